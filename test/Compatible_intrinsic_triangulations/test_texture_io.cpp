// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/OBJ_texture_coordinates.h (OBJ + MTL with per-corner texture coordinates) and of
// uv_atlas.h (cylindrical, spherical and per-face atlases), and, when stb is available, a smoke
// test of the example renderer. Fixture files go to a private temporary directory.

#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <cit_support/generators.h>
#include <cit_support/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#if __has_include(<stb/stb_image_write.h>) && __has_include(<stb/stb_image.h>)
#define CIT_TEST_WITH_RENDERER 1
#include "../../tools/cit_map/render/render_png.h"
#endif

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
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
using H = Mesh::Halfedge_index;
using F = Mesh::Face_index;
using P2 = K::Point_2;
using UV_map = Mesh::Property_map<H, P2>;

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
             ("cit_test_texture_io_" + std::to_string(rd()) + std::to_string(rd()));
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

std::string temp_file(const std::string& name) { return (temp_dir() / name).string(); }

std::string write_fixture(const std::string& name, const std::string& contents) {
  const std::string p = temp_file(name);
  std::ofstream out(p, std::ios::binary);
  out << contents;
  return p;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const P2 sentinel(-7., -7.);

UV_map fresh_uv(Mesh& m) {
  auto [map, created] = m.add_property_map<H, P2>("h:uv", sentinel);
  REQUIRE(created);
  return map;
}

std::map<V, std::size_t> vertex_positions(const Mesh& m) {
  std::map<V, std::size_t> index;
  for(V v : vertices(m))
    index.emplace(v, index.size());
  return index;
}

// (position of target(h) in vertices(m), uv of h) around f, starting at halfedge(f)
std::vector<std::pair<std::size_t, P2>> corners(const Mesh& m, F f, UV_map uv) {
  const auto index = vertex_positions(m);
  std::vector<std::pair<std::size_t, P2>> c;
  for(H h : halfedges_around_face(halfedge(f, m), m))
    c.emplace_back(index.at(target(h, m)), get(uv, h));
  return c;
}

// equality of two corner cycles up to rotation, uv compared exactly
bool same_cycle(const std::vector<std::pair<std::size_t, P2>>& a,
                const std::vector<std::pair<std::size_t, P2>>& b) {
  if(a.size() != b.size())
    return false;
  for(std::size_t s = 0; s < b.size(); ++s) {
    bool equal = true;
    for(std::size_t i = 0; i < a.size() && equal; ++i) {
      const auto& x = a[i];
      const auto& y = b[(i + s) % b.size()];
      equal = x.first == y.first && x.second.x() == y.second.x() && x.second.y() == y.second.y();
    }
    if(equal)
      return true;
  }
  return false;
}

// distinct uv values per vertex
std::map<V, std::set<std::pair<double, double>>> uvs_per_vertex(const Mesh& m, UV_map uv) {
  std::map<V, std::set<std::pair<double, double>>> values;
  for(H h : halfedges(m))
    if(!is_border(h, m))
      values[target(h, m)].insert({get(uv, h).x(), get(uv, h).y()});
  return values;
}

std::size_t number_of_seam_vertices(const Mesh& m, UV_map uv) {
  std::size_t n = 0;
  for(const auto& entry : uvs_per_vertex(m, uv))
    n += entry.second.size() > 1 ? 1 : 0;
  return n;
}

// twice the signed area of the image of a face in the texture plane (shoelace formula)
double uv_signed_area(const Mesh& m, F f, UV_map uv) {
  double a = 0.;
  for(H h : halfedges_around_face(halfedge(f, m), m)) {
    const P2 p = get(uv, prev(h, m));
    const P2 q = get(uv, h);
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a;
}

using Vec3 = std::array<double, 3>;

Vec3 to_vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// unit normal (Newell) and centroid of a face
std::pair<Vec3, Vec3> normal_and_centroid(const Mesh& m, F f) {
  Vec3 n{0., 0., 0.}, c{0., 0., 0.};
  std::size_t k = 0;
  for(H h : halfedges_around_face(halfedge(f, m), m)) {
    const Vec3 a = to_vec(m.point(source(h, m)));
    const Vec3 b = to_vec(m.point(target(h, m)));
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    for(int i = 0; i < 3; ++i)
      c[i] += b[i];
    ++k;
  }
  const double len = std::sqrt(dot(n, n));
  for(int i = 0; i < 3; ++i) {
    n[i] /= len;
    c[i] /= double(k);
  }
  return {n, c};
}

// A unit cube made of 6 quads, outward oriented.
Mesh quad_cube() {
  Mesh m;
  std::vector<V> v;
  for(int i = 0; i < 8; ++i)
    v.push_back(m.add_vertex(K::Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads)
    REQUIRE(m.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]) != Mesh::null_face());
  REQUIRE(CGAL::is_closed(m));
  return m;
}

// Reads `contents` (as file `name`) and expects a failure with the message
// "<path>:<line>: ..." (or "<path>: ..." if line == 0) containing `fragment`, and untouched
// outputs.
void expect_failure(const std::string& name,
                    const std::string& contents,
                    std::size_t line,
                    const std::string& fragment) {
  const std::string path = write_fixture(name, contents);
  Mesh m;
  UV_map uv = fresh_uv(m);
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(path, m, uv);
  INFO("file " << name << ", message: " << read.message);
  CHECK_FALSE(read.ok());
  CHECK(read.error == CIT::ERROR_INVALID_FILE);
  CHECK_FALSE(read.has_texture_coordinates);
  const std::string prefix = line > 0 ? path + ":" + std::to_string(line) + ": " : path + ": ";
  CHECK(read.message.rfind(prefix, 0) == 0);
  CHECK(read.message.find(fragment) != std::string::npos);
  CHECK(m.number_of_vertices() == 0);
  CHECK(m.number_of_faces() == 0);
}

const std::string tetra_vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const std::string tetra_faces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

} // namespace

