// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the procedural mesh generators: every mesh is a closed, valid, manifold triangle mesh
// with the documented face count and Euler characteristic, outward oriented and free of
// degenerate faces; parameters (uv, directions) reproduce the vertex positions.

#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace PMP = CGAL::Polygon_mesh_processing;

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

namespace {

constexpr double pi = CGAL_PI;

template <typename Mesh>
std::array<double, 3> position(const Mesh& m, typename Mesh::Vertex_index v) {
  const auto& p = m.point(v);
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// Closed, valid, manifold triangle mesh with the expected counts, no degenerate face and a
// positive enclosed volume.
template <typename Mesh>
void check_closed_surface(const Mesh& m,
                          long long euler_characteristic,
                          std::size_t expected_faces) {
  REQUIRE(m.is_valid(false));
  REQUIRE(CGAL::is_triangle_mesh(m));
  REQUIRE(CGAL::is_closed(m));
  CHECK(num_faces(m) == expected_faces);
  const long long chi = static_cast<long long>(num_vertices(m)) -
                        static_cast<long long>(num_edges(m)) + static_cast<long long>(num_faces(m));
  CHECK(chi == euler_characteristic);

  // Manifold vertices: the umbrella around each vertex holds all its incoming halfedges.
  std::vector<std::size_t> incoming(num_vertices(m), 0);
  for(auto h : halfedges(m))
    ++incoming[target(h, m).idx()];
  std::size_t non_manifold = 0, isolated = 0;
  for(auto v : vertices(m)) {
    if(m.is_isolated(v)) {
      ++isolated;
      continue;
    }
    std::size_t umbrella = 0;
    for(auto h : CGAL::halfedges_around_target(v, m)) {
      CGAL_USE(h);
      ++umbrella;
    }
    if(umbrella != incoming[v.idx()])
      ++non_manifold;
  }
  CHECK(isolated == 0);
  CHECK(non_manifold == 0);

  std::size_t degenerate = 0;
  for(auto f : faces(m))
    if(PMP::is_degenerate_triangle_face(f, m))
      ++degenerate;
  CHECK(degenerate == 0);

  CHECK(CGAL::to_double(PMP::volume(m)) > 0.);
}

// Every face is positively oriented as seen from the origin (exact predicate): with the Euler
// characteristic and closedness this proves a star-shaped, embedded, outward-oriented sphere.
template <typename Mesh>
std::size_t count_faces_not_facing_out_from_origin(const Mesh& m) {
  using Point = typename Mesh::Point;
  const Point origin(CGAL::ORIGIN);
  std::size_t bad = 0;
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    const Point& p = m.point(source(h, m));
    const Point& q = m.point(target(h, m));
    const Point& r = m.point(target(next(h, m), m));
    if(CGAL::orientation(origin, p, q, r) != CGAL::POSITIVE)
      ++bad;
  }
  return bad;
}

template <typename Mesh>
double min_angle_degrees(const Mesh& m, typename Mesh::Face_index f) {
  std::array<std::array<double, 3>, 3> c;
  int i = 0;
  for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
    c[i++] = position(m, v);
  double best = 180.;
  for(int k = 0; k < 3; ++k) {
    const auto& a = c[k];
    const auto& b = c[(k + 1) % 3];
    const auto& d = c[(k + 2) % 3];
    double u[3], w[3];
    for(int x = 0; x < 3; ++x) {
      u[x] = b[x] - a[x];
      w[x] = d[x] - a[x];
    }
    const double uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
    const double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                          u[0] * w[1] - u[1] * w[0]};
    const double n = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    best = (std::min)(best, std::atan2(n, uw) * 180. / pi);
  }
  return best;
}

template <typename Mesh>
bool same_points(const Mesh& a, const Mesh& b) {
  if(num_vertices(a) != num_vertices(b))
    return false;
  for(auto v : vertices(a))
    if(position(a, v) != position(b, v))
      return false;
  return true;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double norm(const std::array<double, 3>& a) { return distance(a, {0., 0., 0.}); }

// Torus faces point away from the core circle of radius R in the xy plane.
template <typename Mesh>
std::size_t count_torus_faces_facing_in(const Mesh& m, double R) {
  std::size_t bad = 0;
  for(auto f : faces(m)) {
    std::array<std::array<double, 3>, 3> c;
    int i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      c[i++] = position(m, v);
    double u[3], w[3], g[3];
    for(int x = 0; x < 3; ++x) {
      u[x] = c[1][x] - c[0][x];
      w[x] = c[2][x] - c[0][x];
      g[x] = (c[0][x] + c[1][x] + c[2][x]) / 3.;
    }
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    const double rho = std::sqrt(g[0] * g[0] + g[1] * g[1]);
    const double core[3] = {R * g[0] / rho, R * g[1] / rho, 0.};
    const double out = n[0] * (g[0] - core[0]) + n[1] * (g[1] - core[1]) + n[2] * (g[2] - core[2]);
    if(!(out > 0.))
      ++bad;
  }
  return bad;
}

} // namespace

