// SPDX-License-Identifier: GPL-3.0-or-later
//
// optimize_map: lowers the distortion of the map of a compatible intrinsic triangulation by
// moving the vertex images, and writes the optimized images.
// Usage: optimize_map [A B AtoB BtoA [STEPS]]
//   default: the genus-0 pair of data/, 10 steps (a negative STEPS: until converged)
// Writes AtoB_optimized.txt and BtoA_optimized.txt into the current directory.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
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
typedef Mesh::Property_map<V, Cit::Face_location> Image_map;

int main(int argc, char** argv) {
  const std::string file_a = argc > 1 ? argv[1] : CGAL::data_file_path("A.off");
  const std::string file_b = argc > 2 ? argv[2] : CGAL::data_file_path("B.obj");
  const std::string file_ab = argc > 3 ? argv[3] : CGAL::data_file_path("AtoB.txt");
  const std::string file_ba = argc > 4 ? argv[4] : CGAL::data_file_path("BtoA.txt");
  const int steps = argc > 5 ? std::atoi(argv[5]) : 10;

  Mesh a, b;
  Image_map a_to_b = a.add_property_map<V, Cit::Face_location>("v:image").first;
  Image_map b_to_a = b.add_property_map<V, Cit::Face_location>("v:image").first;
  if(!CGAL::IO::read_polygon_mesh(file_a, a) || !CGAL::IO::read_polygon_mesh(file_b, b) ||
     !CIT::IO::read_vertex_images(file_ab, a, b, a_to_b) ||
     !CIT::IO::read_vertex_images(file_ba, b, a, b_to_a))
  {
    std::cerr << "cannot read the inputs (build_cit tells why)\n";
    return EXIT_FAILURE;
  }
  Cit cit(a, b);
  if(const CIT::Error_code ec = cit.initialize(a_to_b, b_to_a); ec != CIT::OK) {
    std::cerr << "no CIT: " << CIT::get_error_message(ec) << ": " << cit.message() << '\n';
    return EXIT_FAILURE;
  }

  // Each accepted step moves the images and replaces the CIT by one built from the new images
  // (paper Sec. 6). The defaults are those of the manual; the callback reports every step.
  CIT::Optimization_settings settings;
  settings.max_steps = steps;
  settings.callback = [](const CIT::Optimization_step& s) {
    std::cout << "step " << s.step << ": energy " << s.energy << '\n';
    return true; // false would stop after this step
  };
  const double initial_energy = cit.energy();
  const CIT::Optimization_report report = CIT::optimize(cit, settings);
  std::cout << report.message << '\n';
  if(!report.ok() || report.stop_reason == CIT::Optimization_report::CANCELLED) {
    std::cerr << "optimization failed: " << report.description() << '\n';
    return EXIT_FAILURE;
  }
  if(!(cit.energy() <= initial_energy)) {
    std::cerr << "the energy rose from " << initial_energy << " to " << cit.energy() << '\n';
    return EXIT_FAILURE;
  }

  // The optimized map: the images the current CIT was built from (input vertex i of each side is
  // the i-th vertex of vertices(mesh)).
  Image_map optimized_ab = a.add_property_map<V, Cit::Face_location>("v:optimized").first;
  Image_map optimized_ba = b.add_property_map<V, Cit::Face_location>("v:optimized").first;
  for(V v : vertices(a))
    put(optimized_ab, v, cit.built_image(0, Cit::Index(v)));
  for(V v : vertices(b))
    put(optimized_ba, v, cit.built_image(1, Cit::Index(v)));
  if(!CIT::IO::write_vertex_images("AtoB_optimized.txt", a, b, optimized_ab) ||
     !CIT::IO::write_vertex_images("BtoA_optimized.txt", b, a, optimized_ba))
  {
    std::cerr << "cannot write the optimized images\n";
    return EXIT_FAILURE;
  }

  // The files hold the whole map: a CIT built again from them (with the options the optimizer
  // built its CITs with) has the optimized energy.
  Cit again(a, b);
  if(!CIT::IO::read_vertex_images("AtoB_optimized.txt", a, b, a_to_b) ||
     !CIT::IO::read_vertex_images("BtoA_optimized.txt", b, a, b_to_a) ||
     again.initialize(a_to_b, b_to_a, cit.initialization_options()) != CIT::OK ||
     again.energy() != cit.energy())
  {
    std::cerr << "the written images do not give the optimized CIT back\n";
    return EXIT_FAILURE;
  }
  std::cout << "energy " << initial_energy << " -> " << cit.energy()
            << "; wrote AtoB_optimized.txt and BtoA_optimized.txt\n";
  return EXIT_SUCCESS;
}
