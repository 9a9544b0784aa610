// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map report: report.json of one pair (its skeleton with every section present, null until
// its stage runs; the sections of the CIT, the optimization and the overlay), how a run ends
// (finish()) and the summary line printed on stdout.
#ifndef CIT_MAP_REPORT_H
#define CIT_MAP_REPORT_H

#include "output_dir.h"
#include "outputs.h"
#include "statistics.h"
#include "types.h"

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Optimization_settings.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cit_map {

// A null value unless `s` is set.
inline Json string_or_null(const std::string& s) { return s.empty() ? Json() : Json(s); }

// The report before the first stage: every section, null until its stage has run.
inline void start_report(Pair_run& run, bool fix_anchors) {
  const Options& opt = run.opt;
  Json& report = run.report;
  report["status"] = "ok";
  report["message"] = "";
  Json& input = run.input();
  input = Json::object();
  for(const char* key : {"a", "b", "map_ab", "map_ba"})
    input[key] = Json();
  input["demo"] = string_or_null(run.in.demo_description);
  Json& options = report["options"];
  options["fix_anchors"] = fix_anchors;
  options["energy_flips"] = opt.energy_flips;
  options["steps"] = opt.steps;
  options["uv_atlas_a"] = string_or_null(opt.uv_atlas[0]);
  options["uv_atlas_b"] = string_or_null(opt.uv_atlas[1]);
  options["texture_a"] = string_or_null(opt.texture[0]);
  options["texture_b"] = string_or_null(opt.texture[1]);
  options["render"] = opt.render;
  for(const char* key : {"initialization", "landmark_error", "cit"})
    report[key] = Json();
  report["energy"]["initial"] = Json();
  report["energy"]["final"] = Json();
  report["optimization"] = Json();
  report["overlay"] = Json();
  Json& timing = run.timing();
  timing = Json::object();
  if(run.in.seconds_generate >= 0)
    timing["generate"] = run.in.seconds_generate;
  for(const char* key : {"read", "build", "validate", "optimize", "overlay"})
    timing[key] = Json();
  if(opt.render)
    timing["render"] = Json();
  timing["total"] = Json();
  report["stages"] = Json();
}

inline Run_result run_result(const Pair_run& run, int exit_code, const std::string& status) {
  Run_result result;
  result.exit_code = exit_code;
  result.status = status;
  result.report = run.report;
  return result;
}

// Ends a run: the status and message of the report, its total time, report.json written, and
// the message on stderr of an input error (or, with --quiet, of a failed CIT).
inline Run_result finish(Pair_run& run, const Stop& stop) {
  Json& report = run.report;
  report["status"] = stop.status;
  report["message"] = stop.message;
  run.timing()["total"] = seconds_since(run.t_start) + std::max(0., run.in.seconds_generate);
  int exit_code = stop.exit_code;
  if(!write_text_file(run.report_path, json_text(report))) {
    std::cerr << program << ": error: cannot write " << run.report_path.string() << '\n';
    exit_code = EXIT_BAD_INPUT;
  }
  if(stop.exit_code == EXIT_BAD_INPUT)
    std::cerr << program << ": error: " << run.prefix << stop.message << '\n';
  else if(stop.exit_code == EXIT_CIT_FAILED && run.opt.quiet)
    std::cerr << program << ": " << run.prefix << stop.status << ": " << stop.message << '\n';
  return run_result(run, exit_code, stop.status);
}

// what is left when no CIT was reached: each patch with its faces and input vertices
inline Json patches_to_json(const Cit& cit) {
  Json patches = Json::array();
  for(const Cit::Incompatible_patch& P : cit.incompatible_patches()) {
    Json jp = Json::object();
    jp["faces_a"] = int(P.faces_a.size());
    jp["faces_b"] = int(P.faces_b.size());
    Json vs = Json::array();
    for(const std::pair<int, int>& v : P.vertices) {
      Json jv = Json::object();
      jv["mesh"] = v.first == 0 ? "A" : "B";
      jv["vertex"] = v.second;
      vs.push_back(jv);
    }
    jp["vertices"] = vs;
    patches.push_back(jp);
  }
  return patches;
}

// The CIT as the report and the summary line describe it.
struct Cit_description
{
  bool valid = false;
  std::string validation_message;
  int incompatible_edges = 0;
  double min_angle_deg = 0;
};

// Fills the section "cit" of the report and validates the CIT (timing_s.validate).
inline Cit_description describe_cit(Pair_run& run, const Cit& cit, CIT::Error_code ec) {
  Cit_description d;
  Json& c = run.report["cit"];
  c = Json::object();
  const Cit::Signpost& ta = cit.triangulation(0);
  const Cit::Signpost& tb = cit.triangulation(1);
  if(ec == CIT::OK) {
    c["vertices"] = ta.number_of_vertices();
    c["edges"] = ta.number_of_edges();
    c["faces"] = ta.number_of_faces();
  } else {
    // the two sides may differ when no CIT was reached
    const Cit::Signpost* sides[2] = {&ta, &tb};
    for(const char* key : {"vertices", "edges", "faces"}) {
      const std::string k = key;
      Json pair = Json::object();
      for(int s = 0; s < 2; ++s)
        pair[s == 0 ? "a" : "b"] = k == "vertices" ? sides[s]->number_of_vertices()
                                   : k == "edges"  ? sides[s]->number_of_edges()
                                                   : sides[s]->number_of_faces();
      c[k] = pair;
    }
  }
  d.incompatible_edges = cit.number_of_incompatible_edges();
  c["incompatible_edges"] = d.incompatible_edges;
  c["incompatible_patches"] =
      ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY || ec == CIT::ERROR_ORIENTATION_REVERSED
          ? patches_to_json(cit)
          : Json::array();
  int merged = 0, anchors = 0;
  for(int v = 0; v < ta.vertex_capacity(); ++v) {
    if(!ta.is_vertex_alive(v))
      continue;
    const Cit::Vertex_kind kind = cit.vertex_kind(0, v);
    merged += kind == Cit::MERGED;
    anchors += kind == Cit::ANCHOR;
  }
  c["merged_vertices"] = merged;
  c["anchors"] = anchors;
  c["moved_vertices"]["a"] = cit.number_of_moved_vertices(0);
  c["moved_vertices"]["b"] = cit.number_of_moved_vertices(1);
  const double rad_to_deg = 180.0 / CGAL_PI;
  d.min_angle_deg = cit.minimum_angle() * rad_to_deg;
  c["min_angle_deg"] = d.min_angle_deg;
  const auto t = Clock::now();
  std::ostringstream validation;
  d.valid = ec == CIT::OK && cit.is_valid(run.a_to_b, run.b_to_a, &validation);
  run.timing()["validate"] = seconds_since(t);
  d.validation_message = validation.str();
  while(!d.validation_message.empty() && d.validation_message.back() == '\n')
    d.validation_message.pop_back();
  std::replace(d.validation_message.begin(), d.validation_message.end(), '\n', ';');
  c["valid"] = d.valid;
  c["validation_message"] = ec == CIT::OK ? d.validation_message : std::string("not checked");
  c["error"]["code"] = int(ec);
  c["error"]["message"] = CIT::get_error_message(ec);
  return d;
}

// the status of an optimization as report.json and the summary line name it: the stop reason,
// or what failed
inline const char* optimization_status(const CIT::Optimization_report& r) {
  switch(r.error) {
  case CIT::OK:
    return CIT::to_string(r.stop_reason);
  case CIT::ERROR_NOT_COMPATIBLE:
    return "not_compatible";
  case CIT::ERROR_CANNOT_WRITE_FILE:
    return "checkpoint_failed";
  default:
    return "resume_failed";
  }
}

// the section "optimization" of the report; `step_seconds` holds the duration of each step
inline Json optimization_to_json(const CIT::Optimization_report& r,
                                 const std::vector<double>& step_seconds) {
  Json o = Json::object();
  o["steps"] = r.steps;
  o["converged"] = r.ok() && r.stop_reason == CIT::Optimization_report::CONVERGED;
  o["status"] = optimization_status(r);
  // converged because neither mode found any step (a trap), not by the energy threshold
  o["stalled"] = r.stalled;
  o["mode_switches"] = r.mode_switches;
  o["cit_builds"] = r.cit_builds;
  o["cit_builds_failed"] = r.failed_cit_builds;
  o["cit_trials_incremental"] = r.incremental_cit_trials;
  o["cit_trials_partial"] = r.partial_cit_trials;
  o["cit_trials_in_place_over_rebuilt"] = r.in_place_over_rebuilt_trials;
  o["history_resets"] = r.history_resets;
  o["transport_failures"] = r.transport_failures;
  const bool energy_flips = r.energy_flips_from_step >= 0;
  o["energy_flips_from_step"] = energy_flips ? Json(r.energy_flips_from_step) : Json();
  o["energy_before_energy_flips"] = energy_flips ? Json(r.energy_before_energy_flips) : Json();
  if(step_seconds.empty()) {
    o["step_seconds_median"] = Json();
  } else {
    std::vector<double> d = step_seconds;
    std::sort(d.begin(), d.end());
    const std::size_t m = d.size() / 2;
    o["step_seconds_median"] = d.size() % 2 == 1 ? d[m] : 0.5 * (d[m - 1] + d[m]);
  }
  o["message"] = r.message;
  return o;
}

// Fills the section "overlay" of the report (and the render times) from what write_overlay()
// did; `build_seconds` is the time of the overlay's construction by the CIT.
inline void overlay_to_json(Pair_run& run, const Overlay_summary& summary, double build_seconds) {
  Json& ov = run.report["overlay"];
  ov = Json::object();
  for(const char* key : {"status", "message", "polygons", "vertices", "area_a", "area_b"})
    ov[key] = Json();
  ov["build_s"] = build_seconds;
  ov["status"] = summary.overlay_failed ? "failed" : "ok";
  ov["message"] = summary.overlay_failed ? summary.error : std::string();
  if(summary.seconds_render >= 0) {
    run.timing()["render"] = summary.seconds_render;
    Json& pictures = run.timing()["render_pictures"];
    pictures = Json::object();
    for(const auto& p : summary.render_times)
      pictures[p.first] = p.second;
  }
  if(summary.overlay_failed)
    return;
  ov["polygons"] = summary.polygons;
  ov["vertices"] = summary.vertices;
  ov["area_a"] = summary.area[0];
  ov["area_b"] = summary.area[1];
}

} // namespace cit_map

#endif // CIT_MAP_REPORT_H
