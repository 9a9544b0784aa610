// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the map optimizer (paper Sec. 6). Prints one JSON document:
// {"benchmark": "optimize", "results": [{"case", "faces_a", "faces_b", "steps", "status",
//  "energy_initial", "energy_final", "step_seconds_median", "cit_builds_per_step_median",
//  "cit_builds", "cit_builds_failed" (totals; failed: trials without a CIT),
//  "build_seconds" (the first CIT construction), "seconds"}, ...]}.
// The vase runs twice: "vase" on Surface_mesh<EPICK::Point_3> and "vase_epeck" on
// Surface_mesh<EPECK::Point_3> (the same doubles; the cost of exact input points).
//
// Usage: bench_optimize [--data-dir DIR] [--steps N] [--threads T] [--sizes 50000]
//   --steps: accepted steps per case (default 20; 0: until converged)
//   --threads: threads of the optimizer (line searches in parallel)
//   --laplacian-weight W: initial Laplacian weight (default 1, the library default; the
//     reference uses 1e9)
//   --history N: steps in the temporal smoothing (default 5; 0: none)
//   --threshold E: energy decrease below which a step counts as unsuccessful (default 1e-5)
//   --energy-flips M: Optimization_settings::final_energy_flip_margin (default 1e-9; negative:
//     the paper's connectivity until the end)

#include "bench_common.h"

#include <iomanip>
#include <vector>

#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/demo_pairs.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

using namespace cit_bench;

namespace {

std::vector<std::string> results;

int threads = 1;
double initial_laplacian_weight = 1;
int history_size = 5;
double energy_threshold = 1e-5;
double energy_flip_margin = CIT::Optimization_settings().final_energy_flip_margin;

typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Exact_mesh> Exact_cit;
typedef Exact_mesh::Property_map<Exact_mesh::Vertex_index, Exact_cit::Face_location>
    Exact_image_map;

// copies `in` into `out` vertex by vertex and face by face: the indices are kept, and so is the
// first corner of every face (source(halfedge(f)), which the weights of a location start from)
void copy_to_exact(const Mesh& in, Exact_mesh& out) {
  for(auto v : vertices(in)) {
    const K::Point_3& p = in.point(v);
    out.add_vertex(EK::Point_3(p.x(), p.y(), p.z()));
  }
  for(auto f : faces(in)) {
    std::vector<Exact_mesh::Vertex_index> c;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, in), in))
      c.push_back(Exact_mesh::Vertex_index(std::size_t(target(h, in))));
    const Exact_mesh::Face_index g = out.add_face(c);
    if(std::size_t(source(halfedge(g, out), out)) != std::size_t(source(halfedge(f, in), in))) {
      std::cerr << "bench_optimize: the EPECK copy does not keep the first corner of a face\n";
      std::exit(EXIT_FAILURE);
    }
  }
}

// the images of the vertices of `source` (locations on the other mesh, whose copy keeps its face
// indices and first corners) as a map on `copy`, the copy of `source`
Exact_image_map copy_images(const Mesh& source, Image_map images, Exact_mesh& copy) {
  Exact_image_map out =
      copy.add_property_map<Exact_mesh::Vertex_index, Exact_cit::Face_location>("v:image").first;
  for(auto v : vertices(source)) {
    const Cit::Face_location& l = images[v];
    out[Exact_mesh::Vertex_index(std::size_t(v))] =
        Exact_cit::Face_location(Exact_mesh::Face_index(std::size_t(l.first)),
                                 {{EK::FT(l.second[0]), EK::FT(l.second[1]), EK::FT(l.second[2])}});
  }
  return out;
}

