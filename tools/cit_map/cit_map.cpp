// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map: builds a compatible intrinsic triangulation (CIT) of two closed triangle meshes of
// equal genus from the images of their vertices on each other, validates it, writes the overlay
// (common refinement) with the images of the input edges and a JSON report. Run
// `cit_map --help` for the options, the output files and the exit codes.
//
// Built with CIT_HAVE_STB (stb found by CMake), it can also write checkerboard textures and PNG
// pictures of the map (render_png.h, which must be the first inclusion of the stb headers;
// map_pictures.h) and of the optimization (energy_plot.h).

#ifdef CIT_HAVE_STB
#include "energy_plot.h"
#include "map_pictures.h"
#include "render_png.h"
#endif
#include "options.h"
#include "map_distortion.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/demo_pair_of_genus.h>
#include <CGAL/Compatible_intrinsic_triangulations/demo_pairs.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/initialize_from_landmarks.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>
#include <CGAL/Compatible_intrinsic_triangulations/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <list>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef _WIN32
#include <io.h>
#else
#include <unistd.h>
#endif

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace fs = std::filesystem;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Face_location;
typedef Mesh::Property_map<Mesh::Vertex_index, Face_location> Image_map;
typedef Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> UV_map;
typedef std::chrono::steady_clock Clock;

namespace {

// ------------------------------------------------------------------------------------ exit codes

const int EXIT_OK = 0;         // a valid CIT was built
const int EXIT_CIT_FAILED = 1; // the input was read, but no (valid) CIT could be built
const int EXIT_BAD_INPUT = 2;  // bad command line, bad input, or unusable output directory

const char* const program = "cit_map";

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ------------------------------------------------------------------------------------ signals

// The signals that ask a run to stop: Ctrl-C (SIGINT), SIGTERM (sent by `timeout`, `kill` and
// batch schedulers such as Slurm at a time limit) and SIGHUP (a closed terminal or ssh session).
// The first one sets `interrupted` to its number: the optimizer stops after its current step
// and every output is still written. The handler restores the default actions, so that a
// second signal ends the program at once.
#ifdef SIGHUP
const int stop_signals[] = {SIGINT, SIGTERM, SIGHUP};
#else
const int stop_signals[] = {SIGINT, SIGTERM};
#endif

volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_stop_signal(int signal_number) {
  interrupted = signal_number;
  for(int s : stop_signals)
    std::signal(s, SIG_DFL);
}

const char* signal_name(int signal_number) {
  switch(signal_number) {
  case SIGINT:
    return "SIGINT";
  case SIGTERM:
    return "SIGTERM";
#ifdef SIGHUP
  case SIGHUP:
    return "SIGHUP";
#endif
  }
  return "a signal";
}

bool stderr_is_terminal() {
#ifdef _WIN32
  return _isatty(_fileno(stderr)) != 0;
#else
  return isatty(fileno(stderr)) != 0;
#endif
}

// ------------------------------------------------------------------------------------ JSON

// A small JSON value: objects keep the insertion order of their members, so that the report
// reads top-down; non-finite numbers are written as null.
class Json
{
public:
  Json() = default;
  Json(bool b)
    : m_kind(BOOLEAN)
    , m_bool(b) {}
  Json(double d)
    : m_kind(REAL)
    , m_real(d) {}
  template <class I,
            class = std::enable_if_t<std::is_integral<I>::value && !std::is_same<I, bool>::value>>
  Json(I i)
    : m_kind(INTEGER)
    , m_integer(static_cast<long long>(i)) {}
  Json(const char* s)
    : m_kind(STRING)
    , m_string(s) {}
  Json(std::string s)
    : m_kind(STRING)
    , m_string(std::move(s)) {}

  static Json object() {
    Json j;
    j.m_kind = OBJECT;
    return j;
  }
  static Json array() {
    Json j;
    j.m_kind = ARRAY;
    return j;
  }

  // the member `key` of an object (created as null if absent)
  Json& operator[](const std::string& key) {
    if(m_kind == NUL)
      m_kind = OBJECT;
    for(auto& kv : m_members)
      if(kv.first == key)
        return kv.second;
    m_members.emplace_back(key, Json());
    return m_members.back().second;
  }
  void push_back(Json v) {
    m_kind = ARRAY;
    m_items.push_back(std::move(v));
  }

  std::string dump() const {
    std::string out;
    write(out, 0);
    out += '\n';
    return out;
  }

private:
  enum Kind { NUL, BOOLEAN, INTEGER, REAL, STRING, ARRAY, OBJECT };

  static void write_string(std::string& out, const std::string& s) {
    out += '"';
    for(const char ch : s) {
      const unsigned char c = static_cast<unsigned char>(ch);
      switch(ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if(c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", unsigned(c));
          out += buffer;
        } else {
          out += ch;
        }
      }
    }
    out += '"';
  }

  bool is_scalar() const { return m_kind != ARRAY && m_kind != OBJECT; }

  void write(std::string& out, int level) const {
    const std::string indent(2 * (level + 1), ' ');
    const std::string close(2 * level, ' ');
    switch(m_kind) {
    case NUL:
      out += "null";
      break;
    case BOOLEAN:
      out += m_bool ? "true" : "false";
      break;
    case INTEGER:
      out += std::to_string(m_integer);
      break;
    case REAL: {
      if(!std::isfinite(m_real)) {
        out += "null";
        break;
      }
      char buffer[64];
      const auto r = std::to_chars(buffer, buffer + sizeof(buffer), m_real);
      out.append(buffer, r.ptr);
      break;
    }
    case STRING:
      write_string(out, m_string);
      break;
    case ARRAY: {
      const bool inline_items =
          std::all_of(m_items.begin(), m_items.end(), [](const Json& j) { return j.is_scalar(); });
      out += '[';
      for(std::size_t i = 0; i < m_items.size(); ++i) {
        out += i == 0 ? "" : ",";
        if(inline_items)
          out += i == 0 ? "" : " ";
        else
          out += "\n" + indent;
        m_items[i].write(out, level + 1);
      }
      if(!inline_items && !m_items.empty())
        out += "\n" + close;
      out += ']';
      break;
    }
    case OBJECT:
      out += '{';
      for(auto it = m_members.begin(); it != m_members.end(); ++it) {
        out += it == m_members.begin() ? "\n" : ",\n";
        out += indent;
        write_string(out, it->first);
        out += ": ";
        it->second.write(out, level + 1);
      }
      if(!m_members.empty())
        out += "\n" + close;
      out += '}';
      break;
    }
  }

  Kind m_kind = NUL;
  bool m_bool = false;
  long long m_integer = 0;
  double m_real = 0;
  std::string m_string;
  std::vector<Json> m_items;
  std::list<std::pair<std::string, Json>> m_members; // stable references for operator[]
};

// ------------------------------------------------------------------------------------ statistics

// Every field of CIT::Initialization_statistics, with the stage it belongs to. The report and
// --verbose list exactly these; the static_assert below fires when a field is added to
// internal::Cit_statistics, so that this table is kept complete.
typedef CIT::Initialization_statistics Stats;

struct Counter_field
{
  const char* stage;
  const char* name;
  long Stats::*member;
};

const Counter_field counter_fields[] = {
    {"insert", "insertions", &Stats::insertions},
    {"delaunay", "delaunay_flips", &Stats::delaunay_flips},
    {"merge_nearby", "nearby_merges", &Stats::nearby_merges},
    {"flip_to_compatible", "simple_flips", &Stats::simple_flips},
    {"flip_to_compatible", "simple_co_flips", &Stats::simple_co_flips},
    {"flip_to_compatible", "flip_compatible", &Stats::flip_compatible},
    {"flip_to_compatible", "flat_polygon_flips", &Stats::flat_polygon_flips},
    {"flip_to_compatible", "double_flips", &Stats::double_flips},
    {"flip_to_compatible", "ftc_rounds", &Stats::ftc_rounds},
    {"explore", "exploration_flips", &Stats::exploration_flips},
    {"convexify", "relocations", &Stats::relocations},
    {"split", "splits", &Stats::splits},
    {"min_angle", "min_angle_flips", &Stats::min_angle_flips},
    {"min_angle", "energy_flips", &Stats::energy_flips},
    {"orientation", "orientation_switches", &Stats::orientation_switches},
    {"patch_repair", "repair_rounds", &Stats::repair_rounds},
    {"patch_repair", "repaired_patches", &Stats::repaired_patches},
    {"patch_repair", "repaired_images", &Stats::repaired_images},
};

struct Time_field
{
  const char* stage;
  const char* name;
  double Stats::*member;
};

const Time_field time_fields[] = {
    {"insert", "seconds_insert", &Stats::seconds_insert},
    {"delaunay", "seconds_delaunay", &Stats::seconds_delaunay},
    {"merge_nearby", "seconds_merge_nearby", &Stats::seconds_merge_nearby},
    {"flip_to_compatible", "seconds_ftc", &Stats::seconds_ftc},
    {"explore", "seconds_explore", &Stats::seconds_explore},
    {"merge_patterns", "seconds_merge_patterns", &Stats::seconds_merge_patterns},
    {"convexify", "seconds_convexify", &Stats::seconds_convexify},
    {"split", "seconds_split", &Stats::seconds_split},
    {"min_angle", "seconds_min_angle", &Stats::seconds_min_angle},
    {"total", "seconds_total", &Stats::seconds_total},
};

const int number_of_counter_fields = int(sizeof(counter_fields) / sizeof(counter_fields[0]));
const int number_of_time_fields = int(sizeof(time_fields) / sizeof(time_fields[0]));

static_assert(sizeof(Stats) ==
                  sizeof(long) * 18 + sizeof(std::array<long, 5>) + sizeof(double) * 10,
              "internal::Cit_statistics changed: update counter_fields / time_fields and the "
              "merge_patterns handling in cit_map.cpp so that the report lists every field");

const char* const stage_order[] = {
    "insert",    "delaunay", "merge_nearby", "flip_to_compatible", "explore",      "merge_patterns",
    "convexify", "split",    "min_angle",    "orientation",        "patch_repair", "total"};

Json stats_to_json(const Stats& st) {
  Json j = Json::object();
  for(const Counter_field& f : counter_fields)
    j[f.name] = st.*(f.member);
  Json patterns = Json::array();
  for(long p : st.merge_patterns)
    patterns.push_back(p);
  j["merge_patterns"] = patterns;
  for(const Time_field& f : time_fields)
    j[f.name] = st.*(f.member);
  return j;
}

void print_stages(std::ostream& os, const Stats& st) {
  os << "stages (seconds, counters):\n";
  for(const char* stage : stage_order) {
    const std::string s = stage;
    std::ostringstream counters;
    for(int i = 0; i < number_of_counter_fields; ++i)
      if(s == counter_fields[i].stage)
        counters << (counters.tellp() > 0 ? ", " : "") << counter_fields[i].name << ' '
                 << st.*(counter_fields[i].member);
    if(s == "merge_patterns") {
      counters << "merge_patterns";
      for(long p : st.merge_patterns)
        counters << ' ' << p;
    }
    std::string time = "-";
    for(int i = 0; i < number_of_time_fields; ++i)
      if(s == time_fields[i].stage) {
        std::ostringstream t;
        t << std::fixed << std::setprecision(4) << st.*(time_fields[i].member) << " s";
        time = t.str();
      }
    os << "  " << std::left << std::setw(20) << stage << std::right << std::setw(10) << time
       << (counters.tellp() > 0 ? "  " + counters.str() : std::string()) << '\n';
  }
}

// ------------------------------------------------------------------------------------ options

using cit_map_options::Options;
using cit_map_options::parse_arguments;
using cit_map_options::print_help;

// ------------------------------------------------------------------------------------ paths

// whether `a` and `b` name the same file (or would, once created)
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if(!ec)
      return eq;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca.lexically_normal() == cb.lexically_normal();
}

