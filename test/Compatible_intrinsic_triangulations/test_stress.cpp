// SPDX-License-Identifier: GPL-3.0-or-later
// Stress test of the CIT construction on randomly damaged vertex images: images moved to random
// points in the star of their face, and images of random vertex pairs swapped. Every run goes
// through the files (written, read back) as the command-line tool does; it either builds a
// valid CIT with a valid overlay, or fails with an error code and a message (for incompatible
// connectivity: the incompatible patches). Nothing may crash, hang or throw. The number of runs
// per pair is CIT_STRESS_RUNS (default 40); the summary goes to stdout.
//
// With CIT_MAP_EXECUTABLE (the path of cit_map, set by CMake when the examples are built), the
// first runs of each pair also go through the tool: exit 0 (built) or 1 (cit_failed), never a
// crash, and a report.json in either case.
#include "test_pairs.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace cit_test;
namespace fs = std::filesystem;

namespace {

typedef Mesh::Property_map<Mesh::Vertex_index, Loc> Image_map;

int runs_per_pair() {
  const char* env = std::getenv("CIT_STRESS_RUNS");
  if(env == nullptr)
    return 40;
  const int n = std::atoi(env);
  return n > 0 ? n : 40;
}

// a uniformly random point of the triangle (barycentric coordinates, all positive)
std::array<double, 3> random_barycentric(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(1e-3, 1.0);
  double x = u(rng), y = u(rng);
  if(x + y > 1) {
    x = 1 - x;
    y = 1 - y;
  }
  const double z = std::max(1e-3, 1 - x - y);
  const double s = x + y + z;
  return {{x / s, y / s, z / s}};
}

// damages the images of `from` (on `to`): each image moves with probability `move_rate` to a
// random point of a face around a random corner of its face (the star), and round(swap_rate *
// n) random pairs of vertices exchange their images (n: the images that are not at a vertex)
void damage(const Mesh& from,
            const Mesh& to,
            Image_map images,
            double move_rate,
            double swap_rate,
            std::mt19937& rng) {
  // images at a vertex of `to` (a coordinate 1) stay: moving one would break its mutual
  // vertex-to-vertex pair, which the reader refuses before any build (tested elsewhere)
  std::vector<Mesh::Vertex_index> vs;
  for(Mesh::Vertex_index v : from.vertices()) {
    const auto& b = images[v].second;
    if(b[0] < 1 && b[1] < 1 && b[2] < 1)
      vs.push_back(v);
  }
  if(vs.empty())
    return;
  std::uniform_real_distribution<double> u(0, 1);
  for(Mesh::Vertex_index v : vs) {
    if(u(rng) >= move_rate)
      continue;
    const Mesh::Face_index f = images[v].first;
    std::vector<Mesh::Vertex_index> corners;
    for(Mesh::Vertex_index c : CGAL::vertices_around_face(to.halfedge(f), to))
      corners.push_back(c);
    const Mesh::Vertex_index c = corners[std::uniform_int_distribution<int>(0, 2)(rng)];
    std::vector<Mesh::Face_index> star;
    for(Mesh::Face_index g : CGAL::faces_around_target(to.halfedge(c), to))
      if(g != Mesh::null_face())
        star.push_back(g);
    const Mesh::Face_index g =
        star[std::uniform_int_distribution<std::size_t>(0, star.size() - 1)(rng)];
    const std::array<double, 3> b = random_barycentric(rng);
    images[v] = Loc(g, {{b[0], b[1], b[2]}});
  }
  const std::size_t swaps = std::size_t(swap_rate * double(vs.size()) + 0.5);
  std::uniform_int_distribution<std::size_t> pick(0, vs.size() - 1);
  for(std::size_t k = 0; k < swaps; ++k) {
    const Mesh::Vertex_index x = vs[pick(rng)], y = vs[pick(rng)];
    const Loc t = images[x];
    images[x] = images[y];
    images[y] = t;
  }
}

bool write_off(const std::string& file, const Mesh& m) {
  std::ofstream os(file);
  os.precision(17);
  return CGAL::IO::write_OFF(os, m) && bool(os);
}

struct Stress_summary
{
  int runs = 0;
  std::map<std::string, int> outcomes; // "built" or the error message
  double worst_seconds_per_kiloface = 0;
  int tool_runs = 0;
};

// one pair: `runs` damaged image sets, through files, built and checked
void stress_pair(const std::string& name, const Pair& original, int runs, Stress_summary& sum) {
  const std::size_t faces = num_faces(original.a) + num_faces(original.b);
  const fs::path dir = fs::path("cit_stress") / name;
  fs::create_directories(dir);
  const std::string mesh_a = (dir / "A.off").string(), mesh_b = (dir / "B.off").string();
  REQUIRE(write_off(mesh_a, original.a));
  REQUIRE(write_off(mesh_b, original.b));
  std::mt19937 rng(12345);
  const double move_rates[] = {0.0, 0.01, 0.05, 0.2, 0.5};
  const double swap_rates[] = {0.0, 0.0, 0.001, 0.01, 0.05};
  const char* tool = std::getenv("CIT_MAP_EXECUTABLE");
#ifdef CIT_MAP_EXECUTABLE
  if(tool == nullptr)
    tool = CIT_MAP_EXECUTABLE;
#endif
  for(int run = 0; run < runs; ++run) {
    Pair p;
    p.a = original.a;
    p.b = original.b;
    p.a_img = p.a.property_map<Mesh::Vertex_index, Loc>("v:image").first;
    p.b_img = p.b.property_map<Mesh::Vertex_index, Loc>("v:image").first;
    const double move = move_rates[run % 5], swap = swap_rates[(run / 5) % 5];
    damage(p.a, p.b, p.a_img, move, swap, rng);
    damage(p.b, p.a, p.b_img, move, swap, rng);
    INFO(name << " run " << run << ": move rate " << move << ", swap rate " << swap);
    const std::string map_ab = (dir / "AtoB.txt").string(), map_ba = (dir / "BtoA.txt").string();
    REQUIRE(CIT::IO::write_vertex_images(map_ab, p.a, p.b, p.a_img));
    REQUIRE(CIT::IO::write_vertex_images(map_ba, p.b, p.a, p.b_img));
    Pair q;
    q.a = original.a;
    q.b = original.b;
    q.a_img = q.a.property_map<Mesh::Vertex_index, Loc>("v:image").first;
    q.b_img = q.b.property_map<Mesh::Vertex_index, Loc>("v:image").first;
    const CIT::IO::Vertex_image_read_result ra =
        CIT::IO::read_vertex_images(map_ab, q.a, q.b, q.a_img);
    const CIT::IO::Vertex_image_read_result rb =
        CIT::IO::read_vertex_images(map_ba, q.b, q.a, q.b_img);
    INFO(ra.message << " / " << rb.message);
    REQUIRE(ra.ok());
    REQUIRE(rb.ok());
    const auto t0 = std::chrono::steady_clock::now();
    Cit cit(q.a, q.b);
    REQUIRE(cit.error_code() == CIT::OK);
    const CIT::Error_code ec = cit.initialize(q.a_img, q.b_img);
    std::string outcome;
    if(ec == CIT::OK) {
      std::ostringstream why;
      const bool valid = cit.is_valid(q.a_img, q.b_img, &why);
      INFO(why.str());
      REQUIRE(valid);
      INFO(cit.overlay_message());
      REQUIRE(cit.overlay_status() == CIT::OK);
      REQUIRE(std::isfinite(cit.energy()));
      outcome = "built";
    } else {
      INFO(CIT::get_error_message(ec) << ": " << cit.message());
      REQUIRE(!cit.message().empty());
      REQUIRE(!cit.is_compatible());
      if(ec == CIT::ERROR_INCOMPATIBLE_CONNECTIVITY)
        REQUIRE(cit.message().find("incompatible edges remain") != std::string::npos);
      outcome = CIT::get_error_message(ec);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sum.worst_seconds_per_kiloface =
        std::max(sum.worst_seconds_per_kiloface, seconds / (double(faces) / 1000));
    ++sum.outcomes[outcome];
    ++sum.runs;
    // the first runs of each damage kind also through the tool, if it was built
    if(tool != nullptr && run < 10) {
      const fs::path out = dir / ("tool_" + std::to_string(run));
      const std::string command = std::string("\"") + tool + "\" --mesh-a \"" + mesh_a +
                                  "\" --mesh-b \"" + mesh_b + "\" --map-ab \"" + map_ab +
                                  "\" --map-ba \"" + map_ba + "\" --steps 0 --quiet --out \"" +
                                  out.string() + "\" > /dev/null 2>&1";
      const int status = std::system(command.c_str());
      INFO(command << " -> " << status);
#ifdef WEXITSTATUS
      REQUIRE(WIFEXITED(status));
      const int code = WEXITSTATUS(status);
#else
      const int code = status;
#endif
      // 0: built, 1: cit_failed, 2: images refused before the build (a moved vertex-to-vertex
      // image whose partner still points at it); the same outcome as the library's
      const int expected = ec == CIT::OK ? 0 : ec == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES ? 2 : 1;
      REQUIRE(code == expected);
      REQUIRE(fs::exists(out / "report.json"));
      ++sum.tool_runs;
    }
  }
}

void print(const std::string& name, const Stress_summary& s) {
  std::cout << "stress " << name << ": " << s.runs << " runs (" << s.tool_runs
            << " through cit_map), worst build " << s.worst_seconds_per_kiloface
            << " s per 1000 faces\n";
  for(const auto& o : s.outcomes)
    std::cout << "  " << o.second << "  " << o.first << '\n';
}

} // namespace

TEST_CASE("damaged vertex images of generated pairs: a valid CIT or a clear failure", "[stress]") {
  const int runs = runs_per_pair();
  for(int genus = 0; genus < 2; ++genus) {
    Pair p;
    make_generated_pair(p, 600, genus);
    Stress_summary s;
    const std::string name = "genus" + std::to_string(genus);
    stress_pair(name, p, runs, s);
    print(name, s);
    REQUIRE(s.runs == runs);
    REQUIRE(s.outcomes["built"] > 0); // the undamaged and lightly damaged sets build
  }
}

TEST_CASE("damaged vertex images of the vase: a valid CIT or a clear failure", "[stress][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Stress_summary s;
  const int runs = std::max(1, runs_per_pair() / 8);
  stress_pair("vase", p, runs, s);
  print("vase", s);
  REQUIRE(s.runs == runs);
}