// ==========================================================================================
// OBJ reading and writing

TEST_CASE("OBJ round trip with seams is exact", "[texture_io]") {
  Mesh m;
  CIT::make_torus(m, 1., 0.4, 12, 8);
  UV_map uv = fresh_uv(m);
  REQUIRE(CIT::compute_cylindrical_uv_atlas(m, uv));
  REQUIRE(number_of_seam_vertices(m, uv) > 0);

  const std::string obj = temp_file("torus_uv.obj");
  const CIT::Outcome written =
      CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "torus_uv.mtl", "checker");
  CHECK(written.message.empty());
  REQUIRE(written);
  const std::string text = read_text(obj);
  CHECK(text.find("mtllib torus_uv.mtl\n") != std::string::npos);
  CHECK(text.find("usemtl checker\n") != std::string::npos);

  // one vt line per distinct value
  std::set<std::pair<double, double>> distinct;
  for(F f : faces(m))
    for(H h : halfedges_around_face(halfedge(f, m), m))
      distinct.insert({get(uv, h).x(), get(uv, h).y()});
  std::size_t vt_lines = 0;
  {
    std::istringstream is(text);
    std::string line;
    while(std::getline(is, line))
      vt_lines += line.rfind("vt ", 0) == 0 ? 1 : 0;
  }
  CHECK(vt_lines == distinct.size());

  Mesh r;
  UV_map ruv = fresh_uv(r);
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(obj, r, ruv);
  INFO(read.message);
  REQUIRE(read);
  CHECK(read.message.empty());
  CHECK(read.has_texture_coordinates);
  REQUIRE(r.number_of_vertices() == m.number_of_vertices());
  REQUIRE(r.number_of_faces() == m.number_of_faces());
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
    CHECK(r.point(V(static_cast<Mesh::size_type>(i))) ==
          m.point(V(static_cast<Mesh::size_type>(i))));
  for(std::size_t i = 0; i < m.number_of_faces(); ++i) {
    const F f(static_cast<Mesh::size_type>(i));
    CHECK(same_cycle(corners(m, f, uv), corners(r, f, ruv)));
  }
  CHECK(number_of_seam_vertices(r, ruv) == number_of_seam_vertices(m, uv));

  // writing the read mesh again gives the same v and f lines
  const std::string again = temp_file("torus_uv_again.obj");
  REQUIRE(CITIO::write_OBJ_with_texture_coordinates(again, r, r.points(), ruv, "torus_uv.mtl",
                                                    "checker"));
  CHECK(read_text(again) == text);
}

TEST_CASE("OBJ round trip of a per-face atlas on polygons", "[texture_io]") {
  Mesh m = quad_cube();
  UV_map uv = fresh_uv(m);
  REQUIRE(CIT::compute_per_face_uv_atlas(m, uv));
  const std::string obj = temp_file("cube_uv.obj");
  REQUIRE(CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "", ""));
  const std::string text = read_text(obj);
  CHECK(text.find("mtllib") == std::string::npos);
  CHECK(text.find("usemtl") == std::string::npos);

  Mesh r;
  UV_map ruv = fresh_uv(r);
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(obj, r, ruv);
  INFO(read.message);
  REQUIRE(read);
  CHECK(read.has_texture_coordinates);
  REQUIRE(r.number_of_faces() == 6);
  for(F f : faces(m))
    CHECK(same_cycle(corners(m, f, uv), corners(r, f, ruv)));
  // every vertex has one texture coordinate per incident face
  for(const auto& entry : uvs_per_vertex(r, ruv))
    CHECK(entry.second.size() == 3);
}

