// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CIT_SUPPORT_DEMO_PAIRS_H
#define CIT_SUPPORT_DEMO_PAIRS_H

// Support code of the tests, benchmarks, examples and cit_map (support/README.md): not part of
// the installed package.
//
/// \file demo_pairs.h
/// Built-in pairs of differently tessellated, non-isometric closed surfaces with exact vertex
/// images, for demos, tests and benchmarks that need two compatible inputs but no data files.
///
/// Both surfaces of a pair are images of one parameter domain (the unit sphere for genus 0, the
/// square torus \f$[0, 2\pi)^2\f$ for genus 1) under two different embeddings, and each mesh is a
/// triangulation of that domain: a vertex has a parameter, a point of a face has the parameter
/// interpolated linearly from its corners (for the sphere: the interpolated point of the
/// triangle spanned by the corners' unit directions, projected radially back on the sphere). The
/// image of a vertex of one mesh is the point of the other mesh with the same parameter, as a
/// PMP `Face_location` (weight 0 belongs to `source(halfedge(f))`, weight 1 to
/// `target(halfedge(f))`, weight 2 to `target(next(halfedge(f)))`, the convention of
/// `IO::write_vertex_images()`). The two image maps are thus inverse to each other up to the
/// piecewise-linear approximation of the parameterization.

#include <cit_support/generators.h>

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/enum.h>
#include <CGAL/use.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// holds the settings of `make_demo_pair_genus0()` and `make_demo_pair_genus1()`.
struct Demo_pair_options
{
  /// sets the approximate number of faces of each mesh of the pair. Must be at least 20.
  std::size_t target_faces = 2000;

  /// if `true`, the two meshes get the same number of vertices (and faces); by default their
  /// vertex counts differ.
  bool equal_vertex_counts = false;

  /// if `true` (the default), the tessellation of the second mesh is moved in the parameter
  /// domain by a fixed irrational rotation (genus 0) or by fractions of a grid cell in
  /// \f$u\f$ and \f$v\f$ (genus 1), so that no vertex of one mesh has the parameter of a vertex
  /// of the other and no image is a vertex-to-vertex image. If `false`, vertices whose parameters
  /// coincide (within \f$10^{-10}\f$) are mapped to each other exactly: their images have weight
  /// exactly 1 at the other vertex, in both directions, and are merged pairs for the compatible
  /// intrinsic triangulation code.
  bool offset_parameters = true;
};

/// reports the parameterization of a demo pair built by `make_demo_pair_genus0()` (with
/// `Dimension == 3`: unit directions) or `make_demo_pair_genus1()` (with `Dimension == 2`:
/// angles \f$(u, v) \in [0, 2\pi)^2\f$).
///
/// \tparam Dimension the number of coordinates of a parameter.
template <std::size_t Dimension>
struct Demo_pair_result
{
  /// the parameter of every vertex of the first mesh A, in the order of `vertices(a)`.
  std::vector<std::array<double, Dimension>> parameters_a;
  /// the parameter of every vertex of the second mesh B, in the order of `vertices(b)`.
  std::vector<std::array<double, Dimension>> parameters_b;
  /// the number of vertices of A whose image is a vertex of B (weight exactly 1).
  std::size_t vertex_images_a_to_b = 0;
  /// the number of vertices of B whose image is a vertex of A (weight exactly 1).
  std::size_t vertex_images_b_to_a = 0;
  /// a one-line human readable description of the two meshes.
  std::string description;
};

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace demo_pairs {

using internal::pi; // CGAL_PI (internal/triangulation.h)
using internal::two_pi;

using Vec3 = std::array<double, 3>;
using Vec2 = std::array<double, 2>;
using Triangle = std::array<std::size_t, 3>;

constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

// Two parameters closer than this (chord distance of unit directions, or angle difference in
// both u and v) are the same parameter: the image is then snapped to the vertex. The test is
// symmetric, so that snapped images are mutual.
constexpr double coincidence_tolerance = 1e-10;

// ---- small vector helpers

// dot product, normalization and squared distance: those of the mesh generators
using generators::dot;
using generators::normalized;
using generators::squared_distance;

// Computed as cross product then dot product: swapping a and b negates the result exactly.
inline double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return dot(n, c);
}

// Exact sign of det(a, b, c), i.e. of the side of the plane through the origin, a and b on which
// c lies.
inline CGAL::Sign orientation_sign(const Vec3& a, const Vec3& b, const Vec3& c) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using P = K::Point_3;
  return CGAL::orientation(P(0., 0., 0.), P(a[0], a[1], a[2]), P(b[0], b[1], b[2]),
                           P(c[0], c[1], c[2]));
}

// Reduces an angle to [0, 2pi).
inline double wrap_angle(double a) {
  double r = std::fmod(a, two_pi);
  if(r < 0.)
    r += two_pi;
  if(r >= two_pi)
    r = 0.;
  return r;
}

// The representative of a - b in [-pi, pi).
inline double angle_difference(double a, double b) {
  double d = std::fmod(a - b, two_pi);
  if(d < -pi)
    d += two_pi;
  else if(d >= pi)
    d -= two_pi;
  return d;
}

