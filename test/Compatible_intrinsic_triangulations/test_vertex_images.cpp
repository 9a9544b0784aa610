// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/vertex_images.h: reading the shared vase images, and one test per class of
// malformed input on a small octahedron, with fixture files written to a temporary directory.

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace CITIO = CGAL::Compatible_intrinsic_triangulations::IO;
namespace fs = std::filesystem;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using F = Mesh::Face_index;
using Loc = std::pair<F, std::array<K::FT, 3>>;
using Image_map = Mesh::Property_map<V, Loc>;

// ------------------------------------------------------------------------------------------
// fixtures

// A private temporary directory, removed at exit.
const fs::path& temp_dir() {
  struct Dir
  {
    fs::path path;
    Dir() {
      std::random_device rd;
      path = fs::temp_directory_path() /
             ("cit_test_vertex_images_" + std::to_string(rd()) + std::to_string(rd()));
      fs::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static Dir dir;
  return dir.path;
}

std::string write_fixture(const std::string& name, const std::string& contents) {
  const fs::path p = temp_dir() / name;
  std::ofstream out(p, std::ios::binary);
  out << contents;
  return p.string();
}

// Octahedron: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z; 0-1, 2-3, 4-5 are not edges.
// With `with_garbage`, a removed vertex precedes them (raw index 0), so positions in
// vertices(m) differ from raw indices.
Mesh octahedron(bool with_garbage = false) {
  Mesh m;
  const V dead = with_garbage ? m.add_vertex(K::Point_3(9, 9, 9)) : V();
  const V v[6] = {m.add_vertex(K::Point_3(1, 0, 0)), m.add_vertex(K::Point_3(-1, 0, 0)),
                  m.add_vertex(K::Point_3(0, 1, 0)), m.add_vertex(K::Point_3(0, -1, 0)),
                  m.add_vertex(K::Point_3(0, 0, 1)), m.add_vertex(K::Point_3(0, 0, -1))};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                           {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(const auto& f : faces)
    REQUIRE(m.add_face(v[f[0]], v[f[1]], v[f[2]]) != Mesh::null_face());
  if(with_garbage)
    m.remove_vertex(dead);
  REQUIRE(CGAL::is_valid_polygon_mesh(m));
  REQUIRE(CGAL::is_closed(m));
  REQUIRE(m.number_of_vertices() == 6);
  return m;
}

// Valid images on the octahedron (source = target = octahedron): vertex i maps to vertex i.
std::string identity_line(std::size_t i) {
  return std::to_string(i) + " " + std::to_string(i) + " 1\n";
}

// Valid lines for all source vertices except those in `skip`.
std::string valid_lines_except(std::set<std::size_t> skip) {
  std::string s;
  for(std::size_t i = 0; i < 6; ++i)
    if(skip.count(i) == 0)
      s += identity_line(i);
  return s;
}

Image_map fresh_map(Mesh& m, const std::string& name) {
  auto [map, created] = m.add_property_map<V, Loc>(name, Loc(Mesh::null_face(), {{-1, -1, -1}}));
  REQUIRE(created);
  return map;
}

std::size_t vertex_index(const Mesh& m, V v) {
  std::size_t i = 0;
  for(V w : vertices(m)) {
    if(w == v)
      return i;
    ++i;
  }
  return std::size_t(-1);
}

std::array<V, 3> corners(const Mesh& m, F f) {
  const auto h = halfedge(f, m);
  return {source(h, m), target(h, m), target(next(h, m), m)};
}

// Face of the canonical halfedge (halfedge(e) for e enumerated by edges(m), i.e. index 2n) of
// the edge joining u and v (the opposite one if that is a border halfedge).
F canonical_face(const Mesh& m, V u, V v) {
  for(auto e : edges(m)) {
    auto h = halfedge(e, m);
    if((source(h, m) == u && target(h, m) == v) || (source(h, m) == v && target(h, m) == u)) {
      CHECK(std::size_t(h) == 2 * std::size_t(e));
      return is_border(h, m) ? face(opposite(h, m), m) : face(h, m);
    }
  }
  return Mesh::null_face();
}

// Weight of target vertex `dst` in location `loc` (-1 if not a corner).
double weight_at(const Mesh& m, const Loc& loc, std::size_t dst) {
  const auto c = corners(m, loc.first);
  for(int k = 0; k < 3; ++k)
    if(vertex_index(m, c[k]) == dst)
      return loc.second[k];
  return -1;
}

// Reads `contents` (as file `name`) on the octahedron and expects a failure whose message holds
// the file name, "name:line:" when `line` > 0, and `keyword`.
void expect_failure(const std::string& name,
                    const std::string& contents,
                    int line,
                    const std::string& keyword,
                    const CITIO::Vertex_image_options& options = {}) {
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  const std::string file = write_fixture(name, contents);
  const CITIO::Vertex_image_read_result r = CITIO::read_vertex_images(file, m, m, images, options);
  INFO("message: " << r.message);
  CHECK_FALSE(r.ok());
  CHECK_FALSE(bool(r));
  // an option out of range, or a file that does not fit the meshes
  const bool option_error = keyword == "snap threshold" || keyword == "weight sum tolerance";
  CHECK(r.error == (option_error ? CIT::ERROR_INVALID_OPTION : CIT::ERROR_INVALID_FILE));
  CHECK(r.message.find(name) != std::string::npos);
  if(line > 0)
    CHECK(r.message.find(name + ":" + std::to_string(line) + ":") != std::string::npos);
  else
    CHECK(r.message.find(name + ": ") != std::string::npos);
  CHECK(r.message.find(keyword) != std::string::npos);
  // the map is untouched on failure
  for(V v : vertices(m))
    CHECK(get(images, v).first == Mesh::null_face());
}

// ------------------------------------------------------------------------------------------
// shared vase data

struct Vase
{
  Mesh a, b;
  std::string a_to_b, b_to_a;
};

bool load_vase(Vase& vase) {
  const fs::path dir = fs::path(CIT_SHARED_DATA_DIR) / "vase";
  if(!fs::exists(dir / "A-orig-refined.obj") || !fs::exists(dir / "AtoB.txt")) {
    WARN("SKIPPED: shared data set not found in " << dir.string());
    return false;
  }
  REQUIRE(CGAL::IO::read_polygon_mesh((dir / "A-orig-refined.obj").string(), vase.a));
  REQUIRE(CGAL::IO::read_polygon_mesh((dir / "B-orig-refined.obj").string(), vase.b));
  REQUIRE(num_vertices(vase.a) == 2544);
  REQUIRE(num_vertices(vase.b) == 2576);
  vase.a_to_b = (dir / "AtoB.txt").string();
  vase.b_to_a = (dir / "BtoA.txt").string();
  return true;
}

// Checks every image: valid face, weights in [0,1], sum 1 within 1e-3, exact zero/one pattern
// of vertex and edge points.
void check_images(const Mesh& src,
                  const Mesh& tgt,
                  Image_map images,
                  const CITIO::Vertex_image_read_result& r) {
  std::size_t n_vertex = 0, n_edge = 0, n_face = 0;
  for(V v : vertices(src)) {
    const Loc loc = get(images, v);
    REQUIRE(loc.first != Mesh::null_face());
    REQUIRE(tgt.is_valid(loc.first));
    double sum = 0;
    int zeros = 0, ones = 0;
    for(double w : loc.second) {
      CHECK(w >= 0.);
      CHECK(w <= 1.);
      sum += w;
      zeros += (w == 0.);
      ones += (w == 1.);
    }
    CHECK(std::abs(sum - 1.) <= 1e-3);
    if(zeros == 2) {
      CHECK(ones == 1);
      ++n_vertex;
    } else if(zeros == 1) {
      ++n_edge;
    } else {
      CHECK(zeros == 0);
      ++n_face;
    }
  }
  CHECK(n_vertex == r.number_of_vertex_points);
  CHECK(n_edge == r.number_of_edge_points);
  CHECK(n_face == r.number_of_face_points);
  CHECK(r.vertex_pairs.size() == r.number_of_vertex_points);
}

void check_same_images(const Mesh& src, Image_map a, Image_map b) {
  for(V v : vertices(src)) {
    const Loc la = get(a, v), lb = get(b, v);
    REQUIRE(la.first == lb.first);
    for(int k = 0; k < 3; ++k)
      REQUIRE(la.second[k] == lb.second[k]); // exact
  }
}

} // namespace

// ==========================================================================================

TEST_CASE("vase images are read, snapped, consistent and round-trip", "[vertex_images][data]") {
  Vase vase;
  if(!load_vase(vase))
    return;

  Image_map a_img = fresh_map(vase.a, "v:image");
  Image_map b_img = fresh_map(vase.b, "v:image");
  const auto ab = CITIO::read_vertex_images(vase.a_to_b, vase.a, vase.b, a_img);
  const auto ba = CITIO::read_vertex_images(vase.b_to_a, vase.b, vase.a, b_img);
  INFO("A->B: " << ab.message << "  B->A: " << ba.message);
  REQUIRE(ab.ok());
  REQUIRE(ba.ok());
  CHECK(ab.message.empty());

  // files: A->B 2538 face points + 6 vertex points, B->A 2570 + 6, no edge points
  CHECK(ab.number_of_vertex_points == 6);
  CHECK(ab.number_of_snapped_points == 63);
  CHECK(ab.number_of_edge_points == 63);
  CHECK(ab.number_of_face_points == 2538 - 63);
  CHECK(ba.number_of_vertex_points == 6);
  CHECK(ba.number_of_snapped_points == 67);
  CHECK(ba.number_of_edge_points == 67);
  CHECK(ba.number_of_face_points == 2570 - 67);

  check_images(vase.a, vase.b, a_img, ab);
  check_images(vase.b, vase.a, b_img, ba);

  // a known merged pair
  const std::pair<std::size_t, std::size_t> p(111, 1899), q(1899, 111);
  CHECK(std::find(ab.vertex_pairs.begin(), ab.vertex_pairs.end(), p) != ab.vertex_pairs.end());
  CHECK(std::find(ba.vertex_pairs.begin(), ba.vertex_pairs.end(), q) != ba.vertex_pairs.end());
  CHECK(CITIO::check_vertex_pair_consistency(ab, ba).ok());
  CHECK(CITIO::check_vertex_pair_consistency(ba, ab).ok());

  SECTION("write + read round trip is exact") {
    const std::string fa = (temp_dir() / "vase_AtoB_rt.txt").string();
    const std::string fb = (temp_dir() / "vase_BtoA_rt.txt").string();
    REQUIRE(CITIO::write_vertex_images(fa, vase.a, vase.b, a_img));
    REQUIRE(CITIO::write_vertex_images(fb, vase.b, vase.a, b_img));
    Image_map a2 = fresh_map(vase.a, "v:image2");
    Image_map b2 = fresh_map(vase.b, "v:image2");
    const auto ab2 = CITIO::read_vertex_images(fa, vase.a, vase.b, a2);
    const auto ba2 = CITIO::read_vertex_images(fb, vase.b, vase.a, b2);
    INFO(ab2.message << " " << ba2.message);
    REQUIRE(ab2.ok());
    REQUIRE(ba2.ok());
    CHECK(ab2.number_of_snapped_points == 0);
    CHECK(ab2.number_of_vertex_points == ab.number_of_vertex_points);
    CHECK(ab2.number_of_edge_points == ab.number_of_edge_points);
    CHECK(ab2.number_of_face_points == ab.number_of_face_points);
    CHECK(ab2.vertex_pairs == ab.vertex_pairs);
    CHECK(ba2.vertex_pairs == ba.vertex_pairs);
    check_same_images(vase.a, a_img, a2);
    check_same_images(vase.b, b_img, b2);

    // a written vertex point is one line, an edge point two, a face point three
    std::ifstream in(fa);
    std::size_t lines = 0;
    for(std::string l; std::getline(in, l);)
      ++lines;
    CHECK(lines ==
          ab.number_of_vertex_points + 2 * ab.number_of_edge_points + 3 * ab.number_of_face_points);
  }
}

TEST_CASE("valid octahedron images: vertex, edge and face points", "[vertex_images]") {
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  // any order, tabs, blank and whitespace-only lines, CRLF, identical duplicates, '+' signs
  const std::string contents = "\n"
                               "3\t0\t0.25\r\n"
                               "0 0 1\n"
                               "   \n"
                               "3 2 0.25\n"
                               "1 0 0.5\n"
                               "1 2 0.5\n"
                               "2 0 0.2\n"
                               "2 2 0.3\n"
                               "2 4 0.5\n"
                               "3 4 0.5\n"
                               "4 4 +1\n"
                               "4 4 1.0\n"
                               "5 4 0.5\n"
                               "5 0 0.5\n"
                               "5 0 0.5\n"
                               "3 2 0.250\n";
  const std::string file = write_fixture("valid.txt", contents);
  const auto r = CITIO::read_vertex_images(file, m, m, images);
  INFO(r.message);
  REQUIRE(r.ok());
  REQUIRE(bool(r));
  CHECK(r.message.empty());
  CHECK(r.number_of_vertex_points == 2);
  CHECK(r.number_of_edge_points == 2);
  CHECK(r.number_of_face_points == 2);
  CHECK(r.number_of_snapped_points == 0);
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 0}, {4, 4}};
  CHECK(r.vertex_pairs == pairs);
  check_images(m, m, images, r);

  const std::vector<V> vs(vertices(m).begin(), vertices(m).end());

  // vertex point: face of an incoming halfedge, exactly 1 at the vertex
  {
    const Loc loc = get(images, vs[0]);
    CHECK(loc.first == face(halfedge(vs[0], m), m));
    CHECK(weight_at(m, loc, 0) == 1.);
  }
  // edge point 0-2 (source 1 and 5 -> edges 0-2 and 0-4): canonical face, exact 0 elsewhere
  for(const auto& [s, other] : {std::pair<std::size_t, std::size_t>(1, 2), {5, 4}}) {
    const Loc loc = get(images, vs[s]);
    CHECK(loc.first == canonical_face(m, vs[0], vs[other]));
    CHECK(weight_at(m, loc, 0) == 0.5);
    CHECK(weight_at(m, loc, other) == 0.5);
  }
  // face points, in both cyclic orders of the file: weights in the face's corner order
  {
    const Loc loc = get(images, vs[2]); // 0 2 4 is CCW
    const auto c = corners(m, loc.first);
    std::set<std::size_t> cs;
    for(V v : c)
      cs.insert(vertex_index(m, v));
    CHECK(cs == std::set<std::size_t>{0, 2, 4});
    CHECK(weight_at(m, loc, 0) == 0.2);
    CHECK(weight_at(m, loc, 2) == 0.3);
    CHECK(weight_at(m, loc, 4) == 0.5);
  }
  {
    const Loc loc = get(images, vs[3]); // 0 2 4 given as 0 2 4 order, listed shuffled
    CHECK(weight_at(m, loc, 0) == 0.25);
    CHECK(weight_at(m, loc, 2) == 0.25);
    CHECK(weight_at(m, loc, 4) == 0.5);
  }

  SECTION("the other cyclic order is accepted") {
    Image_map i2 = fresh_map(m, "v:image2");
    const std::string f2 =
        write_fixture("cyclic.txt", "0 4 0.5\n0 2 0.3\n0 0 0.2\n" + valid_lines_except({0}));
    const auto r2 = CITIO::read_vertex_images(f2, m, m, i2);
    INFO(r2.message);
    REQUIRE(r2.ok());
    CHECK(r2.number_of_face_points == 1);
    CHECK(get(i2, vs[0]).first == get(images, vs[2]).first);
    CHECK(get(i2, vs[0]).second == get(images, vs[2]).second);
  }

  SECTION("write + read round trip is exact") {
    const std::string out = (temp_dir() / "valid_rt.txt").string();
    REQUIRE(CITIO::write_vertex_images(out, m, m, images));
    Image_map i2 = fresh_map(m, "v:image2");
    const auto r2 = CITIO::read_vertex_images(out, m, m, i2);
    INFO(r2.message);
    REQUIRE(r2.ok());
    check_same_images(m, images, i2);
    std::ifstream in(out);
    std::size_t lines = 0;
    for(std::string l; std::getline(in, l);)
      ++lines;
    CHECK(lines == 2 * 1 + 2 * 2 + 2 * 3);
  }
}

