// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRIANGULATION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRIANGULATION_H

// Flat, index-based storage of a triangulated closed surface (a Delta-complex: self-edges and
// degree-one vertices are allowed) together with its intrinsic geometry: one length per edge, one
// signpost angle per halfedge and one angle sum per vertex. The input mesh and every intrinsic
// mesh use this same structure, so one tracer serves both. Copying it copies a few vectors.

#include <CGAL/Compatible_intrinsic_triangulations/Surface_point.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

constexpr int null_index = -1;
constexpr double pi = CGAL_PI;
constexpr double two_pi = 2 * CGAL_PI;

struct Vec2
{
  double x = 0, y = 0;
  Vec2() = default;
  Vec2(double x_, double y_)
    : x(x_)
    , y(y_) {}
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  double norm() const { return std::hypot(x, y); }
  double arg() const { return std::atan2(y, x); }
  static Vec2 polar(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }
};

inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

/// reduces `a` to [0, period)
inline double standardize_angle(double a, double period) {
  if(a >= 0 && a < period)
    return a;
  double r = std::fmod(a, period);
  if(r < 0)
    r += period;
  if(r >= period) // fmod round-off
    r = 0;
  return r;
}

/// 16 Area^2 of a triangle from its sides, by Kahan's stable ordering of Heron's formula: <= 0 for
/// a degenerate or impossible triangle, NaN for negative or NaN sides
inline double sixteen_squared_area_from_lengths(double a, double b, double c) {
  // sort a >= b >= c
  if(a < b)
    std::swap(a, b);
  if(a < c)
    std::swap(a, c);
  if(b < c)
    std::swap(b, c);
  return (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
}

/// area of a triangle from its sides (Kahan's stable form of Heron's formula, radicand clamped
/// at 0)
inline double area_from_lengths(double a, double b, double c) {
  return 0.25 * std::sqrt(std::max(0.0, sixteen_squared_area_from_lengths(a, b, c)));
}

/// angle opposite to side `c` in a triangle with sides a, b, c (atan2 of the stable area and
/// the law-of-cosines numerator: accurate for tiny and for flat angles)
inline double angle_from_lengths(double a, double b, double c) {
  return std::atan2(4 * area_from_lengths(a, b, c), a * a + (b - c) * (b + c));
}

/// third corner of a triangle with base from (0,0) to (l0,0), side l1 from the base's end and
/// side l2 back to the origin, in the upper half plane (height from the stable area formula)
inline Vec2 third_corner(double l0, double l1, double l2) {
  const double x = (l0 * l0 + (l2 - l1) * (l2 + l1)) / (2 * l0);
  return {x, 2 * area_from_lengths(l0, l1, l2) / l0};
}

struct Triangulation
{
  // connectivity: halfedges 2e and 2e+1 form edge e; a dead edge has next == null_index
  std::vector<int> next_halfedge;   // per halfedge
  std::vector<int> target_vertex;   // per halfedge
  std::vector<int> incident_face;   // per halfedge
  std::vector<int> vertex_halfedge; // per vertex: one outgoing halfedge, null if dead
  std::vector<int> face_halfedge;   // per face: reference halfedge, null if dead
  std::vector<int> free_vertices, free_edges, free_faces;
  // geometry
  std::vector<double> edge_length;      // per edge
  std::vector<double> signpost;         // per halfedge: direction at its source, unscaled
  std::vector<double> vertex_angle_sum; // per vertex

  // ------------------------------------------------------------------ navigation
  static int twin(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  static int halfedge_of_edge(int e) { return 2 * e; }
  int next(int h) const { return next_halfedge[h]; }
  int prev(int h) const { return next_halfedge[next_halfedge[h]]; }
  int target(int h) const { return target_vertex[h]; }
  int source(int h) const { return target_vertex[h ^ 1]; }
  int face(int h) const { return incident_face[h]; }
  /// the outgoing halfedge after `h` counterclockwise around its source
  int ccw(int h) const { return twin(prev(h)); }
  /// the outgoing halfedge before `h` counterclockwise around its source
  int cw(int h) const { return next(twin(h)); }
  double length(int h) const { return edge_length[h >> 1]; }
  double angle_sum(int v) const { return vertex_angle_sum[v]; }

  int halfedges_capacity() const { return int(next_halfedge.size()); }
  int edges_capacity() const { return int(edge_length.size()); }
  int vertices_capacity() const { return int(vertex_halfedge.size()); }
  int faces_capacity() const { return int(face_halfedge.size()); }
  bool edge_alive(int e) const { return next_halfedge[2 * e] != null_index; }
  bool vertex_alive(int v) const { return vertex_halfedge[v] != null_index; }
  bool face_alive(int f) const { return face_halfedge[f] != null_index; }
  int number_of_vertices() const { return vertices_capacity() - int(free_vertices.size()); }
  int number_of_edges() const { return edges_capacity() - int(free_edges.size()); }
  int number_of_faces() const { return faces_capacity() - int(free_faces.size()); }

  int degree(int v) const {
    int d = 0;
    const int h0 = vertex_halfedge[v];
    int h = h0;
    do {
      ++d;
      h = ccw(h);
    } while(h != h0);
    return d;
  }
  /// whether degree(v) >= k, walking at most k outgoing halfedges
  bool degree_at_least(int v, int k) const {
    const int h0 = vertex_halfedge[v];
    int h = h0;
    for(int d = 1; d < k; ++d) {
      h = ccw(h);
      if(h == h0)
        return false;
    }
    return true;
  }

  /// whether the arrays describe a closed triangulation that every navigation above can walk
  /// without leaving the arrays or looping forever: index ranges, twins alive together, faces of
  /// three halfedges, vertex umbrellas that return to their start (manifold), free lists of
  /// exactly the dead elements, finite positive lengths with the strict triangle inequality in
  /// every face, finite signposts and angle sums. Bounded work, for data read from a file.
  bool is_consistent() const {
    const std::size_t nh = next_halfedge.size(), nv = vertex_halfedge.size(),
                      nf = face_halfedge.size();
    if(nh % 2 != 0 || target_vertex.size() != nh || incident_face.size() != nh ||
       signpost.size() != nh || edge_length.size() != nh / 2 || vertex_angle_sum.size() != nv)
      return false;
    auto index = [](int i, std::size_t n) { return i >= 0 && std::size_t(i) < n; };
    auto alive_h = [&](int h) { return index(h, nh) && next_halfedge[h] != null_index; };
    std::vector<int> outgoing(nv, 0);
    for(std::size_t hu = 0; hu < nh; ++hu) {
      const int h = int(hu);
      if(next_halfedge[h] == null_index) {
        if(next_halfedge[h ^ 1] != null_index)
          return false;
        continue;
      }
      const int h1 = next_halfedge[h];
      if(!alive_h(h1) || !alive_h(next_halfedge[h1]))
        return false;
      const int h2 = next_halfedge[h1];
      if(next_halfedge[h2] != h || h1 == h || h2 == h || h1 == h2 || !alive_h(h ^ 1))
        return false;
      const int f = incident_face[h];
      if(!index(f, nf) || incident_face[h1] != f || incident_face[h2] != f)
        return false;
      const int r = face_halfedge[f];
      if(r != h && r != h1 && r != h2)
        return false;
      if(!index(target_vertex[h], nv) || !index(target_vertex[h ^ 1], nv) ||
         target_vertex[h] != target_vertex[h1 ^ 1])
        return false;
      ++outgoing[target_vertex[h ^ 1]];
      if(!std::isfinite(signpost[h]))
        return false;
    }
    for(std::size_t f = 0; f < nf; ++f) {
      const int r = face_halfedge[f];
      if(r == null_index)
        continue;
      if(!alive_h(r) || incident_face[r] != int(f))
        return false;
      const int r1 = next_halfedge[r], r2 = next_halfedge[r1];
      const double a = edge_length[r >> 1], b = edge_length[r1 >> 1], c = edge_length[r2 >> 1];
      if(!(std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && a > 0 && b > 0 && c > 0 &&
           a < b + c && b < a + c && c < a + b))
        return false;
    }
    for(std::size_t v = 0; v < nv; ++v) {
      const int h0 = vertex_halfedge[v];
      if(h0 == null_index) {
        if(outgoing[v] != 0)
          return false;
        continue;
      }
      if(!alive_h(h0) || target_vertex[h0 ^ 1] != int(v) || outgoing[v] == 0 ||
         !(std::isfinite(vertex_angle_sum[v]) && vertex_angle_sum[v] > 0))
        return false;
      int h = h0;
      for(int k = 1; k < outgoing[v]; ++k) { // one umbrella covers every outgoing halfedge
        h = ccw(h);
        if(h == h0)
          return false;
      }
      if(ccw(h) != h0)
        return false;
    }
    // the free lists hold exactly the dead elements, once each
    auto free_list_ok = [&](const std::vector<int>& list, std::size_t n, auto dead) {
      std::vector<char> seen(n, 0);
      std::size_t dead_count = 0;
      for(std::size_t i = 0; i < n; ++i)
        dead_count += dead(int(i)) ? 1 : 0;
      for(int i : list) {
        if(!index(i, n) || seen[i] || !dead(i))
          return false;
        seen[i] = 1;
      }
      return list.size() == dead_count;
    };
    return free_list_ok(free_vertices, nv,
                        [&](int v) { return vertex_halfedge[v] == null_index; }) &&
           free_list_ok(free_edges, nh / 2,
                        [&](int e) { return next_halfedge[2 * e] == null_index; }) &&
           free_list_ok(free_faces, nf, [&](int f) { return face_halfedge[f] == null_index; });
  }

  /// position of `h` among the halfedges of its face, counted from the face's reference halfedge
  int index_in_face(int h) const {
    const int r = face_halfedge[incident_face[h]];
    if(h == r)
      return 0;
    return next_halfedge[r] == h ? 1 : 2;
  }
  std::array<int, 3> face_halfedges(int f) const {
    const int h0 = face_halfedge[f];
    const int h1 = next_halfedge[h0];
    return {{h0, h1, next_halfedge[h1]}};
  }
  std::array<int, 3> face_vertices(int f) const {
    const std::array<int, 3> h = face_halfedges(f);
    return {{source(h[0]), source(h[1]), source(h[2])}};
  }

  // ------------------------------------------------------------------ geometry
  /// corner angle at the source of `h` inside face(h)
  double corner_angle(int h) const {
    return angle_from_lengths(length(h), length(prev(h)), length(next(h)));
  }
  double face_area(int f) const {
    const std::array<int, 3> h = face_halfedges(f);
    return area_from_lengths(length(h[0]), length(h[1]), length(h[2]));
  }
  /// half the cotangent of the angle opposite to `h` in face(h)
  double halfedge_cotan_weight(int h) const {
    const double lij = length(h), ljk = length(next(h)), lki = length(prev(h));
    const double area = area_from_lengths(lij, ljk, lki);
    return (ljk * ljk + lki * lki - lij * lij) / (8 * area);
  }
  double edge_cotan_weight(int e) const {
    return halfedge_cotan_weight(2 * e) + halfedge_cotan_weight(2 * e + 1);
  }
  /// corners of face `f` laid out in the plane: reference halfedge from the origin along +x
  std::array<Vec2, 3> face_layout(int f) const {
    const std::array<int, 3> h = face_halfedges(f);
    const double l0 = length(h[0]);
    return {{Vec2(0, 0), Vec2(l0, 0), third_corner(l0, length(h[1]), length(h[2]))}};
  }
  /// corner angle spanned by the signposts from `h` to its counterclockwise successor;
  /// the full angle sum for a vertex of degree one
  double signpost_span(int h) const {
    const int s = ccw(h);
    const double theta = vertex_angle_sum[source(h)];
    if(s == h)
      return theta;
    const double span = standardize_angle(signpost[s] - signpost[h], theta);
    return span == 0 ? theta : span;
  }

  // ------------------------------------------------------------------ signposts
  /// sets the signpost of `h` from its clockwise neighbour (the CW-neighbour rule)
  void update_signpost_from_cw(int h) {
    const int c = cw(h);
    signpost[h] = standardize_angle(signpost[c] + corner_angle(c), vertex_angle_sum[source(h)]);
  }
  /// sets the signposts of all outgoing halfedges of source(h0) counterclockwise from h0
  void accumulate_signposts_ccw(int h0) {
    const double theta = vertex_angle_sum[source(h0)];
    int h = h0;
    for(int s = ccw(h); s != h0; h = s, s = ccw(s))
      signpost[s] = standardize_angle(signpost[h] + corner_angle(h), theta);
  }

  // ------------------------------------------------------------------ allocation
  int new_vertex() {
    if(!free_vertices.empty()) {
      const int v = free_vertices.back();
      free_vertices.pop_back();
      return v;
    }
    vertex_halfedge.push_back(null_index);
    vertex_angle_sum.push_back(two_pi);
    return int(vertex_halfedge.size()) - 1;
  }
  int new_edge() {
    if(!free_edges.empty()) {
      const int e = free_edges.back();
      free_edges.pop_back();
      return e;
    }
    for(int i = 0; i < 2; ++i) {
      next_halfedge.push_back(null_index);
      target_vertex.push_back(null_index);
      incident_face.push_back(null_index);
      signpost.push_back(0);
    }
    edge_length.push_back(0);
    return int(edge_length.size()) - 1;
  }
  int new_face() {
    if(!free_faces.empty()) {
      const int f = free_faces.back();
      free_faces.pop_back();
      return f;
    }
    face_halfedge.push_back(null_index);
    return int(face_halfedge.size()) - 1;
  }
  void delete_vertex(int v) {
    vertex_halfedge[v] = null_index;
    free_vertices.push_back(v);
  }
  void delete_edge(int e) {
    for(int h = 2 * e; h < 2 * e + 2; ++h)
      next_halfedge[h] = target_vertex[h] = incident_face[h] = null_index;
    free_edges.push_back(e);
  }
  void delete_face(int f) {
    face_halfedge[f] = null_index;
    free_faces.push_back(f);
  }
  /// links three halfedges into face `f`, `h0` becoming its reference halfedge
  void make_face(int f, int h0, int h1, int h2) {
    next_halfedge[h0] = h1;
    next_halfedge[h1] = h2;
    next_halfedge[h2] = h0;
    incident_face[h0] = incident_face[h1] = incident_face[h2] = f;
    face_halfedge[f] = h0;
  }
};

/// the parameter along edge E of T (0 at the source of its halfedge 2E, 1 at its target) of a
/// vertex or edge point p on the closed edge; none for a face point or a point off E
inline std::optional<double>
parameter_on_edge(const Triangulation& T, const Surface_point& p, int E) {
  if(p.is_edge())
    return p.element == E ? std::optional<double>(p.t()) : std::nullopt;
  if(p.is_vertex()) {
    if(T.source(2 * E) == p.element)
      return 0.0;
    if(T.target(2 * E) == p.element)
      return 1.0;
  }
  return std::nullopt;
}

/// expresses point p (vertex, edge or face point of T) as barycentric coordinates of face f
/// (in the order of the face's halfedges from its reference halfedge); false if p is not in
/// the closed face
inline bool
point_in_face(const Triangulation& T, const Surface_point& p, int f, std::array<double, 3>& b) {
  const std::array<int, 3> h = T.face_halfedges(f);
  b = {{0, 0, 0}};
  switch(p.kind) {
  case Surface_point::FACE:
    if(p.element != f)
      return false;
    b = p.coordinates;
    return true;
  case Surface_point::VERTEX:
    for(int i = 0; i < 3; ++i)
      if(T.source(h[i]) == p.element) {
        b[i] = 1;
        return true;
      }
    return false;
  case Surface_point::EDGE:
    for(int i = 0; i < 3; ++i)
      if((h[i] >> 1) == p.element) {
        const double t_h = (h[i] & 1) ? 1.0 - p.t() : p.t();
        b[i] = 1.0 - t_h;
        b[(i + 1) % 3] = t_h;
        return true;
      }
    return false;
  }
  return false;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRIANGULATION_H
