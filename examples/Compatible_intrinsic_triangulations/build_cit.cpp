// SPDX-License-Identifier: GPL-3.0-or-later
//
// build_cit: builds the compatible intrinsic triangulation (CIT) of two closed meshes A and B
// of equal genus from the images of their vertices on each other, and checks it.
// Usage: build_cit [A B AtoB BtoA]
//   default: the genus-0 pair of data/ (A.off, B.obj, AtoB.txt, BtoA.txt)

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Mesh::Vertex_index V;

int main(int argc, char** argv) {
  const std::string file_a = argc > 1 ? argv[1] : CGAL::data_file_path("A.off");
  const std::string file_b = argc > 2 ? argv[2] : CGAL::data_file_path("B.obj");
  const std::string file_ab = argc > 3 ? argv[3] : CGAL::data_file_path("AtoB.txt");
  const std::string file_ba = argc > 4 ? argv[4] : CGAL::data_file_path("BtoA.txt");

  Mesh a, b;
  if(!CGAL::IO::read_polygon_mesh(file_a, a) || !CGAL::IO::read_polygon_mesh(file_b, b)) {
    std::cerr << "cannot read the meshes " << file_a << " and " << file_b << '\n';
    return EXIT_FAILURE;
  }

  // The image of every vertex of A is a point of B, and vice versa: a face and barycentric
  // weights (PMP's Face_location), read from the package's text format ("src dst w" lines).
  auto a_to_b = a.add_property_map<V, Cit::Face_location>("v:image").first;
  auto b_to_a = b.add_property_map<V, Cit::Face_location>("v:image").first;
  const CIT::IO::Vertex_image_read_result ab = CIT::IO::read_vertex_images(file_ab, a, b, a_to_b);
  const CIT::IO::Vertex_image_read_result ba = CIT::IO::read_vertex_images(file_ba, b, a, b_to_a);
  if(!ab || !ba) {
    std::cerr << (ab ? ba.message : ab.message) << '\n';
    return EXIT_FAILURE;
  }

  // The constructor reads both geometries once (the meshes are not modified); initialize()
  // inserts the images of A's vertices into an intrinsic triangulation of B and those of B's
  // into one of A, then flips, merges and splits until both connectivities are the same.
  Cit cit(a, b);
  if(const CIT::Error_code ec = cit.initialize(a_to_b, b_to_a); ec != CIT::OK) {
    std::cerr << "no CIT: " << CIT::get_error_message(ec) << ": " << cit.message() << '\n';
    return EXIT_FAILURE;
  }

  // The intrinsic triangulation over A (side 0) and the one over B (side 1) are compatible:
  // the same numbers of vertices, edges and faces, corresponding one to one.
  const Cit::Signpost& over_a = cit.triangulation(0);
  const Cit::Signpost& over_b = cit.triangulation(1);
  std::cout << "A: " << num_vertices(a) << " vertices, " << num_faces(a)
            << " faces; B: " << num_vertices(b) << " vertices, " << num_faces(b) << " faces\n"
            << "CIT: " << over_a.number_of_vertices() << " vertices, " << over_a.number_of_edges()
            << " edges, " << over_a.number_of_faces() << " faces on each side, built in "
            << cit.statistics().seconds_total << " s\n";
  if(over_a.number_of_vertices() != over_b.number_of_vertices() ||
     over_a.number_of_edges() != over_b.number_of_edges() ||
     over_a.number_of_faces() != over_b.number_of_faces())
  {
    std::cerr << "the two sides have different sizes\n";
    return EXIT_FAILURE;
  }

  // An independent check: both signpost triangulations are valid, the connectivities are
  // identical, every vertex sits at its image (unless merging moved it), no face is degenerate.
  if(!cit.is_valid(a_to_b, b_to_a, &std::cerr))
    return EXIT_FAILURE;
  std::cout << "valid; vertices moved off their images: " << cit.number_of_moved_vertices(0)
            << " of A, " << cit.number_of_moved_vertices(1) << " of B\n";

  // The distortion of the piecewise-linear map (symmetric Dirichlet energy, both surfaces scaled
  // to area 1) is at least 4, and 4 only for an isometry.
  const double energy = cit.energy();
  std::cout << "energy " << energy << ", smallest angle " << cit.minimum_angle() << " rad\n";
  if(!std::isfinite(energy) || energy < 4) {
    std::cerr << "unexpected energy " << energy << '\n';
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
