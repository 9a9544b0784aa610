// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of demo_pairs.h: both meshes of a genus-0 and a genus-1 demo pair are closed, valid and
// of the right genus; every vertex image is a valid Face_location whose interpolated parameter
// is the parameter of its source vertex; mapping a vertex to the other mesh and locating the
// result back (with an independent brute-force search) gives the parameter back; there is no
// vertex-to-vertex image unless requested, and requested ones are mutual; the images survive a
// write/read round trip through IO/vertex_images.h.

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/demo_pairs.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace D = CIT::internal::demo_pairs;
namespace fs = std::filesystem;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using V = Mesh::Vertex_index;
using F = Mesh::Face_index;
using Location = std::pair<F, std::array<double, 3>>;
using Image_map = Mesh::Property_map<V, Location>;
using Vec3 = std::array<double, 3>;
using Vec2 = std::array<double, 2>;

constexpr double pi = CGAL_PI;

// A demo pair with its image maps, created on the empty meshes before the call.
template <std::size_t Dim>
struct Pair
{
  Mesh a, b;
  Image_map a_to_b, b_to_a;
  CIT::Demo_pair_result<Dim> result;
  double seconds = 0.;

  explicit Pair(const CIT::Demo_pair_options& options) {
    a_to_b = a.add_property_map<V, Location>("v:image", Location()).first;
    b_to_a = b.add_property_map<V, Location>("v:image", Location()).first;
    const auto start = std::chrono::steady_clock::now();
    if constexpr(Dim == 3)
      result = CIT::make_demo_pair_genus0(a, b, a_to_b, b_to_a, options);
    else
      result = CIT::make_demo_pair_genus1(a, b, a_to_b, b_to_a, options);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

CIT::Demo_pair_options options(std::size_t faces, bool equal_counts, bool offset) {
  CIT::Demo_pair_options o;
  o.target_faces = faces;
  o.equal_vertex_counts = equal_counts;
  o.offset_parameters = offset;
  return o;
}

Vec3 position(const Mesh& m, V v) {
  const K::Point_3& p = m.point(v);
  return {p.x(), p.y(), p.z()};
}

std::array<V, 3> corners(const Mesh& m, F f) {
  const auto h = m.halfedge(f);
  return {m.source(h), m.target(h), m.target(m.next(h))};
}

// ---- parameter arithmetic

double distance(const Vec3& p, const Vec3& q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

Vec3 normalized(const Vec3& p) {
  const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  return {p[0] / n, p[1] / n, p[2] / n};
}

// The representative of a - b in [-pi, pi).
double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2. * pi);
  if(d < -pi)
    d += 2. * pi;
  else if(d >= pi)
    d -= 2. * pi;
  return d;
}

// Parameter distance: chord distance for directions, max angle difference for (u, v).
double parameter_distance(const Vec3& p, const Vec3& q) { return distance(p, q); }
double parameter_distance(const Vec2& p, const Vec2& q) {
  return (std::max)(std::abs(angle_diff(p[0], q[0])), std::abs(angle_diff(p[1], q[1])));
}

// Interpolates corner parameters: normalized for directions; unwrapped around `near` for
// angles.
Vec3 interpolate(const std::array<Vec3, 3>& c, const std::array<double, 3>& w, const Vec3&) {
  Vec3 p{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int i = 0; i < 3; ++i)
      p[i] += w[k] * c[k][i];
  return normalized(p);
}
Vec2 interpolate(const std::array<Vec2, 3>& c, const std::array<double, 3>& w, const Vec2& near) {
  Vec2 p{0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int i = 0; i < 2; ++i)
      p[i] += w[k] * (near[i] + angle_diff(c[k][i], near[i]));
  return p;
}

// Parameter of a location on `m`, whose vertex parameters are `param` (indexed by vertex index).
template <class P>
P parameter_of(const Mesh& m, const std::vector<P>& param, const Location& loc, const P& near) {
  const std::array<V, 3> c = corners(m, loc.first);
  return interpolate(std::array<P, 3>{param[c[0]], param[c[1]], param[c[2]]}, loc.second, near);
}

// ---- independent brute-force location of a parameter (no acceleration, tolerant tests)

double det(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

bool brute_force_locate(const Mesh& m,
                        const std::vector<Vec3>& param,
                        const Vec3& d,
                        Location& loc) {
  for(F f : m.faces()) {
    const std::array<V, 3> c = corners(m, f);
    const Vec3 &p0 = param[c[0]], &p1 = param[c[1]], &p2 = param[c[2]];
    std::array<double, 3> w{det(p1, p2, d), det(p2, p0, d), det(p0, p1, d)};
    if(*std::min_element(w.begin(), w.end()) < -1e-14)
      continue;
    const double s = w[0] + w[1] + w[2];
    loc = Location(f, {w[0] / s, w[1] / s, w[2] / s});
    return true;
  }
  return false;
}

bool brute_force_locate(const Mesh& m,
                        const std::vector<Vec2>& param,
                        const Vec2& uv,
                        Location& loc) {
  for(F f : m.faces()) {
    const std::array<V, 3> c = corners(m, f);
    std::array<Vec2, 3> q;
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 2; ++i)
        q[k][i] = angle_diff(param[c[k]][i], uv[i]); // relative to uv
    const auto cross = [](const Vec2& a, const Vec2& b, const Vec2& p) {
      return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    };
    const Vec2 o{0., 0.};
    const double area = cross(q[0], q[1], q[2]); // twice the (u, v) area
    // every face of a torus grid has the (u, v) area 2 pi^2 / #vertices; others are wrapped
    const double expected = 4. * pi * pi / static_cast<double>(num_vertices(m));
    if(!(std::abs(area - expected) <= 1e-6 * expected))
      continue;
    const std::array<double, 3> w{cross(q[1], q[2], o) / area, cross(q[2], q[0], o) / area,
                                  cross(q[0], q[1], o) / area};
    if(*std::min_element(w.begin(), w.end()) < -1e-12)
      continue;
    loc = Location(f, w);
    return true;
  }
  return false;
}

// ---- checks

// Closed, valid, connected triangle mesh with Euler characteristic `chi`.
void check_surface(const Mesh& m, long long chi) {
  REQUIRE(m.is_valid(false));
  REQUIRE(CGAL::is_triangle_mesh(m));
  REQUIRE(CGAL::is_closed(m));
  CHECK(static_cast<long long>(num_vertices(m)) - static_cast<long long>(num_edges(m)) +
            static_cast<long long>(num_faces(m)) ==
        chi);
  std::vector<bool> seen(num_vertices(m), false);
  std::vector<V> stack{*m.vertices().begin()};
  seen[stack.back()] = true;
  std::size_t reached = 1;
  while(!stack.empty()) {
    const V v = stack.back();
    stack.pop_back();
    for(V w : vertices_around_target(m.halfedge(v), m))
      if(!seen[w]) {
        seen[w] = true;
        ++reached;
        stack.push_back(w);
      }
  }
  CHECK(reached == num_vertices(m));
}

// Every image is a face location with weights in [0, 1] summing to 1, whose interpolated
// parameter is the source vertex parameter; returns the number of vertex images.
template <class P>
std::size_t check_images(const Mesh& source,
                         const std::vector<P>& source_param,
                         const Mesh& target,
                         const std::vector<P>& target_param,
                         const Image_map& images) {
  std::size_t vertex_images = 0, bad_weights = 0, bad_parameter = 0;
  double worst = 0.;
  for(V v : source.vertices()) {
    const Location& loc = images[v];
    REQUIRE(loc.first != Mesh::null_face());
    REQUIRE(std::size_t(loc.first) < target.number_of_faces());
    double sum = 0.;
    for(double w : loc.second) {
      if(!(w >= 0. && w <= 1.))
        ++bad_weights;
      sum += w;
      if(w == 1.)
        ++vertex_images;
    }
    if(!(std::abs(sum - 1.) <= 1e-12))
      ++bad_weights;
    const double e = parameter_distance(parameter_of(target, target_param, loc, source_param[v]),
                                        source_param[v]);
    worst = (std::max)(worst, e);
    if(!(e <= 1e-9))
      ++bad_parameter;
  }
  INFO("largest parameter error " << worst);
  CHECK(bad_weights == 0);
  CHECK(bad_parameter == 0);
  return vertex_images;
}

// Maps every vertex of A to B, reads off the parameter there and locates it back in A by brute
// force: the parameter of that point is the vertex's parameter.
template <class P>
void check_composition(const Mesh& a,
                       const std::vector<P>& param_a,
                       const Mesh& b,
                       const std::vector<P>& param_b,
                       const Image_map& a_to_b) {
  std::size_t not_found = 0, bad = 0;
  for(V v : a.vertices()) {
    const P on_b = parameter_of(b, param_b, a_to_b[v], param_a[v]);
    Location back;
    if(!brute_force_locate(a, param_a, on_b, back)) {
      ++not_found;
      continue;
    }
    if(!(parameter_distance(parameter_of(a, param_a, back, on_b), param_a[v]) <= 1e-9))
      ++bad;
  }
  CHECK(not_found == 0);
  CHECK(bad == 0);
}

// No vertex of A has (nearly) the parameter of a vertex of B.
template <class P>
double min_parameter_distance(const std::vector<P>& pa, const std::vector<P>& pb) {
  double best = 1e300;
  for(const P& p : pa)
    for(const P& q : pb)
      best = (std::min)(best, parameter_distance(p, q));
  return best;
}

// Vertex images are mutual: A's v -> B's w exactly iff B's w -> A's v exactly.
void check_vertex_pairs_mutual(const Mesh& a,
                               const Mesh& b,
                               const Image_map& a_to_b,
                               const Image_map& b_to_a) {
  const auto vertex_image = [](const Mesh& target, const Location& loc, V& w) {
    for(int k = 0; k < 3; ++k)
      if(loc.second[k] == 1.) {
        w = corners(target, loc.first)[k];
        return true;
      }
    return false;
  };
  std::size_t broken = 0;
  for(V v : a.vertices()) {
    V w, back;
    if(vertex_image(b, a_to_b[v], w) && !(vertex_image(a, b_to_a[w], back) && back == v))
      ++broken;
  }
  for(V w : b.vertices()) {
    V v, back;
    if(vertex_image(a, b_to_a[w], v) && !(vertex_image(b, a_to_b[v], back) && back == w))
      ++broken;
  }
  CHECK(broken == 0);
}

// Writes both maps, reads them back without snapping, checks the vertex pairs and parameters.
template <class P>
void check_round_trip(const Mesh& a,
                      const std::vector<P>& pa,
                      const Mesh& b,
                      const std::vector<P>& pb,
                      const Image_map& a_to_b,
                      const Image_map& b_to_a) {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() /
                       ("cit_test_demo_pairs_" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir);
  const std::string fa = (dir / "AtoB.txt").string(), fb = (dir / "BtoA.txt").string();
  REQUIRE(CIT::IO::write_vertex_images(fa, a, b, a_to_b));
  REQUIRE(CIT::IO::write_vertex_images(fb, b, a, b_to_a));

  Mesh a2 = a, b2 = b;
  Image_map ra = a2.add_property_map<V, Location>("v:read", Location()).first;
  Image_map rb = b2.add_property_map<V, Location>("v:read", Location()).first;
  CIT::IO::Vertex_image_options no_snap;
  no_snap.snap_threshold = 0.;
  const CIT::IO::Vertex_image_read_result r1 = CIT::IO::read_vertex_images(fa, a2, b2, ra, no_snap);
  const CIT::IO::Vertex_image_read_result r2 = CIT::IO::read_vertex_images(fb, b2, a2, rb, no_snap);
  std::error_code ec;
  fs::remove_all(dir, ec);
  REQUIRE(r1.ok());
  REQUIRE(r2.ok());
  CHECK(CIT::IO::check_vertex_pair_consistency(r1, r2).ok());
  check_images(a2, pa, b2, pb, ra);
  check_images(b2, pb, a2, pa, rb);
}

template <std::size_t Dim>
void check_pair(const Pair<Dim>& p, long long chi, bool expect_vertex_images) {
  INFO(p.result.description);
  check_surface(p.a, chi);
  check_surface(p.b, chi);
  REQUIRE(p.result.parameters_a.size() == num_vertices(p.a));
  REQUIRE(p.result.parameters_b.size() == num_vertices(p.b));
  const std::size_t va =
      check_images(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  const std::size_t vb =
      check_images(p.b, p.result.parameters_b, p.a, p.result.parameters_a, p.b_to_a);
  CHECK(va == p.result.vertex_images_a_to_b);
  CHECK(vb == p.result.vertex_images_b_to_a);
  CHECK(va == vb);
  check_vertex_pairs_mutual(p.a, p.b, p.a_to_b, p.b_to_a);
  if(expect_vertex_images) {
    CHECK(va > 0);
  } else {
    CHECK(va == 0);
    CHECK(min_parameter_distance(p.result.parameters_a, p.result.parameters_b) > 1e-6);
  }
}

// Max distance between the image of a vertex of A on B and B's surface point with the same
// parameter (the piecewise-linear approximation error).
template <std::size_t Dim, class Position>
double geometric_error(const Pair<Dim>& p, Position position_b) {
  double worst = 0.;
  for(V v : p.a.vertices()) {
    const Location& loc = p.a_to_b[v];
    const std::array<V, 3> c = corners(p.b, loc.first);
    Vec3 q{0., 0., 0.};
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i)
        q[i] += loc.second[k] * position(p.b, c[k])[i];
    worst = (std::max)(worst, distance(q, position_b(p.result.parameters_a[v])));
  }
  return worst;
}

template <std::size_t Dim, class PositionA, class PositionB>
void check_positions(const Pair<Dim>& p, PositionA position_a, PositionB position_b) {
  double worst = 0.;
  for(V v : p.a.vertices())
    worst = (std::max)(worst, distance(position(p.a, v), position_a(p.result.parameters_a[v])));
  for(V v : p.b.vertices())
    worst = (std::max)(worst, distance(position(p.b, v), position_b(p.result.parameters_b[v])));
  CHECK(worst < 1e-12);
}

} // namespace

