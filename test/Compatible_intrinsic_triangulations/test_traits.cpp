// SPDX-License-Identifier: GPL-3.0-or-later
// The traits concept: the whole public API instantiated with a minimal archetype of
// CompatibleIntrinsicTriangulationTraits_3 on a point type that has no CGAL kernel, so that a
// member the package uses but the concept does not list, or a predicate taken from the points'
// kernel instead of the traits, fails to compile; the traits object given as `geom_traits` is
// the one used; a layout kernel other than the default.
#include "test_pairs.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_traits_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/generators.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <array>
#include <atomic>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel IK;

namespace {

// ---------------------------------------------------------------------------------------------
// the archetype: exactly the members of the concept, on a point type without a kernel

/// a 3D point with nothing but its coordinates, readable only through the traits
class Archetype_point_3
{
public:
  Archetype_point_3() = default;
  Archetype_point_3(double x, double y, double z)
    : m_c{{x, y, z}} {}
  double coordinate(int i) const { return m_c[std::size_t(i)]; }

private:
  std::array<double, 3> m_c{{0, 0, 0}};
};

IK::Point_3 to_kernel_point(const Archetype_point_3& p) {
  return IK::Point_3(p.coordinate(0), p.coordinate(1), p.coordinate(2));
}

/// counts the calls of the predicates made through one traits object (and its copies)
struct Call_counters
{
  std::atomic<long> orientation{0}, collinear{0}, coordinates{0}, barycenter{0};
};

class Archetype_traits
{
public:
  typedef double FT;
  typedef Archetype_point_3 Point_3;
  typedef IK::Point_2 Point_2;

  struct Compute_coordinate
  {
    int i = 0;
    Call_counters* counters = nullptr;
    FT operator()(const Point_3& p) const {
      if(counters)
        ++counters->coordinates;
      return p.coordinate(i);
    }
  };
  typedef Compute_coordinate Compute_x_3;
  typedef Compute_coordinate Compute_y_3;
  typedef Compute_coordinate Compute_z_3;

  struct Collinear_3
  {
    Call_counters* counters = nullptr;
    bool operator()(const Point_3& p, const Point_3& q, const Point_3& r) const {
      if(counters)
        ++counters->collinear;
      return CGAL::collinear(to_kernel_point(p), to_kernel_point(q), to_kernel_point(r));
    }
  };

  struct Construct_barycenter_3
  {
    Call_counters* counters = nullptr;
    Point_3
    operator()(const Point_3& p, FT wp, const Point_3& q, FT wq, const Point_3& r, FT wr) const {
      if(counters)
        ++counters->barycenter;
      const IK::Point_3 b =
          CGAL::barycenter(to_kernel_point(p), wp, to_kernel_point(q), wq, to_kernel_point(r), wr);
      return Point_3(b.x(), b.y(), b.z());
    }
  };

  struct Orientation_2
  {
    Call_counters* counters = nullptr;
    CGAL::Orientation operator()(const Point_2& p, const Point_2& q, const Point_2& r) const {
      if(counters)
        ++counters->orientation;
      return CGAL::orientation(p, q, r);
    }
  };

  Archetype_traits() = default;
  explicit Archetype_traits(Call_counters* counters)
    : m_counters(counters) {}

  Compute_x_3 compute_x_3_object() const { return {0, m_counters}; }
  Compute_y_3 compute_y_3_object() const { return {1, m_counters}; }
  Compute_z_3 compute_z_3_object() const { return {2, m_counters}; }
  Collinear_3 collinear_3_object() const { return {m_counters}; }
  Construct_barycenter_3 construct_barycenter_3_object() const { return {m_counters}; }
  Orientation_2 orientation_2_object() const { return {m_counters}; }

private:
  Call_counters* m_counters = nullptr;
};

typedef CGAL::Surface_mesh<Archetype_point_3> Archetype_mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Archetype_mesh, Archetype_traits> Archetype_cit;
typedef Archetype_cit::Face_location Archetype_location;
typedef Archetype_mesh::Property_map<Archetype_mesh::Vertex_index, Archetype_location>
    Archetype_image_map;

} // namespace

