// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the signpost intrinsic triangulation layer. Prints one JSON document:
// {"benchmark": "signpost", "results": [{"operation", "mesh", "faces", "seconds",
//  "operations", "operations_per_second"}, ...]}; seconds are medians over repetitions.
//
// Usage: bench_signpost [--data-dir DIR] [--repetitions N] [--sizes 10000,50000,200000]

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Mesh> Signpost;
typedef std::chrono::steady_clock Clock;

namespace {

struct Record
{
  std::string operation, mesh;
  int faces;
  double seconds;
  long operations;
};

std::vector<Record> records;

template <class F>
double median_seconds(int repetitions, F&& f) {
  std::vector<double> t;
  for(int r = 0; r < repetitions; ++r) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// inserts the points into a fresh copy of `base` and flips to Delaunay
void bench_mesh(const std::string& name,
                const Signpost& base,
                const std::vector<CIT::Surface_point>& points,
                int repetitions) {
  const int faces = base.number_of_faces();
  Signpost tri;
  const double s_insert = median_seconds(repetitions, [&] {
    tri = base;
    for(const CIT::Surface_point& p : points)
      tri.insert_vertex(p);
  });
  records.push_back({"insert_points", name, faces, s_insert, long(points.size())});
  int flips = 0;
  const double s_both = median_seconds(repetitions, [&] {
    tri = base;
    for(const CIT::Surface_point& p : points)
      tri.insert_vertex(p);
    flips = tri.flip_to_delaunay();
  });
  records.push_back(
      {"insert_points_and_flip_to_delaunay", name, faces, s_both, long(points.size()) + flips});
  Signpost::Edge_traces traces;
  const double s_trace = median_seconds(repetitions, [&] { tri.trace_all_edges(traces); });
  records.push_back(
      {"trace_all_intrinsic_edges", name, tri.number_of_faces(), s_trace, tri.number_of_edges()});
  Signpost copy;
  const double s_copy = median_seconds(repetitions * 5, [&] { copy = tri; });
  records.push_back({"copy_state", name, tri.number_of_faces(), s_copy, 1});
  if(!copy.is_valid(&std::cerr))
    std::cerr << "warning: invalid triangulation after " << name << '\n';
}

std::vector<CIT::Surface_point> random_points(int n, int num_faces, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> fd(0, num_faces - 1);
  std::uniform_real_distribution<double> w(0.0, 1.0);
  std::vector<CIT::Surface_point> pts;
  for(int i = 0; i < n; ++i) {
    double a = w(gen), b = w(gen);
    if(a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    pts.push_back(CIT::Surface_point::face(fd(gen), 1 - a - b, a, b));
  }
  // in face order, i.e. spatially coherent like real vertex images (a random order measures
  // cache misses rather than the algorithm)
  std::sort(pts.begin(), pts.end(), [](const CIT::Surface_point& p, const CIT::Surface_point& q) {
    return p.element < q.element;
  });
  return pts;
}

} // namespace

int main(int argc, char** argv) {
  std::string data_dir = CIT_SHARED_DATA_DIR;
  int repetitions = 7;
  std::vector<int> sizes = {10000, 50000, 200000};
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--data-dir" && i + 1 < argc)
      data_dir = argv[++i];
    else if(arg == "--repetitions" && i + 1 < argc)
      repetitions = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string tok;
      while(std::getline(ss, tok, ','))
        sizes.push_back(std::atoi(tok.c_str()));
    } else {
      std::cerr << "usage: bench_signpost [--data-dir DIR] [--repetitions N] [--sizes a,b,c]\n";
      return arg == "--help" ? EXIT_SUCCESS : EXIT_FAILURE;
    }
  }

  // vase: A's vertex images inserted into B's intrinsic mesh
  Mesh a, b;
  const std::string fa = data_dir + "/vase/A-orig-refined.obj",
                    fb = data_dir + "/vase/B-orig-refined.obj";
  if(std::ifstream(fa).good() && CGAL::IO::read_polygon_mesh(fa, a) &&
     CGAL::IO::read_polygon_mesh(fb, b))
  {
    auto img = a.add_property_map<Mesh::Vertex_index, Signpost::Face_location>("v:image").first;
    const auto r = CIT::IO::read_vertex_images(data_dir + "/vase/AtoB.txt", a, b, img);
    if(!r.ok()) {
      std::cerr << r.message << '\n';
      return EXIT_FAILURE;
    }
    Signpost base(b);
    std::vector<CIT::Surface_point> pts;
    for(auto v : vertices(a))
      pts.push_back(base.to_surface_point(img[v]));
    bench_mesh("vase_B_with_A_images", base, pts, repetitions);
  } else {
    std::cerr << "note: " << fa << " not found, vase benchmark skipped\n";
  }
  // generated spheres: as many random points as input vertices
  for(int n : sizes) {
    Mesh m;
    CIT::make_sphere_with_faces(m, std::size_t(n));
    Signpost base(m);
    bench_mesh("sphere_" + std::to_string(n), base,
               random_points(int(num_vertices(m)), int(num_faces(m)), 1),
               std::max(1, repetitions / 2));
  }

  std::cout << "{\n  \"benchmark\": \"signpost\",\n  \"results\": [\n";
  for(std::size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    std::cout << "    {\"operation\": \"" << r.operation << "\", \"mesh\": \"" << r.mesh
              << "\", \"faces\": " << r.faces << ", \"seconds\": " << r.seconds
              << ", \"operations\": " << r.operations
              << ", \"operations_per_second\": " << (r.seconds > 0 ? r.operations / r.seconds : 0)
              << "}" << (i + 1 < records.size() ? "," : "") << "\n";
  }
  std::cout << "  ]\n}\n";
  return EXIT_SUCCESS;
}