TEST_CASE("load-time snapping", "[vertex_images]") {
  Mesh m = octahedron();
  const std::vector<V> vs(vertices(m).begin(), vertices(m).end());
  const std::string near_edge = "0 0 0.004\n0 2 0.496\n0 4 0.5\n" + valid_lines_except({0});
  const std::string file = write_fixture("snap.txt", near_edge);

  SECTION("default threshold snaps to the edge opposite the small corner") {
    Image_map images = fresh_map(m, "v:image");
    const auto r = CITIO::read_vertex_images(file, m, m, images);
    INFO(r.message);
    REQUIRE(r.ok());
    CHECK(r.number_of_snapped_points == 1);
    CHECK(r.number_of_edge_points == 1);
    CHECK(r.number_of_face_points == 0);
    const Loc loc = get(images, vs[0]);
    CHECK(loc.first == canonical_face(m, vs[2], vs[4]));
    CHECK(weight_at(m, loc, 2) == 0.496 / (0.496 + 0.5));
    CHECK(weight_at(m, loc, 4) == 0.5 / (0.496 + 0.5));
    const int zeros = (loc.second[0] == 0.) + (loc.second[1] == 0.) + (loc.second[2] == 0.);
    CHECK(zeros == 1);

    const std::string out = (temp_dir() / "snap_rt.txt").string();
    REQUIRE(CITIO::write_vertex_images(out, m, m, images));
    Image_map i2 = fresh_map(m, "v:image2");
    const auto r2 = CITIO::read_vertex_images(out, m, m, i2);
    REQUIRE(r2.ok());
    CHECK(r2.number_of_snapped_points == 0);
    check_same_images(m, images, i2);
  }
  SECTION("threshold 0 disables snapping") {
    Image_map images = fresh_map(m, "v:image");
    CITIO::Vertex_image_options options;
    options.snap_threshold = 0;
    const auto r = CITIO::read_vertex_images(file, m, m, images, options);
    REQUIRE(r.ok());
    CHECK(r.number_of_snapped_points == 0);
    CHECK(r.number_of_face_points == 1);
    CHECK(weight_at(m, get(images, vs[0]), 0) == 0.004);
  }
  SECTION("a smaller threshold leaves the point in its face") {
    Image_map images = fresh_map(m, "v:image");
    CITIO::Vertex_image_options options;
    options.snap_threshold = 0.004; // not < 0.004
    const auto r = CITIO::read_vertex_images(file, m, m, images, options);
    REQUIRE(r.ok());
    CHECK(r.number_of_snapped_points == 0);
  }
  SECTION("a zero weight entry is a face point that gets snapped") {
    Image_map images = fresh_map(m, "v:image");
    const std::string f0 =
        write_fixture("snap_zero.txt", "0 0 0\n0 2 0.5\n0 4 0.5\n" + valid_lines_except({0}));
    const auto r = CITIO::read_vertex_images(f0, m, m, images);
    REQUIRE(r.ok());
    CHECK(r.number_of_snapped_points == 1);
    CHECK(weight_at(m, get(images, vs[0]), 2) == 0.5);
  }
}

