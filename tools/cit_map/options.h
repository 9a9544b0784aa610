// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map options: the command line of cit_map, its help text (help.cpp) and its parsing
// (options.cpp), apart from the program and without CGAL, so that the parser is fuzzed on its own
// (test/Compatible_intrinsic_triangulations/fuzz/fuzz_cit_map_options.cpp).
#ifndef CIT_MAP_OPTIONS_H
#define CIT_MAP_OPTIONS_H

#include <array>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace cit_map {

struct Options
{
  enum Mode { NONE, FILES, DATA_DIR, DEMO };
  Mode mode = NONE;
  std::string mesh_a, mesh_b, map_ab, map_ba;
  double snap_threshold = -1;              // --snap-threshold T; negative: the reference's 0.005
  std::string landmarks_a, landmarks_b;    // landmark input form (orbifold initialization)
  std::vector<std::size_t> cones;          // --cones: positions in the landmark lists
  bool low_distortion_initial_map = false; // --initial-map low-distortion
  std::string data_dir;
  std::vector<std::string> demos; // "genus0", "genus1", ..., "genus20"
  std::size_t demo_faces = 2000;
  std::string out = "cit_out";
  long steps = -1;                     // optimizer steps; negative: until converged
  std::string checkpoint;              // --checkpoint FILE
  long checkpoint_every = 1;           // --checkpoint-every K
  double laplacian_weight = -1;        // --laplacian-weight W; negative: the library default
  bool incremental_trials = true;      // --incremental-trials on|off
  bool other_metric_flips = true;      // --other-metric-flips on|off
  long threads = 0;                    // --threads N; 0: all hardware threads (at most 3 used)
  std::string resume;                  // --resume FILE
  std::array<std::string, 2> uv_atlas; // --uv-atlas-a/-b: "", cylindrical, spherical, per-face
  std::array<std::string, 2> texture;  // --texture-a/-b: "", "checker" or an image file
  bool render = false;
  bool fix_anchors = false;
  std::string energy_flips = "after-convergence"; // --energy-flips: also always, never
  bool quiet = false;
  bool verbose = false;
  bool help = false;
};

// The largest genus of a built-in demo pair (--demo genusG).
constexpr int max_demo_genus = 20;

// The genus G of a demo kind "genusG" (G from 0 to max_demo_genus, no leading zero), or -1.
inline int demo_genus(const std::string& kind) {
  const std::string prefix = "genus";
  if(kind.size() <= prefix.size() || kind.compare(0, prefix.size(), prefix) != 0)
    return -1;
  const std::string digits = kind.substr(prefix.size());
  if(digits.size() > 2 || (digits.size() == 2 && digits[0] == '0'))
    return -1;
  int g = 0;
  for(char c : digits) {
    if(c < '0' || c > '9')
      return -1;
    g = 10 * g + (c - '0');
  }
  return g <= max_demo_genus ? g : -1;
}

// The smallest --demo-faces of the demo of genus g: 20 for the sphere and torus pairs of
// demo_pairs.h, from genus 2 four times the faces of the base plate of demo_pair_of_genus.h
// (demo_pair_of_genus_minimum_faces(), which cit_map checks against this).
inline std::size_t demo_minimum_faces(int genus) {
  return genus < 2 ? 20 : 4 * (36 * std::size_t(genus) + 28);
}

// Writes the text of --help (help.cpp).
void print_help(std::ostream& os);

// Parses the command line into `o`; returns an error message or an empty string.
std::string parse_arguments(int argc, char** argv, Options& o);

} // namespace cit_map

#endif // CIT_MAP_OPTIONS_H