// A fixed rotation of irrational angle (1 radian) about the axis (1, sqrt 2, sqrt 3): no
// rotated vertex of a tessellation built from rational data lands on a vertex of another one.
inline Vec3 rotate(const Vec3& p) {
  const Vec3 k = normalized(Vec3{1., std::sqrt(2.), std::sqrt(3.)});
  const double c = std::cos(1.), s = std::sin(1.);
  const Vec3 kxp{k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]};
  const double kp = dot(k, p);
  Vec3 r;
  for(int i = 0; i < 3; ++i)
    r[i] = p[i] * c + kxp[i] * s + k[i] * kp * (1. - c);
  return normalized(r);
}

// ---- the embeddings of the parameter domains (documented with the public functions)

inline Vec3 genus0_position_a(const Vec3& d) { return Vec3{1.35 * d[0], 1.0 * d[1], 0.8 * d[2]}; }

inline Vec3 genus0_position_b(const Vec3& d) {
  const double r = 1. + 0.15 * std::sin(3. * d[0]) * std::sin(3. * d[1]) * std::sin(3. * d[2]);
  return Vec3{0.95 * r * d[0], 1.1 * r * d[1], 1.2 * r * d[2]};
}

constexpr double torus_a_major = 1.0, torus_a_minor = 0.4, torus_a_twist = 0.;
constexpr double torus_b_major = 1.25, torus_b_minor = 0.3, torus_b_twist = 3.;

inline Vec3 torus_position(double major, double minor, const Vec2& uv) {
  const double rho = major + minor * std::cos(uv[1]);
  return Vec3{rho * std::cos(uv[0]), rho * std::sin(uv[0]), minor * std::sin(uv[1])};
}

inline Vec3 genus1_position_a(const Vec2& uv) {
  return torus_position(torus_a_major, torus_a_minor, uv);
}

inline Vec3 genus1_position_b(const Vec2& uv) {
  return torus_position(torus_b_major, torus_b_minor, uv);
}

// ---- triangle soups

using generators::Soup;

using Scratch_mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

// The points (in index order) and faces (in index order, corners in Face_location order) of a
// freshly built scratch mesh.
inline Soup soup_of(const Scratch_mesh& m) {
  Soup soup;
  soup.points.reserve(m.number_of_vertices());
  for(Scratch_mesh::Vertex_index v : m.vertices()) {
    CGAL_assertion(std::size_t(v.idx()) == soup.points.size());
    const auto& p = m.point(v);
    soup.points.push_back(Vec3{p.x(), p.y(), p.z()});
  }
  soup.triangles.reserve(m.number_of_faces());
  for(Scratch_mesh::Face_index f : m.faces()) {
    const Scratch_mesh::Halfedge_index h = m.halfedge(f);
    soup.triangles.push_back(Triangle{std::size_t(m.source(h).idx()),
                                      std::size_t(m.target(h).idx()),
                                      std::size_t(m.target(m.next(h)).idx())});
  }
  return soup;
}

// The regular icosahedron on the unit sphere, faces oriented outward (generators.h).
inline Soup unit_icosahedron() { return generators::icosahedron(); }

// Class I geodesic sphere of frequency n: every icosahedron face is cut into n^2 triangles by
// the lattice of barycentric points (a, b, c) / n, projected on the unit sphere. 20 n^2 faces,
// 10 n^2 + 2 vertices: the icosahedron's, then the others in order of first appearance.
inline Soup geodesic_sphere(std::size_t n) {
  CGAL_precondition(n >= 1);
  const Soup ico = unit_icosahedron();
  Soup soup;
  soup.points = ico.points;
  soup.points.reserve(10 * n * n + 2);
  soup.triangles.reserve(20 * n * n);
  std::unordered_map<std::uint64_t, std::size_t> edge_points;
  std::vector<std::size_t> local((n + 1) * (n + 1), npos);

  for(const Triangle& t : ico.triangles) {
    for(std::size_t i = 0; i <= n; ++i)
      for(std::size_t j = 0; i + j <= n; ++j) {
        const std::array<std::size_t, 3> w{n - i - j, i, j};
        const int zeros = int(w[0] == 0) + int(w[1] == 0) + int(w[2] == 0);
        std::size_t id = npos;
        if(zeros == 2) {
          for(int k = 0; k < 3; ++k)
            if(w[k] == n)
              id = t[k];
        } else if(zeros == 1) {
          const int z = w[0] == 0 ? 0 : (w[1] == 0 ? 1 : 2);
          std::size_t vp = t[(z + 1) % 3], vq = t[(z + 2) % 3];
          std::size_t wp = w[(z + 1) % 3], wq = w[(z + 2) % 3];
          if(vp > vq) {
            std::swap(vp, vq);
            std::swap(wp, wq);
          }
          const std::uint64_t key = (std::uint64_t(vp) * 12 + vq) * (n + 1) + wp;
          const auto it = edge_points.find(key);
          if(it != edge_points.end()) {
            id = it->second;
          } else {
            const Vec3& P = ico.points[vp];
            const Vec3& Q = ico.points[vq];
            const double a = double(wp), b = double(wq);
            id = soup.points.size();
            soup.points.push_back(
                normalized(Vec3{a * P[0] + b * Q[0], a * P[1] + b * Q[1], a * P[2] + b * Q[2]}));
            edge_points.emplace(key, id);
          }
        } else {
          Vec3 q{0., 0., 0.};
          for(int k = 0; k < 3; ++k)
            for(int c = 0; c < 3; ++c)
              q[c] += double(w[k]) * ico.points[t[k]][c];
          id = soup.points.size();
          soup.points.push_back(normalized(q));
        }
        local[i * (n + 1) + j] = id;
      }
    const auto L = [&](std::size_t i, std::size_t j) { return local[i * (n + 1) + j]; };
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; i + j < n; ++j) {
        soup.triangles.push_back(Triangle{L(i, j), L(i + 1, j), L(i, j + 1)});
        if(i + j + 1 < n)
          soup.triangles.push_back(Triangle{L(i + 1, j), L(i + 1, j + 1), L(i, j + 1)});
      }
  }
  CGAL_assertion(soup.points.size() == 10 * n * n + 2);
  return soup;
}

