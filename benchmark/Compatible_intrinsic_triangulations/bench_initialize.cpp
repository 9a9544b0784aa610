// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of CIT generation. Prints one JSON document:
// {"benchmark": "initialize", "results": [{"case", "faces_a", "faces_b", "status", "seconds",
//  "stage_seconds": {...}, "energy"}, ...]}; seconds are medians over repetitions.
//
// Usage: bench_initialize [--data-dir DIR] [--repetitions N] [--sizes 10000,50000]

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/demo_pairs.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Mesh::Property_map<Mesh::Vertex_index, Cit::Face_location> Image_map;

namespace {

std::vector<std::string> results;

void run(
    const std::string& name, const Mesh& a, const Mesh& b, Image_map ai, Image_map bi, int reps) {
  Cit cit(a, b);
  std::vector<double> t;
  std::vector<CIT::Initialization_statistics> st;
  CIT::Error_code ec = CIT::OK;
  for(int r = 0; r < reps; ++r) {
    ec = cit.initialize(ai, bi);
    t.push_back(cit.statistics().seconds_total);
    st.push_back(cit.statistics());
  }
  std::vector<std::size_t> order(t.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return t[x] < t[y]; });
  const CIT::Initialization_statistics& m = st[order[order.size() / 2]];
  std::ostringstream os;
  os << "{\"case\": \"" << name << "\", \"faces_a\": " << num_faces(a)
     << ", \"faces_b\": " << num_faces(b) << ", \"status\": \""
     << (ec == CIT::OK ? "ok" : "cit_failed") << "\", \"seconds\": " << m.seconds_total
     << ", \"stage_seconds\": {\"insert\": " << m.seconds_insert
     << ", \"delaunay\": " << m.seconds_delaunay << ", \"merge_nearby\": " << m.seconds_merge_nearby
     << ", \"flip_to_compatible\": " << m.seconds_ftc << ", \"explore\": " << m.seconds_explore
     << ", \"merge_patterns\": " << m.seconds_merge_patterns
     << ", \"convexify\": " << m.seconds_convexify << ", \"split\": " << m.seconds_split
     << ", \"min_angle\": " << m.seconds_min_angle << "}, \"energy\": ";
  if(ec == CIT::OK)
    os << cit.energy();
  else
    os << "null";
  os << "}";
  results.push_back(os.str());
}

} // namespace

int main(int argc, char** argv) {
  std::string data_dir = CIT_SHARED_DATA_DIR;
  int reps = 5;
  std::vector<int> sizes = {10000, 50000};
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--data-dir" && i + 1 < argc)
      data_dir = argv[++i];
    else if(arg == "--repetitions" && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string tok;
      while(std::getline(ss, tok, ','))
        sizes.push_back(std::atoi(tok.c_str()));
    } else {
      std::cerr << "usage: bench_initialize [--data-dir DIR] [--repetitions N] [--sizes a,b]\n";
      return arg == "--help" ? EXIT_SUCCESS : EXIT_FAILURE;
    }
  }
  {
    Mesh a, b;
    const std::string fa = data_dir + "/vase/A-orig-refined.obj",
                      fb = data_dir + "/vase/B-orig-refined.obj";
    if(std::ifstream(fa).good() && CGAL::IO::read_polygon_mesh(fa, a) &&
       CGAL::IO::read_polygon_mesh(fb, b))
    {
      Image_map ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
      Image_map bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
      if(!CIT::IO::read_vertex_images(data_dir + "/vase/AtoB.txt", a, b, ai) ||
         !CIT::IO::read_vertex_images(data_dir + "/vase/BtoA.txt", b, a, bi))
      {
        std::cerr << "cannot read the vase vertex images\n";
        return EXIT_FAILURE;
      }
      run("vase", a, b, ai, bi, reps);
    } else {
      std::cerr << "note: " << fa << " not found, vase case skipped\n";
    }
  }
  for(int n : sizes)
    for(int genus = 0; genus < 2; ++genus) {
      Mesh a, b;
      Image_map ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
      Image_map bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
      CIT::Demo_pair_options o;
      o.target_faces = std::size_t(n);
      if(genus == 0)
        CIT::make_demo_pair_genus0(a, b, ai, bi, o);
      else
        CIT::make_demo_pair_genus1(a, b, ai, bi, o);
      run("demo_genus" + std::to_string(genus) + "_" + std::to_string(n), a, b, ai, bi,
          std::max(1, reps / 2));
    }
  std::cout << "{\n  \"benchmark\": \"initialize\",\n  \"results\": [\n";
  for(std::size_t i = 0; i < results.size(); ++i)
    std::cout << "    " << results[i] << (i + 1 < results.size() ? "," : "") << "\n";
  std::cout << "  ]\n}\n";
  return EXIT_SUCCESS;
}
