// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map: the types, exit codes and number formats that the stages of the program share. With
// the headers that include it (inputs.h, landmarks.h, run.h, outputs.h, report.h, demo.h), it
// is compiled in the one translation unit that includes the package (cit_map.cpp).
#ifndef CIT_MAP_TYPES_H
#define CIT_MAP_TYPES_H

#include "json.h"
#include "options.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cit_map {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace fs = std::filesystem;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Face_location;
typedef Mesh::Property_map<Mesh::Vertex_index, Face_location> Image_map;
typedef Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> UV_map;
typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Point_map;
typedef std::chrono::steady_clock Clock;

const int EXIT_OK = 0;         // a valid CIT was built
const int EXIT_CIT_FAILED = 1; // the input was read, but no (valid) CIT could be built
const int EXIT_BAD_INPUT = 2;  // bad command line, bad input, or unusable output directory

const char* const program = "cit_map";

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// the shortest text that reads back to `x`
inline std::string shortest(double x) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

inline std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// "BonA" for side 0 (positions on A, texture of B), "AonB" for side 1
inline std::string other_on(int side) { return side == 0 ? "BonA" : "AonB"; }

// The texture of one input mesh: its per-corner texture coordinates, if it has any, and the
// texture image of --texture-a/-b ("" for none, "checker", or an image file).
struct Side_texture
{
  bool has_uv = false;
  UV_map uv;
  std::string image;
};

// How a run ends before its last stage: the exit code, the status of the report and its message.
struct Stop
{
  int exit_code;
  std::string status, message;
};

inline Stop input_error(const std::string& message) {
  return Stop{EXIT_BAD_INPUT, "input_error", message};
}

inline Stop cit_failed(const std::string& message) {
  return Stop{EXIT_CIT_FAILED, "cit_failed", message};
}

// The files of one pair.
struct Pair_inputs
{
  std::string mesh_a, mesh_b, map_ab, map_ba;
  std::string landmarks_a, landmarks_b;   // landmark input: map_ab/map_ba are written first
  std::string demo_description;           // --demo only
  double seconds_generate = -1;           // --demo only
  std::vector<std::string> extra_outputs; // files written into the output dir besides report
};

struct Run_result
{
  int exit_code = EXIT_OK;
  std::string status; // the "status" of the report
  Json report;
};

// One run of a pair, handed from stage to stage (run.h): the report so far, the meshes with
// their textures and vertex images. The CIT itself lives next to it, built on `a` and `b`.
struct Pair_run
{
  Pair_run(const Pair_inputs& in,
           const fs::path& out_dir,
           const Options& opt,
           const std::string& label)
    : in(in)
    , opt(opt)
    , out_dir(out_dir)
    , prefix(label.empty() ? std::string() : label + ": ")
    , report_path(out_dir / "report.json")
    , t_start(Clock::now()) {}

  const Pair_inputs& in;
  const Options& opt;
  const fs::path out_dir;
  const std::string prefix; // of the lines printed: "LABEL: " or nothing
  const fs::path report_path;
  const Clock::time_point t_start;
  Json report = Json::object();

  Mesh a, b;
  std::array<Side_texture, 2> tex;
  std::string map_ab, map_ba; // the vertex-image files read (landmarks: those computed)
  std::vector<std::pair<int, int>> landmark_pairs; // drawn by --render
  Image_map a_to_b, b_to_a;
  CIT::IO::Vertex_image_read_result read_ab, read_ba;

  Json& timing() { return report["timing_s"]; }
  Json& input() { return report["input"]; }
};

} // namespace cit_map

#endif // CIT_MAP_TYPES_H
