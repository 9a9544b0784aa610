// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that instantiates the package with the exact-constructions kernel,
// with Polyhedron_3 and with a vertex point map given as a named parameter.
#include "test_pairs.h"

#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <catch2/catch.hpp>

#include <unordered_map>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Exact_mesh> Exact_signpost;

// every member compiles with the exact kernel
template class CGAL::Compatible_intrinsic_triangulations::Signpost_intrinsic_triangulation_3<
    Exact_mesh>;

TEST_CASE("signpost layer on an EPECK surface mesh", "[kernels]") {
  Exact_mesh m;
  CIT::make_torus(m, 1.0, 0.4, 20, 10, 1.0);
  Exact_signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  const double area = t.total_area();
  t.flip_to_delaunay();
  REQUIRE(t.is_valid());
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  const Exact_signpost::Face_location loc = t.face_location(0);
  REQUIRE(loc.second[0] + loc.second[1] + loc.second[2] == EK::FT(1));
}

// ---------------------------------------------------------------------------------------------
// The whole pipeline (CIT, optimizer, overlay, image IO) on other mesh types and kernels, against
// the Surface_mesh<EPICK> run on the same input: the same doubles go in (EPECK coordinates
// converted from the EPICK ones), so every figure must agree to 1e-12.

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel IK;
typedef CGAL::Surface_mesh<IK::Point_3> Inexact_mesh;
typedef CGAL::Polyhedron_3<IK> Polyhedron;

// what a run of the pipeline gives
struct Pipeline_figures
{
  double initial_energy = 0, final_energy = 0, reread_energy = 0;
  std::size_t overlay_vertices = 0, overlay_faces = 0;
  double overlay_area_a = 0, overlay_area_b = 0; // the overlay's polygons, on A and on B
  std::vector<double> built_points; // the coordinates of every built image, A's then B's
};