// ------------------------------------------------------------------------------------------
// malformed input, one class per test case

TEST_CASE("error: unopenable file", "[vertex_images][errors]") {
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  const std::string file = (temp_dir() / "does_not_exist.txt").string();
  const auto r = CITIO::read_vertex_images(file, m, m, images);
  CHECK_FALSE(r.ok());
  CHECK(r.error == CIT::ERROR_CANNOT_OPEN_FILE);
  CHECK(r.message.find("does_not_exist.txt") != std::string::npos);
  CHECK(r.message.find("cannot open") != std::string::npos);
}

TEST_CASE("error: line does not parse as 'int int number'", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("few.txt", "\n0 0\n" + rest, 2, "expected three fields");
  expect_failure("one.txt", "0\n" + rest, 1, "expected three fields");
  expect_failure("extra.txt", rest + "0 0 1 7\n", 6, "extra field");
  expect_failure("extra2.txt", "0 0 1 # comment\n" + rest, 1, "extra field");
  expect_failure("src_word.txt", "a 0 1\n" + rest, 1, "not an integer");
  expect_failure("dst_float.txt", "0 1.5 1\n" + rest, 1, "not an integer");
  expect_failure("dst_hex.txt", "0 0x1 1\n" + rest, 1, "not an integer");
  expect_failure("w_word.txt", "0 0 abc\n" + rest, 1, "not a number");
  expect_failure("w_trail.txt", "0 0 1x\n" + rest, 1, "not a number");
  expect_failure("w_comma.txt", "0 0 1,0\n" + rest, 1, "not a number");
}