TEST_CASE("OBJ without texture coordinates", "[texture_io]") {
  SECTION("write_OBJ_polygons + read") {
    Mesh m = quad_cube();
    const std::string obj = temp_file("cube.obj");
    REQUIRE(CITIO::write_OBJ_polygons(obj, m, m.points()));
    CHECK(read_text(obj).find("vt") == std::string::npos);
    Mesh r;
    UV_map ruv = fresh_uv(r);
    const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(obj, r, ruv);
    INFO(read.message);
    REQUIRE(read);
    CHECK_FALSE(read.has_texture_coordinates);
    CHECK(read.message.empty());
    REQUIRE(r.number_of_faces() == 6);
    for(H h : halfedges(r))
      CHECK(get(ruv, h) == sentinel); // untouched
    const std::map<V, std::size_t> index = vertex_positions(m);
    for(F f : faces(m)) {
      std::vector<std::pair<std::size_t, P2>> a, b;
      for(H h : halfedges_around_face(halfedge(f, m), m))
        a.emplace_back(index.at(target(h, m)), sentinel);
      for(H h : halfedges_around_face(halfedge(f, r), r))
        b.emplace_back(index.at(target(h, r)), sentinel);
      CHECK(same_cycle(a, b));
    }
  }
  SECTION("normals, comments, groups, materials and unused vt lines are ignored") {
    const std::string path = write_fixture(
        "plain.obj", "# a tetrahedron\nmtllib x.mtl\no tet\ng group\n" + tetra_vertices +
                         "vn 0 0 1\nvt 0.5 0.5\ns off\nusemtl m\n"
                         "f 1//1 3//1 2//1 # first face\n"
                         "f 1 2 4\n  f 2 3 4\n\n\tf -2 -4 -1\r\n");
    Mesh r;
    UV_map ruv = fresh_uv(r);
    const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(path, r, ruv);
    INFO(read.message);
    REQUIRE(read);
    CHECK_FALSE(read.has_texture_coordinates);
    CHECK(r.number_of_vertices() == 4);
    CHECK(r.number_of_faces() == 4);
    CHECK(CGAL::is_closed(r));
    for(H h : halfedges(r))
      CHECK(get(ruv, h) == sentinel);
  }
}

TEST_CASE("OBJ corner forms and relative indices", "[texture_io]") {
  // one triangle per corner form; vt k is (k, 10 k)
  const std::string path =
      write_fixture("forms.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                 "vt 1 10\nvt 2 20\nvt 3 30\nvt 4 40\nvn 0 0 1\n"
                                 "f 1/1 3/3 2/2\n"
                                 "f 1/1/1 2/2/1 4/4/1\n"
                                 "f -3/-3 -2/-2 -1/-1\n" // vertices 2 3 4, vt 2 3 4
                                 "f 3/3/1 1/1/-1 4/4/1\n");
  Mesh r;
  UV_map ruv = fresh_uv(r);
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(path, r, ruv);
  INFO(read.message);
  REQUIRE(read);
  CHECK(read.has_texture_coordinates);
  REQUIRE(r.number_of_faces() == 4);
  for(H h : halfedges(r)) {
    if(is_border(h, r))
      continue;
    const double k = double(std::size_t(target(h, r)) + 1);
    CHECK(get(ruv, h) == P2(k, 10 * k));
  }
}

TEST_CASE("OBJ reader: a vertex with different texture coordinates per face", "[texture_io]") {
  // vertex 1 has vt 1 in the first face and vt 5 in the others
  const std::string path =
      write_fixture("seam.obj", tetra_vertices + "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
                                                 "vt 0.25 0.75\n"
                                                 "f 1/1 3/3 2/2\nf 1/5 2/2 4/4\n"
                                                 "f 2/2 3/3 4/4\nf 3/3 1/5 4/4\n");
  Mesh r;
  UV_map ruv = fresh_uv(r);
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(path, r, ruv);
  INFO(read.message);
  REQUIRE(read);
  const auto values = uvs_per_vertex(r, ruv);
  CHECK(values.at(V(0)).size() == 2);
  CHECK(values.at(V(0)).count({0., 0.}) == 1);
  CHECK(values.at(V(0)).count({0.25, 0.75}) == 1);
  CHECK(values.at(V(1)).size() == 1);
  CHECK(number_of_seam_vertices(r, ruv) == 1);
}