// ---- filling the user's mesh

template <class TriangleMesh>
struct Built_mesh
{
  using GT = boost::graph_traits<TriangleMesh>;
  std::vector<typename GT::vertex_descriptor> vertices;
  std::vector<typename GT::face_descriptor> faces;
  // Per face, the soup indices of its corners in Face_location order.
  std::vector<Triangle> corners;
};

// Adds the soup to the empty `mesh` (keeping its property maps, unlike CGAL::clear()).
template <class TriangleMesh>
Built_mesh<TriangleMesh>
build(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, TriangleMesh& mesh) {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  CGAL_precondition(CGAL::is_empty(mesh));

  Built_mesh<TriangleMesh> built;
  VPM vpm = get(CGAL::vertex_point, mesh);
  built.vertices.reserve(points.size());
  for(const Vec3& p : points) {
    const vertex_descriptor v = add_vertex(mesh);
    put(vpm, v, Point(p[0], p[1], p[2]));
    built.vertices.push_back(v);
  }
  built.faces.reserve(triangles.size());
  built.corners.reserve(triangles.size());
  for(const Triangle& t : triangles) {
    const std::array<vertex_descriptor, 3> c{built.vertices[t[0]], built.vertices[t[1]],
                                             built.vertices[t[2]]};
    const auto f = CGAL::Euler::add_face(c, mesh);
    CGAL_assertion(f != GT::null_face());
    const auto h = halfedge(f, mesh);
    const std::array<vertex_descriptor, 3> fc{source(h, mesh), target(h, mesh),
                                              target(next(h, mesh), mesh)};
    Triangle corners{t[0], t[1], t[2]};
    for(int k = 0; k < 3; ++k)
      for(int m = 0; m < 3; ++m)
        if(fc[k] == c[m])
          corners[k] = t[m];
    built.faces.push_back(f);
    built.corners.push_back(corners);
  }
  return built;
}

// A point of a face of a built mesh: face index and weights in the face's corner order.
struct Located
{
  std::size_t face = npos;
  std::array<double, 3> weights{{0., 0., 0.}};
};

// Clamps to [0, 1] and renormalizes.
inline std::array<double, 3> clamped(std::array<double, 3> w) {
  double sum = 0.;
  for(double& x : w) {
    if(!(x > 0.))
      x = 0.;
    sum += x;
  }
  if(!(sum > 0.))
    return std::array<double, 3>{{1. / 3., 1. / 3., 1. / 3.}};
  for(double& x : w)
    x = (std::min)(1., x / sum);
  return w;
}

// ---- point location on a triangulation of the unit sphere

// Locates unit directions in the spherical triangulation spanned by the unit directions of the
// vertices of a closed genus-0 mesh (faces positively oriented as seen from the origin): a cube
// map bucket grid of face centroids gives a start face, then a remembering stochastic visibility
// walk with exact orientation tests finds a face whose closed spherical triangle contains the
// direction (brute force if the walk does not end).
class Sphere_locator
{
public:
  Sphere_locator(const std::vector<Vec3>& directions, const std::vector<Triangle>& corners)
    : directions_(directions)
    , corners_(corners) {
    const std::size_t nf = corners.size();
    std::unordered_map<std::uint64_t, std::size_t> directed;
    directed.reserve(3 * nf);
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
        directed.emplace(key(corners[f][k], corners[f][(k + 1) % 3]), f);
    neighbors_.resize(nf);
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k) {
        const auto it = directed.find(key(corners[f][(k + 1) % 3], corners[f][k]));
        CGAL_assertion(it != directed.end());
        neighbors_[f][k] = it == directed.end() ? f : it->second;
      }

    grid_ = (std::max)(std::size_t(1),
                       std::size_t(std::ceil(std::sqrt(static_cast<double>(nf) / 12.))));
    buckets_.assign(6 * grid_ * grid_, npos);
    for(std::size_t f = 0; f < nf; ++f) {
      Vec3 c{0., 0., 0.};
      for(int k = 0; k < 3; ++k)
        for(int i = 0; i < 3; ++i)
          c[i] += directions_[corners_[f][k]][i];
      if(dot(c, c) > 0.)
        buckets_[bucket(c)] = f;
    }
  }

  // Finds a face containing the unit direction `d`; `hint` is the start face if the bucket of
  // `d` is empty (or npos).
  Located locate(const Vec3& d, std::size_t hint = npos) {
    std::size_t f = buckets_[bucket(d)];
    if(f == npos)
      f = hint < corners_.size() ? hint : 0;
    f = walk(d, f);
    if(f == npos)
      f = brute_force(d);
    return weights(d, f);
  }