TEST_CASE("error: non-finite weight", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("nan.txt", "0 0 nan\n" + rest, 1, "not finite");
  expect_failure("inf.txt", rest + "0 0 inf\n", 6, "not finite");
  expect_failure("minf.txt", "0 0 -inf\n" + rest, 1, "not finite");
  expect_failure("huge.txt", "0 0 1e999\n" + rest, 1, "not finite");
}

TEST_CASE("error: negative index", "[vertex_images][errors]") {
  expect_failure("neg_src.txt", "-1 0 1\n" + valid_lines_except({}), 1, "negative source");
  expect_failure("neg_dst.txt", "0 -2 1\n" + valid_lines_except({0}), 1, "negative target");
}

TEST_CASE("error: source index out of range", "[vertex_images][errors]") {
  expect_failure("src_range.txt", valid_lines_except({}) + "6 0 1\n", 7,
                 "source vertex 6 out of range [0, 6)");
  expect_failure("src_huge.txt", "123456789012345678901234567890 0 1\n", 1, "out of range [0, 6)");
}

TEST_CASE("error: target index out of range", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("dst_range.txt", "0 9999 1\n" + rest, 1, "target vertex 9999 out of range [0, 6)");
  expect_failure("dst_huge.txt", "0 99999999999999999999999 1\n" + rest, 1, "out of range [0, 6)");
}