// ------------------------------------------------------------------------------------------
// malformed input, one class per section

TEST_CASE("OBJ reader errors", "[texture_io][errors]") {
  const std::string v4 = tetra_vertices; // lines 1-4
  SECTION("unopenable file") {
    Mesh m;
    UV_map uv = fresh_uv(m);
    const std::string path = temp_file("does_not_exist.obj");
    const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(path, m, uv);
    CHECK(read.error == CIT::ERROR_CANNOT_OPEN_FILE);
    CHECK(read.message == path + ": cannot open file for reading");
    CHECK_FALSE(read.has_texture_coordinates);
  }
  SECTION("bad numbers") {
    expect_failure("bad_v.obj", "v 0 0 0\nv 1 x 0\n", 2, "'x' is not a finite number");
    expect_failure("bad_v2.obj", "v 0 0 0\nv 1 0 0,5\n", 2, "not a finite number");
    expect_failure("nan_v.obj", v4 + "v nan 0 0\n" + tetra_faces, 5, "not a finite number");
    expect_failure("inf_v.obj", "v 1e999 0 0\n", 1, "not a finite number");
    expect_failure("bad_vt.obj", v4 + "vt 0.5 a\n" + tetra_faces, 5, "'a' is not a finite");
    expect_failure("plus_minus.obj", "v +-1 0 0\n", 1, "not a finite number");
  }
  SECTION("wrong number of values") {
    expect_failure("few_v.obj", "v 1 2\n", 1, "at least 3 coordinates, found 2");
    expect_failure("many_v.obj", "v 1 2 3 4 5 6 7\n", 1, "at most 6");
    expect_failure("no_vt.obj", v4 + "vt\n", 5, "at least 1 coordinate, found 0");
    expect_failure("many_vt.obj", v4 + "vt 1 2 3 4\n", 5, "at most 3");
  }
  SECTION("index out of range") {
    expect_failure("v_range.obj", v4 + "f 1 2 3\nf 1 2 9\n", 6,
                   "vertex index 9 out of range [1, 4]");
    expect_failure("vt_range.obj", v4 + "vt 0 0\nvt 1 0\nf 1/1 2/2 3/3\n", 7,
                   "texture coordinate index 3 out of range [1, 2]");
    expect_failure("vt_none.obj", v4 + "f 1/1 2/1 3/1\n", 5,
                   "texture coordinate index 1 out of range [1, 0]");
    expect_failure("relative.obj", v4 + "f -1 -2 -5\n", 5,
                   "relative vertex index -5 refers before the first vertex (4 defined so far)");
    expect_failure("relative_vt.obj", v4 + "vt 0 0\nf 1/-1 2/-2 3/-1\n", 6,
                   "relative texture coordinate index -2");
    expect_failure("zero.obj", v4 + "f 0 1 2\n", 5, "vertex index 0 is invalid");
    expect_failure("zero_n.obj", v4 + "f 1//0 2//1 3//1\n", 5, "normal index 0 is invalid");
    expect_failure("huge.obj", v4 + "f 1 2 99999999999999999999999\n", 5,
                   "vertex index 99999999999999999999999 is out of range");
  }
  SECTION("malformed indices and corners") {
    expect_failure("float_index.obj", v4 + "f 1 2 3.5\n", 5,
                   "vertex index '3.5' is not an integer");
    expect_failure("word_index.obj", v4 + "f 1 2/x 3\n", 5,
                   "texture coordinate index 'x' is not an integer");
    expect_failure("normal_word.obj", v4 + "f 1//n 2//1 3//1\n", 5,
                   "normal index 'n' is not an integer");
    expect_failure("slash.obj", v4 + "f 1/ 2 3\n", 5, "malformed face corner '1/'");
    expect_failure("slash2.obj", v4 + "f 1/1/1/1 2 3\n", 5, "malformed face corner");
    expect_failure("slash3.obj", v4 + "f /1 2 3\n", 5, "malformed face corner");
    expect_failure("slash4.obj", v4 + "vt 0 0\nf 1/1/ 2/1/ 3/1/\n", 6, "malformed face corner");
  }
  SECTION("degenerate faces") {
    expect_failure("two.obj", v4 + "f 1 2\n", 5, "face has 2 corners (at least 3 needed)");
    expect_failure("one.obj", v4 + "f 1\n", 5, "face has 1 corner (at least 3 needed)");
    expect_failure("repeat.obj", v4 + "f 1 3 2\nf 1 2 1\n", 6,
                   "vertex 1 appears more than once in the face");
    expect_failure("repeat_rel.obj", v4 + "f 4 1 -1\n", 5, "vertex 4 appears more than once");
    // a face of 300000 corners whose last corner repeats the first: the check is not
    // quadratic in the corner count (a quadratic check would run for minutes)
    {
      const int n = 300000;
      std::string text;
      text.reserve(std::size_t(n) * 12);
      for(int i = 0; i < n; ++i)
        text += "v " + std::to_string(i % 97) + " " + std::to_string(i / 97) + " 0\n";
      text += "f";
      for(int i = 1; i <= n; ++i)
        text += " " + std::to_string(i);
      text += " 1\n";
      expect_failure("repeat_long.obj", text, n + 1, "vertex 1 appears more than once");
    }
  }
  SECTION("texture coordinates on some corners or faces only") {
    expect_failure("mixed_corners.obj", v4 + "vt 0 0\nf 1/1 2 3/1\n", 6,
                   "face mixes corners with and without texture coordinates");
    expect_failure("mixed_faces.obj",
                   v4 + "vt 0 0\nf 1/1 3/1 2/1\nf 1/1 2/1 4/1\nf 2 3 4\nf 3/1 1/1 4/1\n", 8,
                   "the face at line 6 has texture coordinates but the face at line 8 has none");
    expect_failure("mixed_faces2.obj", v4 + "vt 0 0\nf 1 3 2\nf 1/1 2/1 4/1\n", 7,
                   "the face at line 7 has texture coordinates but the face at line 6 has none");
  }
  SECTION("faces the mesh cannot hold") {
    // edge 1->2 used twice in the same direction
    expect_failure("orientation.obj", v4 + "f 1 2 3\nf 1 2 4\n", 6, "cannot be added");
    // an edge shared by three faces
    expect_failure("non_manifold.obj", v4 + "v 1 1 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", 8,
                   "cannot be added");
    // two triangles that share only vertex 1: add_face() takes both (vertex 1 is on a border
    // each time), but vertex 1 then has two fans of faces
    expect_failure("pinched.obj", v4 + "v 1 1 1\nf 1 2 3\nf 1 4 5\n", 0,
                   "vertex 1 is non-manifold: several fans of faces meet there");
  }
  SECTION("file-level problems") {
    expect_failure("empty.obj", "", 0, "the file has no face");
    expect_failure("only_v.obj", v4, 0, "the file has no face");
    expect_failure("keyword.obj", v4 + "hello 1 2 3\n", 5, "unknown keyword 'hello'");
    expect_failure("keyword2.obj", v4 + tetra_faces + "f1 2 3\n", 9, "unknown keyword 'f1'");
  }
}