TEST_CASE("genus-0 demo pair: default options", "[demo_pairs]") {
  Pair<3> p(CIT::Demo_pair_options{});
  INFO(p.result.description);
  CHECK(num_faces(p.a) == 2000);
  CHECK(std::abs(double(num_faces(p.b)) - 2000.) < 200.);
  CHECK(num_vertices(p.a) != num_vertices(p.b));
  check_pair(p, 2, false);
  check_positions(p, D::genus0_position_a, D::genus0_position_b);
  check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  check_composition(p.b, p.result.parameters_b, p.a, p.result.parameters_a, p.b_to_a);
  const double e = geometric_error(p, D::genus0_position_b);
  INFO("geometric error " << e);
  CHECK(e < 0.02);
  check_round_trip(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b, p.b_to_a);
}

TEST_CASE("genus-1 demo pair: default options", "[demo_pairs]") {
  Pair<2> p(CIT::Demo_pair_options{});
  INFO(p.result.description);
  CHECK(std::abs(double(num_faces(p.a)) - 2000.) < 200.);
  CHECK(std::abs(double(num_faces(p.b)) - 2000.) < 200.);
  CHECK(num_vertices(p.a) != num_vertices(p.b));
  check_pair(p, 0, false);
  check_positions(p, D::genus1_position_a, D::genus1_position_b);
  check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  check_composition(p.b, p.result.parameters_b, p.a, p.result.parameters_a, p.b_to_a);
  const double e = geometric_error(p, D::genus1_position_b);
  INFO("geometric error " << e);
  CHECK(e < 0.02);
  check_round_trip(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b, p.b_to_a);
}