TEST_CASE("error: weight outside [0,1]", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("w_big.txt", "0 0 1.5\n" + rest, 1, "outside [0, 1]");
  expect_failure("w_neg.txt", "0 0 0.5\n0 2 -0.5\n" + rest, 2, "outside [0, 1]");
}

TEST_CASE("error: weights do not sum to 1", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("sum_edge.txt", "0 0 0.5\n0 2 0.4\n" + rest, 1, "sum to");
  expect_failure("sum_face.txt", "0 0 0.3\n0 2 0.3\n0 4 0.3\n" + rest, 1, "sum to");
  // within the tolerance is fine
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  const std::string ok = write_fixture("sum_ok.txt", "0 0 0.5\n0 2 0.5009\n" + rest);
  CHECK(CITIO::read_vertex_images(ok, m, m, images).ok());
}

TEST_CASE("error: vertex point weight is not exactly 1", "[vertex_images][errors]") {
  expect_failure("w_vertex.txt", "0 0 0.9999\n" + valid_lines_except({0}), 1, "exactly 1");
}

TEST_CASE("error: same src and dst with different weights (repeated dst)",
          "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("conflict.txt", "0 0 0.5\n0 2 0.5\n\n0 0 0.4\n" + rest, 4, "conflicting weights");
  expect_failure("conflict1.txt", rest + "0 0 1\n0 0 0.5\n", 7, "repeated target vertex");
  // identical duplicates (also textually different spellings of the same number) collapse
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  const std::string ok = write_fixture("dup_ok.txt", "0 0 0.5\n0 2 0.5\n0 0 5e-1\n" + rest);
  const auto r = CITIO::read_vertex_images(ok, m, m, images);
  CHECK(r.ok());
  CHECK(r.number_of_edge_points == 1);
}