TEST_CASE("OBJ and MTL writer errors", "[texture_io][errors]") {
  Mesh m;
  CIT::make_icosphere(m, 0);
  UV_map uv = fresh_uv(m);
  REQUIRE(CIT::compute_per_face_uv_atlas(m, uv));
  std::string error;
  CIT::Outcome outcome;
  const std::string missing_dir = (temp_dir() / "no_such_dir" / "x.obj").string();

  outcome = CITIO::write_OBJ_with_texture_coordinates(missing_dir, m, m.points(), uv, "", "");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_CANNOT_WRITE_FILE);
  CHECK(error == missing_dir + ": cannot open file for writing");
  outcome = CITIO::write_OBJ_polygons(missing_dir, m, m.points());
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_CANNOT_WRITE_FILE);
  CHECK(error == missing_dir + ": cannot open file for writing");
  outcome = CITIO::write_MTL(missing_dir, "m", "");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_CANNOT_WRITE_FILE);
  CHECK(error == missing_dir + ": cannot open file for writing");

  const std::string obj = temp_file("names.obj");
  outcome = CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "a.mtl", "");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_INVALID_OPTION);
  CHECK(error.find("invalid material name") != std::string::npos);
  outcome = CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "a.mtl", "a b");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(error.find("invalid material name 'a b'") != std::string::npos);
  outcome = CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "a b.mtl", "m");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(error.find("contains whitespace") != std::string::npos);
  outcome = CITIO::write_MTL(temp_file("x.mtl"), "", "");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_INVALID_OPTION);
  CHECK(error.find("invalid material name") != std::string::npos);
  outcome = CITIO::write_MTL(temp_file("x.mtl"), "m", "my texture.png");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(error.find("contains whitespace") != std::string::npos);
  CHECK_FALSE(fs::exists(obj));

  // non-finite values
  put(uv, halfedge(*faces(m).begin(), m), P2(std::nan(""), 0.));
  outcome = CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "", "");
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(outcome.error == CIT::ERROR_NON_FINITE_POINT);
  CHECK(error == obj + ": face 0 has a non-finite texture coordinate");
  m.point(*vertices(m).begin()) = K::Point_3(0., std::numeric_limits<double>::infinity(), 0.);
  outcome = CITIO::write_OBJ_polygons(obj, m, m.points());
  CHECK_FALSE(outcome.ok());
  error = outcome.message;
  CHECK(error == obj + ": vertex 0 has a non-finite coordinate");
  CHECK_FALSE(fs::exists(obj));
}