private:
  static std::uint64_t key(std::size_t a, std::size_t b) {
    return (std::uint64_t(a) << 32) | std::uint64_t(b);
  }

  std::size_t bucket(const Vec3& d) const {
    int a = 0;
    for(int i = 1; i < 3; ++i)
      if(std::abs(d[i]) > std::abs(d[a]))
        a = i;
    const double m = std::abs(d[a]);
    const auto cell = [&](double x) {
      const double s = (x / m + 1.) / 2. * static_cast<double>(grid_);
      if(!(s > 0.))
        return std::size_t(0);
      return (std::min)(grid_ - 1, static_cast<std::size_t>(s));
    };
    const std::size_t side = 2 * std::size_t(a) + (d[a] > 0. ? 1 : 0);
    return (side * grid_ + cell(d[(a + 1) % 3])) * grid_ + cell(d[(a + 2) % 3]);
  }

  bool inside(const Vec3& d, std::size_t f) const {
    for(int k = 0; k < 3; ++k)
      if(orientation_sign(directions_[corners_[f][k]], directions_[corners_[f][(k + 1) % 3]], d) ==
         CGAL::NEGATIVE)
        return false;
    return true;
  }

  std::size_t walk(const Vec3& d, std::size_t f) {
    const std::size_t max_steps = 4 * corners_.size() + 16;
    std::size_t previous = npos;
    for(std::size_t step = 0; step < max_steps; ++step) {
      state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
      const int first = int((state_ >> 33) % 3);
      std::size_t next = npos;
      for(int m = 0; m < 3 && next == npos; ++m) {
        const int k = (first + m) % 3;
        const std::size_t g = neighbors_[f][k];
        if(g == previous) // we came from there: d is on this side of that edge
          continue;
        if(orientation_sign(directions_[corners_[f][k]], directions_[corners_[f][(k + 1) % 3]],
                            d) == CGAL::NEGATIVE)
          next = g;
      }
      if(next == npos)
        return f;
      previous = f;
      f = next;
    }
    return npos;
  }

  std::size_t brute_force(const Vec3& d) const {
    std::size_t best = 0;
    double best_score = -(std::numeric_limits<double>::max)();
    for(std::size_t f = 0; f < corners_.size(); ++f) {
      if(inside(d, f))
        return f;
      double score = (std::numeric_limits<double>::max)();
      for(int k = 0; k < 3; ++k)
        score = (std::min)(
            score, det3(directions_[corners_[f][k]], directions_[corners_[f][(k + 1) % 3]], d));
      if(score > best_score) {
        best_score = score;
        best = f;
      }
    }
    return best;
  }

  // Barycentric weights of the intersection of the ray along d with the plane of the face's
  // corner directions; a direction within the coincidence tolerance of a corner is that corner.
  Located weights(const Vec3& d, std::size_t f) const {
    Located loc;
    loc.face = f;
    const Triangle& c = corners_[f];
    for(int k = 0; k < 3; ++k)
      if(squared_distance(d, directions_[c[k]]) < coincidence_tolerance * coincidence_tolerance) {
        loc.weights[k] = 1.;
        return loc;
      }
    const Vec3& d0 = directions_[c[0]];
    const Vec3& d1 = directions_[c[1]];
    const Vec3& d2 = directions_[c[2]];
    loc.weights = clamped({det3(d1, d2, d), det3(d2, d0, d), det3(d0, d1, d)});
    return loc;
  }

  const std::vector<Vec3>& directions_;
  const std::vector<Triangle>& corners_;
  std::vector<std::array<std::size_t, 3>> neighbors_; // across the edge from corner k to k+1
  std::size_t grid_ = 1;
  std::vector<std::size_t> buckets_;
  std::uint64_t state_ = 0x853c49e6748fea9bULL;
};

// ---- point location in a torus grid of make_torus()

// The grid of make_torus(nu, nv, twist) with parameters shifted by (phase_u, phase_v): vertex
// (i, j) has parameter (2 pi i / nu + phase_u, 2 pi (j + twist i / nu) / nv + phase_v).
struct Torus_grid
{
  std::size_t nu = 0, nv = 0;
  double twist = 0., phase_u = 0., phase_v = 0.;
};

class Torus_locator
{
public:
  Torus_locator(const Torus_grid& grid,
                const std::vector<Vec2>& parameters,
                const std::vector<Triangle>& corners)
    : grid_(grid)
    , parameters_(parameters)
    , corners_(corners) {
    CGAL_precondition(parameters.size() == grid.nu * grid.nv);
    faces_.reserve(corners.size());
    for(std::size_t f = 0; f < corners.size(); ++f) {
      const bool fresh = faces_.emplace(key(corners[f]), f).second;
      CGAL_assertion(fresh);
      CGAL_USE(fresh);
    }
  }