TEMPLATE_TEST_CASE("icosphere", "[generators]", Epick, Epeck) {
  using Mesh = CGAL::Surface_mesh<typename TestType::Point_3>;
  std::size_t expected_faces = 20;
  for(unsigned int s = 0; s <= 3; ++s, expected_faces *= 4) {
    Mesh m;
    std::vector<std::array<double, 3>> dirs;
    CIT::make_icosphere(m, s, 2., &dirs);
    check_closed_surface(m, 2, expected_faces);
    CHECK(num_vertices(m) == expected_faces / 2 + 2);
    CHECK(count_faces_not_facing_out_from_origin(m) == 0);
    REQUIRE(dirs.size() == num_vertices(m));
    double worst = 0.;
    for(auto v : vertices(m)) {
      const auto p = position(m, v);
      const auto& d = dirs[v.idx()];
      worst = (std::max)(worst, std::abs(norm(p) - 2.));
      worst = (std::max)(worst, distance(p, {2. * d[0], 2. * d[1], 2. * d[2]}));
    }
    CHECK(worst < 1e-12);
  }
  Mesh m;
  CIT::make_icosphere(m, 3);
  CHECK(CGAL::to_double(PMP::volume(m)) == Approx(4. * pi / 3.).epsilon(0.02));
}

TEMPLATE_TEST_CASE("ellipsoid and bumpy sphere", "[generators]", Epick, Epeck) {
  using Mesh = CGAL::Surface_mesh<typename TestType::Point_3>;
  Mesh m;
  std::vector<std::array<double, 3>> dirs;
  CIT::make_ellipsoid(m, 3, 1.5, 1., 0.5, &dirs);
  check_closed_surface(m, 2, 1280);
  CHECK(count_faces_not_facing_out_from_origin(m) == 0);
  CHECK(CGAL::to_double(PMP::volume(m)) == Approx(4. * pi / 3. * 0.75).epsilon(0.02));
  REQUIRE(dirs.size() == num_vertices(m));
  double worst = 0.;
  for(auto v : vertices(m)) {
    const auto& d = dirs[v.idx()];
    worst = (std::max)(worst, std::abs(norm(d) - 1.));
    worst = (std::max)(worst, distance(position(m, v), {1.5 * d[0], d[1], 0.5 * d[2]}));
  }
  CHECK(worst < 1e-12);

  Mesh bumpy;
  std::vector<std::array<double, 3>> bumpy_dirs;
  CIT::make_bumpy_sphere(bumpy, 3, 0.3, 4., &bumpy_dirs);
  check_closed_surface(bumpy, 2, 1280);
  CHECK(count_faces_not_facing_out_from_origin(bumpy) == 0);
  CHECK(bumpy_dirs == dirs); // same icosphere parameter
  double rmin = 10., rmax = 0., worst_dir = 0.;
  for(auto v : vertices(bumpy)) {
    const auto p = position(bumpy, v);
    const double r = norm(p);
    rmin = (std::min)(rmin, r);
    rmax = (std::max)(rmax, r);
    const auto& d = bumpy_dirs[v.idx()];
    worst_dir = (std::max)(worst_dir, distance(p, {r * d[0], r * d[1], r * d[2]}));
  }
  CHECK(worst_dir < 1e-12);
  CHECK(rmin < 0.9); // really bumpy: not a sphere
  CHECK(rmax > 1.1);
}

TEMPLATE_TEST_CASE("torus", "[generators]", Epick, Epeck) {
  using Mesh = CGAL::Surface_mesh<typename TestType::Point_3>;
  const double R = 1., r = 0.35;
  for(double twist : {0., 0.5, 3., -2.7}) {
    CAPTURE(twist);
    Mesh m;
    std::vector<std::array<double, 2>> uv;
    CIT::make_torus(m, R, r, 24, 12, twist, &uv);
    check_closed_surface(m, 0, 2 * 24 * 12);
    CHECK(num_vertices(m) == 24 * 12);
    CHECK(count_torus_faces_facing_in(m, R) == 0);
    // The inscribed 24 x 12 polyhedron loses about 6% of the smooth volume.
    CHECK(CGAL::to_double(PMP::volume(m)) == Approx(2. * pi * pi * R * r * r).epsilon(0.08));
    REQUIRE(uv.size() == num_vertices(m));
    double worst = 0.;
    bool in_range = true;
    for(auto v : vertices(m)) {
      const double u = uv[v.idx()][0], w = uv[v.idx()][1];
      in_range = in_range && u >= 0. && u < 2. * pi && w >= 0. && w < 2. * pi;
      const std::array<double, 3> p{(R + r * std::cos(w)) * std::cos(u),
                                    (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)};
      worst = (std::max)(worst, distance(position(m, v), p));
    }
    CHECK(in_range);
    CHECK(worst < 1e-12);
  }

  // The smallest grids are still valid combinatorial tori (no repeated edge).
  for(double twist : {0., 1., 1.5}) {
    Mesh small;
    CIT::make_torus(small, R, r, 3, 3, twist);
    check_closed_surface(small, 0, 18);
  }

  Mesh plain, twisted;
  CIT::make_torus(plain, R, r, 24, 12);
  CIT::make_torus(twisted, R, r, 24, 12, 0.5);
  CHECK_FALSE(same_points(plain, twisted));
}