TEST_CASE("demo pairs with equal vertex counts", "[demo_pairs]") {
  SECTION("genus 0") {
    Pair<3> p(options(3000, true, true));
    CHECK(num_vertices(p.a) == num_vertices(p.b));
    check_pair(p, 2, false);
    check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  }
  SECTION("genus 1") {
    Pair<2> p(options(3000, true, true));
    CHECK(num_vertices(p.a) == num_vertices(p.b));
    check_pair(p, 0, false);
    check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  }
}

TEST_CASE("demo pairs with requested vertex coincidences", "[demo_pairs]") {
  SECTION("genus 0, same tessellation: every image is a vertex") {
    Pair<3> p(options(500, true, false));
    check_pair(p, 2, true);
    CHECK(p.result.vertex_images_a_to_b == num_vertices(p.a));
    check_round_trip(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b, p.b_to_a);
  }
  SECTION("genus 0, different tessellations") {
    Pair<3> p(options(500, false, false));
    check_pair(p, 2, p.result.vertex_images_a_to_b > 0);
    check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
  }
  SECTION("genus 1: the grids share the vertex (0, 0) and more") {
    Pair<2> p(options(2000, false, false));
    check_pair(p, 0, true);
    check_composition(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b);
    check_round_trip(p.a, p.result.parameters_a, p.b, p.result.parameters_b, p.a_to_b, p.b_to_a);
  }
}