  // Finds the face of the grid containing the parameter (u, v), in O(1).
  Located locate(const Vec2& uv) const {
    const std::size_t nu = grid_.nu, nv = grid_.nv;
    const double s = wrap_angle(uv[0] - grid_.phase_u) * static_cast<double>(nu) / two_pi;
    std::size_t i = static_cast<std::size_t>(s);
    double alpha = s - static_cast<double>(i);
    if(i >= nu) {
      i = nu - 1;
      alpha = 1.;
    }
    // v in grid steps, minus the linear shear of the strip between rings i and i + 1 (ring nu is
    // ring 0 shifted by round(twist) steps)
    const long long seam = std::llround(grid_.twist);
    const double o0 = grid_.twist * static_cast<double>(i) / static_cast<double>(nu);
    const double o1 = i + 1 < nu
                          ? grid_.twist * static_cast<double>(i + 1) / static_cast<double>(nu)
                          : static_cast<double>(seam);
    const double t = wrap_angle(uv[1] - grid_.phase_v) * static_cast<double>(nv) / two_pi - o0 -
                     alpha * (o1 - o0);
    const double jf = std::floor(t);
    const double beta = t - jf;
    const long long j = static_cast<long long>(jf);

    const long long nvl = static_cast<long long>(nv);
    const auto id = [&](std::size_t ring, long long jj) {
      if(ring == nu) {
        ring = 0;
        jj += seam;
      }
      jj = ((jj % nvl) + nvl) % nvl;
      return ring * nv + static_cast<std::size_t>(jj);
    };
    const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
    Triangle ids;
    std::array<double, 3> w;
    if(beta <= alpha) { // face [a, b, c] below the diagonal (i, j)-(i+1, j+1)
      ids = Triangle{a, b, c};
      w = {1. - alpha, alpha - beta, beta};
    } else { // face [a, c, d]
      ids = Triangle{a, c, d};
      w = {1. - beta, alpha, beta - alpha};
    }
    w = clamped(w);

    Located loc;
    const auto it = faces_.find(key(ids));
    CGAL_assertion(it != faces_.end());
    loc.face = it->second;
    const Triangle& fc = corners_[loc.face];
    for(int k = 0; k < 3; ++k) {
      const Vec2& p = parameters_[fc[k]];
      if(std::abs(angle_difference(uv[0], p[0])) < coincidence_tolerance &&
         std::abs(angle_difference(uv[1], p[1])) < coincidence_tolerance)
      {
        loc.weights = {0., 0., 0.};
        loc.weights[k] = 1.;
        return loc;
      }
      for(int m = 0; m < 3; ++m)
        if(fc[k] == ids[m])
          loc.weights[k] = w[m];
    }
    return loc;
  }

private:
  struct Triangle_hash
  {
    std::size_t operator()(const Triangle& t) const {
      std::uint64_t h = 0;
      for(std::size_t x : t)
        h = (h ^ std::uint64_t(x)) * 0x100000001b3ULL;
      return static_cast<std::size_t>(h);
    }
  };

  static Triangle key(Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  }

  Torus_grid grid_;
  const std::vector<Vec2>& parameters_;
  const std::vector<Triangle>& corners_;
  std::unordered_map<Triangle, std::size_t, Triangle_hash> faces_;
};

// Grid dimensions of about `target_faces` faces with nu / nv close to `ratio`.
inline std::array<std::size_t, 2> torus_dimensions(std::size_t target_faces, double ratio) {
  const double half = static_cast<double>(target_faces) / 2.;
  const std::size_t nv =
      (std::max)(std::size_t(4), static_cast<std::size_t>(std::llround(std::sqrt(half / ratio))));
  const std::size_t nu = (std::max)(
      std::size_t(4), static_cast<std::size_t>(std::llround(half / static_cast<double>(nv))));
  return {nu, nv};
}

// Dimensions nu x nv == count with nu / nv closest to ratio, other than `avoid` unless no other
// factorization has cells less than twice too long or too wide.
inline std::array<std::size_t, 2> torus_dimensions_with_count(
    std::size_t count, double ratio, const std::array<std::size_t, 2>& avoid) {
  std::array<std::size_t, 2> best = avoid;
  double best_error = std::log(2.);
  for(std::size_t nv = 4; nv * 4 <= count; ++nv) {
    if(count % nv != 0)
      continue;
    const std::size_t nu = count / nv;
    if(nu < 4 || (nu == avoid[0] && nv == avoid[1]))
      continue;
    const double error =
        std::abs(std::log(static_cast<double>(nu) / (ratio * static_cast<double>(nv))));
    if(error < best_error) {
      best_error = error;
      best = {nu, nv};
    }
  }
  return best;
}

// Writes the located images into a property map, returns the number of vertex images.
template <class ImageMap, class SourceMesh, class TargetMesh>
std::size_t put_images(const Built_mesh<SourceMesh>& source,
                       const Built_mesh<TargetMesh>& target,
                       const std::vector<Located>& images,
                       ImageMap map) {
  using Location = typename boost::property_traits<ImageMap>::value_type;
  using FT = typename Location::second_type::value_type;
  std::size_t vertex_images = 0;
  for(std::size_t i = 0; i < images.size(); ++i) {
    const Located& l = images[i];
    Location loc;
    loc.first = target.faces[l.face];
    loc.second = {FT(l.weights[0]), FT(l.weights[1]), FT(l.weights[2])};
    if(l.weights[0] == 1. || l.weights[1] == 1. || l.weights[2] == 1.)
      ++vertex_images;
    put(map, source.vertices[i], loc);
  }
  return vertex_images;
}