// every member compiles with the archetype
template class CGAL::Compatible_intrinsic_triangulations::
    Signpost_intrinsic_triangulation_3<Archetype_mesh, Archetype_traits>;
template class CGAL::Compatible_intrinsic_triangulations::
    Compatible_intrinsic_triangulation_3<Archetype_mesh, Archetype_traits>;

namespace {

// copies `in` vertex by vertex and face by face, so that indices are kept
void copy_to_archetype(const cit_test::Mesh& in, Archetype_mesh& out) {
  for(auto v : vertices(in)) {
    const IK::Point_3& p = in.point(v);
    out.add_vertex(Archetype_point_3(p.x(), p.y(), p.z()));
  }
  for(auto f : faces(in)) {
    std::vector<Archetype_mesh::Vertex_index> c;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, in), in))
      c.push_back(Archetype_mesh::Vertex_index(std::size_t(target(h, in))));
    out.add_face(c);
  }
}

// the location on the copy of a location on the original: the weights follow the corners of
// the face from halfedge(f), which the copy need not keep, so they are matched by vertex
Archetype_location
copy_location(const cit_test::Loc& l, const cit_test::Mesh& in, const Archetype_mesh& out) {
  const Archetype_mesh::Face_index f(std::size_t(l.first));
  std::array<double, 3> w{{0, 0, 0}};
  int k = 0;
  for(auto h : CGAL::halfedges_around_face(halfedge(l.first, in), in)) {
    int slot = 0;
    for(auto g : CGAL::halfedges_around_face(halfedge(f, out), out)) {
      if(std::size_t(source(g, out)) == std::size_t(source(h, in)))
        break;
      ++slot;
    }
    REQUIRE(slot < 3);
    w[std::size_t(slot)] = double(l.second[std::size_t(k++)]);
  }
  return Archetype_location(f, w);
}

double polygon_area(const std::vector<IK::Point_3>& q) {
  IK::Vector_3 twice(0, 0, 0);
  for(std::size_t i = 1; i + 1 < q.size(); ++i)
    twice = twice + CGAL::cross_product(q[i] - q[0], q[i + 1] - q[0]);
  return 0.5 * std::sqrt(twice.squared_length());
}

} // namespace

