// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CIT_SUPPORT_GENERATORS_H
#define CIT_SUPPORT_GENERATORS_H

// Support code of the tests, benchmarks, examples and cit_map (support/README.md): not part of
// the installed package.
//
/// \file generators.h
/// Procedural closed triangle meshes (spheres, ellipsoids, tori, sliver meshes) for tests,
/// examples and benchmarks.
///
/// Every generator clears the output mesh with `CGAL::clear()` and then fills it with a closed,
/// manifold, consistently oriented triangle mesh whose faces are counterclockwise when seen from
/// outside (outward normals) and have non-zero area. Vertices and faces are created in a fixed
/// order documented with each function, so the same call always builds the same mesh. Coordinates
/// are computed in `double` and converted to the point type of the mesh's internal vertex point
/// map, so any CGAL kernel (EPICK, EPECK, ...) can be used. Note that `CGAL::clear()` on a
/// `CGAL::Surface_mesh` also removes its user-added property maps.

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/use.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace generators {

using internal::pi; // CGAL_PI (internal/triangulation.h)
using internal::two_pi;

using Vec3 = std::array<double, 3>;
using Triangle = std::array<std::size_t, 3>;

// A triangle soup with double coordinates, the intermediate form of every generator.
struct Soup
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline double determinant(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

inline Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  CGAL_assertion(n > 0.);
  return Vec3{a[0] / n, a[1] / n, a[2] / n};
}

inline double squared_distance(const Vec3& a, const Vec3& b) {
  const Vec3 d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return dot(d, d);
}

// Reduces an angle to [0, 2pi).
inline double wrap_angle(double a) {
  double r = std::fmod(a, two_pi);
  if(r < 0.)
    r += two_pi;
  if(r >= two_pi) // fmod of a tiny negative number can round up to 2pi
    r = 0.;
  return r;
}

// Uniform double in [-1, 1) from the raw 32-bit output of the engine.
// std::uniform_real_distribution is implementation-defined, this is not: the same seed gives the
// same mesh on every platform.
inline double uniform_symmetric(std::mt19937& gen) {
  return 2. * (static_cast<double>(gen()) / 4294967296.) - 1.;
}

// Clears `mesh` and fills it with `soup`, vertices in the order of `soup.points`, faces in the
// order of `soup.triangles`.
template <typename TriangleMesh>
void fill_mesh(const Soup& soup, TriangleMesh& mesh) {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;

  CGAL::clear(mesh);
  const std::size_t nf = soup.triangles.size();
  reserve(mesh, static_cast<typename GT::vertices_size_type>(soup.points.size()),
          static_cast<typename GT::edges_size_type>(3 * nf / 2),
          static_cast<typename GT::faces_size_type>(nf));

  VPM vpm = get(CGAL::vertex_point, mesh);
  std::vector<vertex_descriptor> vertices;
  vertices.reserve(soup.points.size());
  for(const Vec3& p : soup.points) {
    const vertex_descriptor v = add_vertex(mesh);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vertices.push_back(v);
  }
  for(const Triangle& t : soup.triangles) {
    const std::array<vertex_descriptor, 3> corners{vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    const face_descriptor f = CGAL::Euler::add_face(corners, mesh);
    CGAL_assertion(f != GT::null_face());
    CGAL_USE(f);
  }
}

// The regular icosahedron inscribed in the unit sphere. Vertices are the cyclic permutations of
// (0, +-1, +-t), t the golden ratio; faces are the vertex triples at edge distance, in
// lexicographic order, oriented outward.
inline Soup icosahedron() {
  const double t = (1. + std::sqrt(5.)) / 2.;
  Soup soup;
  std::vector<Vec3> raw;
  for(int c = 0; c < 3; ++c)
    for(int s1 = -1; s1 <= 1; s1 += 2)
      for(int s2 = -1; s2 <= 1; s2 += 2) {
        Vec3 p{0., 0., 0.};
        p[(c + 1) % 3] = s1;
        p[(c + 2) % 3] = s2 * t;
        raw.push_back(p);
      }
  // Edge length of the raw icosahedron is 2; the next distance is 2t.
  const auto adjacent = [&](std::size_t i, std::size_t j) {
    return std::abs(squared_distance(raw[i], raw[j]) - 4.) < 1e-6;
  };
  for(std::size_t i = 0; i < 12; ++i)
    for(std::size_t j = i + 1; j < 12; ++j) {
      if(!adjacent(i, j))
        continue;
      for(std::size_t k = j + 1; k < 12; ++k) {
        if(!adjacent(i, k) || !adjacent(j, k))
          continue;
        if(determinant(raw[i], raw[j], raw[k]) > 0.)
          soup.triangles.push_back(Triangle{i, j, k});
        else
          soup.triangles.push_back(Triangle{i, k, j});
      }
    }
  CGAL_assertion(soup.triangles.size() == 20);
  for(const Vec3& p : raw)
    soup.points.push_back(normalized(p));
  return soup;
}

// Subdivides every triangle into four, placing the new vertices at the normalized edge midpoints.
// New vertices are numbered in order of first appearance while scanning the triangles.
inline void subdivide_on_unit_sphere(Soup& soup) {
  std::unordered_map<std::uint64_t, std::size_t> midpoints;
  midpoints.reserve(3 * soup.triangles.size() / 2);
  const auto midpoint = [&](std::size_t a, std::size_t b) {
    const std::uint64_t key = (static_cast<std::uint64_t>((std::min)(a, b)) << 32) |
                              static_cast<std::uint64_t>((std::max)(a, b));
    const auto it = midpoints.find(key);
    if(it != midpoints.end())
      return it->second;
    const Vec3& p = soup.points[a];
    const Vec3& q = soup.points[b];
    const std::size_t id = soup.points.size();
    soup.points.push_back(normalized(Vec3{p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
    midpoints.emplace(key, id);
    return id;
  };

  std::vector<Triangle> fine;
  fine.reserve(4 * soup.triangles.size());
  for(const Triangle& t : soup.triangles) {
    const std::size_t ab = midpoint(t[0], t[1]);
    const std::size_t bc = midpoint(t[1], t[2]);
    const std::size_t ca = midpoint(t[2], t[0]);
    fine.push_back(Triangle{t[0], ab, ca});
    fine.push_back(Triangle{ab, t[1], bc});
    fine.push_back(Triangle{ca, bc, t[2]});
    fine.push_back(Triangle{ab, bc, ca});
  }
  soup.triangles.swap(fine);
}

inline Soup unit_icosphere(unsigned int subdivisions) {
  CGAL_precondition(subdivisions <= 10);
  Soup soup = icosahedron();
  for(unsigned int s = 0; s < subdivisions; ++s)
    subdivide_on_unit_sphere(soup);
  return soup;
}

inline void copy_directions(const Soup& unit_soup, std::vector<std::array<double, 3>>* directions) {
  if(directions != nullptr)
    *directions = unit_soup.points;
}

// Torus grid, vertex (i, j) has index i * nv + j. See make_torus() for the geometry.
inline Soup torus_soup(double major_radius,
                       double minor_radius,
                       std::size_t nu,
                       std::size_t nv,
                       double twist,
                       std::vector<std::array<double, 2>>* uv) {
  CGAL_precondition(nu >= 3 && nv >= 3);
  CGAL_precondition(minor_radius > 0. && major_radius > minor_radius);
  CGAL_precondition(std::isfinite(twist));

  Soup soup;
  soup.points.reserve(nu * nv);
  soup.triangles.reserve(2 * nu * nv);
  if(uv != nullptr) {
    uv->clear();
    uv->reserve(nu * nv);
  }

  for(std::size_t i = 0; i < nu; ++i) {
    const double u = two_pi * static_cast<double>(i) / static_cast<double>(nu);
    const double shift = twist * static_cast<double>(i) / static_cast<double>(nu);
    for(std::size_t j = 0; j < nv; ++j) {
      const double v =
          wrap_angle(two_pi * (static_cast<double>(j) + shift) / static_cast<double>(nv));
      const double rho = major_radius + minor_radius * std::cos(v);
      soup.points.push_back(Vec3{rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(v)});
      if(uv != nullptr)
        uv->push_back(std::array<double, 2>{u, v});
    }
  }

  // Ring nu is ring 0 shifted by `twist` cells: its vertex j is ring 0's vertex j + round(twist).
  const long long nvl = static_cast<long long>(nv);
  const long long seam = static_cast<long long>(std::llround(twist));
  const auto id = [&](std::size_t i, long long j) {
    if(i == nu) {
      i = 0;
      j += seam;
    }
    const long long jj = ((j % nvl) + nvl) % nvl;
    return i * nv + static_cast<std::size_t>(jj);
  };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const long long jl = static_cast<long long>(j);
      const std::size_t a = id(i, jl), b = id(i + 1, jl), c = id(i + 1, jl + 1), d = id(i, jl + 1);
      soup.triangles.push_back(Triangle{a, b, c});
      soup.triangles.push_back(Triangle{a, c, d});
    }
  return soup;
}

// Latitude-longitude sphere: north pole, `rings` rings of `segments` vertices from north to south
// (vertex j of ring k has index 1 + k * segments + j), south pole. Unit radius.
inline Soup uv_sphere_soup(std::size_t segments, std::size_t rings) {
  CGAL_precondition(segments >= 3 && rings >= 1);
  Soup soup;
  soup.points.reserve(segments * rings + 2);
  soup.triangles.reserve(2 * segments * rings);
  soup.points.push_back(Vec3{0., 0., 1.});
  for(std::size_t k = 0; k < rings; ++k) {
    const double theta = pi * static_cast<double>(k + 1) / static_cast<double>(rings + 1);
    for(std::size_t j = 0; j < segments; ++j) {
      const double phi = two_pi * static_cast<double>(j) / static_cast<double>(segments);
      soup.points.push_back(
          Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  soup.points.push_back(Vec3{0., 0., -1.});

  const std::size_t north = 0, south = segments * rings + 1;
  const auto id = [&](std::size_t k, std::size_t j) { return 1 + k * segments + (j % segments); };
  for(std::size_t j = 0; j < segments; ++j)
    soup.triangles.push_back(Triangle{north, id(0, j), id(0, j + 1)});
  for(std::size_t k = 0; k + 1 < rings; ++k)
    for(std::size_t j = 0; j < segments; ++j) {
      soup.triangles.push_back(Triangle{id(k, j), id(k + 1, j), id(k + 1, j + 1)});
      soup.triangles.push_back(Triangle{id(k, j), id(k + 1, j + 1), id(k, j + 1)});
    }
  for(std::size_t j = 0; j < segments; ++j)
    soup.triangles.push_back(Triangle{id(rings - 1, j), south, id(rings - 1, j + 1)});
  return soup;
}

// Number of triangles of the box sphere with k[0] x k[1] x k[2] cells.
inline std::size_t box_sphere_face_count(const std::array<std::size_t, 3>& k) {
  return 4 * (k[0] * k[1] + k[1] * k[2] + k[2] * k[0]);
}

// Cube sphere: the surface of a box with k[0] x k[1] x k[2] cells, warped equiangularly
// (tan(pi/4 s), s in [-1,1] along each axis) onto the cube [-1,1]^3, then projected radially on the
// unit sphere. Vertices are the boundary lattice points (i0, i1, i2) in lexicographic order. Faces
// are listed per box side (axis 0, 1, 2; low side, then high side); each quad is split along its
// shorter diagonal on the sphere (the diagonal through its lowest corner unless the other one is
// more than 1% shorter).
inline Soup box_sphere_soup(const std::array<std::size_t, 3>& k) {
  CGAL_precondition(k[0] >= 1 && k[1] >= 1 && k[2] >= 1);
  const std::uint64_t n1 = k[1] + 1, n2 = k[2] + 1;
  const auto key = [&](std::size_t i0, std::size_t i1, std::size_t i2) {
    return (static_cast<std::uint64_t>(i0) * n1 + i1) * n2 + i2;
  };

  Soup soup;
  std::unordered_map<std::uint64_t, std::size_t> index;
  const std::size_t nv = box_sphere_face_count(k) / 2 + 2;
  index.reserve(nv);
  soup.points.reserve(nv);
  const auto warp = [](std::size_t i, std::size_t n) {
    const double s = 2. * static_cast<double>(i) / static_cast<double>(n) - 1.;
    return std::tan(pi / 4. * s);
  };
  const auto add_point = [&](std::size_t i0, std::size_t i1, std::size_t i2) {
    index.emplace(key(i0, i1, i2), soup.points.size());
    soup.points.push_back(normalized(Vec3{warp(i0, k[0]), warp(i1, k[1]), warp(i2, k[2])}));
  };
  for(std::size_t i0 = 0; i0 <= k[0]; ++i0)
    for(std::size_t i1 = 0; i1 <= k[1]; ++i1) {
      if(i0 == 0 || i0 == k[0] || i1 == 0 || i1 == k[1]) {
        for(std::size_t i2 = 0; i2 <= k[2]; ++i2)
          add_point(i0, i1, i2);
      } else {
        add_point(i0, i1, 0);
        add_point(i0, i1, k[2]);
      }
    }
  CGAL_assertion(soup.points.size() == nv);

  soup.triangles.reserve(box_sphere_face_count(k));
  for(int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3; // e_b x e_c = e_a
    for(int side = 0; side < 2; ++side) {
      const std::size_t fixed = side == 0 ? 0 : k[a];
      for(std::size_t s = 0; s < k[b]; ++s)
        for(std::size_t t = 0; t < k[c]; ++t) {
          const auto corner = [&](std::size_t ds, std::size_t dt) {
            std::array<std::size_t, 3> ijk{0, 0, 0};
            ijk[a] = fixed;
            ijk[b] = s + ds;
            ijk[c] = t + dt;
            return index.at(key(ijk[0], ijk[1], ijk[2]));
          };
          // Counterclockwise seen from +e_a; reversed on the low side (outward normal -e_a).
          std::array<std::size_t, 4> q{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
          if(side == 0)
            std::swap(q[1], q[3]);
          const double d02 = squared_distance(soup.points[q[0]], soup.points[q[2]]);
          const double d13 = squared_distance(soup.points[q[1]], soup.points[q[3]]);
          if(d13 < 0.98 * d02) {
            soup.triangles.push_back(Triangle{q[0], q[1], q[3]});
            soup.triangles.push_back(Triangle{q[1], q[2], q[3]});
          } else {
            soup.triangles.push_back(Triangle{q[0], q[1], q[2]});
            soup.triangles.push_back(Triangle{q[0], q[2], q[3]});
          }
        }
    }
  }
  return soup;
}

// Picks box dimensions with entries in {k, k+1} whose face count is closest to `target`.
inline std::array<std::size_t, 3> box_sphere_dimensions(std::size_t target) {
  const std::size_t k0 = static_cast<std::size_t>(std::sqrt(static_cast<double>(target) / 12.));
  std::array<std::size_t, 3> best{1, 1, 1};
  std::size_t best_error = (std::numeric_limits<std::size_t>::max)();
  for(std::size_t k = (k0 > 1 ? k0 - 1 : 1); k <= k0 + 1; ++k)
    for(std::size_t extra = 0; extra <= 3; ++extra) {
      const std::array<std::size_t, 3> dims{k + (extra >= 3 ? 1 : 0), k + (extra >= 2 ? 1 : 0),
                                            k + (extra >= 1 ? 1 : 0)};
      const std::size_t f = box_sphere_face_count(dims);
      const std::size_t error = f > target ? f - target : target - f;
      if(error < best_error) {
        best_error = error;
        best = dims;
      }
    }
  return best;
}

inline void scale(Soup& soup, double factor) {
  for(Vec3& p : soup.points)
    for(double& x : p)
      x *= factor;
}

} // namespace generators
} // namespace internal
#endif // DOXYGEN_RUNNING

/// fills `mesh` with a subdivided icosahedron projected on the sphere of radius `radius` centered
/// at the origin.
///
/// The mesh has \f$20 \cdot 4^s\f$ faces, \f$30 \cdot 4^s\f$ edges and \f$10 \cdot 4^s + 2\f$
/// vertices for \f$s\f$ = `subdivisions`. The first 12 vertices are those of the icosahedron; each
/// subdivision step splits every triangle into four and appends the new edge-midpoint vertices
/// (pushed onto the sphere) in order of first appearance.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param subdivisions the number of 1-to-4 subdivision steps.
/// \param radius the radius of the sphere.
/// \param directions if not null, receives the unit direction of every vertex (its position
///        divided by `radius`), indexed in vertex creation order. This is the sphere parameter of
///        the vertex, shared with `make_ellipsoid()` and `make_bumpy_sphere()`.
/// \pre `subdivisions <= 10` and `radius > 0`.
template <typename TriangleMesh>
void make_icosphere(TriangleMesh& mesh,
                    unsigned int subdivisions,
                    double radius = 1.,
                    std::vector<std::array<double, 3>>* directions = nullptr) {
  namespace G = internal::generators;
  CGAL_precondition(radius > 0.);
  G::Soup soup = G::unit_icosphere(subdivisions);
  G::copy_directions(soup, directions);
  G::scale(soup, radius);
  G::fill_mesh(soup, mesh);
}

/// fills `mesh` with the axis-aligned ellipsoid \f$x^2/a^2 + y^2/b^2 + z^2/c^2 = 1\f$, obtained by
/// scaling the unit icosphere of `make_icosphere()` by `a`, `b` and `c` along the three axes.
///
/// The mesh has the same connectivity and vertex order as `make_icosphere(mesh, subdivisions)`:
/// the vertex with unit direction \f$d\f$ is at \f$(a d_x, b d_y, c d_z)\f$.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param subdivisions the number of subdivision steps of the icosphere.
/// \param a the semi-axis along \f$x\f$.
/// \param b the semi-axis along \f$y\f$.
/// \param c the semi-axis along \f$z\f$.
/// \param directions if not null, receives the unit direction \f$d\f$ of every vertex, that is
///        \f$(x/a, y/b, z/c)\f$, in vertex creation order.
/// \pre `subdivisions <= 10`, `a > 0`, `b > 0` and `c > 0`.
template <typename TriangleMesh>
void make_ellipsoid(TriangleMesh& mesh,
                    unsigned int subdivisions,
                    double a,
                    double b,
                    double c,
                    std::vector<std::array<double, 3>>* directions = nullptr) {
  namespace G = internal::generators;
  CGAL_precondition(a > 0. && b > 0. && c > 0.);
  G::Soup soup = G::unit_icosphere(subdivisions);
  G::copy_directions(soup, directions);
  for(G::Vec3& p : soup.points) {
    p[0] *= a;
    p[1] *= b;
    p[2] *= c;
  }
  G::fill_mesh(soup, mesh);
}

/// fills `mesh` with a star-shaped bumpy sphere: the unit icosphere of `make_icosphere()` with
/// every vertex of unit direction \f$d\f$ moved to \f$r(d)\, d\f$, where \f$r(d) = 1 + \alpha
/// \sin(\omega d_x) \sin(\omega d_y) \sin(\omega d_z)\f$, \f$\alpha\f$ = `amplitude` and
/// \f$\omega\f$ = `frequency`, so that \f$1 - \alpha \le r(d) \le 1 + \alpha\f$ (with
/// \f$\omega = 3\f$ both bounds are nearly reached).
///
/// The surface is genus 0 and not isometric to a sphere; it has the same connectivity and vertex
/// order as `make_icosphere(mesh, subdivisions)`. Since vertices only move along their rays from
/// the origin, the mesh stays embedded and outward oriented.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param subdivisions the number of subdivision steps of the icosphere.
/// \param amplitude the relative height \f$\alpha\f$ of the bumps.
/// \param frequency the angular frequency \f$\omega\f$ of the bumps.
/// \param directions if not null, receives the unit direction \f$d\f$ of every vertex (its
///        normalized position), in vertex creation order.
/// \pre `subdivisions <= 10` and `0 <= amplitude < 1`.
template <typename TriangleMesh>
void make_bumpy_sphere(TriangleMesh& mesh,
                       unsigned int subdivisions,
                       double amplitude = 0.2,
                       double frequency = 3.,
                       std::vector<std::array<double, 3>>* directions = nullptr) {
  namespace G = internal::generators;
  CGAL_precondition(amplitude >= 0. && amplitude < 1.);
  CGAL_precondition(std::isfinite(frequency));
  G::Soup soup = G::unit_icosphere(subdivisions);
  G::copy_directions(soup, directions);
  for(G::Vec3& p : soup.points) {
    const double r = 1. + amplitude * std::sin(frequency * p[0]) * std::sin(frequency * p[1]) *
                              std::sin(frequency * p[2]);
    for(double& x : p)
      x *= r;
  }
  G::fill_mesh(soup, mesh);
}

/// fills `mesh` with a regular \f$(u,v)\f$ grid torus around the \f$z\f$ axis, with `nu` rings
/// of `nv` vertices and \f$2 \cdot nu \cdot nv\f$ triangles.
///
/// Vertex \f$(i,j)\f$, \f$0 \le i <\f$ `nu`, \f$0 \le j <\f$ `nv`, has index \f$i \cdot nv + j\f$,
/// angles \f$u_i = 2\pi i / nu\f$ and \f$v_{ij} = 2\pi (j + \tau i / nu) / nv\f$ (reduced to
/// \f$[0, 2\pi)\f$), \f$\tau\f$ = `twist`, and position
/// \f$((R + r\cos v)\cos u, (R + r\cos v)\sin u, r \sin v)\f$.
/// So ring \f$i\f$ is shifted along \f$v\f$ by the fraction \f$i / nu\f$ of `twist` grid steps:
/// different twists tessellate the same torus differently. Going once around in \f$u\f$, the
/// grid is closed by identifying ring `nu` with ring 0 shifted by `round(twist)` steps. An integer
/// twist thus gives a seamless helical grid; otherwise ring 0 is a seam where the shear differs.
///
/// Each grid quad \f$(i,j), (i+1,j), (i+1,j+1), (i,j+1)\f$ is split, always in the same direction,
/// along its diagonal from \f$(i,j)\f$ to \f$(i+1,j+1)\f$ into the faces
/// \f$[(i,j), (i+1,j), (i+1,j+1)]\f$ and \f$[(i,j), (i+1,j+1), (i,j+1)]\f$, listed in the order of
/// \f$i\f$ then \f$j\f$. Large twists shear the grid and lengthen this diagonal.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param major_radius the distance \f$R\f$ from the axis to the center of the tube.
/// \param minor_radius the radius \f$r\f$ of the tube.
/// \param nu the number of rings around the \f$z\f$ axis (\f$u\f$ direction).
/// \param nv the number of vertices per ring (\f$v\f$ direction).
/// \param twist the \f$v\f$ shift \f$\tau\f$, in grid steps, accumulated over one turn in \f$u\f$.
/// \param uv if not null, receives the parameter \f$(u, v)\f$ of every vertex, both angles in
///        \f$[0, 2\pi)\f$, in vertex index order.
/// \pre `nu >= 3`, `nv >= 3`, `major_radius > minor_radius > 0` and `twist` is finite.
template <typename TriangleMesh>
void make_torus(TriangleMesh& mesh,
                double major_radius,
                double minor_radius,
                std::size_t nu,
                std::size_t nv,
                double twist = 0.,
                std::vector<std::array<double, 2>>* uv = nullptr) {
  namespace G = internal::generators;
  G::fill_mesh(G::torus_soup(major_radius, minor_radius, nu, nv, twist, uv), mesh);
}

/// fills `mesh` with a closed genus-0 surface made of skinny triangles, for robustness tests.
///
/// The mesh is a latitude-longitude sphere with `n` longitudinal segments and
/// \f$m = \max(2, \lfloor n/40 \rfloor - 1)\f$ rings, hence \f$2 n m\f$ faces and \f$n m + 2\f$
/// vertices: the north pole, the rings from north to south (vertex \f$j\f$ of ring \f$k\f$ has
/// index \f$1 + k n + j\f$) and the south pole. Cells are about \f$n / (2(m+1)) \approx 20\f$ times
/// taller than wide for \f$n \ge 120\f$ (minimum angles of about 3 degrees at the equator, less
/// towards the poles): with seed 42, 92% of the faces have a minimum angle below 5 degrees for
/// \f$n = 128\f$ and all of them for \f$n = 240\f$. The poles have degree \f$n\f$.
/// Then every non-pole vertex is perturbed, with a `std::mt19937` seeded with `seed`: its longitude
/// and colatitude by up to 10% of the grid steps, and its distance to the origin by up to 20% of
/// the longitude step (relative to the unit radius, so that triangles stay thin). These moves keep
/// every face positively oriented as seen from the origin, so the mesh stays embedded, outward
/// oriented and free of zero-area faces. The random numbers are taken from the raw engine output
/// (not from a standard distribution), so a seed gives the same mesh everywhere.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param n the number of longitudinal segments.
/// \param seed the seed of the random perturbation.
/// \pre `n >= 8`.
template <typename TriangleMesh>
void make_sliver_mesh(TriangleMesh& mesh, std::size_t n, unsigned int seed) {
  namespace G = internal::generators;
  CGAL_precondition(n >= 8);
  const std::size_t rings = (std::max)(std::size_t(2), n / 40 > 1 ? n / 40 - 1 : std::size_t(0));
  G::Soup soup = G::uv_sphere_soup(n, rings);

  std::mt19937 gen(seed);
  const double dphi = G::two_pi / static_cast<double>(n);
  const double dtheta = G::pi / static_cast<double>(rings + 1);
  for(std::size_t k = 0; k < rings; ++k)
    for(std::size_t j = 0; j < n; ++j) {
      const double phi = (static_cast<double>(j) + 0.1 * G::uniform_symmetric(gen)) * dphi;
      const double theta = (static_cast<double>(k + 1) + 0.1 * G::uniform_symmetric(gen)) * dtheta;
      const double r = 1. + 0.2 * dphi * G::uniform_symmetric(gen);
      soup.points[1 + k * n + j] =
          G::Vec3{r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                  r * std::cos(theta)};
    }
  G::fill_mesh(soup, mesh);
}

/// fills `mesh` with a grid torus of about `target_faces` triangles, calling `make_torus()` with
/// grid dimensions chosen so that \f$nu / nv \approx R / r\f$ (nearly square cells) and
/// \f$2 \cdot nu \cdot nv\f$ is as close as possible to `target_faces`.
///
/// The face count is exactly \f$2 \cdot nu \cdot nv\f$, within about \f$nv\f$ faces of the target
/// (0.5% for 10k faces, 0.1% for 200k faces).
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param target_faces the desired number of faces.
/// \param major_radius the distance \f$R\f$ from the axis to the center of the tube.
/// \param minor_radius the radius \f$r\f$ of the tube.
/// \param twist forwarded to `make_torus()`.
/// \param uv forwarded to `make_torus()`.
/// \pre `target_faces >= 18` and `major_radius > minor_radius > 0`.
template <typename TriangleMesh>
void make_torus_with_faces(TriangleMesh& mesh,
                           std::size_t target_faces,
                           double major_radius = 1.,
                           double minor_radius = 0.4,
                           double twist = 0.,
                           std::vector<std::array<double, 2>>* uv = nullptr) {
  CGAL_precondition(target_faces >= 18);
  CGAL_precondition(minor_radius > 0. && major_radius > minor_radius);
  const double ratio = major_radius / minor_radius;
  const double half = static_cast<double>(target_faces) / 2.;
  const long long nv0 = std::llround(std::sqrt(half / ratio));
  std::size_t best_nu = 3, best_nv = 3;
  double best_score = (std::numeric_limits<double>::max)();
  for(long long c = nv0 - 3; c <= nv0 + 3; ++c) {
    if(c < 3)
      continue;
    const std::size_t nv = static_cast<std::size_t>(c);
    const std::size_t nu = (std::max)(
        std::size_t(3), static_cast<std::size_t>(std::llround(half / static_cast<double>(c))));
    // Face count error first; among equal counts, prefer the cell aspect closest to square.
    const double count_error = std::abs(static_cast<double>(2 * nu * nv) - 2. * half);
    const double aspect_error =
        std::abs(std::log(static_cast<double>(nu) / (ratio * static_cast<double>(c))));
    const double score = count_error + 1e-3 * aspect_error;
    if(score < best_score) {
      best_score = score;
      best_nu = nu;
      best_nv = nv;
    }
  }
  make_torus(mesh, major_radius, minor_radius, best_nu, best_nv, twist, uv);
}

/// fills `mesh` with a sphere of radius `radius` centered at the origin with about `target_faces`
/// triangles, well shaped and of bounded vertex degree, for any target size.
///
/// The mesh is a "cube sphere": the surface of a box of \f$k_0 \times k_1 \times k_2\f$ cells,
/// \f$k_i \in \{k, k+1\}\f$, mapped on the cube \f$[-1,1]^3\f$ with an equiangular warp
/// \f$s \mapsto \tan(\pi s / 4)\f$ along each axis, then projected radially on the sphere. Each
/// quad is split along its shorter diagonal. The face count is exactly \f$4 (k_0 k_1 + k_1 k_2 +
/// k_2 k_0)\f$, the value of this form closest to `target_faces`, within about \f$4k\f$ faces of it
/// (1.2% for 10k faces, 0.3% for 200k faces); there are \f$2 (k_0 k_1 + k_1 k_2 + k_2 k_0) + 2\f$
/// vertices, the box boundary lattice points \f$(i_0, i_1, i_2)\f$ in lexicographic order.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point property map
///         whose value type is constructible from three `double`s.
/// \param mesh the output mesh, cleared first.
/// \param target_faces the desired number of faces.
/// \param radius the radius of the sphere.
/// \param directions if not null, receives the unit direction of every vertex (its position
///        divided by `radius`), in vertex creation order.
/// \pre `target_faces >= 12` and `radius > 0`.
template <typename TriangleMesh>
void make_sphere_with_faces(TriangleMesh& mesh,
                            std::size_t target_faces,
                            double radius = 1.,
                            std::vector<std::array<double, 3>>* directions = nullptr) {
  namespace G = internal::generators;
  CGAL_precondition(target_faces >= 12);
  CGAL_precondition(radius > 0.);
  G::Soup soup = G::box_sphere_soup(G::box_sphere_dimensions(target_faces));
  G::copy_directions(soup, directions);
  G::scale(soup, radius);
  G::fill_mesh(soup, mesh);
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CIT_SUPPORT_GENERATORS_H