TEST_CASE("demo pairs of about 10k faces", "[demo_pairs]") {
  Pair<3> s(options(10000, false, true));
  check_pair(s, 2, false);
  CHECK(std::abs(double(num_faces(s.a)) - 10000.) < 1000.);
  Pair<2> t(options(10000, false, true));
  check_pair(t, 0, false);
  CHECK(std::abs(double(num_faces(t.a)) - 10000.) < 1000.);
  std::cout << "demo pairs of ~10k faces: genus 0 built in " << s.seconds * 1e3 << " ms ("
            << s.result.description << "); genus 1 built in " << t.seconds * 1e3 << " ms ("
            << t.result.description << ")" << std::endl;
}

TEST_CASE("demo pairs of tiny meshes", "[demo_pairs]") {
  Pair<3> s(options(20, false, true));
  check_pair(s, 2, false);
  check_composition(s.a, s.result.parameters_a, s.b, s.result.parameters_b, s.a_to_b);
  Pair<2> t(options(20, false, true));
  check_pair(t, 0, false);
  check_composition(t.a, t.result.parameters_a, t.b, t.result.parameters_b, t.a_to_b);
}

TEST_CASE("torus grid location with a non-integer twist and phases", "[demo_pairs]") {
  for(double twist : {0., 1.7, -2.4}) {
    D::Scratch_mesh m;
    std::vector<Vec2> uv;
    CIT::make_torus(m, 1., 0.4, 11, 7, twist, &uv);
    const D::Soup soup = D::soup_of(m);
    D::Torus_grid grid;
    grid.nu = 11;
    grid.nv = 7;
    grid.twist = twist;
    grid.phase_u = 0.3;
    grid.phase_v = -1.1;
    for(Vec2& p : uv)
      p = {D::wrap_angle(p[0] + grid.phase_u), D::wrap_angle(p[1] + grid.phase_v)};
    const D::Torus_locator locator(grid, uv, soup.triangles);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> angle(-10., 10.);
    std::size_t bad = 0;
    for(int n = 0; n < 20000; ++n) {
      const Vec2 q{angle(gen), angle(gen)};
      const D::Located l = locator.locate(q);
      std::array<Vec2, 3> c;
      for(int k = 0; k < 3; ++k)
        c[k] = uv[soup.triangles[l.face][k]];
      const Vec2 r = interpolate(c, l.weights, q);
      double sum = 0.;
      for(double w : l.weights) {
        sum += w;
        if(!(w >= 0. && w <= 1.))
          ++bad;
      }
      if(!(std::abs(sum - 1.) <= 1e-12) || !(parameter_distance(r, q) <= 1e-9))
        ++bad;
    }
    INFO("twist " << twist);
    CHECK(bad == 0);
  }
}

