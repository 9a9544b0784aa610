// SPDX-License-Identifier: GPL-3.0-or-later
// Shared helpers of the test executables: meshes, data paths and invariant checks.
#ifndef CIT_TEST_UTILS_H
#define CIT_TEST_UTILS_H

#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace cit_test {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Mesh> Signpost;
typedef CIT::Surface_point Surface_point;

inline std::string shared_data(const std::string& rel) {
  return std::string(CIT_SHARED_DATA_DIR) + "/" + rel;
}

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// loads a mesh of the shared data set; returns false (and warns) if the data set is absent
inline bool load_shared_mesh(const std::string& rel, Mesh& m) {
  const std::string path = shared_data(rel);
  if(!file_exists(path)) {
    WARN("SKIPPED: shared data file " << path << " is absent (../shared/data not available)");
    return false;
  }
  REQUIRE(CGAL::IO::read_polygon_mesh(path, m));
  return true;
}

/// angle sums of all live vertices
template <class T>
std::vector<double> angle_sums(const T& tri) {
  std::vector<double> s(tri.vertex_capacity(), 0);
  for(int v = 0; v < tri.vertex_capacity(); ++v)
    if(tri.is_vertex_alive(v)) {
      const int h0 = tri.halfedge_of_vertex(v);
      int h = h0;
      do {
        s[v] += tri.corner_angle(h);
        h = tri.next_around_source(h);
      } while(h != h0);
    }
  return s;
}

/// checks validity and prints the first problem
template <class T>
void require_valid(const T& tri) {
  std::ostringstream os;
  const bool ok = tri.is_valid(&os);
  INFO(os.str());
  REQUIRE(ok);
}

/// checks that every traced halfedge ends at its target's location (untrimmed)
template <class T>
double max_trace_error(const T& tri) {
  double m = 0;
  std::vector<Surface_point> path;
  for(int e = 0; e < tri.edge_capacity(); ++e) {
    if(!tri.is_edge_alive(e))
      continue;
    for(int h : {2 * e, 2 * e + 1})
      m = std::max(m, tri.trace_halfedge(h, path, false));
  }
  return m;
}

/// distance between two angles modulo `period`
inline double angle_difference(double a, double b, double period) {
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

inline double mean_edge_length(const Mesh& m) {
  double s = 0;
  for(auto e : edges(m))
    s += std::sqrt(
        CGAL::to_double(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m)))));
  return s / double(num_edges(m));
}

/// a random interior point of a random face of the input mesh
inline Surface_point random_face_point(std::mt19937& gen, int num_faces) {
  std::uniform_int_distribution<int> fd(0, num_faces - 1);
  std::uniform_real_distribution<double> u(0.02, 1.0);
  double a = u(gen), b = u(gen), c = u(gen);
  const double s = a + b + c;
  return Surface_point::face(fd(gen), a / s, b / s, c / s);
}

} // namespace cit_test

#endif
