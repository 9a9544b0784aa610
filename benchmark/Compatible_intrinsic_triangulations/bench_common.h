// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmarks share: command-line options, medians, the JSON document and the vase
// data set loader.
#ifndef CIT_BENCH_COMMON_H
#define CIT_BENCH_COMMON_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cit_bench {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Mesh::Property_map<Mesh::Vertex_index, Cit::Face_location> Image_map;

/// the options every benchmark understands
struct Options
{
  std::string data_dir = CIT_SHARED_DATA_DIR;
  int repetitions = 5;
  int threads = 1;
  std::vector<int> sizes;
};

/// parses --data-dir, --repetitions and --sizes; exits on --help or an unknown argument
inline Options parse_options(int argc, char** argv, const char* name, std::vector<int> sizes) {
  Options o;
  o.sizes = std::move(sizes);
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--data-dir" && i + 1 < argc)
      o.data_dir = argv[++i];
    else if(arg == "--repetitions" && i + 1 < argc)
      o.repetitions = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--threads" && i + 1 < argc)
      o.threads = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--sizes" && i + 1 < argc) {
      o.sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string tok;
      while(std::getline(ss, tok, ','))
        o.sizes.push_back(std::atoi(tok.c_str()));
    } else {
      std::cerr << "usage: " << name
                << " [--data-dir DIR] [--repetitions N] [--threads N] [--sizes a,b,...]\n";
      std::exit(arg == "--help" ? EXIT_SUCCESS : EXIT_FAILURE);
    }
  }
  return o;
}

/// the median of a list of values
inline double median(std::vector<double> v) {
  if(v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// seconds elapsed since t0
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// prints {"benchmark": name, "results": [each result, a JSON object]}
inline void print_results(const std::string& name, const std::vector<std::string>& results) {
  std::cout << "{\n  \"benchmark\": \"" << name << "\",\n  \"results\": [\n";
  for(std::size_t i = 0; i < results.size(); ++i)
    std::cout << "    " << results[i] << (i + 1 < results.size() ? "," : "") << "\n";
  std::cout << "  ]\n}\n";
}

/// loads the vase pair and its vertex images; false (with a note on stderr) if absent
inline bool load_vase(const std::string& data_dir, Mesh& a, Mesh& b, Image_map& ai, Image_map& bi) {
  const std::string fa = data_dir + "/vase/A-orig-refined.obj",
                    fb = data_dir + "/vase/B-orig-refined.obj";
  if(!std::ifstream(fa).good() || !CGAL::IO::read_polygon_mesh(fa, a) ||
     !CGAL::IO::read_polygon_mesh(fb, b))
  {
    std::cerr << "note: " << fa << " not found, vase case skipped\n";
    return false;
  }
  ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  if(!CIT::IO::read_vertex_images(data_dir + "/vase/AtoB.txt", a, b, ai) ||
     !CIT::IO::read_vertex_images(data_dir + "/vase/BtoA.txt", b, a, bi))
  {
    std::cerr << "cannot read the vase vertex images\n";
    std::exit(EXIT_FAILURE);
  }
  return true;
}

} // namespace cit_bench

#endif // CIT_BENCH_COMMON_H
