// SPDX-License-Identifier: GPL-3.0-or-later
//
// signpost_delaunay: the signpost layer alone. Builds the signpost intrinsic triangulation of a
// mesh, inserts random points of the surface, flips to the intrinsic Delaunay triangulation and
// checks it. The surface itself never changes: only its triangulation does.
// Usage: signpost_delaunay [MESH [POINTS]]
//   default: data/sliver_sphere.off (a sphere made of sliver triangles), 200 points

#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Mesh> Signpost;

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("sliver_sphere.off");
  const int points = argc > 2 ? std::atoi(argv[2]) : 200;
  const unsigned int seed = 1;                 // the random points are the same on every run
  const double relative_area_tolerance = 1e-9; // rounding in the sum of the face areas

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || points < 0) {
    std::cerr << "cannot read a polygon mesh from " << file << '\n';
    return EXIT_FAILURE;
  }
  // reads the mesh once (a closed, manifold triangle mesh); the mesh is not modified
  Signpost tri(mesh);
  if(tri.error_code() != CIT::OK) {
    std::cerr << file << ": " << CIT::get_error_message(tri.error_code()) << '\n';
    return EXIT_FAILURE;
  }
  const double area = tri.total_area();
  std::cout << "input: " << tri.number_of_vertices() << " vertices, " << tri.number_of_faces()
            << " faces, smallest angle " << tri.minimum_angle() << " rad\n";

  // Intrinsic Delaunay flips: every edge gets a non-negative cotangent weight. The edges become
  // geodesics across the input faces; the slivers disappear from the triangulation.
  int flips = tri.flip_to_delaunay();
  std::cout << "intrinsic Delaunay after " << flips << " flips: smallest angle "
            << tri.minimum_angle() << " rad\n";

  // Random points of the surface (a random input face, uniform barycentric weights) are located
  // in the intrinsic triangulation (a face, an edge or a vertex) and inserted there; more flips
  // make the triangulation Delaunay again.
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> random_face(0, int(num_faces(mesh)) - 1);
  std::uniform_real_distribution<double> random_weight(0.0, 1.0);
  for(int i = 0; i < points; ++i) {
    double u = random_weight(random), v = random_weight(random);
    if(u + v > 1) { // fold the unit square onto the triangle u + v <= 1
      u = 1 - u;
      v = 1 - v;
    }
    tri.insert_vertex(CIT::Surface_point::face(random_face(random), 1 - u - v, u, v));
  }
  flips = tri.flip_to_delaunay();
  int non_delaunay = 0;
  for(Signpost::Index e = 0; e < tri.edge_capacity(); ++e)
    if(tri.is_edge_alive(e) && !tri.is_delaunay(e))
      ++non_delaunay;
  std::cout << "after " << points << " insertions and " << flips
            << " flips: " << tri.number_of_vertices() << " vertices, " << tri.number_of_faces()
            << " faces, non-Delaunay edges " << non_delaunay << ", largest signpost error "
            << tri.max_signpost_error() << " rad\n";

  // Checks: Delaunay, the same surface (area), a valid signpost triangulation (connectivity,
  // edge lengths, angles and the locations of the vertices on the input mesh).
  if(non_delaunay != 0 || std::abs(tri.total_area() - area) > relative_area_tolerance * area ||
     !tri.is_valid(&std::cerr))
  {
    std::cerr << "the intrinsic Delaunay triangulation is not as expected\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