template <class Cit_type, class Mesh_type, class Images>
void run(const std::string& name,
         const Mesh_type& a,
         const Mesh_type& b,
         Images ai,
         Images bi,
         int steps) {
  Cit_type cit(a, b);
  const auto t_build = std::chrono::steady_clock::now();
  if(cit.initialize(ai, bi) != CIT::OK) {
    std::cerr << name << ": no CIT (" << cit.message() << ")\n";
    return;
  }
  const double build_seconds = seconds_since(t_build);
  CIT::Optimization_settings s;
  s.max_steps = steps > 0 ? steps : -1;
  s.threads = threads;
  s.initial_laplacian_weight = initial_laplacian_weight;
  s.history_size = history_size;
  s.energy_decrease_threshold = energy_threshold;
  s.temporal_smoothing = history_size > 0;
  s.final_energy_flip_margin = energy_flip_margin;
  std::vector<double> step_seconds, builds;
  double last = 0;
  s.callback = [&](const CIT::Optimization_step& r) {
    if(r.step > 0) {
      step_seconds.push_back(r.seconds - last);
      builds.push_back(r.cit_builds);
    }
    last = r.seconds;
    std::cerr << name << " step " << r.step << " energy " << std::setprecision(10) << r.energy
              << std::setprecision(6) << " (" << (r.first_order ? "first" : "second")
              << " order, step " << r.step_size << ", wL " << r.laplacian_weight << ", "
              << r.cit_builds << " CITs, " << r.seconds << " s)\n";
    return true;
  };
  const double E0 = cit.energy();
  const CIT::Optimization_report rep = CIT::optimize(cit, s);
  std::ostringstream os;
  os.precision(10);
  os << "{\"case\": \"" << name << "\", \"faces_a\": " << num_faces(a)
     << ", \"faces_b\": " << num_faces(b) << ", \"steps\": " << rep.steps << ", \"status\": \""
     << CIT::to_string(rep.stop_reason) << "\", \"stalled\": " << (rep.stalled ? "true" : "false")
     << ", \"energy_initial\": " << E0 << ", \"energy_final\": " << cit.energy()
     << ", \"step_seconds_median\": " << median(step_seconds)
     << ", \"cit_builds_per_step_median\": " << median(builds)
     << ", \"cit_builds\": " << rep.cit_builds
     << ", \"cit_builds_failed\": " << rep.failed_cit_builds << ", \"threads\": " << threads
     << ", \"mode_switches\": " << rep.mode_switches
     << ", \"energy_flips_from_step\": " << rep.energy_flips_from_step
     << ", \"energy_before_energy_flips\": "
     << (rep.energy_flips_from_step >= 0 ? std::to_string(rep.energy_before_energy_flips)
                                         : std::string("null"))
     << ", \"history\": " << history_size << ", \"history_resets\": " << rep.history_resets
     << ", \"transport_failures\": " << rep.transport_failures
     << ", \"initial_laplacian_weight\": " << initial_laplacian_weight
     << ", \"energy_decrease_threshold\": " << energy_threshold
     << ", \"stage_seconds\": {\"derivatives\": " << rep.derivative_seconds
     << ", \"directions\": " << rep.direction_seconds
     << ", \"line_searches\": " << rep.line_search_seconds
     << ", \"transport\": " << rep.transport_seconds << "}, \"build_seconds\": " << build_seconds
     << ", \"seconds\": " << rep.seconds << "}";
  results.push_back(os.str());
}

} // namespace

int main(int argc, char** argv) {
  // --laplacian-weight W (initial wL) is this benchmark's own option
  std::vector<char*> args;
  int steps = 20;
  for(int i = 0; i < argc; ++i) {
    if(std::string(argv[i]) == "--laplacian-weight" && i + 1 < argc)
      initial_laplacian_weight = std::atof(argv[++i]);
    else if(std::string(argv[i]) == "--steps" && i + 1 < argc)
      steps = std::max(0, std::atoi(argv[++i]));
    else if(std::string(argv[i]) == "--threshold" && i + 1 < argc)
      energy_threshold = std::atof(argv[++i]);
    else if(std::string(argv[i]) == "--energy-flips" && i + 1 < argc)
      energy_flip_margin = std::atof(argv[++i]);
    else if(std::string(argv[i]) == "--history" && i + 1 < argc)
      history_size = std::atoi(argv[++i]);
    else
      args.push_back(argv[i]);
  }
  Options o = parse_options(int(args.size()), args.data(), "bench_optimize", {});
  threads = o.threads;
  {
    Mesh a, b;
    Image_map ai, bi;
    if(load_vase(o.data_dir, a, b, ai, bi)) {
      run<Cit>("vase", a, b, ai, bi, steps);
      Exact_mesh ea, eb;
      copy_to_exact(a, ea);
      copy_to_exact(b, eb);
      run<Exact_cit>("vase_epeck", ea, eb, copy_images(a, ai, ea), copy_images(b, bi, eb), steps);
    }
  }
  for(int n : o.sizes) {
    Mesh a, b;
    Image_map ai = a.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    Image_map bi = b.add_property_map<Mesh::Vertex_index, Cit::Face_location>("v:image").first;
    CIT::Demo_pair_options dp;
    dp.target_faces = std::size_t(n);
    CIT::make_demo_pair_genus1(a, b, ai, bi, dp);
    run<Cit>("demo_genus1_" + std::to_string(n), a, b, ai, bi, steps);
  }
  print_results("optimize", results);
  return EXIT_SUCCESS;
}
