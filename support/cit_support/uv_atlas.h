// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CIT_SUPPORT_UV_ATLAS_H
#define CIT_SUPPORT_UV_ATLAS_H

// Support code of the tests, benchmarks, examples and cit_map (support/README.md): not part of
// the installed package.
//
/// \file uv_atlas.h
/// Simple texture atlases (cylindrical, spherical and one chart per face) for demos and tests of
/// texture transfer.
///
/// Every function writes per-halfedge texture coordinates: the value of halfedge `h` is the
/// texture coordinate of the corner `target(h)` in the face `face(h)`, the convention of
/// `IO::write_OBJ_with_texture_coordinates()`. A vertex can get different values in different
/// faces: the edges between such faces are the seams of the atlas. Border halfedges are not
/// written. Faces of any degree are accepted.

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/use.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// describes the frame chosen by `compute_cylindrical_uv_atlas()` and
/// `compute_spherical_uv_atlas()`.
struct Uv_atlas_result
{
  /// `true` if the texture coordinates were written.
  bool ok = false;
  /// the centroid of the vertices.
  std::array<double, 3> center{{0., 0., 0.}};
  /// the unit axis of the atlas, a principal axis of the vertices.
  std::array<double, 3> axis{{0., 0., 0.}};
  /// the unit direction, orthogonal to `axis`, where the angle around the axis is 0: the cut
  /// (seam) of the atlas is the half-plane spanned by `axis` and `reference` from the axis.
  std::array<double, 3> reference{{0., 0., 0.}};
  /// the smallest height `dot(p - center, axis)` of a vertex.
  double height_min = 0.;
  /// the largest height `dot(p - center, axis)` of a vertex.
  double height_max = 0.;
  /// the number of faces that straddle the cut (their corners were unwrapped: some of their
  /// first texture coordinates are `>= 1`).
  std::size_t number_of_cut_faces = 0;
  /// the number of face corners on the axis (their angle is undefined; see the functions).
  std::size_t number_of_axis_corners = 0;

