// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the overlay (paper Sec. 5): edge images, overlay polygons and point location
// from a built CIT, then the copy into a CGAL::Surface_mesh. Prints one JSON document:
// {"benchmark": "overlay", "results": [{"case", "faces_a", "faces_b", "overlay_vertices",
//  "polygons", "overlay_seconds", "extract_seconds", "map_to_b_microseconds"}, ...]};
// times are medians over repetitions.
//
// Usage: bench_overlay [--data-dir DIR] [--repetitions N] [--sizes 10000,100000]

#include "bench_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <cit_support/demo_pairs.h>

#include <random>

using namespace cit_bench;

namespace {

std::vector<std::string> results;

void run(
    const std::string& name, const Mesh& a, const Mesh& b, Image_map ai, Image_map bi, int reps) {
  Cit cit(a, b);
  if(cit.initialize(ai, bi) != CIT::OK) {
    std::cerr << name << ": no CIT (" << cit.message() << ")\n";
    return;
  }
  std::vector<double> t_overlay, t_extract;
  std::array<std::vector<double>, 4> t_stage;
  Mesh overlay;
  for(int r = 0; r < reps; ++r) {
    cit.invalidate_overlay();
    auto t0 = std::chrono::steady_clock::now();
    if(cit.overlay_status() != CIT::OK) {
      std::cerr << name << ": overlay failed (" << cit.overlay_message() << ")\n";
      return;
    }
    t_overlay.push_back(seconds_since(t0));
    for(int k = 0; k < 4; ++k)
      t_stage[k].push_back(cit.overlay().data.stage_seconds[k]);
    overlay = Mesh();
    auto on_a = overlay.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:on_a").first;
    auto on_b = overlay.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:on_b").first;
    t0 = std::chrono::steady_clock::now();
    CIT::extract_overlay_mesh(cit, overlay, on_a, on_b);
    t_extract.push_back(seconds_since(t0));
  }
  // pointwise map: random points of A
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Mesh::Face_index> fs(faces(a).begin(), faces(a).end());
  const int n_points = 100000;
  std::vector<Cit::Face_location> pts;
  for(int k = 0; k < n_points; ++k) {
    double w0 = u(gen), w1 = u(gen);
    if(w0 + w1 > 1) {
      w0 = 1 - w0;
      w1 = 1 - w1;
    }
    pts.push_back(
        {fs[std::size_t(u(gen) * double(fs.size())) % fs.size()], {{w0, w1, 1 - w0 - w1}}});
  }
  const auto t0 = std::chrono::steady_clock::now();
  int mapped = 0;
  for(const auto& p : pts)
    mapped += bool(cit.map_to_b(p));
  const double t_map = seconds_since(t0) / n_points;
  const auto& d = cit.overlay().data;
  std::ostringstream os;
  os << "{\"case\": \"" << name << "\", \"faces_a\": " << num_faces(a)
     << ", \"faces_b\": " << num_faces(b) << ", \"overlay_vertices\": " << num_vertices(overlay)
     << ", \"polygons\": " << d.number_of_polygons()
     << ", \"overlay_seconds\": " << median(t_overlay)
     << ", \"stage_seconds\": {\"trace_edges\": " << median(t_stage[0])
     << ", \"faces\": " << median(t_stage[1]) << ", \"point_location\": " << median(t_stage[2])
     << ", \"edge_images\": " << median(t_stage[3]) << "}"
     << ", \"extract_seconds\": " << median(t_extract)
     << ", \"map_to_b_microseconds\": " << 1e6 * t_map << ", \"mapped\": " << mapped << "}";
  results.push_back(os.str());
}

} // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv, "bench_overlay", {10000, 100000});
  {
    Mesh a, b;
    Image_map ai, bi;
    if(load_vase(o.data_dir, a, b, ai, bi))
      run("vase", a, b, ai, bi, o.repetitions);
  }
  for(int n : o.sizes) {
    Mesh a, b;
    Image_map ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    Image_map bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    CIT::Demo_pair_options dp;
    dp.target_faces = std::size_t(n);
    CIT::make_demo_pair_genus1(a, b, ai, bi, dp);
    run("demo_genus1_" + std::to_string(n), a, b, ai, bi, std::max(1, o.repetitions / 2));
  }
  print_results("overlay", results);
  return EXIT_SUCCESS;
}