TEST_CASE("MTL file", "[texture_io]") {
  const std::string mtl = temp_file("checker.mtl");
  REQUIRE(CITIO::write_MTL(mtl, "checker", "checker.png"));
  const std::string text = read_text(mtl);
  CHECK(text.find("newmtl checker\n") != std::string::npos);
  CHECK(text.find("map_Kd checker.png\n") != std::string::npos);
  REQUIRE(CITIO::write_MTL(mtl, "plain", ""));
  CHECK(read_text(mtl).find("map_Kd") == std::string::npos);
}

// ==========================================================================================
// atlases

TEST_CASE("cylindrical atlas of a torus: axis, seams, areas, orientation", "[uv_atlas]") {
  Mesh m;
  CIT::make_torus(m, 1., 0.4, 24, 16);
  UV_map uv = fresh_uv(m);
  const CIT::Uv_atlas_result r = CIT::compute_cylindrical_uv_atlas(m, uv);
  REQUIRE(r);
  CHECK(r.axis[0] == Approx(0.).margin(1e-9));
  CHECK(r.axis[1] == Approx(0.).margin(1e-9));
  CHECK(r.axis[2] == Approx(1.));
  CHECK(std::abs(dot(r.axis, r.reference)) < 1e-9);
  CHECK(r.height_min == Approx(-0.4));
  CHECK(r.height_max == Approx(0.4));
  CHECK(r.number_of_cut_faces > 0);
  CHECK(r.number_of_axis_corners == 0);

  // seam vertices: two values whose u differ by exactly 1, same v
  const auto values = uvs_per_vertex(m, uv);
  std::size_t seam = 0;
  for(const auto& entry : values) {
    REQUIRE(entry.second.size() <= 2);
    if(entry.second.size() == 2) {
      ++seam;
      const auto a = *entry.second.begin();
      const auto b = *entry.second.rbegin();
      CHECK(b.first - a.first == Approx(1.));
      CHECK(a.second == b.second);
    }
  }
  CHECK(seam >= 16); // at least one ring of the grid

  std::size_t outer = 0, inner = 0;
  for(F f : faces(m)) {
    for(H h : halfedges_around_face(halfedge(f, m), m)) {
      CHECK(get(uv, h).x() >= 0.);
      CHECK(get(uv, h).x() < 1.5);
      CHECK(get(uv, h).y() >= 0.);
      CHECK(get(uv, h).y() <= 1.);
    }
    const double area = uv_signed_area(m, f, uv);
    CHECK(std::abs(area) > 1e-6);
    // counterclockwise iff the normal points away from the axis
    const auto [n, c] = normal_and_centroid(m, f);
    Vec3 radial{c[0], c[1], 0.};
    const double len = std::sqrt(dot(radial, radial));
    const double away = dot(n, radial) / len;
    if(away > 0.3) {
      CHECK(area > 0.);
      ++outer;
    } else if(away < -0.3) {
      CHECK(area < 0.);
      ++inner;
    }
  }
  CHECK(outer > 100);
  CHECK(inner > 50);
}

