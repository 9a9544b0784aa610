// SPDX-License-Identifier: GPL-3.0-or-later
//
// landmarks_to_map: from two closed genus-0 meshes and matching landmark files to an optimized
// map with texture transfer, with no other tool.
// Usage: landmarks_to_map A.off B.off landmarks_A landmarks_B [OUT [STEPS]]
//   landmarks: one 0-based vertex index per line, or SHREC .vts lines "index x y z"
//   OUT        output directory (default landmarks_to_map_output)
//   STEPS      largest number of optimization steps (default 30; 0: no optimization)
// 1. embeds both meshes into the same orbifold (cones chosen among the landmarks) and locates
//    every vertex of each mesh on the other: OUT/AtoB_initial.txt, OUT/BtoA_initial.txt;
// 2. builds the compatible intrinsic triangulation (the cones are anchors) and optimizes the
//    map: OUT/AtoB_optimized.txt, OUT/BtoA_optimized.txt;
// 3. gives B a spherical texture atlas and carries it onto A through the overlay:
//    OUT/B_on_A.obj + B_on_A.mtl + checker.png, and OUT/B_checker_on_A.png (left B, right A).

#include "texture_on_overlay.h" // first: it compiles the stb implementations (render_png.h)
#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>
#include <cit_support/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Face_location;
typedef Mesh::Vertex_index V;
typedef Mesh::Halfedge_index H;
typedef Mesh::Property_map<H, K::Point_2> UV_map;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if(argc < 5 || argc > 7) {
    std::cerr << "usage: " << argv[0] << " A.off B.off landmarks_A landmarks_B [OUT [STEPS]]\n";
    return EXIT_FAILURE;
  }
  const fs::path out = argc > 5 ? argv[5] : "landmarks_to_map_output";
  const int steps = argc > 6 ? std::atoi(argv[6]) : 30;
  std::error_code fs_error;
  fs::create_directories(out, fs_error);
  Mesh a, b;
  if(!CGAL::IO::read_polygon_mesh(argv[1], a) || !CGAL::IO::read_polygon_mesh(argv[2], b)) {
    std::cerr << "cannot read the meshes\n";
    return EXIT_FAILURE;
  }
  // one 0-based vertex index per line, or SHREC .vts lines "index x y z"
  const CIT::IO::Landmark_read_result la = CIT::IO::read_landmarks(argv[3], a);
  const CIT::IO::Landmark_read_result lb = CIT::IO::read_landmarks(argv[4], b);
  if(!la || !lb) {
    std::cerr << (la ? lb.message : la.message) << '\n';
    return EXIT_FAILURE;
  }

  auto a_to_b = a.add_property_map<V, Face_location>("v:image").first;
  auto b_to_a = b.add_property_map<V, Face_location>("v:image").first;
  // ---- the orbifold images and the CIT, with the cones as anchors (they map exactly onto each
  // other); if the CIT cannot be built from the images, they are computed again with fewer
  // conductivity updates, then with the next cone subsets
  CIT::Orbifold_initialization_options options; // parallelogram orbifold, mean-value weights
  Cit cit(a, b);
  CIT::Initialization_options init;
  init.fix_anchors = true;
  const CIT::Landmark_initialization_result lr = CIT::initialize_from_landmarks(
      cit, a, b, la.indices, lb.indices, a_to_b, b_to_a, options, init);
  const CIT::Orbifold_initialization_result& r = lr.orbifold;
  if(!r) {
    std::cerr << "orbifold initialization failed: " << r.message << '\n';
    return EXIT_FAILURE;
  }
  const CIT::Error_code ec = lr.cit_status;
  std::cout << "cones (landmark positions):";
  for(std::size_t c : r.cones)
    std::cout << ' ' << c;
  std::cout << "\nlandmark error: mean " << r.landmark_error_mean << ", max "
            << r.landmark_error_max << " of the bounding-box diagonal\n"
            << "collapsed embedding triangles: " << r.collapsed_triangles[0] << " on A, "
            << r.collapsed_triangles[1] << " on B (before the conductivity updates "
            << r.collapsed_before_reweighting[0] << " and " << r.collapsed_before_reweighting[1]
            << ")\n";
  CIT::IO::write_vertex_images((out / "AtoB_initial.txt").string(), a, b, a_to_b);
  CIT::IO::write_vertex_images((out / "BtoA_initial.txt").string(), b, a, b_to_a);
  if(ec != CIT::OK) {
    std::cerr << CIT::get_error_message(ec) << ": " << cit.message() << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "CIT with " << cit.triangulation(0).number_of_faces() << " faces, energy "
            << cit.energy() << '\n';

  // ---- optimization of the symmetric Dirichlet energy (paper Sec. 6)
  if(steps > 0) {
    CIT::Optimization_settings settings;
    settings.max_steps = steps;
    settings.callback = [](const CIT::Optimization_step& s) {
      std::cout << "  step " << s.step << ": energy " << s.energy << '\n';
      return true; // false would stop the optimization
    };
    const CIT::Optimization_report report = CIT::optimize(cit, settings);
    std::cout << report.message << '\n';
    auto optimized_ab = a.add_property_map<V, Face_location>("v:optimized").first;
    auto optimized_ba = b.add_property_map<V, Face_location>("v:optimized").first;
    Cit::Index i = 0; // the images the optimized CIT was built from
    for(V v : vertices(a))
      put(optimized_ab, v, cit.built_image(0, i++));
    i = 0;
    for(V v : vertices(b))
      put(optimized_ba, v, cit.built_image(1, i++));
    CIT::IO::write_vertex_images((out / "AtoB_optimized.txt").string(), a, b, optimized_ab);
    CIT::IO::write_vertex_images((out / "BtoA_optimized.txt").string(), b, a, optimized_ba);
  }

  // ---- B's spherical texture atlas carried onto A through the overlay, per polygon corner
  UV_map uv_b = b.add_property_map<H, K::Point_2>("h:uv").first;
  if(!CIT::compute_spherical_uv_atlas(b, uv_b)) {
    std::cerr << "no texture atlas for B\n";
    return EXIT_FAILURE;
  }
  std::string error;
  std::size_t polygons = 0, overlay_vertices = 0;
  if(!cit_examples::write_texture_on_overlay(cit, a, b, uv_b, out, error, polygons,
                                             overlay_vertices)) {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << (out / "B_on_A.obj").string() << " and "
            << (out / "B_checker_on_A.png").string() << '\n';
  return EXIT_SUCCESS;
}
