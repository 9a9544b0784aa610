// SPDX-License-Identifier: GPL-3.0-or-later
//
// Builds a signpost intrinsic triangulation over a triangle mesh, inserts random points on the
// surface, flips to the intrinsic Delaunay triangulation and prints statistics.
//
// Usage: signpost_delaunay [mesh.off|obj|ply] [--points N] [--seed S]
// Without a mesh file, a generated mesh full of sliver triangles is used.

#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Mesh> Signpost;

int main(int argc, char** argv) {
  std::string filename;
  int points = 2000;
  unsigned seed = 1;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--points" && i + 1 < argc)
      points = std::atoi(argv[++i]);
    else if(arg == "--seed" && i + 1 < argc)
      seed = unsigned(std::atoi(argv[++i]));
    else if(arg == "--help" || arg == "-h") {
      std::cout << "usage: signpost_delaunay [mesh] [--points N] [--seed S]\n"
                   "Inserts N random surface points into the intrinsic triangulation of the mesh\n"
                   "(default: a generated sliver-rich sphere), flips to intrinsic Delaunay and\n"
                   "prints statistics.\n";
      return EXIT_SUCCESS;
    } else
      filename = arg;
  }
  if(points < 0) {
    std::cerr << "error: --points must be non-negative\n";
    return EXIT_FAILURE;
  }

  Mesh mesh;
  if(filename.empty()) {
    CIT::make_sliver_mesh(mesh, 160, 1);
    std::cout << "input: generated sliver-rich sphere\n";
  } else if(!CGAL::IO::read_polygon_mesh(filename, mesh)) {
    std::cerr << "error: cannot read a polygon mesh from " << filename << '\n';
    return EXIT_FAILURE;
  } else {
    std::cout << "input: " << filename << '\n';
  }

  Signpost tri(mesh);
  if(tri.error_code() != CIT::OK) {
    std::cerr << "error: " << (filename.empty() ? "generated mesh" : filename) << ": "
              << CIT::get_error_message(tri.error_code()) << '\n';
    return EXIT_FAILURE;
  }
  const double rad_to_deg = 180.0 / 3.14159265358979323846;
  std::cout << "input mesh: " << tri.number_of_vertices() << " vertices, " << tri.number_of_faces()
            << " faces, area " << tri.total_area() << ", min angle "
            << tri.minimum_angle() * rad_to_deg << " deg\n";

  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  // random points: a random input face and random barycentric weights
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> face_dist(0, int(num_faces(mesh)) - 1);
  std::uniform_real_distribution<double> w(0.0, 1.0);
  int inserted = 0;
  for(int i = 0; i < points; ++i) {
    double a = w(gen), b = w(gen);
    if(a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const CIT::Surface_point p = CIT::Surface_point::face(face_dist(gen), 1 - a - b, a, b);
    const int v = tri.insert_vertex(p);
    inserted += tri.is_original_vertex(v) ? 0 : 1;
  }
  const auto t1 = Clock::now();
  const int flips = tri.flip_to_delaunay();
  const auto t2 = Clock::now();

  int non_delaunay = 0;
  for(int e = 0; e < tri.edge_capacity(); ++e)
    if(tri.is_edge_alive(e) && !tri.is_delaunay(e))
      ++non_delaunay;
  const double ms_insert = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double ms_flip = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::cout << "inserted " << inserted << " vertices in " << ms_insert << " ms\n"
            << "flipped " << flips << " edges to intrinsic Delaunay in " << ms_flip << " ms\n"
            << "intrinsic mesh: " << tri.number_of_vertices() << " vertices, "
            << tri.number_of_edges() << " edges, " << tri.number_of_faces() << " faces\n"
            << "total area " << tri.total_area() << ", min angle "
            << tri.minimum_angle() * rad_to_deg << " deg, non-Delaunay edges " << non_delaunay
            << '\n'
            << "max signpost error " << tri.max_signpost_error() << '\n'
            << "valid: " << (tri.is_valid(&std::cerr) ? "yes" : "no") << '\n';
  return EXIT_SUCCESS;
}