// The per-vertex parameters in the order of vertices(mesh).
template <class TriangleMesh, class Parameter>
std::vector<Parameter> in_vertex_order(const TriangleMesh& mesh,
                                       const Built_mesh<TriangleMesh>& built,
                                       const std::vector<Parameter>& parameters) {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::unordered_map<vertex_descriptor, std::size_t> index;
  index.reserve(built.vertices.size());
  for(std::size_t i = 0; i < built.vertices.size(); ++i)
    index.emplace(built.vertices[i], i);
  std::vector<Parameter> result;
  result.reserve(parameters.size());
  for(vertex_descriptor v : vertices(mesh))
    result.push_back(parameters[index.at(v)]);
  return result;
}

inline std::string counts(std::size_t nv, std::size_t nf) {
  return std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces";
}

} // namespace demo_pairs
} // namespace internal
#endif // DOXYGEN_RUNNING

/// fills `a` and `b` with two differently tessellated, non-isometric genus-0 surfaces and
/// `a_to_b`, `b_to_a` with the exact images of their vertices on each other.
///
/// The parameter of a vertex is a unit direction \f$d\f$:
/// - A is the ellipsoid \f$(1.35\, d_x, d_y, 0.8\, d_z)\f$ on a class I geodesic icosphere of
///   frequency \f$n = \mathrm{round}(\sqrt{T/20})\f$, \f$T\f$ = `options.target_faces`
///   (\f$20 n^2\f$ faces, \f$10 n^2 + 2\f$ vertices: each icosahedron face is cut into \f$n^2\f$
///   triangles by its barycentric lattice, projected on the sphere);
/// - B is the bumpy ellipsoid \f$r(d)\,(0.95\, d_x, 1.1\, d_y, 1.2\, d_z)\f$,
///   \f$r(d) = 1 + 0.15 \sin(3 d_x) \sin(3 d_y) \sin(3 d_z)\f$, on the cube sphere of
///   `make_sphere_with_faces()` with about \f$T\f$ faces (on the same geodesic icosphere as A if
///   `options.equal_vertex_counts`), whose vertex directions are rotated by a fixed rotation of
///   1 radian about the axis \f$(1, \sqrt 2, \sqrt 3)\f$ unless `options.offset_parameters` is
///   `false`. If the vertex counts happen to be equal without being requested, B gets more faces.
///
/// The image of a vertex with direction \f$d\f$ lies in the face of the other mesh whose
/// spherical triangle (spanned by its corners' directions) contains \f$d\f$, found with exact
/// orientation predicates; its weights are the barycentric coordinates of the intersection of
/// the ray along \f$d\f$ with the plane of the corners' directions, clamped to [0, 1] and
/// renormalized. Interpolating the corners' directions with these weights and normalizing
/// gives \f$d\f$ back. Point location uses a bucket grid and a walk: 10k-face pairs take a few
/// milliseconds.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s, and hashable vertex
///         descriptors.
/// \tparam ImageMapA a model of `WritablePropertyMap` with key type
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` (of `a`) and value type
///         `std::pair<boost::graph_traits<TriangleMesh>::%face_descriptor, std::array<FT, 3> >`
///         (PMP's `Face_location`, on `b`), `FT` constructible from `double`.
/// \tparam ImageMapB the same, from the vertices of `b` to locations on `a`.
/// \param a the first mesh; must be empty. It may already carry property maps, such as
///        `a_to_b`: they are kept (the meshes are not cleared).
/// \param b the second mesh; must be empty.
/// \param a_to_b receives the image on `b` of every vertex of `a`.
/// \param b_to_a receives the image on `a` of every vertex of `b`.
/// \param options the size and the variants of the pair.
/// \returns the unit direction of every vertex of both meshes and the number of vertex-to-vertex
///          images (0 with the default options).
/// \pre `a` and `b` are empty and `options.target_faces >= 20`.
template <class TriangleMesh, class ImageMapA, class ImageMapB>
Demo_pair_result<3> make_demo_pair_genus0(TriangleMesh& a,
                                          TriangleMesh& b,
                                          ImageMapA a_to_b,
                                          ImageMapB b_to_a,
                                          const Demo_pair_options& options = Demo_pair_options()) {
  namespace D = internal::demo_pairs;
  CGAL_precondition(options.target_faces >= 20);
  CGAL_precondition(CGAL::is_empty(a) && CGAL::is_empty(b));

  const std::size_t n =
      (std::max)(std::size_t(1), static_cast<std::size_t>(std::llround(
                                     std::sqrt(static_cast<double>(options.target_faces) / 20.))));
  const D::Soup soup_a = D::geodesic_sphere(n);

  D::Soup soup_b;
  std::string kind_b;
  if(options.equal_vertex_counts) {
    soup_b = soup_a;
    kind_b = "geodesic icosphere of frequency " + std::to_string(n);
  } else {
    std::size_t target_b = options.target_faces;
    for(;;) {
      D::Scratch_mesh scratch;
      make_sphere_with_faces(scratch, target_b);
      soup_b = D::soup_of(scratch);
      if(soup_b.points.size() != soup_a.points.size())
        break;
      target_b += target_b / 10 + 12;
    }
    kind_b = "cube sphere";
  }
  std::vector<D::Vec3> dir_b = soup_b.points;
  if(options.offset_parameters)
    for(D::Vec3& d : dir_b)
      d = D::rotate(d);
  const std::vector<D::Vec3>& dir_a = soup_a.points;

  std::vector<D::Vec3> points_a, points_b;
  points_a.reserve(dir_a.size());
  for(const D::Vec3& d : dir_a)
    points_a.push_back(D::genus0_position_a(d));
  points_b.reserve(dir_b.size());
  for(const D::Vec3& d : dir_b)
    points_b.push_back(D::genus0_position_b(d));

  const D::Built_mesh<TriangleMesh> built_a = D::build(points_a, soup_a.triangles, a);
  const D::Built_mesh<TriangleMesh> built_b = D::build(points_b, soup_b.triangles, b);

  D::Sphere_locator locate_in_a(dir_a, built_a.corners);
  D::Sphere_locator locate_in_b(dir_b, built_b.corners);
  std::vector<D::Located> images_a(dir_a.size()), images_b(dir_b.size());
  std::size_t hint = D::npos;
  for(std::size_t i = 0; i < dir_a.size(); ++i) {
    images_a[i] = locate_in_b.locate(dir_a[i], hint);
    hint = images_a[i].face;
  }
  hint = D::npos;
  for(std::size_t i = 0; i < dir_b.size(); ++i) {
    images_b[i] = locate_in_a.locate(dir_b[i], hint);
    hint = images_b[i].face;
  }

  Demo_pair_result<3> result;
  result.vertex_images_a_to_b = D::put_images(built_a, built_b, images_a, a_to_b);
  result.vertex_images_b_to_a = D::put_images(built_b, built_a, images_b, b_to_a);
  result.parameters_a = D::in_vertex_order(a, built_a, dir_a);
  result.parameters_b = D::in_vertex_order(b, built_b, dir_b);
  result.description = "A: ellipsoid 1.35 x 1 x 0.8, geodesic icosphere of frequency " +
                       std::to_string(n) + " (" + D::counts(dir_a.size(), soup_a.triangles.size()) +
                       "); B: bumpy ellipsoid, " + kind_b +
                       (options.offset_parameters ? ", rotated" : "") + " (" +
                       D::counts(dir_b.size(), soup_b.triangles.size()) + ")";
  return result;
}

/// fills `a` and `b` with two differently tessellated, non-isometric tori and `a_to_b`, `b_to_a`
/// with the exact images of their vertices on each other.
///
/// The parameter of a vertex is a pair of angles \f$(u, v) \in [0, 2\pi)^2\f$:
/// - A is `make_torus()` with \f$R = 1\f$, \f$r = 0.4\f$, twist 0 and a grid of
///   \f$nu_A \times nv_A\f$ vertices, \f$2\, nu_A\, nv_A \approx T\f$ = `options.target_faces`,
///   \f$nu_A / nv_A \approx R / r\f$; its vertex parameters are those of `make_torus()`;
/// - B is `make_torus()` with \f$R = 1.25\f$, \f$r = 0.3\f$, twist 3 and a grid of
///   \f$nu_B \times nv_B\f$ vertices chosen the same way (if `options.equal_vertex_counts`:
///   another factorization of \f$nu_A\, nv_A\f$ with \f$nu_B / nv_B\f$ within a factor 2 of
///   \f$R / r\f$, or A's grid dimensions if there is none; otherwise with
///   \f$nu_B\, nv_B \ne nu_A\, nv_A\f$), whose parameters
///   are shifted, unless `options.offset_parameters` is `false`, by
///   \f$(0.381966 \cdot 2\pi / nu_B, 0.236068 \cdot 2\pi / nv_B)\f$ (fractions of a grid step):
///   the vertex of grid parameter \f$(u, v)\f$ gets the parameter
///   \f$(u + \phi_u, v + \phi_v)\f$ and is placed at the point of that parameter,
///   \f$((R + r \cos v) \cos u, (R + r \cos v) \sin u, r \sin v)\f$ (so B is rotated about the
///   \f$z\f$ axis and along its tube with respect to the plain `make_torus()` output).
///
/// The image of a vertex is found in O(1) in the other mesh's grid, following the diagonal
/// convention and the twist (including the seam) of `make_torus()`; its weights are the
/// barycentric coordinates of \f$(u, v)\f$ in the face's \f$(u, v)\f$ triangle (unwrapped around
/// the periodic boundary), clamped to [0, 1] and renormalized.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s, and hashable vertex
///         descriptors.
/// \tparam ImageMapA a model of `WritablePropertyMap` from the vertices of `a` to PMP's
///         `Face_location` on `b` (see `make_demo_pair_genus0()`).
/// \tparam ImageMapB the same, from the vertices of `b` to locations on `a`.
/// \param a the first mesh; must be empty (its property maps are kept).
/// \param b the second mesh; must be empty.
/// \param a_to_b receives the image on `b` of every vertex of `a`.
/// \param b_to_a receives the image on `a` of every vertex of `b`.
/// \param options the size and the variants of the pair.
/// \returns the parameter \f$(u, v)\f$ of every vertex of both meshes and the number of
///          vertex-to-vertex images (0 with the default options).
/// \pre `a` and `b` are empty and `options.target_faces >= 20`.
template <class TriangleMesh, class ImageMapA, class ImageMapB>
Demo_pair_result<2> make_demo_pair_genus1(TriangleMesh& a,
                                          TriangleMesh& b,
                                          ImageMapA a_to_b,
                                          ImageMapB b_to_a,
                                          const Demo_pair_options& options = Demo_pair_options()) {
  namespace D = internal::demo_pairs;
  CGAL_precondition(options.target_faces >= 20);
  CGAL_precondition(CGAL::is_empty(a) && CGAL::is_empty(b));

  const double ratio_a = D::torus_a_major / D::torus_a_minor;
  const double ratio_b = D::torus_b_major / D::torus_b_minor;
  const std::array<std::size_t, 2> dims_a = D::torus_dimensions(options.target_faces, ratio_a);
  std::array<std::size_t, 2> dims_b = D::torus_dimensions(options.target_faces, ratio_b);
  if(options.equal_vertex_counts)
    dims_b = D::torus_dimensions_with_count(dims_a[0] * dims_a[1], ratio_b, dims_a);
  else if(dims_b[0] * dims_b[1] == dims_a[0] * dims_a[1])
    ++dims_b[0];

  D::Torus_grid grid_a, grid_b;
  grid_a.nu = dims_a[0];
  grid_a.nv = dims_a[1];
  grid_a.twist = D::torus_a_twist;
  grid_b.nu = dims_b[0];
  grid_b.nv = dims_b[1];
  grid_b.twist = D::torus_b_twist;
  if(options.offset_parameters) {
    grid_b.phase_u = 0.381966011250105 * D::two_pi / static_cast<double>(grid_b.nu);
    grid_b.phase_v = 0.236067977499790 * D::two_pi / static_cast<double>(grid_b.nv);
  }

  std::vector<D::Vec2> uv_a, uv_b;
  D::Soup soup_a, soup_b;
  {
    D::Scratch_mesh scratch;
    make_torus(scratch, D::torus_a_major, D::torus_a_minor, grid_a.nu, grid_a.nv, grid_a.twist,
               &uv_a);
    soup_a = D::soup_of(scratch);
  }
  {
    D::Scratch_mesh scratch;
    make_torus(scratch, D::torus_b_major, D::torus_b_minor, grid_b.nu, grid_b.nv, grid_b.twist,
               &uv_b);
    soup_b = D::soup_of(scratch);
  }
  for(std::size_t i = 0; i < uv_a.size(); ++i)
    soup_a.points[i] = D::genus1_position_a(uv_a[i]);
  for(std::size_t i = 0; i < uv_b.size(); ++i) {
    uv_b[i] = {D::wrap_angle(uv_b[i][0] + grid_b.phase_u),
               D::wrap_angle(uv_b[i][1] + grid_b.phase_v)};
    soup_b.points[i] = D::genus1_position_b(uv_b[i]);
  }

  const D::Built_mesh<TriangleMesh> built_a = D::build(soup_a.points, soup_a.triangles, a);
  const D::Built_mesh<TriangleMesh> built_b = D::build(soup_b.points, soup_b.triangles, b);

  const D::Torus_locator locate_in_a(grid_a, uv_a, built_a.corners);
  const D::Torus_locator locate_in_b(grid_b, uv_b, built_b.corners);
  std::vector<D::Located> images_a(uv_a.size()), images_b(uv_b.size());
  for(std::size_t i = 0; i < uv_a.size(); ++i)
    images_a[i] = locate_in_b.locate(uv_a[i]);
  for(std::size_t i = 0; i < uv_b.size(); ++i)
    images_b[i] = locate_in_a.locate(uv_b[i]);

  Demo_pair_result<2> result;
  result.vertex_images_a_to_b = D::put_images(built_a, built_b, images_a, a_to_b);
  result.vertex_images_b_to_a = D::put_images(built_b, built_a, images_b, b_to_a);
  result.parameters_a = D::in_vertex_order(a, built_a, uv_a);
  result.parameters_b = D::in_vertex_order(b, built_b, uv_b);
  const auto grid = [](const D::Torus_grid& g) {
    return std::to_string(g.nu) + " x " + std::to_string(g.nv) + " grid";
  };
  result.description = "A: torus R = 1, r = 0.4, " + grid(grid_a) + ", twist 0 (" +
                       D::counts(uv_a.size(), soup_a.triangles.size()) +
                       "); B: torus R = 1.25, r = 0.3, " + grid(grid_b) + ", twist 3" +
                       (options.offset_parameters ? ", offset" : "") + " (" +
                       D::counts(uv_b.size(), soup_b.triangles.size()) + ")";
  return result;
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CIT_SUPPORT_DEMO_PAIRS_H
