// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map options: the parser of the command line. Each group of options (inputs, optimization,
// outputs) is one function that recognizes its arguments; the checks that involve several
// options run once all are read.

#include "options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

namespace cit_map {

namespace {

namespace fs = std::filesystem;

bool parse_count(const std::string& s, long& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  const auto r = std::from_chars(first, last, value);
  return r.ec == std::errc() && r.ptr == last && value >= 0;
}

// The arguments of the command line, read left to right: `arg` is the current one, value()
// takes the next one as its value.
struct Argument_reader
{
  Argument_reader(int argc, char** argv)
    : argc(argc)
    , argv(argv) {}

  const int argc;
  char** const argv;
  int i = 1;
  std::string arg;

  bool has_next() const { return i + 1 < argc; }

  std::string value(std::string& target) {
    if(i + 1 >= argc)
      return "option " + arg + " needs a value";
    target = argv[++i];
    if(target.empty())
      return "option " + arg + " needs a non-empty value";
    return std::string();
  }

  // an option with the two values `first` and `second`: `flag` becomes whether it is `yes`
  std::string two_way(const char* first, const char* second, const char* yes, bool& flag) {
    std::string v;
    std::string e = value(v);
    if(!e.empty())
      return e;
    if(v != first && v != second)
      return arg + " expects " + first + " or " + second + ", got '" + v + "'";
    flag = v == yes;
    return std::string();
  }
};

// The form of the input (--mesh-a/--mesh-b/--map-ab/--map-ba or landmarks, --data-dir, --demo)
// may be given only once.
std::string set_mode(Options& o, Options::Mode m) {
  if(o.mode != Options::NONE && o.mode != m)
    return "--mesh-a/--mesh-b/--map-ab/--map-ba, --data-dir and --demo are exclusive";
  o.mode = m;
  return std::string();
}

std::string parse_cones(const std::string& v, Options& o) {
  std::string error;
  std::size_t start = 0;
  while(error.empty() && start <= v.size()) {
    const std::size_t comma = std::min(v.find(',', start), v.size());
    long c = 0;
    if(!parse_count(v.substr(start, comma - start), c))
      error = "--cones expects comma-separated landmark positions (0-based), got '" + v + "'";
    o.cones.push_back(std::size_t(c));
    start = comma + 1;
  }
  return error;
}

// The inputs: returns false if `r.arg` is none of them, else sets `error` if its value is bad.
bool parse_input_option(Argument_reader& r, Options& o, bool& files_given, std::string& error) {
  const std::string& arg = r.arg;
  if(arg == "--mesh-a" || arg == "--mesh-b" || arg == "--map-ab" || arg == "--map-ba") {
    std::string& target = arg == "--mesh-a"   ? o.mesh_a
                          : arg == "--mesh-b" ? o.mesh_b
                          : arg == "--map-ab" ? o.map_ab
                                              : o.map_ba;
    error = r.value(target);
    if(error.empty())
      error = set_mode(o, Options::FILES);
    files_given = true;
  } else if(arg == "--snap-threshold") {
    std::string v;
    error = r.value(v);
    if(error.empty()) {
      char* end = nullptr;
      o.snap_threshold = std::strtod(v.c_str(), &end);
      if(v.empty() || *end != '\0' || !(o.snap_threshold >= 0 && o.snap_threshold <= 0.5))
        error = "--snap-threshold expects a number from 0 to 0.5, got '" + v + "'";
    }
  } else if(arg == "--landmarks-a" || arg == "--landmarks-b") {
    error = r.value(arg == "--landmarks-a" ? o.landmarks_a : o.landmarks_b);
    if(error.empty())
      error = set_mode(o, Options::FILES);
    files_given = true;
  } else if(arg == "--cones") {
    std::string v;
    error = r.value(v);
    if(error.empty())
      error = parse_cones(v, o);
  } else if(arg == "--initial-map") {
    error = r.two_way("tutte", "low-distortion", "low-distortion", o.low_distortion_initial_map);
  } else if(arg == "--data-dir") {
    error = r.value(o.data_dir);
    if(error.empty())
      error = set_mode(o, Options::DATA_DIR);
  } else if(arg == "--demo") {
    error = set_mode(o, Options::DEMO);
    if(error.empty() && r.has_next() && r.argv[r.i + 1][0] != '-') {
      const std::string kind = r.argv[++r.i];
      if(demo_genus(kind) < 0)
        error = "unknown demo '" + kind + "' (expected genus0, genus1, ..., genus" +
                std::to_string(max_demo_genus) + ")";
      else
        o.demos.assign(1, kind);
    }
  } else if(arg == "--demo-faces") {
    std::string v;
    long n = 0;
    error = r.value(v);
    if(error.empty() && (!parse_count(v, n) || n < 20))
      error = "--demo-faces expects an integer >= 20, got '" + v + "'";
    o.demo_faces = std::size_t(n);
  } else {
    return false;
  }
  return true;
}

// The optimization, its checkpoints and its threads; as parse_input_option().
bool parse_run_option(Argument_reader& r, Options& o, std::string& error) {
  const std::string& arg = r.arg;
  std::string v;
  if(arg == "--steps") {
    error = r.value(v);
    if(error.empty() && !parse_count(v, o.steps))
      error = "--steps expects a non-negative integer, got '" + v + "'";
  } else if(arg == "--laplacian-weight") {
    error = r.value(v);
    if(error.empty()) {
      char* end = nullptr;
      o.laplacian_weight = std::strtod(v.c_str(), &end);
      if(v.empty() || *end != '\0' || !std::isfinite(o.laplacian_weight) || o.laplacian_weight < 0)
        error = "--laplacian-weight expects a non-negative number, got '" + v + "'";
    }
  } else if(arg == "--incremental-trials") {
    error = r.two_way("on", "off", "on", o.incremental_trials);
  } else if(arg == "--other-metric-flips") {
    error = r.two_way("on", "off", "on", o.other_metric_flips);
  } else if(arg == "--threads") {
    error = r.value(v);
    if(error.empty() && (!parse_count(v, o.threads) || o.threads < 1))
      error = "--threads expects a positive integer, got '" + v + "'";
  } else if(arg == "--checkpoint" || arg == "--resume") {
    error = r.value(arg == "--checkpoint" ? o.checkpoint : o.resume);
  } else if(arg == "--checkpoint-every") {
    error = r.value(v);
    if(error.empty() && (!parse_count(v, o.checkpoint_every) || o.checkpoint_every < 1))
      error = "--checkpoint-every expects a positive integer, got '" + v + "'";
  } else if(arg == "--fix-anchors") {
    o.fix_anchors = true;
  } else if(arg == "--energy-flips") {
    error = r.value(o.energy_flips);
    if(error.empty() && o.energy_flips != "after-convergence" && o.energy_flips != "always" &&
       o.energy_flips != "never")
      error = "unknown --energy-flips '" + o.energy_flips +
              "' (expected after-convergence, always or never)";
  } else {
    return false;
  }
  return true;
}

// The output directory, the textures, the pictures and what is printed; as parse_input_option().
bool parse_output_option(Argument_reader& r, Options& o, std::string& error) {
  const std::string& arg = r.arg;
  if(arg == "--help" || arg == "-h") {
    o.help = true;
  } else if(arg == "--out") {
    error = r.value(o.out);
  } else if(arg == "--uv-atlas-a" || arg == "--uv-atlas-b") {
    std::string& kind = o.uv_atlas[arg == "--uv-atlas-a" ? 0 : 1];
    error = r.value(kind);
    if(error.empty() && kind != "cylindrical" && kind != "spherical" && kind != "per-face")
      error = "unknown atlas '" + kind + "' for " + arg +
              " (expected cylindrical, spherical or per-face)";
  } else if(arg == "--texture-a" || arg == "--texture-b") {
    std::string& image = o.texture[arg == "--texture-a" ? 0 : 1];
    error = r.value(image);
    std::error_code ec;
    if(error.empty() && image != "checker") {
      if(!fs::is_regular_file(image, ec))
        error = arg + " " + image + ": no such image file";
      else if(std::any_of(image.begin(), image.end(),
                          [](unsigned char c) { return std::isspace(c) != 0; }))
        error = arg + " " + image + ": the path contains whitespace (MTL files cannot hold it)";
    }
  } else if(arg == "--render") {
    o.render = true;
  } else if(arg == "--quiet") {
    o.quiet = true;
  } else if(arg == "--verbose") {
    o.verbose = true;
  } else {
    return false;
  }
  return true;
}

// The explicit inputs of the form that `files_given` and the landmarks select are all there.
std::string check_input_files(const Options& o, bool landmarks) {
  typedef std::pair<const char*, const std::string*> Required;
  if(landmarks) {
    const Required required[] = {{"--mesh-a", &o.mesh_a},
                                 {"--mesh-b", &o.mesh_b},
                                 {"--landmarks-a", &o.landmarks_a},
                                 {"--landmarks-b", &o.landmarks_b}};
    for(const auto& r : required)
      if(r.second->empty())
        return std::string("missing ") + r.first +
               " (landmark inputs need --mesh-a, --mesh-b, --landmarks-a and --landmarks-b)";
    return std::string();
  }
  const Required required[] = {{"--mesh-a", &o.mesh_a},
                               {"--mesh-b", &o.mesh_b},
                               {"--map-ab", &o.map_ab},
                               {"--map-ba", &o.map_ba}};
  for(const auto& r : required)
    if(r.second->empty())
      return std::string("missing ") + r.first +
             " (explicit inputs need --mesh-a, --mesh-b, "
             "--map-ab and --map-ba)";
  return std::string();
}

// The checks that involve several options, once all are read; fills in the default demos.
std::string check_options(Options& o, bool files_given) {
  if(o.quiet && o.verbose)
    return "--quiet and --verbose are exclusive";
  if(o.mode == Options::NONE)
    return "no input: give --mesh-a/--mesh-b/--map-ab/--map-ba, --data-dir or --demo";
  const bool landmarks = !o.landmarks_a.empty() || !o.landmarks_b.empty();
  if(!o.cones.empty() && !landmarks)
    return "--cones needs --landmarks-a and --landmarks-b";
  if(landmarks && (!o.map_ab.empty() || !o.map_ba.empty()))
    return "--landmarks-a/--landmarks-b and --map-ab/--map-ba are exclusive";
  if(o.snap_threshold >= 0 && landmarks)
    return "--snap-threshold applies to image files (--map-ab/--map-ba, --data-dir or the "
           "images of --demo); the images computed from landmarks are read exactly";
  if(files_given) {
    const std::string error = check_input_files(o, landmarks);
    if(!error.empty())
      return error;
  }
  if(o.mode == Options::DEMO && o.demos.empty())
    o.demos = {"genus0", "genus1"};
  if(o.mode != Options::DEMO && o.demo_faces != 2000)
    return "--demo-faces needs --demo";
  for(const std::string& kind : o.demos) {
    const std::size_t minimum = demo_minimum_faces(demo_genus(kind));
    if(o.demo_faces < minimum)
      return "--demo-faces " + std::to_string(o.demo_faces) + " is too few for --demo " + kind +
             " (at least " + std::to_string(minimum) + ")";
  }
  if((!o.checkpoint.empty() || !o.resume.empty()) && o.demos.size() > 1)
    return "--checkpoint and --resume need a single pair (--demo KIND)";
  if((!o.checkpoint.empty() || !o.resume.empty()) && o.steps == 0)
    return "--checkpoint and --resume need optimizer steps (not --steps 0)";
#ifndef CIT_HAVE_STB
  const char* const no_stb = " needs stb, but cit_map was built without it (install libstb-dev "
                             "and reconfigure with CMake)";
  if(o.render)
    return std::string("--render") + no_stb;
  for(int s = 0; s < 2; ++s)
    if(o.texture[s] == "checker")
      return std::string(s == 0 ? "--texture-a" : "--texture-b") + " checker" + no_stb;
#endif
  return std::string();
}

} // namespace

std::string parse_arguments(int argc, char** argv, Options& o) {
  bool files_given = false;
  Argument_reader r(argc, argv);
  for(; r.i < argc; ++r.i) {
    r.arg = argv[r.i];
    std::string error;
    if(!parse_input_option(r, o, files_given, error) && !parse_run_option(r, o, error) &&
       !parse_output_option(r, o, error))
      error = "unknown argument '" + r.arg + "'";
    if(!error.empty())
      return error;
  }
  if(o.help)
    return std::string();
  return check_options(o, files_given);
}

} // namespace cit_map