TEST_CASE("cylindrical and spherical atlases of an ellipsoid are counterclockwise", "[uv_atlas]") {
  Mesh m;
  CIT::make_ellipsoid(m, 3, 1., 1., 1.6); // elongated along z, a vertex at each pole
  UV_map uv = fresh_uv(m);
  for(int spherical = 0; spherical < 2; ++spherical) {
    INFO((spherical ? "spherical" : "cylindrical"));
    const CIT::Uv_atlas_result r = spherical ? CIT::compute_spherical_uv_atlas(m, uv)
                                             : CIT::compute_cylindrical_uv_atlas(m, uv);
    REQUIRE(r);
    CHECK(r.axis[2] == Approx(1.));
    CHECK(r.number_of_cut_faces > 0);
    CHECK(r.number_of_axis_corners == 12); // the two poles have degree 6
    double vmin = 1., vmax = 0.;
    for(F f : faces(m)) {
      CHECK(uv_signed_area(m, f, uv) > 1e-6);
      for(H h : halfedges_around_face(halfedge(f, m), m)) {
        vmin = (std::min)(vmin, get(uv, h).y());
        vmax = (std::max)(vmax, get(uv, h).y());
      }
    }
    CHECK(vmin == Approx(0.).margin(1e-12));
    CHECK(vmax == Approx(1.));
    // the poles have one value per incident face
    for(const auto& entry : uvs_per_vertex(m, uv)) {
      const K::Point_3& p = m.point(entry.first);
      if(std::abs(p.x()) < 1e-12 && std::abs(p.y()) < 1e-12)
        CHECK(entry.second.size() == 6);
    }
    CHECK(number_of_seam_vertices(m, uv) > 10);
  }
}

TEST_CASE("spherical atlas of an icosphere", "[uv_atlas]") {
  Mesh m;
  CIT::make_icosphere(m, 3);
  UV_map uv = fresh_uv(m);
  const CIT::Uv_atlas_result r = CIT::compute_spherical_uv_atlas(m, uv);
  REQUIRE(r);
  CHECK(std::sqrt(dot(r.axis, r.axis)) == Approx(1.));
  CHECK(number_of_seam_vertices(m, uv) > 0);
  // away from the poles (where the axis may cross faces), every image is counterclockwise
  std::size_t checked = 0;
  for(F f : faces(m)) {
    const auto nc = normal_and_centroid(m, f);
    const Vec3& c = nc.second;
    if(std::abs(dot(c, r.axis)) / std::sqrt(dot(c, c)) > 0.95)
      continue;
    CHECK(uv_signed_area(m, f, uv) > 1e-6);
    ++checked;
  }
  CHECK(checked > 1000);
}

