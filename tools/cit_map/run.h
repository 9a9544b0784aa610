// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map run: one pair from its files to report.json, in named stages (run_pair()): the output
// directory checked, the inputs read, the CIT built and validated (paper Sec. 4), the map
// optimized (optimize.h), the overlay and its files written (outputs.h).
#ifndef CIT_MAP_RUN_H
#define CIT_MAP_RUN_H

#include "inputs.h"
#include "landmarks.h"
#include "optimize.h"
#include "output_dir.h"
#include "outputs.h"
#include "report.h"
#include "statistics.h"
#include "types.h"

#include <array>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace cit_map {

// Why the output directory cannot be used (an input among the files the run writes there, a
// checkpoint over an input), or an empty string once the directory exists.
inline std::string output_dir_error(const Pair_run& run) {
  const Pair_inputs& in = run.in;
  const Options& opt = run.opt;
  std::vector<std::string> outputs = in.extra_outputs;
  outputs.push_back("report.json");
  if(opt.steps != 0)
    for(const char* name : {"energy.csv", "energy.png", "AtoB_optimized.txt", "BtoA_optimized.txt"})
      outputs.push_back(name);
  std::vector<std::string> inputs = {in.mesh_a, in.mesh_b};
  for(int s = 0; s < 2; ++s) {
    outputs.push_back("overlay_" + other_on(s) + ".obj");
    outputs.push_back(std::string("edges_") + (s == 0 ? "AonB" : "BonA") + ".ply");
    if(!opt.texture[1 - s].empty())
      outputs.push_back("overlay_" + other_on(s) + ".mtl");
    const std::string side = s == 0 ? "A" : "B";
    outputs.push_back("distortion_on_" + side + ".ply");
    if(opt.render)
      for(const std::string& name : {"map_" + side, "map_" + other_on(1 - s), "distortion_" + side})
        outputs.push_back(name + ".png");
    if(opt.texture[s] == "checker")
      outputs.push_back("checker.png");
    else if(!opt.texture[s].empty())
      inputs.push_back(opt.texture[s]);
  }
  if(in.landmarks_a.empty()) {
    inputs.push_back(in.map_ab);
    inputs.push_back(in.map_ba);
  } else {
    inputs.push_back(in.landmarks_a);
    inputs.push_back(in.landmarks_b);
    outputs.push_back("AtoB_initial.txt");
    outputs.push_back("BtoA_initial.txt");
  }
  if(!opt.resume.empty())
    inputs.push_back(opt.resume);
  std::string error = prepare_output_dir(run.out_dir, outputs, inputs);
  if(error.empty() && !opt.checkpoint.empty())
    for(const std::string& input : inputs)
      if(input != opt.resume && same_file(opt.checkpoint, input))
        error = "the checkpoint '" + opt.checkpoint + "' would overwrite the input file '" + input +
                "'";
  return error;
}

// Reads the meshes, their texture coordinates and the vertex images (computed first from
// landmarks), and constructs `cit` on the meshes; returns an error message or an empty string.
inline std::string read_inputs(Pair_run& run, std::optional<Cit>& cit) {
  std::string error = read_meshes(run);
  if(!error.empty())
    return error;
  cit.emplace(run.a, run.b);
  error = mesh_error(run, *cit);
  if(error.empty() && !run.in.landmarks_a.empty())
    error = initialize_images_from_landmarks(run);
  if(error.empty())
    error = read_images(run);
  return error;
}

struct Build
{
  CIT::Error_code ec;
  double seconds;
};

// Builds the CIT from the vertex images (timing_s.build, "stages").
inline Build build_cit(Pair_run& run, Cit& cit, bool fix_anchors) {
  const Options& opt = run.opt;
  CIT::Initialization_options init;
  init.fix_anchors = fix_anchors;
  init.flip_toward_other_metric = opt.other_metric_flips;
  if(opt.energy_flips == "always")
    init.energy_flip_margin = CIT::Optimization_settings().final_energy_flip_margin;
  // both models' insertions and Delaunay flips at once (the same CIT)
  init.threads = opt.threads == 1 || std::thread::hardware_concurrency() < 2 ? 1 : 2;
  const auto t = Clock::now();
  Build build;
  build.ec = cit.initialize(run.a_to_b, run.b_to_a, init);
  build.seconds = seconds_since(t);
  run.timing()["build"] = build.seconds;
  run.report["stages"] = stages_to_json(cit.statistics());
  if(opt.verbose)
    print_stages(std::cout, cit.statistics());
  return build;
}

// How a run ends when the build gave no valid CIT; nothing if it gave one.
inline std::optional<Stop>
check_build(const Pair_run& run, const Cit& cit, const Build& build, const Cit_description& d) {
  const std::string where = " -> " + run.report_path.string();
  if(build.ec != CIT::OK) {
    const std::string message =
        std::string(CIT::get_error_message(build.ec)) + ": " + cit.message();
    if(!run.opt.quiet)
      std::cout << run.prefix << "cit_failed: " << message << " (" << d.incompatible_edges
                << " incompatible edges, build " << fixed(build.seconds, 2) << " s)" << where
                << '\n';
    return cit_failed(message);
  }
  if(!d.valid) {
    const std::string message = "the CIT was built but is not valid: " + d.validation_message;
    if(!run.opt.quiet)
      std::cout << run.prefix << "cit_failed: " << message << where << '\n';
    return cit_failed(message);
  }
  return std::nullopt;
}