// Checks that `outputs` can be written into `dir` without touching an input, and creates `dir`.
// Returns an error message or an empty string.
std::string prepare_output_dir(const fs::path& dir,
                               const std::vector<std::string>& outputs,
                               const std::vector<std::string>& inputs) {
  for(const std::string& in : inputs)
    if(same_file(dir, in))
      return "output directory '" + dir.string() + "' is the input file '" + in +
             "' (choose another --out)";
  std::error_code ec;
  if(fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return "output directory '" + dir.string() + "' exists and is not a directory";
  for(const std::string& name : outputs)
    for(const std::string& in : inputs)
      if(same_file(dir / name, in))
        return "writing '" + (dir / name).string() + "' would overwrite the input file '" + in +
               "' (choose another --out)";
  fs::create_directories(dir, ec);
  if(ec)
    return "cannot create output directory '" + dir.string() + "': " + ec.message();
  return std::string();
}

bool write_text_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.flush();
  return bool(out);
}

// ------------------------------------------------------------------------------------ one run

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

// Disjoint sets of 0..n-1 (union-find with path halving): how many sets the joins leave
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n)
    : m_parent(n) {
    for(std::size_t i = 0; i < n; ++i)
      m_parent[i] = i;
  }
  std::size_t root(std::size_t x) {
    while(m_parent[x] != x)
      x = m_parent[x] = m_parent[m_parent[x]];
    return x;
  }
  void join(std::size_t x, std::size_t y) { m_parent[root(x)] = root(y); }
  bool is_root(std::size_t x) { return root(x) == x; }

private:
  std::vector<std::size_t> m_parent;
};

// Why a manifold polygon soup with an edge traversed twice in one direction (`twice`) is no
// oriented surface: if every edge has two faces and the Euler characteristic V - E + F of the
// used vertices is odd, it is no closed orientable surface at all (a closed orientable surface
// has 2 - 2g); if the faces cannot be reoriented consistently (a search across the edges finds a
// face that must be flipped both ways) it is not orientable (a Klein bottle or a projective
// plane with handles); otherwise the faces are only inconsistently oriented.
std::string orientation_problem(std::size_t point_count,
                                const std::vector<std::vector<std::size_t>>& polygons,
                                const std::map<std::pair<std::size_t, std::size_t>, int>& edges,
                                const std::pair<std::size_t, std::size_t>& twice) {
  const std::string inconsistent = "inconsistent orientation: two faces traverse the edge from "
                                   "vertex " +
                                   std::to_string(twice.first) + " to vertex " +
                                   std::to_string(twice.second) + " in the same direction";
  bool closed = true;
  for(const auto& e : edges)
    closed = closed && e.second == 2;
  std::vector<char> used(point_count, 0);
  for(const std::vector<std::size_t>& f : polygons)
    for(std::size_t v : f)
      used[v] = 1;
  const long long chi = (long long)std::count(used.begin(), used.end(), 1) -
                        (long long)edges.size() + (long long)polygons.size();
  if(closed && chi % 2 != 0)
    return "Euler characteristic V - E + F = " + std::to_string(chi) +
           " is odd: not a closed orientable surface (those of genus g have 2 - 2g) but a "
           "non-orientable one, such as a projective plane";
  // orientability: give each face a sign so that neighbours traverse shared edges oppositely
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, bool>>> sides;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t k = 0; k < polygons[f].size(); ++k) {
      const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % polygons[f].size()];
      sides[{std::min(a, b), std::max(a, b)}].push_back({f, a < b});
    }
  std::vector<int> sign(polygons.size(), 0);
  for(std::size_t start = 0; start < polygons.size(); ++start) {
    if(sign[start] != 0)
      continue;
    sign[start] = 1;
    std::vector<std::size_t> stack(1, start);
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      for(std::size_t k = 0; k < polygons[f].size(); ++k) {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % polygons[f].size()];
        const bool forward = a < b;
        for(const auto& side : sides[{std::min(a, b), std::max(a, b)}]) {
          if(side.first == f)
            continue;
          // the neighbour must traverse the edge the other way once both signs are applied
          const int wanted = side.second == forward ? -sign[f] : sign[f];
          if(sign[side.first] == 0) {
            sign[side.first] = wanted;
            stack.push_back(side.first);
          } else if(sign[side.first] != wanted) {
            return "not orientable: no orientation of the faces is consistent (a surface such "
                   "as a Klein bottle; Euler characteristic V - E + F = " +
                   std::to_string(chi) + ")";
          }
        }
      }
    }
  }
  return inconsistent + " (the faces can be reoriented consistently, e.g. with "
                        "CGAL::Polygon_mesh_processing::orient_polygon_soup())";
}

// Why a file that CGAL::IO::read_polygon_mesh() refuses is not a surface: read as a polygon
// soup, the first non-manifold edge (more than two faces), non-manifold vertex (faces in several
// fans) or edge traversed twice in one direction (inconsistent orientation), by vertex indices
// of the file (0-based); "malformed file" if even the soup cannot be read.
std::string soup_problem(const std::string& file) {
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(file, points, polygons) || polygons.empty())
    return "malformed file";
  std::map<std::pair<std::size_t, std::size_t>, int> directed;   // face sides per direction
  std::map<std::pair<std::size_t, std::size_t>, int> undirected; // faces per edge
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> link(points.size());
  for(const std::vector<std::size_t>& f : polygons)
    for(std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = f[k], b = f[(k + 1) % f.size()], c = f[(k + 2) % f.size()];
      if(a >= points.size() || b >= points.size() || c >= points.size())
        return "a face refers to a missing vertex";
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      link[b].push_back({a, c}); // the corner at b joins its neighbours a and c
    }
  for(const auto& e : undirected)
    if(e.second > 2)
      return "non-manifold edge: " + std::to_string(e.second) +
             " faces share the edge of vertices " + std::to_string(e.first.first) + " and " +
             std::to_string(e.first.second);
  for(const auto& e : directed)
    if(e.second > 1)
      return orientation_problem(points.size(), polygons, undirected, e.first);
  // the fans around each vertex: its corners, joined where they share a neighbour
  for(std::size_t v = 0; v < points.size(); ++v) {
    const auto& corners = link[v];
    if(corners.size() < 2)
      continue;
    Disjoint_sets fans_of(corners.size());
    std::map<std::size_t, std::size_t> corner_of_neighbour;
    for(std::size_t i = 0; i < corners.size(); ++i)
      for(std::size_t u : {corners[i].first, corners[i].second}) {
        const auto it = corner_of_neighbour.find(u);
        if(it == corner_of_neighbour.end())
          corner_of_neighbour[u] = i;
        else
          fans_of.join(i, it->second);
      }
    std::size_t fans = 0;
    for(std::size_t i = 0; i < corners.size(); ++i)
      fans += fans_of.is_root(i) ? 1 : 0;
    if(fans > 1)
      return "non-manifold vertex " + std::to_string(v) + ": " + std::to_string(fans) +
             " fans of faces meet there";
  }
  return "not an oriented 2-manifold surface";
}