TEST_CASE("per-face atlas: disjoint counterclockwise charts, every edge a seam", "[uv_atlas]") {
  Mesh m;
  CIT::make_torus(m, 1., 0.4, 10, 7);
  UV_map uv = fresh_uv(m);
  REQUIRE(CIT::compute_per_face_uv_atlas(m, uv));
  struct Box
  {
    double x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for(F f : faces(m)) {
    Box b{2., 2., -1., -1.};
    for(H h : halfedges_around_face(halfedge(f, m), m)) {
      const P2 p = get(uv, h);
      b.x0 = (std::min)(b.x0, p.x());
      b.y0 = (std::min)(b.y0, p.y());
      b.x1 = (std::max)(b.x1, p.x());
      b.y1 = (std::max)(b.y1, p.y());
    }
    CHECK(b.x0 >= 0.);
    CHECK(b.y0 >= 0.);
    CHECK(b.x1 <= 1.);
    CHECK(b.y1 <= 1.);
    CHECK(uv_signed_area(m, f, uv) > 0.);
    boxes.push_back(b);
  }
  std::size_t overlaps = 0;
  for(std::size_t i = 0; i < boxes.size(); ++i)
    for(std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Box& a = boxes[i];
      const Box& b = boxes[j];
      if(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1)
        ++overlaps;
    }
  CHECK(overlaps == 0);
  // every vertex has one value per incident face (degree 6 on this grid)
  for(const auto& entry : uvs_per_vertex(m, uv))
    CHECK(entry.second.size() == 6);

  SECTION("polygons get regular charts") {
    Mesh cube = quad_cube();
    UV_map cuv = fresh_uv(cube);
    REQUIRE(CIT::compute_per_face_uv_atlas(cube, cuv, 0.2));
    for(F f : faces(cube))
      CHECK(uv_signed_area(cube, f, cuv) > 0.);
  }
}

TEST_CASE("atlases of an empty mesh fail and leave the map untouched", "[uv_atlas]") {
  Mesh m;
  UV_map uv = fresh_uv(m);
  CHECK_FALSE(CIT::compute_cylindrical_uv_atlas(m, uv));
  CHECK_FALSE(CIT::compute_spherical_uv_atlas(m, uv));
  CHECK_FALSE(CIT::compute_per_face_uv_atlas(m, uv));
}

TEST_CASE("atlases accept std::array values", "[uv_atlas]") {
  Mesh m;
  CIT::make_icosphere(m, 1);
  auto uv = m.add_property_map<H, std::array<double, 2>>("h:uv_array").first;
  REQUIRE(CIT::compute_spherical_uv_atlas(m, uv));
  const std::string obj = temp_file("array_uv.obj");
  REQUIRE(CITIO::write_OBJ_with_texture_coordinates(obj, m, m.points(), uv, "", ""));
  Mesh r;
  auto ruv = r.add_property_map<H, std::array<double, 2>>("h:uv_array").first;
  const CITIO::OBJ_read_result read = CITIO::read_OBJ_with_texture_coordinates(obj, r, ruv);
  INFO(read.message);
  REQUIRE(read);
  CHECK(read.has_texture_coordinates);
  for(F f : faces(r))
    for(H h : halfedges_around_face(halfedge(f, r), r)) {
      // the corner of the same face and vertex in the original mesh
      const H g = halfedge(f, m);
      bool found = false;
      for(H k : halfedges_around_face(g, m))
        if(std::size_t(target(k, m)) == std::size_t(target(h, r))) {
          found = true;
          CHECK(get(uv, k) == get(ruv, h));
        }
      CHECK(found);
    }
}

// ==========================================================================================
// renderer (example helper)

#ifdef CIT_TEST_WITH_RENDERER
TEST_CASE("render_png draws a textured sphere", "[texture_io][render]") {
  Mesh m;
  CIT::make_icosphere(m, 3);
  UV_map uv = fresh_uv(m);
  REQUIRE(CIT::compute_spherical_uv_atlas(m, uv));
  cit_render::Render_mesh rm;
  for(V v : vertices(m))
    rm.positions.push_back({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
  for(F f : faces(m)) {
    std::vector<int> p;
    std::vector<std::array<double, 2>> t;
    for(H h : halfedges_around_face(halfedge(f, m), m)) {
      p.push_back(static_cast<int>(std::size_t(target(h, m))));
      t.push_back({{get(uv, h).x(), get(uv, h).y()}});
    }
    rm.polygons.push_back(p);
    rm.uvs.push_back(t);
  }
  cit_render::Render_options opt;
  opt.width = 96;
  opt.height = 64;
  opt.draw_outlines = true;
  std::string error;

  const std::string png = temp_file("sphere.png");
  REQUIRE(cit_render::render_png(png, rm, opt, error));
  CHECK(error.empty());
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(png.c_str(), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  CHECK(w == 96);
  CHECK(h == 64);
  const auto pixel = [&](int x, int y) {
    const unsigned char* p = data + 3 * (y * w + x);
    return std::array<int, 3>{{p[0], p[1], p[2]}};
  };
  CHECK(pixel(0, 0) == std::array<int, 3>{{255, 255, 255}});   // background
  CHECK(pixel(48, 32) != std::array<int, 3>{{255, 255, 255}}); // the sphere
  std::set<std::array<int, 3>> colours;
  for(int y = 0; y < h; ++y)
    for(int x = 0; x < w; ++x)
      colours.insert(pixel(x, y));
  CHECK(colours.size() > 20);
  stbi_image_free(data);

  // two views side by side, with an image texture
  const std::string texture = temp_file("checker.png");
  REQUIRE(cit_render::write_checkerboard_png(texture, 64, opt.texture, error));
  opt.texture.kind = cit_render::Texture::IMAGE;
  opt.texture.image_file = texture;
  cit_render::View back;
  back.direction = {{0., 0., 1.}};
  const std::string views = temp_file("views.png");
  REQUIRE(cit_render::render_png_views(views, rm, opt, {opt.view, back}, error));
  data = stbi_load(views.c_str(), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  CHECK(w == 192);
  CHECK(h == 64);
  stbi_image_free(data);

  // errors
  CHECK_FALSE(cit_render::render_png((temp_dir() / "no_dir" / "x.png").string(), rm, opt, error));
  CHECK(error.find("cannot write PNG file") != std::string::npos);
  opt.texture.image_file = temp_file("missing.png");
  CHECK_FALSE(cit_render::render_png(temp_file("y.png"), rm, opt, error));
  CHECK(error.find("cannot read texture image") != std::string::npos);
  opt.texture.kind = cit_render::Texture::NONE;
  rm.polygons[0][1] = 100000;
  CHECK_FALSE(cit_render::render_png(temp_file("z.png"), rm, opt, error));
  CHECK(error.find("invalid vertex index") != std::string::npos);
}
#endif
