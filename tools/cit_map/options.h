// SPDX-License-Identifier: GPL-3.0-or-later
// The command line of cit_map: its options, its help text and their parsing, apart from the
// program so that the parser can be tested and fuzzed on its own
// (test/Compatible_intrinsic_triangulations/fuzz/fuzz_cit_map_options.cpp).
#ifndef CIT_MAP_OPTIONS_H
#define CIT_MAP_OPTIONS_H

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace cit_map_options {

namespace fs = std::filesystem;

struct Options
{
  enum Mode { NONE, FILES, DATA_DIR, DEMO };
  Mode mode = NONE;
  std::string mesh_a, mesh_b, map_ab, map_ba;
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

inline void print_help(std::ostream& os) {
  os << R"(usage:
  cit_map --mesh-a A --mesh-b B --map-ab AtoB.txt --map-ba BtoA.txt [options]
  cit_map --mesh-a A --mesh-b B --landmarks-a FILE --landmarks-b FILE [--cones i,j,k[,l]]
          [options]
  cit_map --data-dir DIR [options]
  cit_map --demo [genus0|genus1|genus2|...|genus20] [--demo-faces N] [options]
  cit_map --help

examples:
  cit_map --demo genus1 --demo-faces 1000 --steps 20 --out out
  cit_map --data-dir vase --steps 0 --out out      (build and check the CIT only)

Builds a compatible intrinsic triangulation (CIT, Takayama 2022, Sec. 4) of two closed triangle
meshes A and B of equal genus from the images of their vertices on each other, checks it with
is_valid(), optimizes the map (lowers its symmetric Dirichlet energy by moving the vertex
images, Sec. 6; see --steps), writes the optimized vertex images, the overlay of the final CIT
(the common refinement of A and B, Sec. 5) as a pair of OBJ files, the images of the input edges
of each mesh on the other and a JSON report.

inputs (exactly one of the three forms):
  --mesh-a FILE       mesh A (OFF, OBJ or PLY, read with CGAL::IO::read_polygon_mesh; an OBJ
                      file with texture coordinates (vt) is read with them, per corner)
  --mesh-b FILE       mesh B (same formats)
  --map-ab FILE       images of A's vertices on B: lines 'src dst w' (0-based vertex indices of
                      A and B, barycentric weight w); 1 line per vertex point, 2 per edge point,
                      3 per face point
  --map-ba FILE       images of B's vertices on A, same format
  --landmarks-a FILE  instead of --map-ab/--map-ba (closed genus-0 meshes only): landmarks of A,
                      one 0-based vertex index per line, or SHREC .vts lines 'index x y z' (the
                      coordinates must match the vertex); the detected layout is printed. The
                      initial vertex images come from orbifold Tutte embeddings of both meshes
                      (4 cones, parallelogram orbifold, mean-value weights) and are written to
                      OUT/AtoB_initial.txt and OUT/BtoA_initial.txt before the CIT is built. If
                      no CIT builds from them, they are computed again with the conductivity
                      updates stopped as soon as no embedding triangle is collapsed (a map
                      more uneven, but one the CIT construction may handle)
  --landmarks-b FILE  landmarks of B, same format; line i corresponds to line i of --landmarks-a
  --cones i,j,k,l     positions (0-based lines) in the landmark files of the 4 landmarks used as
                      cones, in seam order; default: all landmarks if there are 4, else chosen
                      automatically (well-spread tips, lowest error on the other landmarks;
                      if no CIT builds from their images, the next subsets are tried)
  --initial-map KIND  with --landmarks-a/-b: tutte (default; the embeddings above) or
                      low-distortion (both embeddings then minimize a conformal distortion with
                      every landmark pulled onto its partner, from area-preserving to nearly
                      conformal; the CIT is built from each stage until one builds without
                      the patch repair, and the stage of lowest CIT energy is kept: all
                      landmarks become anchors; slower, and the initial map is far more even;
                      if no stage of any cone subset builds, the tutte images are used)
  --data-dir DIR      the reference's layout: DIR/A-orig-refined.obj and DIR/B-orig-refined.obj
                      if DIR/A-orig-refined.obj exists, else DIR/A-orig.obj and DIR/B-orig.obj;
                      plus DIR/AtoB.txt and DIR/BtoA.txt
  --demo [KIND]       a built-in generated pair with vertex images: genus0 (ellipsoid / bumpy
                      ellipsoid) or genus1 (two different tori), with analytic images
                      (demo_pairs.h); genus2 to genus20: a plate with G holes smoothed by Loop
                      subdivision, remeshed twice, the second deformed, closest-point images
                      and 4 anchors (demo_pair_of_genus.h). Without KIND genus0 and genus1 run
                      one after the other, in OUT/genus0 and OUT/genus1.
  --demo-faces N      approximate number of faces of each demo mesh (default 2000, at least 20;
                      from genus 2 at least 144 G + 112)

options:
  --out DIR           output directory (default cit_out), created if needed. Refused if DIR is an
                      input file or if a file written into DIR would overwrite an input file.
  --fix-anchors       keep vertex-to-vertex image pairs merged (anchors) instead of splitting them
                      (always on with --landmarks-a/-b: the cones become anchors)
  --steps N           optimize the map after the CIT is built (paper Sec. 6) for at most N
                      accepted steps; default: until converged; 0: build the CIT only. A
                      progress line per step goes to stderr (unless --quiet). Ctrl-C
                      (SIGINT), SIGTERM (timeout, kill, Slurm) and SIGHUP stop after the
                      current step and still write every output, with the optimization
                      status "cancelled" (a second signal terminates at once)
  --incremental-trials on|off  when a line-search trial's CIT cannot be built from its images,
                      move the images inside the current CIT instead (on, the default), or
                      count the step infeasible as the reference does (off)
  --laplacian-weight W  initial weight of the Laplacian preconditioner (default 1 on the
                      surfaces scaled to area 1; the reference implementation uses 1e9, which
                      makes the first hundred steps nearly pure Laplacian smoothing)
  --energy-flips WHEN  when the CIT's connectivity gets energy-lowering flips after the paper's
                      max-min-angle flips (corresponding edges flipped while that lowers the
                      energy of their two faces; see the manual): after-convergence (default:
                      the optimizer converges with the paper's connectivity, then goes on with
                      them), always (the initial CIT too; rebuilds the final CIT of a run whose
                      report has optimization.energy_flips_from_step from its optimized
                      images, with --steps 0) or never (the paper's connectivity throughout)
  --threads N         threads of the CIT build and the optimizer (the two models are
                      processed at once where they can, the line-search builds run in
                      parallel; results do not depend on N). Default: the hardware threads
  --checkpoint FILE   save the whole optimizer state to FILE every K accepted steps and at the
                      end (temporary file + rename: FILE is never left half written)
  --checkpoint-every K  steps between checkpoints (default 1)
  --resume FILE       continue the optimization saved in FILE by a run on the same inputs: the
                      CIT is rebuilt from the saved images and the continued run takes the
                      steps the uninterrupted run would have taken (--steps counts both runs).
                      FILE may also be the --checkpoint file of the continued run
  --uv-atlas-a KIND   generate texture coordinates on A (replacing those of its file, if any):
                      cylindrical, spherical (around a principal axis) or per-face (every face
                      its own chart, every edge a seam); see uv_atlas.h
  --uv-atlas-b KIND   the same for B
  --texture-a IMG     the texture image of A: write DIR/overlay_AonB.mtl with map_Kd IMG
                      (relative to DIR when possible), so that a viewer shows A's texture on B.
                      IMG = checker: DIR/checker.png, a 16 x 16 checkerboard (needs stb). A must
                      have texture coordinates
  --texture-b IMG     the same for B's texture on A (DIR/overlay_BonA.mtl)
  --render            write pictures of the map (DIR/map_*.png, DIR/distortion_*.png; needs
                      stb; see the output files below)
  --quiet             print nothing on stdout (errors still go to stderr)
  --verbose           also print the inputs, the vertex-image statistics and the per-stage
                      counters and times of the CIT construction
  --help, -h          print this help and exit

output files (in DIR):
  report.json         always written once DIR is accepted, also on failure:
                        status             "ok" | "cit_failed" | "overlay_failed" | "input_error"
                        message            empty on success, else what went wrong
                        input.a, input.b   file, vertices, edges, faces, genus = (2 - V + E - F) / 2,
                                           texture_coordinates ("file", the atlas kind or null)
                        input.map_ab/ba    file and vertex/edge/face/snapped image counts
                        input.demo         description of the generated pair (--demo only)
                        options            fix_anchors, energy_flips, steps (-1: until
                                           converged),
                                           uv_atlas_a/b, texture_a/b, render
                        initialization     landmark input only: orbifold type, weights, cones
                                           (positions and vertices), chosen automatically,
                                           flipped and collapsed embedding triangles, unlocated
                                           points, seconds (null otherwise)
                        landmark_error     landmark input only: mean and max distance between
                                           each non-cone landmark's image and its partner,
                                           relative to the bounding-box diagonal (both
                                           directions)
                        cit                vertices, edges, faces (per side, equal on success),
                                           incompatible_edges, incompatible_patches (faces_a,
                                           faces_b, vertices: mesh, vertex; on failure),
                                           merged_vertices, anchors,
                                           moved_vertices, min_angle_deg, valid,
                                           validation_message, error (code, message)
                        energy.initial     symmetric Dirichlet energy (>= 4, both surfaces scaled to
                                           area 1); null if no CIT was built
                        energy.final       the energy of the final (optimized) CIT, whose overlay
                                           is written; equal to energy.initial with --steps 0
                        optimization       steps (accepted), converged, status ("converged" |
                                           "max_steps" | "cancelled" | "not_compatible"),
                                           mode_switches, cit_builds (line-search trials),
                                           cit_builds_failed (trials without a CIT),
                                           history_resets, transport_failures (frame transports
                                           that fell back to the identity),
                                           energy_flips_from_step (the step after which the
                                           CIT has energy flips, null if it had none then) and
                                           energy_before_energy_flips (the energy there),
                                           step_seconds_median; null with --steps 0 or if no CIT
                                           was built
                        overlay            status ("ok" | "failed"), message, build_s (seconds
                                           to build the overlay), polygons, vertices, area_a,
                                           area_b (sums of the polygon areas at the positions on
                                           A and on B: the areas of A and B); null if no valid
                                           CIT was built
                        timing_s           generate (--demo), read, build, validate, optimize
                                           (null with --steps 0), overlay (building it and
                                           writing its files), render (--render), total,
                                           render_pictures (seconds per picture)
                        stages             every counter and time of Initialization_statistics
  energy.csv          unless --steps 0: 'step,energy,step_size,mode,seconds', row 0 the initial
                      state, then one row per accepted step (mode second or first, seconds since
                      the start of the optimization); flushed after every row
  AtoB_optimized.txt, BtoA_optimized.txt
                      unless --steps 0: the vertex images of the optimized map (the current
                      images of the final CIT), in the --map-ab/--map-ba format, full precision
  overlay_BonA.obj    the overlay polygons at their positions on A (A's input coordinates), with
                      per-corner texture coordinates (vt) of B carried over through the map when
                      B has them (seams of B's atlas stay seams); mtllib/usemtl with --texture-b
  overlay_AonB.obj    the same polygons at their positions on B, with A's texture coordinates.
                      Both files have the same vertex list and the same polygon list, in the same
                      order (one polygon per overlay face, counterclockwise), full precision
  overlay_BonA.mtl    with --texture-b (overlay_AonB.mtl with --texture-a): the material with
                      the texture image; checker.png with the texture 'checker'
  edges_AonB.ply      the images of A's input edges on B: ASCII PLY, element vertex (double x, y,
                      z; polylines share the vertices of equal positions), element edge (int vertex1,
                      vertex2), each edge image a polyline of consecutive edges
  edges_BonA.ply      the images of B's input edges on A
  distortion_on_A.ply, distortion_on_B.ply
                      the overlay polygons on A and on B coloured by the map's distortion (the
                      symmetric Dirichlet density per polygon, 4 for an isometry, on the
                      logarithmic colour scale of distortion_*.png): ASCII PLY, every polygon
                      with its own vertices; vertex and face colours (red, green, blue) and the
                      face scalar 'distortion' (and 'quality', the same). MeshLab shows the
                      colours and reads 'quality' as the face quality; Blender (File > Import
                      > PLY) imports the vertex colours as a colour attribute (viewport
                      shading: Attribute); ParaView shows the 'RGB' array (Map Scalars off)
  energy.png          unless --steps 0 (needs stb): the energy per step on a logarithmic scale
                      above 4, the step size below it, second- and first-order steps in two
                      colours and the mode switches as dashed lines
  map_A.png, map_AonB.png, map_B.png, map_BonA.png
                      with --render: A with its pattern and B with A's pattern carried by the
                      map (map_AonB), and the same from B. The pattern is the side's texture
                      when it has texture coordinates (--uv-atlas, the OBJ's own, with
                      --texture-a/-b as the image, else a checkerboard), otherwise a solid
                      checkerboard in its own 3D coordinates (no atlas, so no seam), coloured
                      by a rainbow along its longest principal axis. The landmarks (or the
                      anchors) are dots of the same colour on both surfaces
  distortion_A.png, distortion_B.png
                      with --render: the distortion of the map per overlay polygon on A and
                      on B, with its colour bar (from 4 to the density exceeded on 2 % of
                      the area) and the energy
                      Every picture is 1200 x 600: two opposite views of A along its
                      principal axis of least variance (the middle axis up), and of B from the
                      same sides, turned by the rotation that best aligns B with A through
                      the map
  A.off, B.off, AtoB.txt, BtoA.txt
                      --demo only: the generated meshes and vertex images, so that
                        cit_map --mesh-a DIR/A.off --mesh-b DIR/B.off \
                                --map-ab DIR/AtoB.txt --map-ba DIR/BtoA.txt
                      reruns the same computation (the demo itself reads these files back)
  With --demo and no KIND, DIR/genus0/ and DIR/genus1/ hold the files above, and DIR/report.json
  holds the overall status and both reports under "runs".

stdout: one summary line per CIT (unless --quiet); with --verbose, the details above.
stderr: errors, naming the file and the line or the element at fault; unless --quiet, one
  progress line per optimizer step ('step K  energy E  step size S  mode second|first  elapsed
  T s  ~R s left', the estimate only with --steps N), updated in place on a terminal.

exit status:
  0   a valid CIT was built
  1   the inputs were read but no valid CIT could be built, or its overlay failed (report.json
      says why: status "cit_failed" or "overlay_failed")
  2   bad command line, bad input (unreadable or invalid mesh, malformed or inconsistent vertex
      images, genus mismatch), or an output directory that cannot be used
)";
}

inline bool parse_count(const std::string& s, long& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  const auto r = std::from_chars(first, last, value);
  return r.ec == std::errc() && r.ptr == last && value >= 0;
}

// Parses the command line; returns an error message or an empty string.
inline std::string parse_arguments(int argc, char** argv, Options& o) {
  bool files_given = false;
  auto set_mode = [&](Options::Mode m) -> std::string {
    if(o.mode != Options::NONE && o.mode != m)
      return "--mesh-a/--mesh-b/--map-ab/--map-ba, --data-dir and --demo are exclusive";
    o.mode = m;
    return std::string();
  };
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& target) -> std::string {
      if(i + 1 >= argc)
        return "option " + arg + " needs a value";
      target = argv[++i];
      if(target.empty())
        return "option " + arg + " needs a non-empty value";
      return std::string();
    };
    // an option with the two values `first` and `second`: `flag` becomes whether it is `yes`
    auto two_way = [&](const char* first, const char* second, const char* yes,
                       bool& flag) -> std::string {
      std::string v;
      std::string e = value(v);
      if(!e.empty())
        return e;
      if(v != first && v != second)
        return arg + " expects " + first + " or " + second + ", got '" + v + "'";
      flag = v == yes;
      return std::string();
    };
    std::string error;
    if(arg == "--help" || arg == "-h") {
      o.help = true;
    } else if(arg == "--mesh-a" || arg == "--mesh-b" || arg == "--map-ab" || arg == "--map-ba") {
      std::string& target = arg == "--mesh-a"   ? o.mesh_a
                            : arg == "--mesh-b" ? o.mesh_b
                            : arg == "--map-ab" ? o.map_ab
                                                : o.map_ba;
      error = value(target);
      if(error.empty())
        error = set_mode(Options::FILES);
      files_given = true;
    } else if(arg == "--landmarks-a" || arg == "--landmarks-b") {
      error = value(arg == "--landmarks-a" ? o.landmarks_a : o.landmarks_b);
      if(error.empty())
        error = set_mode(Options::FILES);
      files_given = true;
    } else if(arg == "--cones") {
      std::string v;
      error = value(v);
      std::size_t start = 0;
      while(error.empty() && start <= v.size()) {
        const std::size_t comma = std::min(v.find(',', start), v.size());
        long c = 0;
        if(!parse_count(v.substr(start, comma - start), c))
          error = "--cones expects comma-separated landmark positions (0-based), got '" + v + "'";
        o.cones.push_back(std::size_t(c));
        start = comma + 1;
      }
    } else if(arg == "--initial-map") {
      error = two_way("tutte", "low-distortion", "low-distortion", o.low_distortion_initial_map);
    } else if(arg == "--data-dir") {
      error = value(o.data_dir);
      if(error.empty())
        error = set_mode(Options::DATA_DIR);
    } else if(arg == "--demo") {
      error = set_mode(Options::DEMO);
      if(error.empty() && i + 1 < argc && argv[i + 1][0] != '-') {
        const std::string kind = argv[++i];
        if(demo_genus(kind) < 0)
          error = "unknown demo '" + kind + "' (expected genus0, genus1, ..., genus" +
                  std::to_string(max_demo_genus) + ")";
        else
          o.demos.assign(1, kind);
      }
    } else if(arg == "--demo-faces") {
      std::string v;
      long n = 0;
      error = value(v);
      if(error.empty() && (!parse_count(v, n) || n < 20))
        error = "--demo-faces expects an integer >= 20, got '" + v + "'";
      o.demo_faces = std::size_t(n);
    } else if(arg == "--out") {
      error = value(o.out);
    } else if(arg == "--steps") {
      std::string v;
      error = value(v);
      if(error.empty() && !parse_count(v, o.steps))
        error = "--steps expects a non-negative integer, got '" + v + "'";
    } else if(arg == "--laplacian-weight") {
      std::string v;
      error = value(v);
      if(error.empty()) {
        char* end = nullptr;
        o.laplacian_weight = std::strtod(v.c_str(), &end);
        if(v.empty() || *end != '\0' || !std::isfinite(o.laplacian_weight) ||
           o.laplacian_weight < 0)
          error = "--laplacian-weight expects a non-negative number, got '" + v + "'";
      }
    } else if(arg == "--incremental-trials") {
      error = two_way("on", "off", "on", o.incremental_trials);
    } else if(arg == "--threads") {
      std::string v;
      error = value(v);
      if(error.empty() && (!parse_count(v, o.threads) || o.threads < 1))
        error = "--threads expects a positive integer, got '" + v + "'";
    } else if(arg == "--checkpoint" || arg == "--resume") {
      error = value(arg == "--checkpoint" ? o.checkpoint : o.resume);
    } else if(arg == "--checkpoint-every") {
      std::string v;
      error = value(v);
      if(error.empty() && (!parse_count(v, o.checkpoint_every) || o.checkpoint_every < 1))
        error = "--checkpoint-every expects a positive integer, got '" + v + "'";
    } else if(arg == "--uv-atlas-a" || arg == "--uv-atlas-b") {
      std::string& kind = o.uv_atlas[arg == "--uv-atlas-a" ? 0 : 1];
      error = value(kind);
      if(error.empty() && kind != "cylindrical" && kind != "spherical" && kind != "per-face")
        error = "unknown atlas '" + kind + "' for " + arg +
                " (expected cylindrical, spherical or per-face)";
    } else if(arg == "--texture-a" || arg == "--texture-b") {
      std::string& image = o.texture[arg == "--texture-a" ? 0 : 1];
      error = value(image);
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
    } else if(arg == "--fix-anchors") {
      o.fix_anchors = true;
    } else if(arg == "--energy-flips") {
      error = value(o.energy_flips);
      if(error.empty() && o.energy_flips != "after-convergence" && o.energy_flips != "always" &&
         o.energy_flips != "never")
        error = "unknown --energy-flips '" + o.energy_flips +
                "' (expected after-convergence, always or never)";
    } else if(arg == "--quiet") {
      o.quiet = true;
    } else if(arg == "--verbose") {
      o.verbose = true;
    } else {
      error = "unknown argument '" + arg + "'";
    }
    if(!error.empty())
      return error;
  }
  if(o.help)
    return std::string();
  if(o.quiet && o.verbose)
    return "--quiet and --verbose are exclusive";
  if(o.mode == Options::NONE)
    return "no input: give --mesh-a/--mesh-b/--map-ab/--map-ba, --data-dir or --demo";
  const bool landmarks = !o.landmarks_a.empty() || !o.landmarks_b.empty();
  if(!o.cones.empty() && !landmarks)
    return "--cones needs --landmarks-a and --landmarks-b";
  if(landmarks && (!o.map_ab.empty() || !o.map_ba.empty()))
    return "--landmarks-a/--landmarks-b and --map-ab/--map-ba are exclusive";
  if(files_given && landmarks) {
    const std::pair<const char*, const std::string*> required[] = {
        {"--mesh-a", &o.mesh_a},
        {"--mesh-b", &o.mesh_b},
        {"--landmarks-a", &o.landmarks_a},
        {"--landmarks-b", &o.landmarks_b}};
    for(const auto& r : required)
      if(r.second->empty())
        return std::string("missing ") + r.first +
               " (landmark inputs need --mesh-a, --mesh-b, --landmarks-a and --landmarks-b)";
  } else if(files_given) {
    const std::pair<const char*, const std::string*> required[] = {{"--mesh-a", &o.mesh_a},
                                                                   {"--mesh-b", &o.mesh_b},
                                                                   {"--map-ab", &o.map_ab},
                                                                   {"--map-ba", &o.map_ba}};
    for(const auto& r : required)
      if(r.second->empty())
        return std::string("missing ") + r.first +
               " (explicit inputs need --mesh-a, --mesh-b, "
               "--map-ab and --map-ba)";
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

} // namespace cit_map_options

#endif // CIT_MAP_OPTIONS_H
