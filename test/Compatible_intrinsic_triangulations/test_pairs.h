// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh pair with vertex-image maps, and the vase data set loaded into one, for the tests of
// the map (overlay, optimization).
#ifndef CIT_TEST_PAIRS_H
#define CIT_TEST_PAIRS_H

#include "test_utils.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/demo_pairs.h>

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
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/AtoB.txt"), p.a, p.b, p.a_img).ok);
  REQUIRE(CIT::IO::read_vertex_images(shared_data("vase/BtoA.txt"), p.b, p.a, p.b_img).ok);
  return true;
}

} // namespace cit_test

#endif // CIT_TEST_PAIRS_H