// the area of the overlay polygon of `f`, its corners at `points`
template <class Overlay, class Points>
double polygon_area(const Overlay& overlay,
                    typename boost::graph_traits<Overlay>::face_descriptor f,
                    const Points& points) {
  std::vector<IK::Point_3> q;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, overlay), overlay)) {
    const auto& p = get(points, target(h, overlay));
    q.push_back(
        IK::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  IK::Vector_3 twice(0, 0, 0);
  for(std::size_t i = 1; i + 1 < q.size(); ++i)
    twice = twice + CGAL::cross_product(q[i] - q[0], q[i + 1] - q[0]);
  return 0.5 * std::sqrt(twice.squared_length());
}

// appends to `out` the coordinates of the image of every vertex of `source` (`images`, locations
// on `target`, whose points are `target_points`)
template <class Mesh, class Images, class Points>
void append_image_points(const Mesh& source,
                         const Images& images,
                         const Mesh& target,
                         const Points& target_points,
                         std::vector<double>& out) {
  for(auto v : vertices(source)) {
    const auto p = CIT::interpolate(images.at(v), target, target_points);
    for(int k = 0; k < 3; ++k)
      out.push_back(CGAL::to_double(p[k]));
  }
}

// copies the reference pair (meshes and images) into meshes of type `Mesh` (points converted to
// its kernel), builds a CIT, optimizes three steps, extracts the overlay, writes and reads the
// built images back; `point_map_of` gives the vertex point map of each copied mesh
template <class Mesh, class PointMapMaker>
Pipeline_figures
run_pipeline(const cit_test::Pair& reference, const std::string& tag, PointMapMaker point_map_of) {
  typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
  typedef typename Cit::Face_location Location;
  typedef typename Cit::Traits::FT FT;
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef std::unordered_map<vertex_descriptor, Location> Image_table;

  std::array<Mesh, 2> m;
  std::array<Image_table, 2> tables;
  std::array<std::unordered_map<Inexact_mesh::Face_index, face_descriptor>, 2> face_of;
  std::array<std::unordered_map<Inexact_mesh::Vertex_index, vertex_descriptor>, 2> vertex_of;
  const std::array<const Inexact_mesh*, 2> given{{&reference.a, &reference.b}};
  for(int s = 0; s < 2; ++s)
    CGAL::copy_face_graph(
        *given[s], m[s],
        CGAL::parameters::vertex_to_vertex_output_iterator(
            std::inserter(vertex_of[s], vertex_of[s].end()))
            .face_to_face_output_iterator(std::inserter(face_of[s], face_of[s].end())));
  // the weights of a location follow the corners of its face from halfedge(f), which the copy
  // need not keep: they are matched by vertex
  for(int s = 0; s < 2; ++s) {
    const auto& images = s == 0 ? reference.a_img : reference.b_img;
    const Inexact_mesh& target_mesh = *given[1 - s];
    for(auto v : vertices(*given[s])) {
      const cit_test::Loc& l = images[v];
      const face_descriptor f = face_of[1 - s].at(l.first);
      std::array<FT, 3> w{{FT(0), FT(0), FT(0)}};
      int k = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(l.first, target_mesh), target_mesh)) {
        const vertex_descriptor corner = vertex_of[1 - s].at(source(h, target_mesh));
        int slot = 0;
        for(auto g : CGAL::halfedges_around_face(halfedge(f, m[1 - s]), m[1 - s])) {
          if(source(g, m[1 - s]) == corner)
            break;
          ++slot;
        }
        REQUIRE(slot < 3);
        w[std::size_t(slot)] = FT(l.second[std::size_t(k++)]);
      }
      tables[s][vertex_of[s].at(v)] = Location(f, w);
    }
  }
  auto vpm_a = point_map_of(m[0]);
  auto vpm_b = point_map_of(m[1]);
  boost::associative_property_map<Image_table> a_to_b(tables[0]), b_to_a(tables[1]);
  typedef boost::associative_property_map<Image_table> Image_map;

  Pipeline_figures z;
  Cit cit(m[0], m[1], CGAL::parameters::vertex_point_map(vpm_a),
          CGAL::parameters::vertex_point_map(vpm_b));
  REQUIRE(cit.error_code() == CIT::OK);
  const CIT::Error_code built = cit.initialize(a_to_b, b_to_a);
  INFO(tag << ": " << cit.message());
  REQUIRE(built == CIT::OK);
  REQUIRE(cit.is_valid(a_to_b, b_to_a));
  z.initial_energy = cit.energy();
  CIT::Optimization_settings settings;
  settings.max_steps = 3;
  settings.threads = 1;
  const CIT::Optimization_report report = CIT::optimize(cit, settings);
  REQUIRE(report.ok());
  z.final_energy = cit.energy();
  // the built images (the optimized map)
  std::array<Image_table, 2> built_images;
  for(int s = 0; s < 2; ++s) {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(m[s]))
      built_images[s][v] = cit.built_image(s, typename Cit::Index(i++));
  }
  REQUIRE(cit.is_valid(Image_map(built_images[0]), Image_map(built_images[1])));

  // the overlay, its polygons measured on A (the point map written) and on B
  // (compute_overlay_positions() from the locations on B)
  typedef CGAL::Surface_mesh<IK::Point_3> Overlay;
  Overlay overlay;
  auto on_a = overlay.add_property_map<Overlay::Vertex_index, Location>("v:on_a").first;
  auto on_b = overlay.add_property_map<Overlay::Vertex_index, Location>("v:on_b").first;
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b) == CIT::OK);
  typedef typename boost::property_traits<decltype(vpm_b)>::value_type Point;
  auto on_b_points = overlay.add_property_map<Overlay::Vertex_index, Point>("v:b").first;
  CIT::compute_overlay_positions(overlay, on_b, m[1], on_b_points,
                                 CGAL::parameters::vertex_point_map(vpm_b));
  z.overlay_vertices = num_vertices(overlay);
  z.overlay_faces = num_faces(overlay);
  for(auto f : faces(overlay)) {
    z.overlay_area_a += polygon_area(overlay, f, overlay.points());
    z.overlay_area_b += polygon_area(overlay, f, on_b_points);
  }

  // the built images as points, then written and read back: the same CIT
  append_image_points(m[0], built_images[0], m[1], vpm_b, z.built_points);
  append_image_points(m[1], built_images[1], m[0], vpm_a, z.built_points);
  std::array<Image_table, 2> read;
  for(int s = 0; s < 2; ++s) {
    const std::string file = "kernels_" + tag + (s == 0 ? "_AtoB.txt" : "_BtoA.txt");
    REQUIRE(CIT::IO::write_vertex_images(file, m[s], m[1 - s], Image_map(built_images[s])).ok());
    REQUIRE(CIT::IO::read_vertex_images(file, m[s], m[1 - s], Image_map(read[s])).ok());
  }
  Cit again(m[0], m[1], CGAL::parameters::vertex_point_map(vpm_a),
            CGAL::parameters::vertex_point_map(vpm_b));
  REQUIRE(again.initialize(Image_map(read[0]), Image_map(read[1]), cit.initialization_options()) ==
          CIT::OK);
  z.reread_energy = again.energy();
  return z;
}

// the map from landmarks on meshes of type `Mesh` copied from `a` and `b` (points converted):
// the CIT's energy, then the coordinates of every image (A's then B's)
template <class Mesh, class PointMapMaker>
std::vector<double> landmark_map(const Inexact_mesh& a,
                                 const Inexact_mesh& b,
                                 const std::vector<std::size_t>& landmarks,
                                 PointMapMaker point_map_of) {
  typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
  typedef typename Cit::Face_location Location;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef std::unordered_map<vertex_descriptor, Location> Image_table;
  std::array<Mesh, 2> m;
  CGAL::copy_face_graph(a, m[0]);
  CGAL::copy_face_graph(b, m[1]);
  auto vpm_a = point_map_of(m[0]);
  auto vpm_b = point_map_of(m[1]);
  Image_table ta, tb;
  boost::associative_property_map<Image_table> a_to_b(ta), b_to_a(tb);
  Cit cit(m[0], m[1], CGAL::parameters::vertex_point_map(vpm_a),
          CGAL::parameters::vertex_point_map(vpm_b));
  CIT::Initialization_options init;
  init.fix_anchors = true;
  const CIT::Landmark_initialization_result r = CIT::initialize_from_landmarks(
      cit, m[0], m[1], landmarks, landmarks, a_to_b, b_to_a, CIT::Orbifold_initialization_options(),
      init, CGAL::parameters::vertex_point_map(vpm_a), CGAL::parameters::vertex_point_map(vpm_b));
  INFO(r.message);
  REQUIRE(r.ok());
  REQUIRE(cit.is_valid(a_to_b, b_to_a));
  std::vector<double> z(1, cit.energy());
  append_image_points(m[0], ta, m[1], vpm_b, z);
  append_image_points(m[1], tb, m[0], vpm_a, z);
  return z;
}

