// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map: builds a compatible intrinsic triangulation (CIT) of two closed triangle meshes of
// equal genus from the images of their vertices on each other, validates it, optimizes the map,
// writes the overlay (common refinement) with the images of the input edges and a JSON report.
// Run `cit_map --help` for the options, the output files and the exit codes.
//
// main(): the form of the input (explicit files, a data directory of the reference, demo
// pairs). The stages of a run are in the headers it includes, the only translation unit of
// cit_map that includes the package (ARCHITECTURE.md, "cit_map"):
//   options.h          the command line (options.cpp, help.cpp)
//   inputs.h           meshes, texture coordinates, vertex images (soup_diagnostics.h:
//                      why a file is no surface), landmarks.h, demo.h
//   run.h              one pair in stages: build, validate, optimize (optimize.h, with the stop
//                      signals of stop_signals.h), overlay
//   outputs.h          the files of the overlay (output_dir.h: the output directory)
//   report.h           report.json (json.h, statistics.h) and the summary line
//   pictures.h         the distortion files and the PNG pictures (pictures.cpp, render/)

#include "demo.h"
#include "options.h"
#include "output_dir.h"
#include "run.h"
#include "stop_signals.h"
#include "types.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

namespace cit_map {
namespace {

// --data-dir: the reference's layout (refined meshes when present)
int run_data_dir(const Options& opt) {
  const fs::path dir = opt.data_dir;
  std::error_code ec;
  if(!fs::is_directory(dir, ec)) {
    std::cerr << program << ": error: " << opt.data_dir << ": no such directory\n";
    return EXIT_BAD_INPUT;
  }
  const bool refined = fs::exists(dir / "A-orig-refined.obj", ec);
  Pair_inputs in;
  in.mesh_a = (dir / (refined ? "A-orig-refined.obj" : "A-orig.obj")).string();
  in.mesh_b = (dir / (refined ? "B-orig-refined.obj" : "B-orig.obj")).string();
  in.map_ab = (dir / "AtoB.txt").string();
  in.map_ba = (dir / "BtoA.txt").string();
  return run_pair(in, opt.out, opt, "").exit_code;
}

// --demo without KIND: every demo in OUT/KIND and the overall OUT/report.json
int run_demos(const Options& opt) {
  const fs::path out = opt.out;
  const std::string out_error = prepare_output_dir(out, opt.demos, {});
  if(!out_error.empty()) {
    std::cerr << program << ": error: " << out_error << '\n';
    return EXIT_BAD_INPUT;
  }
  int exit_code = EXIT_OK;
  Json runs = Json::object();
  std::string message;
  for(const std::string& kind : opt.demos) {
    const Run_result r = run_demo(kind, out / kind, opt, kind);
    exit_code = std::max(exit_code, r.exit_code);
    if(r.exit_code != EXIT_OK)
      message += (message.empty() ? "" : "; ") + kind + ": " +
                 (r.status.empty() ? std::string("input_error") : r.status);
    runs[kind] = r.report;
    if(interrupted != 0) { // the pairs after this one are not started
      message += std::string(message.empty() ? "" : "; ") + "interrupted by " +
                 signal_name(interrupted) + " after " + kind;
      break;
    }
  }
  Json summary = Json::object();
  summary["status"] = exit_code == EXIT_OK           ? "ok"
                      : exit_code == EXIT_CIT_FAILED ? "cit_failed"
                                                     : "input_error";
  summary["message"] = message;
  summary["runs"] = runs;
  const fs::path summary_path = out / "report.json";
  if(!write_text_file(summary_path, json_text(summary))) {
    std::cerr << program << ": error: cannot write " << summary_path.string() << '\n';
    return EXIT_BAD_INPUT;
  }
  return exit_code;
}

int run(const Options& opt) {
  // without optimizer steps there is no step to finish: the signals keep their default action
  if(opt.steps != 0)
    install_stop_signal_handlers();
  if(opt.mode == Options::FILES) {
    Pair_inputs in;
    in.mesh_a = opt.mesh_a;
    in.mesh_b = opt.mesh_b;
    in.map_ab = opt.map_ab;
    in.map_ba = opt.map_ba;
    in.landmarks_a = opt.landmarks_a;
    in.landmarks_b = opt.landmarks_b;
    return run_pair(in, opt.out, opt, "").exit_code;
  }
  if(opt.mode == Options::DATA_DIR)
    return run_data_dir(opt);
  if(opt.demos.size() == 1)
    return run_demo(opt.demos.front(), opt.out, opt, opt.demos.front()).exit_code;
  return run_demos(opt);
}

} // namespace
} // namespace cit_map

int main(int argc, char** argv) {
  using namespace cit_map;
  Options opt;
  const std::string error = parse_arguments(argc, argv, opt);
  if(!error.empty()) {
    std::cerr << program << ": error: " << error << "\nRun '" << program << " --help' for usage.\n";
    return EXIT_BAD_INPUT;
  }
  if(opt.help) {
    print_help(std::cout);
    return EXIT_OK;
  }
  return run(opt);
}