// Reads a mesh; returns an error message or an empty string. An OBJ file with texture
// coordinates (vt) is read with them, into the halfedge map "h:cit_uv" (`has_uv`); any other
// file is read with CGAL::IO::read_polygon_mesh.
std::string read_mesh(const std::string& file, Mesh& mesh, bool& has_uv) {
  has_uv = false;
  std::error_code ec;
  if(!fs::exists(file, ec))
    return file + ": cannot open file (no such file)";
  if(fs::is_directory(file, ec))
    return file + ": is a directory, not a mesh file";
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if(ext != ".off" && ext != ".obj" && ext != ".ply")
    return file + ": unsupported mesh format '" + ext + "' (use .off, .obj or .ply)";
  {
    std::ifstream probe(file);
    if(!probe)
      return file + ": cannot open file for reading";
  }
  if(ext == ".obj") {
    UV_map uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:cit_uv").first;
    std::string error;
    if(CIT::IO::read_OBJ_with_texture_coordinates(file, mesh, uv, has_uv, error) && has_uv)
      return std::string();
    has_uv = false;
    mesh.clear(); // also removes "h:cit_uv"; read again below as any other file
  }
  if(!CGAL::IO::read_polygon_mesh(file, mesh))
    return file + ": cannot read a polygon mesh (" + soup_problem(file) + ")";
  return std::string();
}

Json mesh_to_json(const std::string& file, const Mesh& m) {
  const long long V = num_vertices(m), E = num_edges(m), F = num_faces(m);
  Json j = Json::object();
  j["file"] = file;
  j["vertices"] = V;
  j["edges"] = E;
  j["faces"] = F;
  const long long twice_genus = 2 - V + E - F;
  if(twice_genus % 2 == 0)
    j["genus"] = twice_genus / 2;
  else
    j["genus"] = double(twice_genus) / 2;
  return j;
}

std::string genus_string(const Mesh& m) {
  const long long twice_genus =
      2 - (long long)num_vertices(m) + (long long)num_edges(m) - (long long)num_faces(m);
  return twice_genus % 2 == 0 ? std::to_string(twice_genus / 2)
                              : std::to_string(double(twice_genus) / 2);
}

// the number of vertices at each position of `m`
std::map<std::array<double, 3>, int> vertices_per_position(const Mesh& m) {
  std::map<std::array<double, 3>, int> count;
  for(Mesh::Vertex_index v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    ++count[{{p.x(), p.y(), p.z()}}];
  }
  return count;
}

// Details for the message of an input mesh that the CIT refuses: the number of connected
// components of a disconnected mesh; for a mesh with boundary, how many boundary edges it has and
// how many of their vertices share their position with another vertex (an unwelded seam).
std::string mesh_problem_details(const Mesh& m, CIT::Error_code ec) {
  if(ec == CIT::ERROR_DISCONNECTED_MESH) {
    Disjoint_sets component_of(m.number_of_vertices() + m.number_of_removed_vertices());
    for(Mesh::Edge_index e : m.edges())
      component_of.join(std::size_t(m.vertex(e, 0)), std::size_t(m.vertex(e, 1)));
    std::size_t components = 0;
    for(Mesh::Vertex_index v : m.vertices())
      components += component_of.is_root(std::size_t(v)) ? 1 : 0;
    // a non-manifold vertex in the file is split by the reader into duplicates, one per
    // component that meets there
    const std::map<std::array<double, 3>, int> count = vertices_per_position(m);
    std::size_t shared = 0;
    for(const auto& pc : count)
      shared += pc.second > 1 ? 1 : 0;
    std::string details = " (" + std::to_string(components) + " connected components";
    if(shared > 0)
      details += "; " + std::to_string(shared) +
                 " positions hold several vertices: non-manifold vertices of the file, split "
                 "by the reader?";
    return details + ")";
  }
  if(ec == CIT::ERROR_NOT_CLOSED) {
    std::size_t border_edges = 0;
    std::vector<Mesh::Vertex_index> border_vertices;
    for(Mesh::Halfedge_index h : m.halfedges())
      if(m.is_border(h)) {
        ++border_edges;
        border_vertices.push_back(m.target(h));
      }
    const std::map<std::array<double, 3>, int> count = vertices_per_position(m);
    std::size_t shared = 0;
    for(Mesh::Vertex_index v : border_vertices) {
      const K::Point_3& p = m.point(v);
      shared += count.at({{p.x(), p.y(), p.z()}}) > 1 ? 1 : 0;
    }
    std::string details = " (" + std::to_string(border_edges) + " boundary edges";
    if(shared > 0)
      details += "; " + std::to_string(shared) +
                 " of their vertices share their position with another vertex: an unwelded "
                 "seam? Merge the duplicate vertices, e.g. with "
                 "CGAL::Polygon_mesh_processing::stitch_borders()";
    return details + ")";
  }
  return std::string();
}

Json images_to_json(const std::string& file, const CIT::IO::Vertex_image_read_result& r) {
  Json j = Json::object();
  j["file"] = file;
  j["vertex_points"] = r.number_of_vertex_points;
  j["edge_points"] = r.number_of_edge_points;
  j["face_points"] = r.number_of_face_points;
  j["snapped_points"] = r.number_of_snapped_points;
  return j;
}

// the shortest text that reads back to `x`
std::string shortest(double x) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// ------------------------------------------------------------------------------------ overlay

typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Point_map;

// "BonA" for side 0 (positions on A, texture of B), "AonB" for side 1
std::string other_on(int side) { return side == 0 ? "BonA" : "AonB"; }

// The texture of one input mesh: its per-corner texture coordinates, if it has any, and the
// texture image of --texture-a/-b ("" for none, "checker", or an image file).
struct Side_texture
{
  bool has_uv = false;
  UV_map uv;
  std::string image;
};

// Writes the texture atlas `kind` (cylindrical, spherical or per-face) of `mesh` into the
// halfedge map "h:cit_uv"; returns false if the geometry does not allow it.
bool make_uv_atlas(Mesh& mesh, const std::string& kind, UV_map& uv) {
  uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:cit_uv").first;
  if(kind == "cylindrical")
    return bool(CIT::compute_cylindrical_uv_atlas(mesh, uv));
  if(kind == "spherical")
    return bool(CIT::compute_spherical_uv_atlas(mesh, uv));
  return CIT::compute_per_face_uv_atlas(mesh, uv);
}

// how an MTL file in `dir` refers to the texture image `image` ("checker": DIR/checker.png)
std::string image_reference(const std::string& image, const fs::path& dir) {
  if(image == "checker")
    return "checker.png";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(image, ec), ec);
  const fs::path from = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  const fs::path relative = fs::relative(file, from, ec);
  return (ec || relative.empty() ? file : relative).generic_string();
}

// area of the planar polygon `f` of `m` at the positions `points`
double polygon_area(const Mesh& m, Mesh::Face_index f, Point_map points) {
  const Mesh::Halfedge_index h0 = halfedge(f, m);
  const K::Point_3& p0 = get(points, target(h0, m));
  K::Vector_3 sum(0, 0, 0);
  for(Mesh::Halfedge_index h = next(h0, m); next(h, m) != h0; h = next(h, m))
    sum = sum + CGAL::cross_product(get(points, target(h, m)) - p0,
                                    get(points, target(next(h, m), m)) - p0);
  return 0.5 * std::sqrt(sum.squared_length());
}

// Writes the images on the other mesh of the input edges of `side` (edge e = e-th of
// edges(mesh)) to the ASCII PLY file `file`: one vertex per distinct point, each polyline as
// consecutive edges.
bool write_edge_images(
    const Cit& cit, int side, const Mesh& mesh, const std::string& file, std::string& error) {
  const Cit::Signpost& other = cit.triangulation(1 - side);
  std::map<std::array<double, 3>, int> index;
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<int, int>> segments;
  std::vector<Face_location> image;
  for(int e = 0; e < int(num_edges(mesh)); ++e) {
    image.clear();
    if(cit.edge_image(side, e, std::back_inserter(image)) != CIT::OK) {
      error = file + ": no image of edge " + std::to_string(e) + ": " + cit.overlay_message();
      return false;
    }
    int previous = -1;
    for(const Face_location& loc : image) {
      const std::array<double, 3> p = other.position(other.to_surface_point(loc));
      const auto inserted = index.emplace(p, int(points.size()));
      if(inserted.second)
        points.push_back(p);
      const int i = inserted.first->second;
      if(previous >= 0 && previous != i)
        segments.emplace_back(previous, i);
      previous = i;
    }
  }
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  os << "ply\nformat ascii 1.0\ncomment images of the input edges of " << (side == 0 ? "A" : "B")
     << " on " << (side == 0 ? "B" : "A") << " (cit_map)\nelement vertex " << points.size()
     << "\nproperty double x\nproperty double y\nproperty double z\nelement edge "
     << segments.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for(const std::array<double, 3>& p : points)
    os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const std::pair<int, int>& s : segments)
    os << s.first << ' ' << s.second << '\n';
  if(!write_text_file(file, os.str())) {
    error = file + ": cannot write file";
    return false;
  }
  return true;
}

#ifdef CIT_HAVE_STB
// the checkerboard of DIR/checker.png and of the pictures
cit_render::Texture checker_texture() {
  cit_render::Texture t;
  t.kind = cit_render::Texture::CHECKERBOARD;
  t.squares_per_unit = 16;
  return t;
}