void require_same_figures(const Pipeline_figures& x, const Pipeline_figures& r) {
  const auto close = [](double p, double q) { return std::abs(p - q) <= 1e-12 * std::abs(q); };
  CHECK(close(x.initial_energy, r.initial_energy));
  CHECK(close(x.final_energy, r.final_energy));
  CHECK(close(x.reread_energy, r.reread_energy));
  CHECK(x.overlay_vertices == r.overlay_vertices);
  CHECK(x.overlay_faces == r.overlay_faces);
  CHECK(close(x.overlay_area_a, r.overlay_area_a));
  CHECK(close(x.overlay_area_b, r.overlay_area_b));
  REQUIRE(x.built_points.size() == r.built_points.size());
  double worst = 0;
  for(std::size_t k = 0; k < x.built_points.size(); ++k)
    worst = std::max(worst, std::abs(x.built_points[k] - r.built_points[k]));
  CHECK(worst <= 1e-12);
}

// a vertex point map that is not the mesh's internal one: the internal points of `m` are moved
// away, the true ones kept in a property map
struct Outside_points
{
  typedef Inexact_mesh::Property_map<Inexact_mesh::Vertex_index, IK::Point_3> Map;
  Map operator()(Inexact_mesh& m) const {
    Map true_points = m.add_property_map<Inexact_mesh::Vertex_index, IK::Point_3>("v:true").first;
    for(auto v : vertices(m)) {
      true_points[v] = m.point(v);
      m.point(v) = IK::Point_3(1e3 + double(v), 0, 0); // garbage that must not be read
    }
    return true_points;
  }
};

struct Internal_points
{
  template <class Mesh>
  auto operator()(Mesh& m) const {
    return get(CGAL::vertex_point, m);
  }
};

} // namespace

TEST_CASE("the whole pipeline on EPECK meshes, Polyhedron_3 and a named vertex point map",
          "[kernels]") {
  cit_test::Pair reference;
  cit_test::make_generated_pair(reference, 600, 1);
  const Pipeline_figures r = run_pipeline<Inexact_mesh>(reference, "epick", Internal_points());
  CHECK(r.final_energy < r.initial_energy);
  CHECK(std::abs(r.overlay_area_a - CGAL::Polygon_mesh_processing::area(reference.a)) <=
        1e-9 * r.overlay_area_a);
  CHECK(std::abs(r.overlay_area_b - CGAL::Polygon_mesh_processing::area(reference.b)) <=
        1e-9 * r.overlay_area_b);
  CHECK(std::abs(r.reread_energy - r.final_energy) <= 1e-12 * r.final_energy);
  SECTION("Surface_mesh<EPECK::Point_3>") {
    require_same_figures(run_pipeline<Exact_mesh>(reference, "epeck", Internal_points()), r);
  }
  SECTION("Polyhedron_3<EPICK>") {
    require_same_figures(run_pipeline<Polyhedron>(reference, "polyhedron", Internal_points()), r);
  }
  SECTION("Surface_mesh<EPICK> with a vertex point map given as a named parameter") {
    require_same_figures(run_pipeline<Inexact_mesh>(reference, "point_map", Outside_points()), r);
  }
}

TEST_CASE("maps from landmarks on Polyhedron_3 and with a named vertex point map", "[kernels]") {
  Inexact_mesh a, b;
  CIT::make_icosphere(a, 2);
  CIT::make_icosphere(b, 2);
  for(auto v : vertices(b)) // an ellipsoid
    b.point(v) = IK::Point_3(1.5 * b.point(v).x(), b.point(v).y(), 0.8 * b.point(v).z());
  const std::vector<std::size_t> landmarks{0, 1, 2, 3, 7};
  const std::vector<double> r = landmark_map<Inexact_mesh>(a, b, landmarks, Internal_points());
  const auto same = [&](const std::vector<double>& x) {
    REQUIRE(x.size() == r.size());
    CHECK(std::abs(x[0] - r[0]) <= 1e-12 * r[0]); // the energy
    double worst = 0;
    for(std::size_t k = 1; k < x.size(); ++k)
      worst = std::max(worst, std::abs(x[k] - r[k]));
    CHECK(worst <= 1e-12);
  };
  SECTION("Polyhedron_3<EPICK>") {
    same(landmark_map<Polyhedron>(a, b, landmarks, Internal_points()));
  }
  SECTION("Surface_mesh<EPICK> with a vertex point map given as a named parameter") {
    same(landmark_map<Inexact_mesh>(a, b, landmarks, Outside_points()));
  }
}
