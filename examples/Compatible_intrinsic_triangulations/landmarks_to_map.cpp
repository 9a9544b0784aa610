// SPDX-License-Identifier: GPL-3.0-or-later
//
// landmarks_to_map: from two closed genus-0 meshes and a few corresponding vertices
// (landmarks) to a map between them: initial vertex images from orbifold Tutte embeddings, a
// compatible intrinsic triangulation (CIT) built from them, a few optimization steps.
// Usage: landmarks_to_map [A B LANDMARKS_A LANDMARKS_B [STEPS]]
//   landmark files: one 0-based vertex index per line (or SHREC .vts lines "index x y z"); line
//   i of both files are corresponding vertices. Default: the genus-0 pair of data/ with six
//   landmarks, 5 steps. Writes AtoB_from_landmarks.txt and BtoA_from_landmarks.txt.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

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
  const std::string file_la = argc > 3 ? argv[3] : CGAL::data_file_path("A_landmarks.txt");
  const std::string file_lb = argc > 4 ? argv[4] : CGAL::data_file_path("B_landmarks.txt");
  const int steps = argc > 5 ? std::atoi(argv[5]) : 5;

  Mesh a, b;
  if(!CGAL::IO::read_polygon_mesh(file_a, a) || !CGAL::IO::read_polygon_mesh(file_b, b)) {
    std::cerr << "cannot read the meshes " << file_a << " and " << file_b << '\n';
    return EXIT_FAILURE;
  }
  const CIT::IO::Landmark_read_result la = CIT::IO::read_landmarks(file_la, a);
  const CIT::IO::Landmark_read_result lb = CIT::IO::read_landmarks(file_lb, b);
  if(!la || !lb) {
    std::cerr << (la ? lb.message : la.message) << '\n';
    return EXIT_FAILURE;
  }

  // Both meshes are embedded onto the same orbifold (a parallelogram with four cones chosen
  // among the landmarks), which locates every vertex of each mesh on the other. The CIT is then
  // built from these images; if it cannot be, the images are computed again with the fallbacks
  // of Orbifold_initialization_options (fewer conductivity updates, other cones).
  auto a_to_b = a.add_property_map<V, Cit::Face_location>("v:image").first;
  auto b_to_a = b.add_property_map<V, Cit::Face_location>("v:image").first;
  Cit cit(a, b);
  CIT::Initialization_options init;
  init.fix_anchors = true; // the cones map exactly onto each other and stay so (anchors)
  const CIT::Landmark_initialization_result r =
      CIT::initialize_from_landmarks(cit, a, b, la.indices, lb.indices, a_to_b, b_to_a,
                                     CIT::Orbifold_initialization_options(), init);
  if(!r.ok()) {
    std::cerr << "no map from the landmarks: " << r.description() << ' ' << cit.message() << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "cones (positions in the landmark files):";
  for(std::size_t c : r.orbifold.cones)
    std::cout << ' ' << c;
  std::cout << "\nother landmarks: image off its partner by " << r.orbifold.landmark_error_mean
            << " (mean), " << r.orbifold.landmark_error_max
            << " (max) of the bounding-box diagonal\n"
            << "CIT after " << r.cit_builds << " build(s), energy " << cit.energy() << '\n';
  for(std::size_t c : r.orbifold.cones) // each cone of A corresponds to its partner on B
    if(cit.corresponding_vertex(0, Cit::Index(la.indices[c])) != Cit::Index(lb.indices[c])) {
      std::cerr << "cone " << c << " is not mapped onto its partner\n";
      return EXIT_FAILURE;
    }

  // A few steps of the optimizer lower the distortion of this initial map (the anchors stay).
  const double initial_energy = cit.energy();
  CIT::Optimization_settings settings;
  settings.max_steps = steps;
  const CIT::Optimization_report report = CIT::optimize(cit, settings);
  std::cout << report.message << "\nenergy " << initial_energy << " -> " << cit.energy() << '\n';
  if(!cit.is_compatible() || !(cit.energy() <= initial_energy)) {
    std::cerr << "the optimization did not lower the energy\n";
    return EXIT_FAILURE;
  }

  // the map: the images of the vertices of A on B and of B on A
  for(V v : vertices(a))
    put(a_to_b, v, cit.built_image(0, Cit::Index(v)));
  for(V v : vertices(b))
    put(b_to_a, v, cit.built_image(1, Cit::Index(v)));
  if(!CIT::IO::write_vertex_images("AtoB_from_landmarks.txt", a, b, a_to_b) ||
     !CIT::IO::write_vertex_images("BtoA_from_landmarks.txt", b, a, b_to_a))
  {
    std::cerr << "cannot write the images\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote AtoB_from_landmarks.txt and BtoA_from_landmarks.txt\n";
  return EXIT_SUCCESS;
}