// The map pictures of --render (map_pictures.h) from the overlay at its positions on A and B:
// the texture of a side where it has texture coordinates (the image of --texture-a/-b, else a
// checkerboard), a solid checkerboard otherwise; `marks` pairs of input vertices of A and B
// (landmarks or anchors) drawn on both.
bool render_map_pictures(const fs::path& dir,
                         const Mesh& overlay,
                         const std::array<std::vector<cit_render::Vec3>, 2>& positions,
                         const std::vector<std::vector<int>>& polygons,
                         const std::array<UV_map, 2>& uv,
                         const std::array<Side_texture, 2>& tex,
                         const Mesh& a,
                         const Mesh& b,
                         const std::vector<std::pair<int, int>>& marks,
                         double energy,
                         std::vector<std::pair<std::string, double>>& times,
                         std::string& error) {
  cit_render::Map_picture_input in;
  in.positions = positions;
  in.polygons = polygons; // the faces of `overlay` in its order
  for(int s = 0; s < 2; ++s)
    if(tex[s].has_uv) {
      if(tex[s].image.empty() || tex[s].image == "checker") {
        in.textures[s] = checker_texture();
      } else {
        in.textures[s].kind = cit_render::Texture::IMAGE;
        in.textures[s].image_file = tex[s].image;
      }
    }
  for(int s = 0; s < 2; ++s) {
    if(!tex[s].has_uv)
      continue;
    // uv[1 - s]: the texture coordinates of s carried to the other side, per polygon corner
    for(Mesh::Face_index f : faces(overlay)) {
      in.uvs[s].emplace_back();
      for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, overlay), overlay))
        in.uvs[s].back().push_back({{get(uv[1 - s], h).x(), get(uv[1 - s], h).y()}});
    }
  }
  for(const std::pair<int, int>& m : marks) {
    const K::Point_3 p = a.point(Mesh::Vertex_index(m.first)),
                     q = b.point(Mesh::Vertex_index(m.second));
    in.marks.emplace_back(cit_render::Vec3{{p.x(), p.y(), p.z()}},
                          cit_render::Vec3{{q.x(), q.y(), q.z()}});
  }
  in.energy = energy;
  cit_render::Map_picture_times t;
  const bool ok = cit_render::write_map_pictures(dir.string(), in, 600, error, &t);
  times = t.seconds;
  return ok;
}
#endif

// what write_overlay() did
struct Overlay_summary
{
  bool overlay_failed = false; // extract_overlay_mesh() failed (else: `error` is an I/O error)
  std::string error;           // empty on success
  std::size_t polygons = 0, vertices = 0;
  std::array<double, 2> area{{0., 0.}};
  double seconds_render = -1;                               // --render only
  std::vector<std::pair<std::string, double>> render_times; // --render: seconds per picture
};

// Extracts the overlay of a valid CIT and writes its files into `dir` (see --help): the OBJ pair
// (same vertices and polygons, positions on A and on B, texture coordinates of the other side),
// their materials, the edge images, the overlay coloured by the distortion and, with `render`,
// the pictures of the map.
Overlay_summary write_overlay(const Cit& cit,
                              const Mesh& a,
                              const Mesh& b,
                              const std::array<Side_texture, 2>& tex,
                              const fs::path& dir,
                              bool render,
                              const std::vector<std::pair<int, int>>& marks) {
  Overlay_summary r;
  Mesh overlay;
  auto on_a = overlay.add_property_map<Mesh::Vertex_index, Face_location>("v:on_a").first;
  auto on_b = overlay.add_property_map<Mesh::Vertex_index, Face_location>("v:on_b").first;
  auto corner_a = overlay.add_property_map<Mesh::Halfedge_index, Face_location>("h:on_a").first;
  auto corner_b = overlay.add_property_map<Mesh::Halfedge_index, Face_location>("h:on_b").first;
  const CIT::Error_code ec =
      CIT::extract_overlay_mesh(cit, overlay, on_a, on_b, corner_a, corner_b);
  if(ec != CIT::OK) {
    r.overlay_failed = true;
    r.error = std::string(CIT::get_error_message(ec)) + ": " + cit.overlay_message();
    return r;
  }
  r.polygons = num_faces(overlay);
  r.vertices = num_vertices(overlay);

  // positions on A (the point map, in A's input coordinates) and on B
  const Cit::Signpost& tb = cit.triangulation(1);
  Point_map point_b =
      overlay.add_property_map<Mesh::Vertex_index, K::Point_3>("v:on_b_point").first;
  for(Mesh::Vertex_index v : vertices(overlay)) {
    const std::array<double, 3> p = tb.position(tb.to_surface_point(get(on_b, v)));
    put(point_b, v, K::Point_3(p[0], p[1], p[2]));
  }
  const std::array<Point_map, 2> points{{overlay.points(), point_b}};
  for(Mesh::Face_index f : faces(overlay))
    for(int s = 0; s < 2; ++s)
      r.area[s] += polygon_area(overlay, f, points[s]);

  // uv[s]: the texture coordinates of the other side, per corner (seams stay seams)
  std::array<UV_map, 2> uv;
  for(int s = 0; s < 2; ++s) {
    const int o = 1 - s;
    if(!tex[o].has_uv)
      continue;
    uv[s] = overlay.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv_" + other_on(s)).first;
    for(Mesh::Halfedge_index h : halfedges(overlay))
      if(!is_border(h, overlay))
        put(uv[s], h,
            o == 0 ? CIT::interpolate_corner(get(corner_a, h), a, tex[0].uv)
                   : CIT::interpolate_corner(get(corner_b, h), b, tex[1].uv));
  }

  std::string error;
  auto fail = [&](const std::string& message) {
    r.error = message;
    return r;
  };
#ifdef CIT_HAVE_STB
  if(tex[0].image == "checker" || tex[1].image == "checker")
    if(!cit_render::write_checkerboard_png((dir / "checker.png").string(), 512, checker_texture(),
                                           error))
      return fail((dir / "checker.png").string() + ": " + error);
#endif
  for(int s = 0; s < 2; ++s) {
    const int o = 1 - s;
    const std::string name = "overlay_" + other_on(s);
    const std::string obj = (dir / (name + ".obj")).string();
    if(!tex[o].has_uv) {
      if(!CIT::IO::write_OBJ_polygons(obj, overlay, points[s], error))
        return fail(error);
      continue;
    }
    const std::string material = std::string("texture_of_") + (o == 0 ? "A" : "B");
    std::string mtl;
    if(!tex[o].image.empty()) {
      mtl = name + ".mtl";
      if(!CIT::IO::write_MTL((dir / mtl).string(), material, image_reference(tex[o].image, dir),
                             error))
        return fail(error);
    }
    if(!CIT::IO::write_OBJ_with_texture_coordinates(obj, overlay, points[s], uv[s], mtl, material,
                                                    error))
      return fail(error);
  }
  // the overlay coloured by the distortion (map_distortion.h)
  std::array<std::vector<cit_render::Vec3>, 2> positions;
  std::vector<std::vector<int>> polygons;
  for(int s = 0; s < 2; ++s)
    for(Mesh::Vertex_index v : vertices(overlay)) {
      const K::Point_3& p = get(points[s], v);
      positions[s].push_back({{p.x(), p.y(), p.z()}});
    }
  for(Mesh::Face_index f : faces(overlay)) {
    polygons.emplace_back();
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, overlay), overlay))
      polygons.back().push_back(int(v));
  }
  {
    std::vector<double> density, share;
    cit_render::map_densities(positions, polygons, density, share);
    const cit_render::Log_scale scale = cit_render::distortion_scale(density, share);
    for(int s = 0; s < 2; ++s) {
      const std::string ply =
          (dir / (std::string("distortion_on_") + (s == 0 ? "A" : "B") + ".ply")).string();
      if(!cit_render::write_distortion_ply(ply, positions[s], polygons, density, scale, error))
        return fail(error);
    }
  }
  for(int s = 0; s < 2; ++s) {
    const std::string ply =
        (dir / (std::string("edges_") + (s == 0 ? "AonB" : "BonA") + ".ply")).string();
    if(!write_edge_images(cit, s, s == 0 ? a : b, ply, error))
      return fail(error);
  }
#ifdef CIT_HAVE_STB
  if(render) {
    const auto t = Clock::now();
    if(!render_map_pictures(dir, overlay, positions, polygons, uv, tex, a, b, marks, cit.energy(),
                            r.render_times, error))
      return fail(error);
    r.seconds_render = seconds_since(t);
  }
#else
  CGAL_USE(render);
  CGAL_USE(marks);
#endif
  return r;
}