// Writes the overlay of the final CIT and its files (paper Sec. 5; "overlay",
// timing_s.overlay); `summary` tells what was written.
inline std::optional<Stop>
overlay_stage(Pair_run& run, const Cit& cit, Overlay_summary& summary, double& seconds) {
  const auto t = Clock::now();
  const CIT::Error_code overlay_ec = cit.overlay_status();
  const double build_seconds = cit.overlay_seconds();
  if(overlay_ec == CIT::OK) {
    summary = write_overlay(run, cit);
  } else {
    summary.overlay_failed = true;
    summary.error = std::string(CIT::get_error_message(overlay_ec)) + ": " + cit.overlay_message();
  }
  overlay_to_json(run, summary, build_seconds);
  seconds = seconds_since(t) - std::max(0., summary.seconds_render);
  run.timing()["overlay"] = seconds;
  if(summary.overlay_failed) {
    const std::string message = "the CIT is valid, but its overlay failed: " + summary.error;
    if(!run.opt.quiet)
      std::cout << run.prefix << "overlay_failed: " << message << " -> " << run.report_path.string()
                << '\n';
    return Stop{EXIT_CIT_FAILED, "overlay_failed", message};
  }
  if(!summary.error.empty())
    return input_error(summary.error);
  return std::nullopt;
}

// Builds the CIT of one pair of inputs, optimizes it, writes its files and `out_dir`/report.json.
inline Run_result run_pair(const Pair_inputs& in,
                           const fs::path& out_dir,
                           const Options& opt,
                           const std::string& label) {
  Pair_run run(in, out_dir, opt, label);
  // landmark input: the cone landmarks map exactly onto each other and are kept as anchors
  const bool fix_anchors = opt.fix_anchors || !in.landmarks_a.empty();
  start_report(run, fix_anchors);
  if(const std::string error = output_dir_error(run); !error.empty()) {
    // nothing may be written: no report
    std::cerr << program << ": error: " << run.prefix << error << '\n';
    run.report["status"] = "input_error";
    run.report["message"] = error;
    return run_result(run, EXIT_BAD_INPUT, "input_error");
  }

  auto t = Clock::now();
  run.map_ab = in.map_ab;
  run.map_ba = in.map_ba;
  std::optional<Cit> cit;
  const std::string error = read_inputs(run, cit);
  const double seconds_read = seconds_since(t);
  run.timing()["read"] = seconds_read;
  if(!error.empty())
    return finish(run, input_error(error));
  if(opt.verbose)
    print_inputs(run, seconds_read);

  const Build build = build_cit(run, *cit, fix_anchors);
  if(build.ec == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES) {
    // the images themselves are at fault (two vertices share an image, a vertex pair is not
    // mutual): an input error, and the intrinsic meshes are only partly built
    return finish(run, input_error(run.map_ab + ", " + run.map_ba + ": " +
                                   CIT::get_error_message(build.ec) + ": " + cit->message()));
  }
  const Cit_description description = describe_cit(run, *cit, build.ec);
  if(std::optional<Stop> stop = check_build(run, *cit, build, description))
    return finish(run, *stop);
  const double energy = cit->energy();
  run.report["energy"]["initial"] = energy;
  // the summary line describes the CIT built from the input images, as the "cit" section
  const Cit::Signpost& ta = cit->triangulation(0);
  const std::array<int, 3> initial_size{
      {int(ta.number_of_vertices()), int(ta.number_of_edges()), int(ta.number_of_faces())}};

  std::string optimization_summary;
  if(opt.steps != 0) {
    if(std::optional<Stop> stop = optimize(run, *cit, optimization_summary))
      return finish(run, *stop);
  } else {
    run.report["energy"]["final"] = energy;
  }

  Overlay_summary overlay;
  double seconds_overlay = 0;
  if(std::optional<Stop> stop = overlay_stage(run, *cit, overlay, seconds_overlay))
    return finish(run, *stop);

  if(!opt.quiet)
    std::cout << run.prefix << "ok: CIT with " << initial_size[0] << " vertices, "
              << initial_size[1] << " edges, " << initial_size[2] << " faces; energy "
              << fixed(energy, 4) << optimization_summary << ", min angle "
              << fixed(description.min_angle_deg, 2) << " deg, valid; overlay " << overlay.polygons
              << " polygons; read " << fixed(seconds_read, 2) << " s, build "
              << fixed(build.seconds, 2) << " s, overlay " << fixed(seconds_overlay, 2) << " s"
              << " -> " << run.report_path.string() << '\n';
  return finish(run, Stop{EXIT_OK, "ok", ""});
}

} // namespace cit_map

#endif // CIT_MAP_RUN_H