TEST_CASE("the whole public API with an archetype traits class", "[traits]") {
  cit_test::Pair reference;
  cit_test::make_generated_pair(reference, 400, 1);
  // the reference run: Surface_mesh<EPICK>, default traits
  cit_test::Cit expected(reference.a, reference.b);
  REQUIRE(expected.initialize(reference.a_img, reference.b_img) == CIT::OK);
  const double expected_initial = expected.energy();
  CIT::Optimization_settings settings;
  settings.max_steps = 2;
  settings.threads = 1;
  REQUIRE(CIT::optimize(expected, settings).ok());

  Archetype_mesh a, b;
  copy_to_archetype(reference.a, a);
  copy_to_archetype(reference.b, b);
  Archetype_image_map a_to_b =
      a.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:image").first;
  Archetype_image_map b_to_a =
      b.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:image").first;
  for(auto v : vertices(reference.a))
    a_to_b[Archetype_mesh::Vertex_index(std::size_t(v))] =
        copy_location(reference.a_img[v], reference.b, b);
  for(auto v : vertices(reference.b))
    b_to_a[Archetype_mesh::Vertex_index(std::size_t(v))] =
        copy_location(reference.b_img[v], reference.a, a);

  Call_counters counters;
  const Archetype_traits traits(&counters);
  Archetype_cit cit(a, b, CGAL::parameters::geom_traits(traits),
                    CGAL::parameters::geom_traits(traits));
  REQUIRE(cit.error_code() == CIT::OK);
  // the input checks read the coordinates and test every face through the object given
  CHECK(counters.coordinates == 3 * long(num_vertices(a) + num_vertices(b)));
  CHECK(counters.collinear == long(num_faces(a) + num_faces(b)));
  REQUIRE(cit.initialize(a_to_b, b_to_a) == CIT::OK);
  REQUIRE(cit.is_valid(a_to_b, b_to_a));
  // every layout decision went through the object given
  CHECK(counters.orientation > 0);
  CHECK(cit.energy() == Approx(expected_initial).epsilon(1e-12));
  REQUIRE(CIT::optimize(cit, settings).ok());
  CHECK(cit.energy() == Approx(expected.energy()).epsilon(1e-12));

  // the overlay, its positions on B by the traits' barycenter
  typedef CGAL::Surface_mesh<IK::Point_3> Overlay;
  Overlay overlay;
  auto on_a = overlay.add_property_map<Overlay::Vertex_index, Archetype_location>("v:on_a").first;
  auto on_b = overlay.add_property_map<Overlay::Vertex_index, Archetype_location>("v:on_b").first;
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b) == CIT::OK);
  auto on_b_points =
      overlay.add_property_map<Overlay::Vertex_index, Archetype_point_3>("v:b").first;
  const long before = counters.barycenter;
  CIT::compute_overlay_positions(overlay, on_b, b, on_b_points,
                                 CGAL::parameters::geom_traits(traits));
  CHECK(counters.barycenter - before == long(num_vertices(overlay)));
  double area_b = 0;
  for(auto f : faces(overlay)) {
    std::vector<IK::Point_3> q;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, overlay), overlay))
      q.push_back(to_kernel_point(on_b_points[target(h, overlay)]));
    area_b += polygon_area(q);
  }
  CHECK(area_b == Approx(CGAL::Polygon_mesh_processing::area(reference.b)).epsilon(1e-9));

  // a point mapped across, an attribute interpolated there
  const std::optional<Archetype_location> mapped =
      cit.map_to_b(cit.triangulation(0).face_location(0));
  REQUIRE(mapped);
  auto ones = b.add_property_map<Archetype_mesh::Vertex_index, double>("v:one", 1.0).first;
  CHECK(CIT::interpolate(*mapped, b, ones) == Approx(1.0));

  // the built images written and read back
  for(int s = 0; s < 2; ++s) {
    Archetype_mesh& m = s == 0 ? a : b;
    const Archetype_mesh& other = s == 0 ? b : a;
    Archetype_image_map built =
        m.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:built").first;
    std::size_t i = 0;
    for(auto v : vertices(m))
      built[v] = cit.built_image(s, Archetype_cit::Index(i++));
    const std::string file = std::string("traits_archetype_") + (s == 0 ? "AtoB.txt" : "BtoA.txt");
    REQUIRE(CIT::IO::write_vertex_images(file, m, other, built).ok());
    Archetype_image_map read =
        m.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:read").first;
    REQUIRE(CIT::IO::read_vertex_images(file, m, other, read).ok());
  }
}