// Builds the CIT of one pair of inputs and writes `out_dir`/report.json.
Run_result run_pair(const Pair_inputs& in,
                    const fs::path& out_dir,
                    const Options& opt,
                    const std::string& label) {
  const auto t_start = Clock::now();
  Run_result result;
  Json& report = result.report;
  report = Json::object();
  report["status"] = "ok";
  report["message"] = "";
  Json& input = report["input"];
  input = Json::object();
  input["a"] = Json();
  input["b"] = Json();
  input["map_ab"] = Json();
  input["map_ba"] = Json();
  input["demo"] = in.demo_description.empty() ? Json() : Json(in.demo_description);
  Json& options = report["options"];
  // landmark input: the cone landmarks map exactly onto each other and are kept as anchors
  const bool fix_anchors = opt.fix_anchors || !in.landmarks_a.empty();
  options["fix_anchors"] = fix_anchors;
  options["energy_flips"] = opt.energy_flips;
  options["steps"] = opt.steps;
  options["uv_atlas_a"] = opt.uv_atlas[0].empty() ? Json() : Json(opt.uv_atlas[0]);
  options["uv_atlas_b"] = opt.uv_atlas[1].empty() ? Json() : Json(opt.uv_atlas[1]);
  options["texture_a"] = opt.texture[0].empty() ? Json() : Json(opt.texture[0]);
  options["texture_b"] = opt.texture[1].empty() ? Json() : Json(opt.texture[1]);
  options["render"] = opt.render;
  report["initialization"] = Json();
  report["landmark_error"] = Json();
  report["cit"] = Json();
  report["energy"]["initial"] = Json();
  report["energy"]["final"] = Json();
  report["optimization"] = Json();
  report["overlay"] = Json();
  Json& timing = report["timing_s"];
  timing = Json::object();
  if(in.seconds_generate >= 0)
    timing["generate"] = in.seconds_generate;
  timing["read"] = Json();
  timing["build"] = Json();
  timing["validate"] = Json();
  timing["optimize"] = Json();
  timing["overlay"] = Json();
  if(opt.render)
    timing["render"] = Json();
  timing["total"] = Json();
  report["stages"] = Json();

  const std::string prefix = label.empty() ? std::string() : label + ": ";
  const fs::path report_path = out_dir / "report.json";

  // report, summary and exit code of a run that stops here
  auto finish = [&](int exit_code, const std::string& status, const std::string& message) {
    result.exit_code = exit_code;
    result.status = status;
    report["status"] = status;
    report["message"] = message;
    timing["total"] = seconds_since(t_start) + std::max(0., in.seconds_generate);
    if(!write_text_file(report_path, report.dump())) {
      std::cerr << program << ": error: cannot write " << report_path.string() << '\n';
      result.exit_code = EXIT_BAD_INPUT;
    }
    if(exit_code == EXIT_BAD_INPUT)
      std::cerr << program << ": error: " << prefix << message << '\n';
    else if(exit_code == EXIT_CIT_FAILED && opt.quiet)
      std::cerr << program << ": " << prefix << status << ": " << message << '\n';
    return result;
  };

  {
    std::vector<std::string> outputs = in.extra_outputs;
    outputs.push_back("report.json");
    if(opt.steps != 0)
      for(const char* name :
          {"energy.csv", "energy.png", "AtoB_optimized.txt", "BtoA_optimized.txt"})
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
        for(const std::string& name :
            {"map_" + side, "map_" + other_on(1 - s), "distortion_" + side})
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
    std::string error = prepare_output_dir(out_dir, outputs, inputs);
    if(error.empty() && !opt.checkpoint.empty())
      for(const std::string& in : inputs)
        if(in != opt.resume && same_file(opt.checkpoint, in))
          error =
              "the checkpoint '" + opt.checkpoint + "' would overwrite the input file '" + in + "'";
    if(!error.empty()) {
      // nothing may be written: no report
      std::cerr << program << ": error: " << prefix << error << '\n';
      result.exit_code = EXIT_BAD_INPUT;
      result.status = "input_error";
      report["status"] = "input_error";
      report["message"] = error;
      return result;
    }
  }

  // ---- read the meshes and validate them
  auto t = Clock::now();
  Mesh a, b;
  std::array<Side_texture, 2> tex;
  {
    std::string error = read_mesh(in.mesh_a, a, tex[0].has_uv);
    if(error.empty())
      input["a"] = mesh_to_json(in.mesh_a, a);
    if(error.empty())
      error = read_mesh(in.mesh_b, b, tex[1].has_uv);
    if(error.empty())
      input["b"] = mesh_to_json(in.mesh_b, b);
    if(!error.empty()) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error", error);
    }
  }
  // ---- texture coordinates: from the OBJ file, or generated by --uv-atlas-a/-b
  for(int s = 0; s < 2; ++s) {
    Mesh& m = s == 0 ? a : b;
    const std::string letter = s == 0 ? "a" : "b";
    Json& source = input[letter]["texture_coordinates"];
    if(tex[s].has_uv) {
      tex[s].uv = m.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:cit_uv").first;
      source = "file";
    }
    const std::string& kind = opt.uv_atlas[s];
    if(!kind.empty()) {
      if(!make_uv_atlas(m, kind, tex[s].uv)) {
        timing["read"] = seconds_since(t);
        return finish(EXIT_BAD_INPUT, "input_error",
                      "--uv-atlas-" + letter + " " + kind + ": no atlas for " +
                          (s == 0 ? in.mesh_a : in.mesh_b) +
                          " (degenerate or non-finite geometry)");
      }
      tex[s].has_uv = true;
      source = kind;
    }
    tex[s].image = opt.texture[s];
    if(!tex[s].image.empty() && !tex[s].has_uv) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error",
                    "--texture-" + letter + ": " + (s == 0 ? in.mesh_a : in.mesh_b) +
                        " has no texture coordinates (read an OBJ file with vt lines, or give "
                        "--uv-atlas-" +
                        letter + ")");
    }
  }
  Cit cit(a, b);
  for(int side = 0; side < 2; ++side) {
    const CIT::Error_code ec = cit.error_code(side);
    if(ec == CIT::OK)
      continue;
    std::string error = std::string("side ") + (side == 0 ? "A (" : "B (") +
                        (side == 0 ? in.mesh_a : in.mesh_b) + "): " + CIT::get_error_message(ec);
    if(ec == CIT::ERROR_GENUS_MISMATCH)
      error += " (A: genus " + genus_string(a) + ", B: genus " + genus_string(b) + ")";
    error += mesh_problem_details(side == 0 ? a : b, ec);
    timing["read"] = seconds_since(t);
    return finish(EXIT_BAD_INPUT, "input_error", error);
  }

  // ---- landmark input: orbifold Tutte initial images, written to OUT/*_initial.txt
  std::string map_ab = in.map_ab, map_ba = in.map_ba;
  std::vector<std::pair<int, int>> landmark_pairs; // drawn by --render
  if(!in.landmarks_a.empty()) {
    const CIT::IO::Landmark_read_result la = CIT::IO::read_landmarks(in.landmarks_a, a);
    if(!la.ok) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error", la.message);
    }
    const CIT::IO::Landmark_read_result lb = CIT::IO::read_landmarks(in.landmarks_b, b);
    if(!lb.ok) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error", lb.message);
    }
    for(std::size_t i = 0; i < la.indices.size() && i < lb.indices.size(); ++i)
      landmark_pairs.emplace_back(int(la.indices[i]), int(lb.indices[i]));
    if(!opt.quiet)
      std::cout << prefix << "landmarks: " << in.landmarks_a << " (" << la.indices.size() << ", "
                << CIT::IO::landmark_format_name(la.format) << "), " << in.landmarks_b << " ("
                << lb.indices.size() << ", " << CIT::IO::landmark_format_name(lb.format) << ")\n";
    Json lj = Json::object();
    lj["a"]["file"] = in.landmarks_a;
    lj["a"]["format"] = CIT::IO::landmark_format_name(la.format);
    lj["a"]["count"] = la.indices.size();
    lj["b"]["file"] = in.landmarks_b;
    lj["b"]["format"] = CIT::IO::landmark_format_name(lb.format);
    lj["b"]["count"] = lb.indices.size();
    input["landmarks"] = lj;
    CIT::Orbifold_initialization_options oo;
    oo.cones = opt.cones;
    oo.minimize_distortion = opt.low_distortion_initial_map;
    Image_map init_ab = a.add_property_map<Mesh::Vertex_index, Face_location>("v:orb").first;
    Image_map init_ba = b.add_property_map<Mesh::Vertex_index, Face_location>("v:orb").first;
    // the images and a probe CIT: if no CIT can be built from the images, they are computed
    // again with fewer conductivity updates, then (automatic cones) with the next cone subsets
    Cit probe(a, b);
    CIT::Initialization_options probe_options;
    probe_options.fix_anchors = true;
    const CIT::Landmark_initialization_result lr = CIT::initialize_from_landmarks(
        probe, a, b, la.indices, lb.indices, init_ab, init_ba, oo, probe_options);
    const CIT::Orbifold_initialization_result& r = lr.orbifold;
    Json& ij = report["initialization"];
    ij = Json::object();
    ij["status"] = r.ok ? "ok" : "failed";
    ij["message"] = r.message;
    ij["orbifold_type"] = CIT::orbifold_type_name(r.orbifold_type);
    ij["weights"] = oo.weight_type == CGAL::Surface_mesh_parameterization::Mean_value ? "mean_value"
                                                                                      : "cotangent";
    Json cones = Json::array(), cva = Json::array(), cvb = Json::array();
    for(std::size_t c : r.cones) {
      cones.push_back(c);
      cva.push_back(la.indices[c]);
      cvb.push_back(lb.indices[c]);
    }
    ij["cones"] = cones;
    ij["cone_vertices_a"] = cva;
    ij["cone_vertices_b"] = cvb;
    ij["cones_chosen_automatically"] = r.cones_chosen_automatically;
    ij["cone_trials"] = r.cone_trials;
    ij["cone_retries"] = lr.cone_retries;                   // subsets tried after failed CIT builds
    ij["reweighting_fallbacks"] = lr.reweighting_fallbacks; // images with fewer updates
    ij["reweighting_target_area_ratio"] = lr.reweighting_target_area_ratio; // of the images used
    ij["cit_builds"] = lr.cit_builds; // probe builds, until one succeeded
    // low-distortion: no stage built, the Tutte images were used
    ij["distortion_minimization_abandoned"] = lr.distortion_minimization_abandoned;
    ij["total_seconds"] = lr.seconds; // all image computations and probe builds
    ij["flipped_triangles"]["a"] = r.flipped_triangles[0];
    ij["flipped_triangles"]["b"] = r.flipped_triangles[1];
    ij["collapsed_triangles"]["a"] = r.collapsed_triangles[0];
    ij["collapsed_triangles"]["b"] = r.collapsed_triangles[1];
    ij["min_area_ratio"]["a"] = r.min_area_ratio[0];
    ij["min_area_ratio"]["b"] = r.min_area_ratio[1];
    ij["collapsed_before_reweighting"]["a"] = r.collapsed_before_reweighting[0];
    ij["collapsed_before_reweighting"]["b"] = r.collapsed_before_reweighting[1];
    ij["reweighting_iterations"]["a"] = r.reweighting_iterations[0];
    ij["reweighting_iterations"]["b"] = r.reweighting_iterations[1];
    ij["unlocated_points"]["a"] = r.unlocated_points[0];
    ij["unlocated_points"]["b"] = r.unlocated_points[1];
    ij["seconds"] = r.seconds;
    ij["initial_map"] = opt.low_distortion_initial_map ? "low_distortion" : "tutte";
    ij["tutte_energy"]["a"] = r.tutte_energy[0];
    ij["tutte_energy"]["b"] = r.tutte_energy[1];
    ij["embedding_energy"]["a"] = r.embedding_energy[0];
    ij["embedding_energy"]["b"] = r.embedding_energy[1];
    ij["matched_landmarks"] = r.matched_landmarks;
    ij["distortion_iterations"] = r.distortion_iterations;
    ij["distortion_stages"] = r.distortion_stages;
    ij["distortion_stage_kept"] = r.distortion_stage_kept;
    ij["distortion_area_weight"] = r.distortion_area_weight;
    if(!r.ok) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error", "orbifold initialization: " + r.message);
    }
    Json& le = report["landmark_error"];
    le = Json::object();
    le["landmarks"] = r.number_of_error_landmarks;
    le["mean"] = r.landmark_error_mean;
    le["max"] = r.landmark_error_max;
    if(!opt.quiet) {
      std::cout << prefix << "orbifold initialization (" << CIT::orbifold_type_name(r.orbifold_type)
                << "): cones";
      for(std::size_t c : r.cones)
        std::cout << ' ' << c;
      std::cout << (r.cones_chosen_automatically ? " (chosen automatically among " +
                                                       std::to_string(r.cone_trials) + " subsets)"
                                                 : std::string())
                << ", flipped " << r.flipped_triangles[0] << "/" << r.flipped_triangles[1]
                << ", collapsed " << r.collapsed_triangles[0] << "/" << r.collapsed_triangles[1]
                << " (before the conductivity updates " << r.collapsed_before_reweighting[0] << "/"
                << r.collapsed_before_reweighting[1] << ", updates " << r.reweighting_iterations[0]
                << "/" << r.reweighting_iterations[1] << "), landmark error mean "
                << fixed(r.landmark_error_mean, 4) << " max " << fixed(r.landmark_error_max, 4)
                << ", " << fixed(r.seconds, 2) << " s\n";
      if(opt.low_distortion_initial_map && lr.distortion_minimization_abandoned) {
        std::cout << prefix
                  << "low-distortion initial map: no stage of any cone subset built a CIT; the "
                     "orbifold Tutte images were computed instead ("
                  << lr.cit_builds << " CIT builds in all): "
                  << (lr.ok() ? std::string("built") : std::string("none built")) << ", "
                  << fixed(lr.seconds, 2) << " s in all\n";
      } else if(opt.low_distortion_initial_map) {
        std::ostringstream w;
        w << r.distortion_area_weight;
        std::cout << prefix << "low-distortion initial map: " << r.matched_landmarks
                  << " landmarks matched exactly, " << r.distortion_stages << " stage(s), "
                  << lr.cit_builds << " CIT build(s); "
                  << (lr.ok() ? "built from stage " + std::to_string(r.distortion_stage_kept) +
                                    " (area weight " + w.str() + ")"
                              : std::string("none built"))
                  << ", embedding energies " << fixed(r.embedding_energy[0], 3) << "/"
                  << fixed(r.embedding_energy[1], 3) << "\n";
      } else if(lr.cit_builds > 1) {
        std::ostringstream target;
        target << lr.reweighting_target_area_ratio;
        std::cout << prefix
                  << "the CIT did not build from the first images: " << lr.reweighting_fallbacks
                  << " recomputation(s) with fewer conductivity updates, " << lr.cone_retries
                  << " more cone subset(s); "
                  << (lr.ok() ? "built with reweighting target " + target.str()
                              : std::string("none built"))
                  << ", " << fixed(lr.seconds, 2) << " s in all\n";
      }
      if(r.collapsed_triangles[0] + r.collapsed_triangles[1] > 0)
        std::cout << prefix
                  << "warning: collapsed embedding triangles (a protrusion without a cone "
                     "shrinks exponentially); the CIT may fail there\n";
    }
    map_ab = (out_dir / "AtoB_initial.txt").string();
    map_ba = (out_dir / "BtoA_initial.txt").string();
    if(!CIT::IO::write_vertex_images(map_ab, a, b, init_ab) ||
       !CIT::IO::write_vertex_images(map_ba, b, a, init_ba))
    {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error", "cannot write " + map_ab + " or " + map_ba);
    }
  }

  // ---- read the vertex images
  Image_map a_to_b = a.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_image").first;
  Image_map b_to_a = b.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_image").first;
  const CIT::IO::Vertex_image_read_result read_ab =
      CIT::IO::read_vertex_images(map_ab, a, b, a_to_b);
  if(!read_ab.ok) {
    timing["read"] = seconds_since(t);
    return finish(EXIT_BAD_INPUT, "input_error", read_ab.message);
  }
  input["map_ab"] = images_to_json(map_ab, read_ab);
  const CIT::IO::Vertex_image_read_result read_ba =
      CIT::IO::read_vertex_images(map_ba, b, a, b_to_a);
  if(!read_ba.ok) {
    timing["read"] = seconds_since(t);
    return finish(EXIT_BAD_INPUT, "input_error", read_ba.message);
  }
  input["map_ba"] = images_to_json(map_ba, read_ba);
  {
    const std::string error = CIT::IO::check_vertex_pair_consistency(read_ab, read_ba);
    if(!error.empty()) {
      timing["read"] = seconds_since(t);
      return finish(EXIT_BAD_INPUT, "input_error",
                    error + " (A->B: " + map_ab + ", B->A: " + map_ba + ")");
    }
  }
  const double seconds_read = seconds_since(t);
  timing["read"] = seconds_read;

  if(opt.verbose) {
    std::cout << prefix << "A: " << in.mesh_a << " (" << num_vertices(a) << " vertices, "
              << num_edges(a) << " edges, " << num_faces(a) << " faces, genus " << genus_string(a)
              << ")\n";
    std::cout << prefix << "B: " << in.mesh_b << " (" << num_vertices(b) << " vertices, "
              << num_edges(b) << " edges, " << num_faces(b) << " faces, genus " << genus_string(b)
              << ")\n";
    const std::pair<const std::string*, const CIT::IO::Vertex_image_read_result*> maps[] = {
        {&map_ab, &read_ab}, {&map_ba, &read_ba}};
    for(const auto& m : maps)
      std::cout << prefix << "images " << *m.first << ": " << m.second->number_of_vertex_points
                << " vertex, " << m.second->number_of_edge_points << " edge, "
                << m.second->number_of_face_points << " face points ("
                << m.second->number_of_snapped_points << " snapped to edges)\n";
    std::cout << prefix << "read " << fixed(seconds_read, 3) << " s\n";
  }

  // ---- build the CIT
  CIT::Initialization_options init;
  init.fix_anchors = fix_anchors;
  if(opt.energy_flips == "always")
    init.energy_flip_margin = CIT::Optimization_settings().final_energy_flip_margin;
  // both models' insertions and Delaunay flips at once (the same CIT)
  init.threads = opt.threads == 1 || std::thread::hardware_concurrency() < 2 ? 1 : 2;
  t = Clock::now();
  const CIT::Error_code ec = cit.initialize(a_to_b, b_to_a, init);
  const double seconds_build = seconds_since(t);
  timing["build"] = seconds_build;
  report["stages"] = stats_to_json(cit.statistics());
  if(opt.verbose)
    print_stages(std::cout, cit.statistics());

  if(ec == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES) {
    // the images themselves are at fault (two vertices share an image, a vertex pair is not
    // mutual): an input error, and the intrinsic meshes are only partly built
    return finish(EXIT_BAD_INPUT, "input_error",
                  map_ab + ", " + map_ba + ": " + CIT::get_error_message(ec) + ": " +
                      cit.message());
  }

  // ---- describe and validate the result
  Json& c = report["cit"];
  c = Json::object();
  const Cit::Signpost& ta = cit.triangulation(0);
  const Cit::Signpost& tb = cit.triangulation(1);
  if(ec == CIT::OK) {
    c["vertices"] = ta.number_of_vertices();
    c["edges"] = ta.number_of_edges();
    c["faces"] = ta.number_of_faces();
  } else {
    // the two sides may differ when no CIT was reached
    for(const char* key : {"vertices", "edges", "faces"}) {
      const std::string k = key;
      Json pair = Json::object();
      pair["a"] = k == "vertices" ? ta.number_of_vertices()
                  : k == "edges"  ? ta.number_of_edges()
                                  : ta.number_of_faces();
      pair["b"] = k == "vertices" ? tb.number_of_vertices()
                  : k == "edges"  ? tb.number_of_edges()
                                  : tb.number_of_faces();
      c[k] = pair;
    }
  }
  const int incompatible = cit.number_of_incompatible_edges();
  c["incompatible_edges"] = incompatible;
  // what is left when no CIT was reached: each patch with its faces and input vertices
  Json patches = Json::array();
  if(ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY || ec == CIT::ERROR_ORIENTATION_REVERSED) {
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
  }
  c["incompatible_patches"] = patches;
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
  const double rad_to_deg = 180.0 / 3.14159265358979323846;
  const double min_angle_deg = cit.minimum_angle() * rad_to_deg;
  c["min_angle_deg"] = min_angle_deg;
  t = Clock::now();
  std::ostringstream validation;
  const bool valid = ec == CIT::OK && cit.is_valid(a_to_b, b_to_a, &validation);
  timing["validate"] = seconds_since(t);
  std::string validation_message = validation.str();
  while(!validation_message.empty() && validation_message.back() == '\n')
    validation_message.pop_back();
  std::replace(validation_message.begin(), validation_message.end(), '\n', ';');
  c["valid"] = valid;
  c["validation_message"] = ec == CIT::OK ? validation_message : std::string("not checked");
  c["error"]["code"] = int(ec);
  c["error"]["message"] = CIT::get_error_message(ec);

  const std::string where = " -> " + report_path.string();
  if(ec != CIT::OK) {
    const std::string message = std::string(CIT::get_error_message(ec)) + ": " + cit.message();
    if(!opt.quiet)
      std::cout << prefix << "cit_failed: " << message << " (" << incompatible
                << " incompatible edges, build " << fixed(seconds_build, 2) << " s)" << where
                << '\n';
    return finish(EXIT_CIT_FAILED, "cit_failed", message);
  }
  if(!valid) {
    const std::string message = "the CIT was built but is not valid: " + validation_message;
    if(!opt.quiet)
      std::cout << prefix << "cit_failed: " << message << where << '\n';
    return finish(EXIT_CIT_FAILED, "cit_failed", message);
  }
  const double energy = cit.energy();
  report["energy"]["initial"] = energy;
  // the summary line describes the CIT built from the input images, as the "cit" section
  const std::array<int, 3> initial_size{
      {int(ta.number_of_vertices()), int(ta.number_of_edges()), int(ta.number_of_faces())}};

  // ---- optimize (paper Sec. 6); the overlay below is that of the optimized CIT
  double final_energy = energy;
  std::string optimization_summary;
  if(opt.steps != 0) {
    t = Clock::now();
    const fs::path csv_path = out_dir / "energy.csv";
    std::ofstream csv(csv_path, std::ios::binary);
    csv << "step,energy,step_size,mode,seconds\n" << std::flush;
    if(!csv)
      return finish(EXIT_BAD_INPUT, "input_error", "cannot write " + csv_path.string());
    const bool terminal = stderr_is_terminal();
    std::vector<double> step_seconds; // duration of each accepted step
    double previous_seconds = 0;
    std::size_t line_length = 0; // of the last progress line, on a terminal
    bool csv_ok = true;
    std::vector<std::array<double, 4>> plot_rows; // step, energy, step size, first order
    CIT::Optimization_settings settings;
    settings.max_steps = opt.steps < 0 ? -1 : int(std::min<long>(opt.steps, INT_MAX));
    settings.checkpoint_file = opt.checkpoint;
    settings.checkpoint_interval = int(std::min<long>(opt.checkpoint_every, INT_MAX));
    settings.resume_file = opt.resume;
    settings.incremental_trials = opt.incremental_trials;
    if(opt.energy_flips == "never")
      settings.final_energy_flip_margin = -1;
    if(opt.laplacian_weight >= 0)
      settings.initial_laplacian_weight = opt.laplacian_weight;
    settings.threads = opt.threads > 0 ? int(std::min<long>(opt.threads, 64))
                                       : int(std::max(1u, std::thread::hardware_concurrency()));
    settings.callback = [&](const CIT::Optimization_step& row) {
      const char* mode = row.first_order ? "first" : "second";
      csv << row.step << ',' << shortest(row.energy) << ',' << shortest(row.step_size) << ','
          << mode << ',' << shortest(row.seconds) << '\n'
          << std::flush;
      csv_ok = csv_ok && bool(csv);
      plot_rows.push_back(
          {{double(row.step), row.energy, row.step_size, row.first_order ? 1. : 0.}});
      if(row.step > 0) {
        step_seconds.push_back(row.seconds - previous_seconds);
        if(!opt.quiet) {
          std::ostringstream line;
          line << prefix << "step " << row.step << "  energy " << fixed(row.energy, 6)
               << "  step size " << std::setprecision(3) << row.step_size << "  mode " << mode
               << (row.energy_flips ? " (energy flips)" : "") << "  elapsed "
               << fixed(row.seconds, 1) << " s";
          if(opt.steps > 0) {
            std::vector<double> d = step_seconds;
            std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
            const double left = d[d.size() / 2] * double(std::max(0L, opt.steps - row.step));
            line << "  ~" << fixed(left, 1) << " s left";
          }
          std::string text = line.str();
          if(terminal) {
            const std::size_t length = text.size();
            if(length < line_length)
              text.append(line_length - length, ' ');
            line_length = length;
            std::cerr << '\r' << text << std::flush;
          } else {
            std::cerr << text << '\n' << std::flush;
          }
        }
      }
      previous_seconds = row.seconds;
      return interrupted == 0;
    };
    const CIT::Optimization_report r = cit.optimize(settings);
    if(terminal && line_length > 0)
      std::cerr << '\n';
    const double seconds_optimize = seconds_since(t);
    timing["optimize"] = seconds_optimize;
    if(r.status == CIT::Optimization_report::CANCELLED && interrupted != 0 && !opt.quiet)
      std::cerr << program << ": " << prefix << "interrupted by " << signal_name(interrupted)
                << " after step " << r.steps << "; writing the outputs\n";
    final_energy = cit.energy();
    Json& o = report["optimization"];
    o = Json::object();
    o["steps"] = r.steps;
    o["converged"] = r.status == CIT::Optimization_report::CONVERGED;
    o["status"] = CIT::to_string(r.status);
    o["mode_switches"] = r.mode_switches;
    o["cit_builds"] = r.cit_builds;
    o["cit_builds_failed"] = r.failed_cit_builds;
    o["cit_trials_incremental"] = r.incremental_cit_trials;
    o["cit_trials_partial"] = r.partial_cit_trials;
    o["history_resets"] = r.history_resets;
    o["transport_failures"] = r.transport_failures;
    o["energy_flips_from_step"] =
        r.energy_flips_from_step >= 0 ? Json(r.energy_flips_from_step) : Json();
    o["energy_before_energy_flips"] =
        r.energy_flips_from_step >= 0 ? Json(r.energy_before_energy_flips) : Json();
    if(step_seconds.empty()) {
      o["step_seconds_median"] = Json();
    } else {
      std::vector<double> d = step_seconds;
      std::sort(d.begin(), d.end());
      const std::size_t m = d.size() / 2;
      o["step_seconds_median"] = d.size() % 2 == 1 ? d[m] : 0.5 * (d[m - 1] + d[m]);
    }
    o["message"] = r.message;
    if(!csv_ok)
      return finish(EXIT_BAD_INPUT, "input_error", "cannot write " + csv_path.string());
#ifdef CIT_HAVE_STB
    {
      std::vector<cit_render::Energy_row> rows;
      for(const auto& x : plot_rows)
        rows.push_back(cit_render::Energy_row{int(x[0]), x[1], x[2], x[3] != 0.});
      cit_render::Picture plot;
      std::string plot_error;
      const fs::path png = out_dir / "energy.png";
      if(cit_render::plot_energy(rows, 1200, 600, plot) &&
         !cit_render::write_png(png.string(), plot, plot_error))
        return finish(EXIT_BAD_INPUT, "input_error", plot_error);
    }
#endif
    if(r.status == CIT::Optimization_report::RESUME_FAILED ||
       r.status == CIT::Optimization_report::CHECKPOINT_FAILED)
    {
      std::cerr << program << ": error: " << prefix << r.message << '\n';
      return finish(EXIT_BAD_INPUT, "input_error", r.message);
    }
    if(r.status == CIT::Optimization_report::NOT_COMPATIBLE || !cit.is_compatible()) {
      const std::string message = "the optimizer found no valid CIT: " + r.message;
      if(!opt.quiet)
        std::cout << prefix << "cit_failed: " << message << where << '\n';
      return finish(EXIT_CIT_FAILED, "cit_failed", message);
    }
    report["energy"]["final"] = final_energy;

    // the optimized vertex images, in the input format: the images the final CIT was built
    // from, so that reading them back rebuilds the same CIT
    Image_map opt_ab =
        a.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_optimized").first;
    Image_map opt_ba =
        b.add_property_map<Mesh::Vertex_index, Face_location>("v:cit_optimized").first;
    for(int s = 0; s < 2; ++s) {
      const Mesh& m = s == 0 ? a : b;
      Image_map& images = s == 0 ? opt_ab : opt_ba;
      Cit::Index i = 0;
      for(Mesh::Vertex_index v : vertices(m))
        put(images, v, cit.built_image(s, i++));
    }
    const std::string file_ab = (out_dir / "AtoB_optimized.txt").string();
    const std::string file_ba = (out_dir / "BtoA_optimized.txt").string();
    if(!CIT::IO::write_vertex_images(file_ab, a, b, opt_ab))
      return finish(EXIT_BAD_INPUT, "input_error", "cannot write " + file_ab);
    if(!CIT::IO::write_vertex_images(file_ba, b, a, opt_ba))
      return finish(EXIT_BAD_INPUT, "input_error", "cannot write " + file_ba);
    optimization_summary = " -> " + fixed(final_energy, 4) + " (" + std::to_string(r.steps) +
                           " steps, " + CIT::to_string(r.status) + ", " +
                           fixed(seconds_optimize, 2) + " s)";
  } else {
    report["energy"]["final"] = final_energy;
  }

  // ---- the overlay (paper Sec. 5) and its files
  t = Clock::now();
  Json& ov = report["overlay"];
  ov = Json::object();
  for(const char* key : {"status", "message", "polygons", "vertices", "area_a", "area_b"})
    ov[key] = Json();
  const CIT::Error_code overlay_ec = cit.overlay_status();
  ov["build_s"] = cit.overlay_seconds();
  Overlay_summary summary;
  if(overlay_ec == CIT::OK) {
    // the dots of --render: the landmarks, else the anchors (vertex-to-vertex pairs kept merged)
    std::vector<std::pair<int, int>> marks = landmark_pairs;
    if(marks.empty())
      for(std::size_t i = 0; i < num_vertices(a); ++i)
        if(cit.vertex_kind(0, Cit::Index(i)) == Cit::ANCHOR) {
          const Face_location l = cit.current_image(0, Cit::Index(i));
          const Mesh::Halfedge_index h = halfedge(l.first, b);
          const Mesh::Vertex_index corner[3] = {source(h, b), target(h, b), target(next(h, b), b)};
          for(int k = 0; k < 3; ++k)
            if(l.second[k] == 1.)
              marks.emplace_back(int(i), int(corner[k]));
        }
    summary = write_overlay(cit, a, b, tex, out_dir, opt.render, marks);
  } else {
    summary.overlay_failed = true;
    summary.error = std::string(CIT::get_error_message(overlay_ec)) + ": " + cit.overlay_message();
  }
  ov["status"] = summary.overlay_failed ? "failed" : "ok";
  ov["message"] = summary.overlay_failed ? summary.error : std::string();
  if(summary.seconds_render >= 0) {
    timing["render"] = summary.seconds_render;
    Json& pictures = timing["render_pictures"];
    pictures = Json::object();
    for(const auto& p : summary.render_times)
      pictures[p.first] = p.second;
  }
  const double seconds_overlay = seconds_since(t) - std::max(0., summary.seconds_render);
  timing["overlay"] = seconds_overlay;
  if(summary.overlay_failed) {
    const std::string message = "the CIT is valid, but its overlay failed: " + summary.error;
    if(!opt.quiet)
      std::cout << prefix << "overlay_failed: " << message << where << '\n';
    return finish(EXIT_CIT_FAILED, "overlay_failed", message);
  }
  ov["polygons"] = summary.polygons;
  ov["vertices"] = summary.vertices;
  ov["area_a"] = summary.area[0];
  ov["area_b"] = summary.area[1];
  if(!summary.error.empty())
    return finish(EXIT_BAD_INPUT, "input_error", summary.error);

  if(!opt.quiet) {
    std::cout << prefix << "ok: CIT with " << initial_size[0] << " vertices, " << initial_size[1]
              << " edges, " << initial_size[2] << " faces; energy " << fixed(energy, 4)
              << optimization_summary << ", min angle " << fixed(min_angle_deg, 2)
              << " deg, valid; overlay " << summary.polygons << " polygons; read "
              << fixed(seconds_read, 2) << " s, build " << fixed(seconds_build, 2) << " s, overlay "
              << fixed(seconds_overlay, 2) << " s" << where << '\n';
  }
  return finish(EXIT_OK, "ok", "");
}