  /// returns `ok`.
  explicit operator bool() const { return ok; }
};

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace uv_atlas {

using internal::pi; // CGAL_PI (internal/triangulation.h)
using internal::two_pi;

using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline Vec3 minus(const Vec3& a, const Vec3& b) {
  return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Flips `a` so that its component of largest magnitude is positive (a deterministic sign for an
// eigenvector).
inline Vec3 canonical_sign(const Vec3& a) {
  int k = 0;
  for(int i = 1; i < 3; ++i)
    if(std::abs(a[i]) > std::abs(a[k]))
      k = i;
  return a[k] < 0. ? Vec3{-a[0], -a[1], -a[2]} : a;
}

template <class T>
T make_uv(double u, double v) {
  if constexpr(std::is_constructible<T, double, double>::value)
    return T(u, v);
  else
    return T{u, v};
}

template <class VertexPointMap, class Key>
Vec3 point_of(VertexPointMap vpm, const Key& v) {
  const auto& p = get(vpm, v);
  return Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// Centroid and principal frame of the vertices; see compute_cylindrical_uv_atlas() for the rule.
template <class PolygonMesh, class VertexPointMap>
bool principal_frame(const PolygonMesh& mesh, VertexPointMap vpm, Uv_atlas_result& r) {
  std::size_t n = 0;
  Vec3 c{0., 0., 0.};
  for(auto v : vertices(mesh)) {
    const Vec3 p = point_of(vpm, v);
    for(int i = 0; i < 3; ++i)
      c[i] += p[i];
    ++n;
  }
  if(n == 0)
    return false;
  for(double& x : c)
    x /= static_cast<double>(n);

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(auto v : vertices(mesh)) {
    const Vec3 d = minus(point_of(vpm, v), c);
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        cov(i, j) += d[i] * d[j];
  }
  if(!cov.allFinite())
    return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if(solver.info() != Eigen::Success)
    return false;
  const Eigen::Vector3d lambda = solver.eigenvalues(); // increasing
  const Eigen::Matrix3d e = solver.eigenvectors();
  // the principal axis, unless the shape is flat (see compute_cylindrical_uv_atlas())
  const bool flat = lambda(1) >= 0.8 * lambda(2) && lambda(0) <= 0.5 * lambda(1);
  const int ia = flat ? 0 : 2;
  const int ir = flat ? 2 : 1;
  r.center = c;
  r.axis = canonical_sign(Vec3{e(0, ia), e(1, ia), e(2, ia)});
  r.reference = canonical_sign(Vec3{e(0, ir), e(1, ir), e(2, ir)});
  for(double x : r.axis)
    if(!std::isfinite(x))
      return false;
  for(double x : r.reference)
    if(!std::isfinite(x))
      return false;

  r.height_min = r.height_max = dot(minus(point_of(vpm, *vertices(mesh).begin()), c), r.axis);
  for(auto v : vertices(mesh)) {
    const double h = dot(minus(point_of(vpm, v), c), r.axis);
    r.height_min = (std::min)(r.height_min, h);
    r.height_max = (std::max)(r.height_max, h);
  }
  return true;
}

// Unwraps the angle coordinates `u` (in [0, 1)) of the corners of one face; corners with
// `defined[i] == false` (on the axis) get the mean of the others. Returns true if the face
// straddles the cut.
inline bool unwrap_face(std::vector<double>& u, const std::vector<char>& defined) {
  std::size_t first = u.size();
  for(std::size_t i = 0; i < u.size(); ++i)
    if(defined[i]) {
      first = i;
      break;
    }
  if(first == u.size()) {
    std::fill(u.begin(), u.end(), 0.);
    return false;
  }
  // the representative of every angle closest to the first defined one
  const double u0 = u[first];
  double lowest = u0;
  for(std::size_t i = 0; i < u.size(); ++i)
    if(defined[i]) {
      u[i] += std::round(u0 - u[i]);
      lowest = (std::min)(lowest, u[i]);
    }
  // shift by a whole turn so that the smallest value is in [0, 1)
  const double shift = std::floor(lowest);
  double sum = 0.;
  std::size_t count = 0;
  bool cut = false;
  for(std::size_t i = 0; i < u.size(); ++i)
    if(defined[i]) {
      u[i] -= shift;
      cut = cut || u[i] >= 1.;
      sum += u[i];
      ++count;
    }
  const double mean = sum / static_cast<double>(count);
  for(std::size_t i = 0; i < u.size(); ++i)
    if(!defined[i])
      u[i] = mean;
  return cut;
}

// Shared driver of the cylindrical and spherical atlases: `height(d)` gives the second texture
// coordinate of the point at offset `d` from the center.
template <class PolygonMesh, class HalfedgeUVMap, class VertexPointMap, class Height>
void write_angle_atlas(const PolygonMesh& mesh,
                       HalfedgeUVMap uv,
                       VertexPointMap vpm,
                       Uv_atlas_result& r,
                       const Height& height) {
  using UV = typename boost::property_traits<HalfedgeUVMap>::value_type;
  using halfedge_descriptor = typename boost::graph_traits<PolygonMesh>::halfedge_descriptor;
  const Vec3 side = cross(r.axis, r.reference);

  double max_radius = 0.;
  for(auto v : vertices(mesh)) {
    const Vec3 d = minus(point_of(vpm, v), r.center);
    max_radius = (std::max)(max_radius, std::hypot(dot(d, r.reference), dot(d, side)));
  }
  const double axis_tolerance = 1e-9 * max_radius;

  std::vector<halfedge_descriptor> hs;
  std::vector<double> us, vs;
  std::vector<char> defined;
  for(auto f : faces(mesh)) {
    hs.clear();
    us.clear();
    vs.clear();
    defined.clear();
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      const Vec3 d = minus(point_of(vpm, target(h, mesh)), r.center);
      const double x = dot(d, r.reference);
      const double y = dot(d, side);
      const bool on_axis = !(std::hypot(x, y) > axis_tolerance);
      double u = on_axis ? 0. : std::atan2(y, x) / (2. * pi);
      if(u < 0.)
        u += 1.;
      if(u >= 1.) // u was a tiny negative number
        u = 0.;
      hs.push_back(h);
      us.push_back(u);
      vs.push_back(height(d));
      defined.push_back(on_axis ? 0 : 1);
      if(on_axis)
        ++r.number_of_axis_corners;
    }
    if(unwrap_face(us, defined))
      ++r.number_of_cut_faces;
    for(std::size_t i = 0; i < hs.size(); ++i)
      put(uv, hs[i], make_uv<UV>(us[i], vs[i]));
  }
}

} // namespace uv_atlas
} // namespace internal
#endif // DOXYGEN_RUNNING

/// writes a cylindrical texture atlas of `mesh` into `uv`: the first texture coordinate is the
/// angle around an axis divided by \f$2\pi\f$, the second the height along the axis, normalized
/// to [0, 1] by the extent of the vertices.
///
/// The frame: `center` is the centroid of the vertices, and the axis is an eigenvector of the
/// covariance matrix of the vertices (a symmetric 3x3 eigenproblem), with eigenvalues
/// \f$\lambda_0 \le \lambda_1 \le \lambda_2\f$. It is the principal axis (the eigenvector of
/// \f$\lambda_2\f$, the direction of largest extent, as for a cylinder, a vase or an elongated
/// ellipsoid), unless the vertex set is flat, that is \f$\lambda_1 \ge 0.8\, \lambda_2\f$ (no
/// dominant direction) and \f$\lambda_0 \le 0.5\, \lambda_1\f$: then it is the eigenvector of
/// \f$\lambda_0\f$ (the symmetry axis of a torus or a disc). For a nearly isotropic vertex set (a
/// sphere) it is any direction. `reference` is the eigenvector of the largest remaining
/// eigenvalue. Each vector is oriented so that its component of largest magnitude is positive.
///
/// For a corner at offset \f$d\f$ from `center`, with \f$x = d \cdot\f$ `reference`,
/// \f$y = d \cdot (\f$ `axis` \f$\times\f$ `reference` \f$)\f$ and \f$h = d \cdot\f$ `axis`:
/// \f$u = \mathrm{atan2}(y, x) / 2\pi\f$, reduced to [0, 1), so \f$u\f$ grows counterclockwise
/// around the axis; \f$v = (h - h_{min}) / (h_{max} - h_{min})\f$.
///
/// Seams: every face is unwrapped separately. Its corners' \f$u\f$ are replaced by the
/// representatives (modulo 1) closest to the \f$u\f$ of its first corner, then shifted by a
/// whole turn so that the smallest one is in [0, 1). A face that straddles the cut (the
/// half-plane at angle 0) thus gets values \f$\ge 1\f$ on its corners past the cut, while its
/// neighbours on that side use values near 0: the vertices on such faces have two texture
/// coordinates, whose \f$u\f$ differ by exactly 1 (a texture that repeats with period 1, such
/// as a checkerboard with an integer number of squares per unit, shows no discontinuity).
/// A corner on the axis (at distance at most \f$10^{-9}\f$ times the largest distance of a
/// vertex to the axis) has no angle: it gets the mean \f$u\f$ of the other corners of its face,
/// so it is a seam vertex too (as the pole of a latitude-longitude grid).
///
/// Orientation: the image of a face is counterclockwise in the texture plane where the face's
/// normal points away from the axis (on an outward-oriented surface of revolution, everywhere
/// except where the surface turns back towards the axis, such as the inner half of a torus,
/// where it is clockwise). Faces whose normal is nearly parallel to the axis (caps) can have a
/// degenerate or reversed image, and a face that the axis crosses (its corners go all around
/// the axis) is distorted.
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam HalfedgeUVMap a model of `WritablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%halfedge_descriptor` whose value type is
///         constructible from two `double`s (such as `K::Point_2`) or brace-initializable from
///         them (such as `std::array<double, 2>`)
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%vertex_descriptor` and a point value type with
///         `x()`, `y()` and `z()` convertible with `CGAL::to_double()`
///
/// \param mesh the mesh
/// \param uv receives the texture coordinate of `target(h)` in `face(h)` for every halfedge `h`
///        of every face
/// \param vpm the vertex positions
///
/// \returns the frame and statistics; `ok == false` (and `uv` untouched) if the mesh has no
///          face, a coordinate is not finite or all vertices have the same height.
template <class PolygonMesh, class HalfedgeUVMap, class VertexPointMap>
Uv_atlas_result
compute_cylindrical_uv_atlas(const PolygonMesh& mesh, HalfedgeUVMap uv, VertexPointMap vpm) {
  namespace U = internal::uv_atlas;
  Uv_atlas_result r;
  if(faces(mesh).begin() == faces(mesh).end() || !U::principal_frame(mesh, vpm, r))
    return Uv_atlas_result();
  const double extent = r.height_max - r.height_min;
  if(!(extent > 0.) || !std::isfinite(extent))
    return Uv_atlas_result();
  const double h0 = r.height_min;
  const U::Vec3 axis = r.axis;
  U::write_angle_atlas(mesh, uv, vpm, r,
                       [&](const U::Vec3& d) { return (U::dot(d, axis) - h0) / extent; });
  r.ok = true;
  return r;
}

/// writes a cylindrical texture atlas of `mesh` into `uv`, with the internal vertex point map of
/// `mesh`; see the overload with a vertex point map.
template <class PolygonMesh, class HalfedgeUVMap>
Uv_atlas_result compute_cylindrical_uv_atlas(const PolygonMesh& mesh, HalfedgeUVMap uv) {
  return compute_cylindrical_uv_atlas(mesh, uv, get(CGAL::vertex_point, mesh));
}

/// writes a spherical (longitude-latitude) texture atlas of `mesh` into `uv`: the first texture
/// coordinate is the longitude around an axis through the centroid divided by \f$2\pi\f$, the
/// second the latitude, mapped to [0, 1] from the south pole to the north pole.
///
/// The frame (`center`, `axis`, `reference`) is chosen as in `compute_cylindrical_uv_atlas()`
/// and so are the longitude \f$u\f$, the per-face unwrapping across the cut and the seams. For a
/// corner at offset \f$d\f$ from `center`, with height \f$h = d \cdot\f$ `axis` and distance
/// \f$\rho\f$ to the axis, \f$v = 1/2 + \mathrm{atan2}(h, \rho) / \pi\f$ (that is
/// \f$1 - \arccos(h / |d|) / \pi\f$): 0 in the direction `-axis` (south pole), 1 in the
/// direction `axis` (north pole), 1/2 at `center` itself.
///
/// Poles: a corner on the axis (at distance at most \f$10^{-9}\f$ times the largest distance of
/// a vertex to the axis) has no longitude; it gets the mean \f$u\f$ of the other corners of its
/// face, so a vertex at a pole has one texture coordinate per incident face (as in a
/// latitude-longitude grid, where the triangles at a pole then have non-zero area). If no vertex
/// is on the axis, the faces the axis crosses (around each pole) have corners all around the
/// axis and get distorted, possibly reversed, images.
///
/// Orientation: the image of a face is counterclockwise in the texture plane where the face's
/// normal points away from `center` (everywhere on an outward-oriented star-shaped surface,
/// except at the faces crossed by the axis).
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam HalfedgeUVMap as in `compute_cylindrical_uv_atlas()`
/// \tparam VertexPointMap as in `compute_cylindrical_uv_atlas()`
///
/// \param mesh the mesh
/// \param uv receives the texture coordinate of `target(h)` in `face(h)` for every halfedge `h`
///        of every face
/// \param vpm the vertex positions
///
/// \returns the frame and statistics (`height_min` and `height_max` are the extent along the
///          axis, as for the cylindrical atlas); `ok == false` (and `uv` untouched) if the mesh
///          has no face, a coordinate is not finite or all vertices are at the same point.
template <class PolygonMesh, class HalfedgeUVMap, class VertexPointMap>
Uv_atlas_result
compute_spherical_uv_atlas(const PolygonMesh& mesh, HalfedgeUVMap uv, VertexPointMap vpm) {
  namespace U = internal::uv_atlas;
  Uv_atlas_result r;
  if(faces(mesh).begin() == faces(mesh).end() || !U::principal_frame(mesh, vpm, r))
    return Uv_atlas_result();
  double max_distance = 0.;
  for(auto v : vertices(mesh)) {
    const U::Vec3 d = U::minus(U::point_of(vpm, v), r.center);
    max_distance = (std::max)(max_distance, std::sqrt(U::dot(d, d)));
  }
  if(!(max_distance > 0.) || !std::isfinite(max_distance))
    return Uv_atlas_result();
  const U::Vec3 axis = r.axis;
  U::write_angle_atlas(mesh, uv, vpm, r, [&](const U::Vec3& d) {
    // the latitude from atan2 is well conditioned at the poles, unlike acos
    const double h = U::dot(d, axis);
    const U::Vec3 radial{d[0] - h * axis[0], d[1] - h * axis[1], d[2] - h * axis[2]};
    return 0.5 + std::atan2(h, std::sqrt(U::dot(radial, radial))) / U::pi;
  });
  r.ok = true;
  return r;
}

/// writes a spherical texture atlas of `mesh` into `uv`, with the internal vertex point map of
/// `mesh`; see the overload with a vertex point map.
template <class PolygonMesh, class HalfedgeUVMap>
Uv_atlas_result compute_spherical_uv_atlas(const PolygonMesh& mesh, HalfedgeUVMap uv) {
  return compute_spherical_uv_atlas(mesh, uv, get(CGAL::vertex_point, mesh));
}

/// writes a texture atlas of `mesh` into `uv` in which every face is its own chart, so every
/// edge is a seam. It is meant for testing that seams are preserved.
///
/// The unit square is divided into a grid of \f$n \times n\f$ square cells of side \f$s = 1/n\f$,
/// \f$n = \lceil \sqrt{F} \rceil\f$ for \f$F\f$ faces. The face at position \f$i\f$ in
/// `faces(mesh)` gets the cell in column \f$i \bmod n\f$ and row \f$\lfloor i / n \rfloor\f$ (from
/// the bottom); its chart lies in the square obtained by removing a margin of `gutter` \f$\cdot
/// s\f$ on every side of the cell. With `gutter > 0`, the charts of different faces are thus
/// disjoint, at distance at least \f$2 \cdot\f$ `gutter` \f$\cdot s\f$. The corner `target(h)` for
/// the \f$k\f$-th halfedge `h` from `halfedge(f)` gets the \f$k\f$-th vertex of the chart. A
/// triangle's chart is the right isosceles triangle with corners (0, 0), (1, 0), (0, 1) of that
/// square; a face of degree \f$m > 3\f$ gets the regular \f$m\f$-gon inscribed in the square, its
/// first vertex at the right. Charts are counterclockwise and do not depend on the geometry.
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam HalfedgeUVMap as in `compute_cylindrical_uv_atlas()`
///
/// \param mesh the mesh
/// \param uv receives the texture coordinate of `target(h)` in `face(h)` for every halfedge `h`
///        of every face
/// \param gutter the margin on each side of a cell, as a fraction of the cell side
///
/// \pre `0 <= gutter < 0.5`
/// \returns `false` (and `uv` untouched) if the mesh has no face, `true` otherwise.
template <class PolygonMesh, class HalfedgeUVMap>
bool compute_per_face_uv_atlas(const PolygonMesh& mesh, HalfedgeUVMap uv, double gutter = 0.1) {
  namespace U = internal::uv_atlas;
  using UV = typename boost::property_traits<HalfedgeUVMap>::value_type;
  CGAL_precondition(gutter >= 0. && gutter < 0.5);
  std::size_t count = 0;
  for(auto f : faces(mesh)) {
    CGAL_USE(f);
    ++count;
  }
  if(count == 0)
    return false;
  std::size_t n = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  while(n * n < count)
    ++n;
  while(n > 1 && (n - 1) * (n - 1) >= count)
    --n;
  const double cell = 1. / static_cast<double>(n);
  const double inner = (1. - 2. * gutter) * cell;

  std::size_t i = 0;
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> hs;
  for(auto f : faces(mesh)) {
    const double x0 = static_cast<double>(i % n) * cell + gutter * cell;
    const double y0 = static_cast<double>(i / n) * cell + gutter * cell;
    hs.clear();
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      hs.push_back(h);
    const std::size_t m = hs.size();
    for(std::size_t k = 0; k < m; ++k) {
      double a = 0., b = 0.; // position in the unit square of the chart
      if(m == 3) {
        a = (k == 1) ? 1. : 0.;
        b = (k == 2) ? 1. : 0.;
      } else {
        const double t = 2. * U::pi * static_cast<double>(k) / static_cast<double>(m);
        a = 0.5 + 0.5 * std::cos(t);
        b = 0.5 + 0.5 * std::sin(t);
      }
      put(uv, hs[k], U::make_uv<UV>(x0 + a * inner, y0 + b * inner));
    }
    ++i;
  }
  return true;
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CIT_SUPPORT_UV_ATLAS_H