TEMPLATE_TEST_CASE("sliver mesh", "[generators]", Epick, Epeck) {
  using Mesh = CGAL::Surface_mesh<typename TestType::Point_3>;
  for(std::size_t n : {8, 64, 128, 240}) {
    CAPTURE(n);
    const std::size_t rings = (std::max)(std::size_t(2), n / 40 > 1 ? n / 40 - 1 : 0);
    Mesh m;
    CIT::make_sliver_mesh(m, n, 42u);
    check_closed_surface(m, 2, 2 * n * rings);
    CHECK(num_vertices(m) == n * rings + 2);
    CHECK(count_faces_not_facing_out_from_origin(m) == 0);
    if(n >= 64) {
      std::size_t skinny = 0;
      double smallest = 180.;
      for(auto f : faces(m)) {
        const double a = min_angle_degrees(m, f);
        smallest = (std::min)(smallest, a);
        if(a < 5.)
          ++skinny;
      }
      CAPTURE(skinny, smallest);
      CHECK(10 * skinny >= num_faces(m));
      if(n >= 128)
        CHECK(10 * skinny >= 8 * num_faces(m));
      CHECK(smallest > 0.);
    }
  }
}

TEST_CASE("generators are deterministic", "[generators]") {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh a, b;
  CIT::make_sliver_mesh(a, 128, 7u);
  CIT::make_sliver_mesh(b, 128, 7u);
  CHECK(same_points(a, b));
  CIT::make_sliver_mesh(b, 128, 8u);
  CHECK_FALSE(same_points(a, b));

  CIT::make_sphere_with_faces(a, 3000);
  CIT::make_sphere_with_faces(b, 3000);
  CHECK(same_points(a, b));

  // The output is cleared first: reusing a mesh gives the same result as a fresh one.
  Mesh fresh;
  CIT::make_icosphere(a, 2);
  CIT::make_icosphere(fresh, 2);
  CHECK(same_points(a, fresh));
  CHECK(num_faces(a) == 320);
}

TEST_CASE("generators with a target face count", "[generators]") {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  for(std::size_t target : {12, 100, 2000, 10000, 50000, 200000}) {
    CAPTURE(target);
    const double tolerance = target >= 10000 ? 0.015 : 0.15;
    Mesh sphere;
    std::vector<std::array<double, 3>> dirs;
    CIT::make_sphere_with_faces(sphere, target, 3., &dirs);
    const std::size_t fs = num_faces(sphere);
    CHECK(static_cast<double>(fs) == Approx(static_cast<double>(target)).epsilon(tolerance));
    check_closed_surface(sphere, 2, fs);
    CHECK(count_faces_not_facing_out_from_origin(sphere) == 0);
    REQUIRE(dirs.size() == num_vertices(sphere));
    double worst = 0.;
    for(auto v : vertices(sphere)) {
      const auto& d = dirs[v.idx()];
      worst = (std::max)(worst, distance(position(sphere, v), {3. * d[0], 3. * d[1], 3. * d[2]}));
    }
    CHECK(worst < 1e-12);
    if(target >= 2000) {
      double smallest = 180.;
      for(auto f : faces(sphere))
        smallest = (std::min)(smallest, min_angle_degrees(sphere, f));
      CHECK(smallest > 25.); // well shaped
    }

    if(target >= 18) {
      Mesh torus;
      std::vector<std::array<double, 2>> uv;
      CIT::make_torus_with_faces(torus, target, 1., 0.4, 0., &uv);
      const std::size_t ft = num_faces(torus);
      CHECK(static_cast<double>(ft) == Approx(static_cast<double>(target)).epsilon(tolerance));
      check_closed_surface(torus, 0, ft);
      CHECK(count_torus_faces_facing_in(torus, 1.) == 0);
      CHECK(uv.size() == num_vertices(torus));
    }
  }
}

#ifndef CGAL_NO_PRECONDITIONS
TEST_CASE("generator preconditions", "[generators]") {
  using Mesh = CGAL::Surface_mesh<Epick::Point_3>;
  Mesh m;
  REQUIRE_THROWS_AS(CIT::make_torus(m, 0.5, 1., 10, 10), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_torus(m, 1., 0.5, 2, 10), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_icosphere(m, 2, -1.), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_ellipsoid(m, 2, 1., 0., 1.), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_bumpy_sphere(m, 2, 1.5), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_sliver_mesh(m, 4, 1u), CGAL::Precondition_exception);
  REQUIRE_THROWS_AS(CIT::make_sphere_with_faces(m, 4), CGAL::Precondition_exception);
}
#endif