// ------------------------------------------------------------------------------------ demo

// Generates the demo pair `kind` into `dir` (A.off, B.off, AtoB.txt, BtoA.txt) and runs it from
// these files, so that the run is exactly what a rerun with explicit files gives.
Run_result run_demo(const std::string& kind,
                    const fs::path& dir,
                    const Options& opt,
                    const std::string& label) {
  Run_result failed;
  failed.exit_code = EXIT_BAD_INPUT;
  failed.report = Json::object();
  failed.report["status"] = "input_error";
  auto fail = [&](const std::string& message) {
    std::cerr << program << ": error: " << (label.empty() ? "" : label + ": ") << message << '\n';
    failed.report["message"] = message;
    return failed;
  };
  const std::vector<std::string> files = {"A.off", "B.off", "AtoB.txt", "BtoA.txt"};
  const std::string error = prepare_output_dir(dir, files, {});
  if(!error.empty())
    return fail(error);

  const auto t0 = Clock::now();
  Mesh a, b;
  Image_map a_to_b = a.add_property_map<Mesh::Vertex_index, Face_location>("v:demo_image").first;
  Image_map b_to_a = b.add_property_map<Mesh::Vertex_index, Face_location>("v:demo_image").first;
  const int genus = cit_map_options::demo_genus(kind);
  CGAL_assertion(genus < 2 || cit_map_options::demo_minimum_faces(genus) ==
                                  CIT::demo_pair_of_genus_minimum_faces(genus));
  std::string description;
  if(genus < 2) {
    CIT::Demo_pair_options demo_options;
    demo_options.target_faces = opt.demo_faces;
    description = genus == 0
                      ? CIT::make_demo_pair_genus0(a, b, a_to_b, b_to_a, demo_options).description
                      : CIT::make_demo_pair_genus1(a, b, a_to_b, b_to_a, demo_options).description;
  } else {
    CIT::Demo_pair_of_genus_options demo_options;
    demo_options.genus = genus;
    demo_options.target_faces = opt.demo_faces;
    demo_options.anchors = 4;
    description = CIT::make_demo_pair_of_genus(a, b, a_to_b, b_to_a, demo_options).description;
  }

  Pair_inputs in;
  in.mesh_a = (dir / "A.off").string();
  in.mesh_b = (dir / "B.off").string();
  in.map_ab = (dir / "AtoB.txt").string();
  in.map_ba = (dir / "BtoA.txt").string();
  in.demo_description = kind + ": " + description;
  const auto precision = CGAL::parameters::stream_precision(17);
  if(!CGAL::IO::write_polygon_mesh(in.mesh_a, a, precision))
    return fail("cannot write " + in.mesh_a);
  if(!CGAL::IO::write_polygon_mesh(in.mesh_b, b, precision))
    return fail("cannot write " + in.mesh_b);
  if(!CIT::IO::write_vertex_images(in.map_ab, a, b, a_to_b))
    return fail("cannot write " + in.map_ab);
  if(!CIT::IO::write_vertex_images(in.map_ba, b, a, b_to_a))
    return fail("cannot write " + in.map_ba);
  in.seconds_generate = seconds_since(t0);
  if(opt.verbose)
    std::cout << (label.empty() ? "" : label + ": ") << "demo " << in.demo_description
              << "; generated and written in " << fixed(in.seconds_generate, 3) << " s\n";
  return run_pair(in, dir, opt, label);
}

} // namespace

