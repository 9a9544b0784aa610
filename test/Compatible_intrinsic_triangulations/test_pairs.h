// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh pair with vertex-image maps, and the vase data set loaded into one, for the tests of
// the map (overlay, optimization).
#ifndef CIT_TEST_PAIRS_H
#define CIT_TEST_PAIRS_H

#include "test_utils.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <cit_support/demo_pairs.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

namespace cit_test {

typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Loc;

/// two meshes with their image maps (A's vertices on B, B's vertices on A)
struct Pair
{
  Mesh a, b;
  Mesh::Property_map<Mesh::Vertex_index, Loc> a_img, b_img;
  Pair() {
    a_img = a.add_property_map<Mesh::Vertex_index, Loc>("v:image").first;
    b_img = b.add_property_map<Mesh::Vertex_index, Loc>("v:image").first;
  }
};

/// fills `p` with a generated pair of genus 1 (or 0) of about `target_faces` faces per mesh and
/// its exact vertex images (demo_pairs.h, default options otherwise)
inline void make_generated_pair(Pair& p, std::size_t target_faces, int genus = 1) {
  CIT::Demo_pair_options o;
  o.target_faces = target_faces;
  if(genus == 0)
    CIT::make_demo_pair_genus0(p.a, p.b, p.a_img, p.b_img, o);
  else
    CIT::make_demo_pair_genus1(p.a, p.b, p.a_img, p.b_img, o);
}

/// loads the shared vase pair and its images; false (with a warning) if the data set is absent
inline bool load_vase(Pair& p) {
  if(!load_shared_mesh("vase/A-orig-refined.obj", p.a) ||
     !load_shared_mesh("vase/B-orig-refined.obj", p.b))
    return false;
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/AtoB.txt"), p.a, p.b, p.a_img).ok());
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/BtoA.txt"), p.b, p.a, p.b_img).ok());
  return true;
}

/// the 3D point of a location on `m`
inline K::Point_3 point_of(const Mesh& m, const Loc& loc) {
  const auto h = m.halfedge(loc.first);
  const std::array<K::Point_3, 3> c{m.point(m.source(h)), m.point(m.target(h)),
                                    m.point(m.target(m.next(h)))};
  double x = 0, y = 0, z = 0;
  for(int k = 0; k < 3; ++k) {
    x += loc.second[k] * c[k].x();
    y += loc.second[k] * c[k].y();
    z += loc.second[k] * c[k].z();
  }
  return K::Point_3(x, y, z);
}

/// the locations on A and on B of the vertices and corners of an overlay mesh
struct Overlay_locations
{
  Mesh::Property_map<Mesh::Vertex_index, Loc> on_a, on_b;
  Mesh::Property_map<Mesh::Halfedge_index, Loc> corner_a, corner_b;
};

/// the location of vertex v of mesh m as an exact vertex point of one of its faces
inline Loc vertex_location(const Mesh& m, Mesh::Vertex_index v) {
  const auto f = face(halfedge(v, m), m);
  std::array<double, 3> w{{0, 0, 0}};
  int i = 0;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
    w[std::size_t(i++)] = source(h, m) == v ? 1.0 : 0.0;
  return {f, w};
}

/// the identity map between two meshes with the same vertices: vertex i of each on vertex i of
/// the other
inline void set_identity_images(const Mesh& a,
                                const Mesh& b,
                                Mesh::Property_map<Mesh::Vertex_index, Loc> a_img,
                                Mesh::Property_map<Mesh::Vertex_index, Loc> b_img) {
  for(auto v : vertices(a)) {
    a_img[v] = vertex_location(b, v);
    b_img[v] = vertex_location(a, v);
  }
}

/// extracts the overlay mesh of the built `cit` into the empty `overlay` and checks that it tiles
/// both surfaces: closed and valid, with the Euler characteristic of A, and its polygons (each in
/// one face of A and one of B, their corners located there) have areas adding up to the areas of
/// A and of B within 1e-9
inline Overlay_locations
check_overlay_tiling(const Cit& cit, const Mesh& a, const Mesh& b, Mesh& overlay) {
  INFO(cit.overlay_message());
  Overlay_locations l;
  l.on_a = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_a").first;
  l.on_b = overlay.add_property_map<Mesh::Vertex_index, Loc>("v:on_b").first;
  l.corner_a = overlay.add_property_map<Mesh::Halfedge_index, Loc>("h:on_a").first;
  l.corner_b = overlay.add_property_map<Mesh::Halfedge_index, Loc>("h:on_b").first;
  REQUIRE(CIT::extract_overlay_mesh(cit, overlay, l.on_a, l.on_b, l.corner_a, l.corner_b) ==
          CIT::OK);
  REQUIRE(overlay.is_valid());
  REQUIRE(CGAL::is_closed(overlay));
  const auto euler = [](const Mesh& m) {
    return long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  };
  REQUIRE(euler(overlay) == euler(a));
  std::array<double, 2> sum{{0., 0.}};
  for(auto f : faces(overlay))
    for(int s = 0; s < 2; ++s) {
      std::vector<K::Point_3> q;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, overlay), overlay))
        q.push_back(point_of(s == 0 ? a : b, s == 0 ? l.corner_a[h] : l.corner_b[h]));
      K::Vector_3 twice(0, 0, 0);
      for(std::size_t i = 1; i + 1 < q.size(); ++i)
        twice = twice + CGAL::cross_product(q[i] - q[0], q[i + 1] - q[0]);
      sum[s] += 0.5 * std::sqrt(twice.squared_length());
    }
  const double area_a = CGAL::Polygon_mesh_processing::area(a);
  const double area_b = CGAL::Polygon_mesh_processing::area(b);
  CHECK(std::abs(sum[0] - area_a) <= 1e-9 * area_a);
  CHECK(std::abs(sum[1] - area_b) <= 1e-9 * area_b);
  return l;
}

} // namespace cit_test

#endif // CIT_TEST_PAIRS_H
