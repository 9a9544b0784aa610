// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of surfaces with several handles (demo_pair_of_genus.h): for each genus and size,
// the generation of the pair, the CIT build, and the optimization until converged (or --steps).
// Prints one JSON document:
// {"benchmark": "genus", "results": [{"case", "genus", "faces_a", "faces_b", "anchors",
//  "generate_seconds", "build_seconds", "overlay_seconds", "energy_initial", "energy_final",
//  "steps", "status", "step_seconds_median", "cit_builds", "cit_builds_failed",
//  "optimize_seconds", "threads"}, ...]}.
//
// Usage: bench_genus [--genera 2,3,5] [--sizes 10000,50000] [--steps N] [--threads T]
//   (and the common --data-dir and --repetitions, unused here)
//   --genera: the genera (default 2, 3, 5)
//   --sizes: faces of A (B gets about 15 % more; default 10000 and 50000)
//   --steps: accepted steps per case (default 0: until converged)
//   --threads: threads of the optimizer

#include "bench_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/demo_pair_of_genus.h>

#include <iomanip>

using namespace cit_bench;

namespace {

std::string run(int genus, int faces, int steps, int threads) {
  const std::string name = "genus" + std::to_string(genus) + "_" + std::to_string(faces);
  Mesh a, b;
  Image_map ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  Image_map bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
  CIT::Demo_pair_of_genus_options o;
  o.genus = genus;
  o.target_faces = std::size_t(faces);
  o.anchors = 4;
  auto t = std::chrono::steady_clock::now();
  const CIT::Demo_pair_of_genus_result pair = CIT::make_demo_pair_of_genus(a, b, ai, bi, o);
  const double generate_seconds = seconds_since(t);
  std::cerr << name << ": " << pair.description << " (" << generate_seconds << " s)\n";

  Cit cit(a, b);
  t = std::chrono::steady_clock::now();
  const CIT::Error_code built = cit.initialize(ai, bi);
  const double build_seconds = seconds_since(t);
  std::ostringstream os;
  os.precision(10);
  os << "{\"case\": \"" << name << "\", \"genus\": " << genus << ", \"faces_a\": " << num_faces(a)
     << ", \"faces_b\": " << num_faces(b) << ", \"anchors\": " << pair.vertex_images
     << ", \"generate_seconds\": " << generate_seconds << ", \"build_seconds\": " << build_seconds;
  if(built != CIT::OK) {
    std::cerr << name << ": no CIT (" << cit.message() << ")\n";
    os << ", \"status\": \"cit_failed\"}";
    return os.str();
  }
  Mesh overlay;
  auto on_a = overlay.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:on_a").first;
  auto on_b = overlay.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:on_b").first;
  t = std::chrono::steady_clock::now();
  const CIT::Error_code overlaid = CIT::extract_overlay_mesh(cit, overlay, on_a, on_b);
  const double overlay_seconds = seconds_since(t);

  CIT::Optimization_settings s;
  s.max_steps = steps > 0 ? steps : -1;
  s.threads = threads;
  std::vector<double> step_seconds;
  double last = 0;
  s.callback = [&](const CIT::Optimization_step& r) {
    if(r.step > 0)
      step_seconds.push_back(r.seconds - last);
    last = r.seconds;
    std::cerr << name << " step " << r.step << " energy " << std::setprecision(10) << r.energy
              << std::setprecision(6) << " (step " << r.step_size << ", " << r.cit_builds
              << " CITs, " << r.seconds << " s)\n";
    return true;
  };
  const double E0 = cit.energy();
  const CIT::Optimization_report rep = CIT::optimize(cit, s);
  os << ", \"overlay_seconds\": " << overlay_seconds
     << ", \"overlay_ok\": " << (overlaid == CIT::OK ? "true" : "false")
     << ", \"overlay_euler_characteristic\": "
     << (long long)num_vertices(overlay) - (long long)num_edges(overlay) +
            (long long)num_faces(overlay)
     << ", \"energy_initial\": " << E0 << ", \"energy_final\": " << cit.energy()
     << ", \"steps\": " << rep.steps << ", \"status\": \"" << CIT::to_string(rep.stop_reason)
     << "\", \"step_seconds_median\": " << median(step_seconds)
     << ", \"cit_builds\": " << rep.cit_builds
     << ", \"cit_builds_failed\": " << rep.failed_cit_builds
     << ", \"optimize_seconds\": " << rep.seconds << ", \"threads\": " << threads << "}";
  return os.str();
}

} // namespace

int main(int argc, char** argv) {
  // --genera and --steps are this benchmark's own options; --sizes and --threads are the
  // common ones (bench_common.h)
  std::vector<int> genera{2, 3, 5};
  int steps = 0;
  std::vector<char*> args;
  for(int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--genera" && i + 1 < argc) {
      genera.clear();
      std::stringstream ss(argv[++i]);
      std::string tok;
      while(std::getline(ss, tok, ','))
        genera.push_back(std::atoi(tok.c_str()));
    } else if(arg == "--steps" && i + 1 < argc)
      steps = std::max(0, std::atoi(argv[++i]));
    else
      args.push_back(argv[i]);
  }
  const Options o = parse_options(int(args.size()), args.data(), "bench_genus", {10000, 50000});
  const std::vector<int>& sizes = o.sizes;
  const int threads = o.threads;
  std::vector<std::string> results;
  for(int faces : sizes)
    for(int genus : genera) {
      if(genus < 0 || genus > 20 ||
         std::size_t(faces) < CIT::demo_pair_of_genus_minimum_faces(genus)) {
        std::cerr << "genus " << genus << " with " << faces << " faces: not a demo pair\n";
        return EXIT_FAILURE;
      }
      results.push_back(run(genus, faces, steps, threads));
    }
  print_results("genus", results);
  return EXIT_SUCCESS;
}