TEST_CASE("sphere location of random directions", "[demo_pairs]") {
  D::Scratch_mesh m;
  CIT::make_sphere_with_faces(m, 3000);
  D::Soup soup = D::soup_of(m);
  for(Vec3& d : soup.points)
    d = D::rotate(d);
  D::Sphere_locator locator(soup.points, soup.triangles);
  std::mt19937 gen(3);
  std::normal_distribution<double> normal;
  std::size_t bad = 0;
  for(int n = 0; n < 20000; ++n) {
    const Vec3 q = normalized(Vec3{normal(gen), normal(gen), normal(gen)});
    const D::Located l = locator.locate(q);
    std::array<Vec3, 3> c;
    for(int k = 0; k < 3; ++k)
      c[k] = soup.points[soup.triangles[l.face][k]];
    if(!(distance(interpolate(c, l.weights, q), q) <= 1e-9))
      ++bad;
    // exact containment
    for(int k = 0; k < 3; ++k)
      if(D::orientation_sign(c[k], c[(k + 1) % 3], q) == CGAL::NEGATIVE)
        ++bad;
  }
  CHECK(bad == 0);
  // vertex directions themselves are located exactly on the vertex
  std::size_t not_vertex = 0;
  for(const Vec3& d : soup.points) {
    const D::Located l = locator.locate(d);
    if(std::max({l.weights[0], l.weights[1], l.weights[2]}) != 1.)
      ++not_vertex;
  }
  CHECK(not_vertex == 0);
}