TEST_CASE("error: target vertices do not form an edge or a face", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({0});
  expect_failure("no_edge.txt", "0 0 0.5\n0 1 0.5\n" + rest, 1, "not joined by an edge");
  // 0, 2, 1: 0-1 is not an edge
  expect_failure("no_face.txt", "0 0 0.3\n0 2 0.3\n0 1 0.4\n" + rest, 1,
                 "do not span a target face");
  // 0, 2, 3 are not mutually adjacent either
  expect_failure("no_face2.txt", rest + "0 0 0.3\n0 2 0.3\n0 3 0.4\n", 6, "do not span");
}

TEST_CASE("error: more than 3 entries", "[vertex_images][errors]") {
  expect_failure("four.txt", "0 0 0.25\n0 2 0.25\n0 4 0.25\n0 3 0.25\n" + valid_lines_except({0}),
                 4, "more than 3 entries");
}

TEST_CASE("error: missing source vertex", "[vertex_images][errors]") {
  expect_failure("missing.txt", valid_lines_except({3, 5}), 0, "source vertex 3 has no image");
  expect_failure("empty.txt", "", 0, "source vertex 0 has no image");
}

TEST_CASE("error: invalid snap threshold", "[vertex_images][errors]") {
  const std::string rest = valid_lines_except({});
  CITIO::Vertex_image_options options;
  options.snap_threshold = 0.6;
  expect_failure("thr_big.txt", rest, 0, "snap threshold", options);
  options.snap_threshold = -0.1;
  expect_failure("thr_neg.txt", rest, 0, "snap threshold", options);
  options.snap_threshold = std::nan("");
  expect_failure("thr_nan.txt", rest, 0, "snap threshold", options);
  options.snap_threshold = 0.5; // the range is closed
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  CHECK(CITIO::read_vertex_images(write_fixture("thr_ok.txt", rest), m, m, images, options).ok());
}