int main(int argc, char** argv) {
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

  // without optimizer steps there is no step to finish: the signals keep their default action
  if(opt.steps != 0)
    for(int s : stop_signals)
      std::signal(s, on_stop_signal);

  const fs::path out = opt.out;
  if(opt.mode == Options::FILES) {
    Pair_inputs in;
    in.mesh_a = opt.mesh_a;
    in.mesh_b = opt.mesh_b;
    in.map_ab = opt.map_ab;
    in.map_ba = opt.map_ba;
    in.landmarks_a = opt.landmarks_a;
    in.landmarks_b = opt.landmarks_b;
    return run_pair(in, out, opt, "").exit_code;
  }

  if(opt.mode == Options::DATA_DIR) {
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
    return run_pair(in, out, opt, "").exit_code;
  }

  // --demo
  if(opt.demos.size() == 1)
    return run_demo(opt.demos.front(), out, opt, opt.demos.front()).exit_code;

  {
    // both demos: OUT/genus0, OUT/genus1 and the overall OUT/report.json
    const std::string out_error = prepare_output_dir(out, opt.demos, {});
    if(!out_error.empty()) {
      std::cerr << program << ": error: " << out_error << '\n';
      return EXIT_BAD_INPUT;
    }
  }
  int exit_code = EXIT_OK;
  Json summary = Json::object();
  Json runs = Json::object();
  std::string message;
  for(const std::string& kind : opt.demos) {
    Run_result r = run_demo(kind, out / kind, opt, kind);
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
  summary["status"] = exit_code == EXIT_OK           ? "ok"
                      : exit_code == EXIT_CIT_FAILED ? "cit_failed"
                                                     : "input_error";
  summary["message"] = message;
  summary["runs"] = runs;
  const fs::path summary_path = out / "report.json";
  if(!write_text_file(summary_path, summary.dump())) {
    std::cerr << program << ": error: cannot write " << summary_path.string() << '\n';
    return EXIT_BAD_INPUT;
  }
  return exit_code;
}