TEST_CASE("maps from landmarks and landmark files with an archetype traits class", "[traits]") {
  cit_test::Mesh ia, ib;
  CIT::make_icosphere(ia, 2);
  CIT::make_icosphere(ib, 2);
  for(auto v : vertices(ib)) // an ellipsoid
    ib.point(v) = IK::Point_3(1.5 * ib.point(v).x(), ib.point(v).y(), 0.8 * ib.point(v).z());
  Archetype_mesh a, b;
  copy_to_archetype(ia, a);
  copy_to_archetype(ib, b);

  // a .vts file: its coordinates are compared through the traits
  const std::string vts = "traits_archetype_landmarks.vts";
  const std::vector<std::size_t> landmarks{0, 1, 2, 3, 7};
  {
    std::ofstream out(vts);
    for(std::size_t i : landmarks) {
      const IK::Point_3& p = ia.point(cit_test::Mesh::Vertex_index(i));
      out << i << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  }
  Call_counters counters;
  const Archetype_traits traits(&counters);
  const CIT::IO::Landmark_read_result read =
      CIT::IO::read_landmarks(vts, a, 1e-4, CGAL::parameters::geom_traits(traits));
  REQUIRE(read.ok());
  CHECK(read.indices == landmarks);
  CHECK(counters.coordinates == 3 * long(num_vertices(a)));

  // the same map as on Surface_mesh<EPICK> with the default traits
  cit_test::Cit expected(ia, ib);
  auto ea = ia.add_property_map<cit_test::Mesh::Vertex_index, cit_test::Loc>("v:img").first;
  auto eb = ib.add_property_map<cit_test::Mesh::Vertex_index, cit_test::Loc>("v:img").first;
  CIT::Initialization_options init;
  init.fix_anchors = true;
  REQUIRE(CIT::initialize_from_landmarks(expected, ia, ib, landmarks, landmarks, ea, eb, {}, init)
              .ok());

  Archetype_cit cit(a, b, CGAL::parameters::geom_traits(traits),
                    CGAL::parameters::geom_traits(traits));
  Archetype_image_map a_to_b =
      a.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:image").first;
  Archetype_image_map b_to_a =
      b.add_property_map<Archetype_mesh::Vertex_index, Archetype_location>("v:image").first;
  const CIT::Landmark_initialization_result r = CIT::initialize_from_landmarks(
      cit, a, b, read.indices, read.indices, a_to_b, b_to_a, {}, init);
  INFO(r.message);
  REQUIRE(r.ok());
  REQUIRE(cit.is_valid(a_to_b, b_to_a));
  CHECK(cit.energy() == Approx(expected.energy()).epsilon(1e-12));
}

// ---------------------------------------------------------------------------------------------
// another layout kernel: Simple_cartesian<double> decides the layouts in floating point. On a
// well-shaped pair no decision is near a tie, so it gives the same CIT as the default.

TEST_CASE("a layout kernel other than the default", "[traits]") {
  typedef CIT::Compatible_intrinsic_triangulation_traits_3<IK, CGAL::Simple_cartesian<double>>
      Floating_layout_traits;
  typedef CIT::Compatible_intrinsic_triangulation_3<cit_test::Mesh, Floating_layout_traits>
      Floating_cit;
  static_assert(std::is_same<Floating_cit::Traits, Floating_layout_traits>::value, "");
  cit_test::Pair p;
  cit_test::make_generated_pair(p, 400, 1);
  cit_test::Cit exact_layouts(p.a, p.b);
  Floating_cit floating_layouts(p.a, p.b);
  REQUIRE(exact_layouts.initialize(p.a_img, p.b_img) == CIT::OK);
  REQUIRE(floating_layouts.initialize(p.a_img, p.b_img) == CIT::OK);
  REQUIRE(floating_layouts.is_valid(p.a_img, p.b_img));
  CHECK(floating_layouts.energy() == Approx(exact_layouts.energy()).epsilon(1e-12));
  CHECK(floating_layouts.triangulation(0).number_of_edges() ==
        exact_layouts.triangulation(0).number_of_edges());
}

// ---------------------------------------------------------------------------------------------
// a CGAL kernel is itself a model of the concept (it has every member, and is its own layout
// kernel): passed as `geom_traits`, it gives the CIT of the default traits

TEST_CASE("a CGAL kernel as the traits class", "[traits]") {
  typedef CIT::Compatible_intrinsic_triangulation_3<cit_test::Mesh, IK> Kernel_cit;
  static_assert(std::is_same<Kernel_cit::Traits, IK>::value, "");
  cit_test::Pair p;
  cit_test::make_generated_pair(p, 400, 1);
  cit_test::Cit by_default(p.a, p.b);
  Kernel_cit by_kernel(p.a, p.b, CGAL::parameters::geom_traits(IK()),
                       CGAL::parameters::geom_traits(IK()));
  REQUIRE(by_default.initialize(p.a_img, p.b_img) == CIT::OK);
  REQUIRE(by_kernel.initialize(p.a_img, p.b_img) == CIT::OK);
  REQUIRE(by_kernel.is_valid(p.a_img, p.b_img));
  CHECK(by_kernel.energy() == by_default.energy());
  CHECK(by_kernel.triangulation(0).number_of_edges() ==
        by_default.triangulation(0).number_of_edges());
  REQUIRE(by_kernel.overlay_status() == CIT::OK);
  CHECK(by_kernel.overlay_status() == by_default.overlay_status());
}