TEST_CASE("error: snapping would produce a vertex point", "[vertex_images][errors]") {
  expect_failure("snap_vertex.txt", "0 0 0\n0 2 0\n0 4 1\n" + valid_lines_except({0}), 1,
                 "vertex point");
}

TEST_CASE("error: an edge point with weight 0 at one end", "[vertex_images][errors]") {
  // written back it would be the single line "0 4 1": a vertex point, possibly in another face
  expect_failure("edge_zero.txt", "0 0 0\n0 4 1\n" + valid_lines_except({0}), 1,
                 "an edge point with weight 0 at one end is a vertex point: give it as the "
                 "single line '0 4 1'");
}

// ------------------------------------------------------------------------------------------

TEST_CASE("vertex pair consistency", "[vertex_images]") {
  CITIO::Vertex_image_read_result ab, ba;
  ab.vertex_pairs = {{0, 3}, {2, 5}};
  ba.vertex_pairs = {{3, 0}, {5, 2}};
  CHECK(CITIO::check_vertex_pair_consistency(ab, ba).ok());

  ba.vertex_pairs = {{3, 0}, {5, 1}};
  std::string msg = CITIO::check_vertex_pair_consistency(ab, ba).message;
  INFO(msg);
  CHECK(msg.find("inconsistent") != std::string::npos);
  CHECK(msg.find("vertex 2 to vertex 5") != std::string::npos);
  CHECK(msg.find("to vertex 1") != std::string::npos);

  ba.vertex_pairs = {{3, 0}};
  msg = CITIO::check_vertex_pair_consistency(ab, ba).message;
  CHECK(msg.find("vertex 2 to vertex 5") != std::string::npos);
  CHECK(msg.find("non-vertex") != std::string::npos);

  ba.vertex_pairs = {{3, 0}, {5, 2}, {4, 4}}; // extra pair on the B side
  msg = CITIO::check_vertex_pair_consistency(ab, ba).message;
  CHECK(msg.find("B->A maps vertex 4 to vertex 4") != std::string::npos);

  ba.error = CIT::ERROR_INVALID_FILE;
  CHECK_FALSE(CITIO::check_vertex_pair_consistency(ab, ba).ok());

  SECTION("from files") {
    Mesh m = octahedron();
    Image_map i1 = fresh_map(m, "v:i1");
    Image_map i2 = fresh_map(m, "v:i2");
    // 1 -> vertex 2, but 2 -> vertex 2 (identity elsewhere)
    const std::string f1 = write_fixture("cons_ab.txt", valid_lines_except({1}) + "1 2 1\n");
    const std::string f2 = write_fixture("cons_ba.txt", valid_lines_except({}));
    const auto r1 = CITIO::read_vertex_images(f1, m, m, i1);
    const auto r2 = CITIO::read_vertex_images(f2, m, m, i2);
    REQUIRE(r1.ok());
    REQUIRE(r2.ok());
    const CIT::Outcome pairs = CITIO::check_vertex_pair_consistency(r1, r2);
    CHECK(pairs.error == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
    msg = pairs.message;
    CHECK(msg.find("A->B maps vertex 1 to vertex 2, but B->A maps vertex 2 to vertex 2") !=
          std::string::npos);
    CHECK(CITIO::check_vertex_pair_consistency(r2, r2).ok());
  }
}

TEST_CASE("write_vertex_images failures", "[vertex_images]") {
  Mesh m = octahedron();
  Image_map images = fresh_map(m, "v:image");
  const std::string in = write_fixture("w_in.txt", valid_lines_except({}));
  REQUIRE(CITIO::read_vertex_images(in, m, m, images).ok());
  const std::string missing = (temp_dir() / "no_dir" / "x.txt").string();
  const CIT::Outcome unwritable = CITIO::write_vertex_images(missing, m, m, images);
  CHECK(unwritable.error == CIT::ERROR_CANNOT_WRITE_FILE);
  CHECK(unwritable.message == missing + ": cannot write the file");

  const V v0 = *vertices(m).begin();
  put(images, v0, Loc(Mesh::null_face(), {{1, 0, 0}}));
  const std::string out = (temp_dir() / "w_null.txt").string();
  const CIT::Outcome no_face = CITIO::write_vertex_images(out, m, m, images);
  CHECK(no_face.error == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
  CHECK(no_face.message == out + ": the image of source vertex 0 has no triangle face");
  CHECK_FALSE(fs::exists(out)); // nothing written

  put(images, v0, Loc(*faces(m).begin(), {{0, 0, 0}}));
  CHECK_FALSE(CITIO::write_vertex_images(out, m, m, images));
}

TEST_CASE("vertex indices follow the vertex iteration order", "[vertex_images]") {
  // meshes with garbage: file indices are positions in vertices(tm), not raw indices
  Mesh s = octahedron(true), t = octahedron(true);
  REQUIRE(s.has_garbage());
  REQUIRE(t.number_of_vertices() == 6);
  REQUIRE(num_vertices(t) == 7); // BGL num_vertices counts removed vertices of a Surface_mesh
  Image_map images = fresh_map(s, "v:image");
  // source vertex i -> target edge (i, next neighbour) at the middle, or vertex i for i = 4, 5
  const std::string file = write_fixture(
      "garbage.txt", "0 0 0.5\n0 2 0.5\n1 1 0.5\n1 3 0.5\n2 2 1\n3 3 1\n4 4 1\n5 5 1\n");
  const auto r = CITIO::read_vertex_images(file, s, t, images);
  INFO(r.message);
  REQUIRE(r.ok());
  const std::vector<V> sv(vertices(s).begin(), vertices(s).end());
  CHECK(weight_at(t, get(images, sv[0]), 0) == 0.5);
  CHECK(weight_at(t, get(images, sv[0]), 2) == 0.5);
  CHECK(weight_at(t, get(images, sv[1]), 3) == 0.5);
  for(std::size_t i = 2; i < 6; ++i)
    CHECK(weight_at(t, get(images, sv[i]), i) == 1.);
  CHECK(r.vertex_pairs.front() == std::pair<std::size_t, std::size_t>(2, 2));

  const std::string out = (temp_dir() / "garbage_rt.txt").string();
  REQUIRE(CITIO::write_vertex_images(out, s, t, images));
  Image_map i2 = fresh_map(s, "v:image2");
  REQUIRE(CITIO::read_vertex_images(out, s, t, i2).ok());
  check_same_images(s, images, i2);
}
