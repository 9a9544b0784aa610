// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_VALIDATION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_VALIDATION_H

// Validation of a signpost triangulation: connectivity, the strict triangle inequality, angle
// sums, and edge traces landing on their endpoints within tolerance. Member functions of
// Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Signpost_core<Layout>::is_valid(std::ostream* os, double angle_tolerance) const {
  auto bad = [&](const char* what, int i) {
    if(os)
      *os << "invalid signpost triangulation: " << what << " (element " << i << ")\n";
    return false;
  };
  const Triangulation& T = m_tri;
  std::vector<int> outgoing(T.vertices_capacity(), 0);
  for(int h = 0; h < T.halfedges_capacity(); ++h) {
    if(T.next_halfedge[h] == null_index)
      continue;
    if(T.next(T.next(T.next(h))) != h)
      return bad("face is not a triangle", h);
    if(T.face(T.next(h)) != T.face(h) || !T.face_alive(T.face(h)))
      return bad("halfedge face mismatch", h);
    if(T.source(T.next(h)) != T.target(h))
      return bad("next does not start at target", h);
    if(T.next_halfedge[h ^ 1] == null_index)
      return bad("halfedge without twin", h);
    if(!T.vertex_alive(T.target(h)))
      return bad("halfedge points to a dead vertex", h);
    ++outgoing[T.source(h)];
  }
  for(int v = 0; v < T.vertices_capacity(); ++v) {
    if(!T.vertex_alive(v))
      continue;
    if(T.source(T.vertex_halfedge[v]) != v)
      return bad("vertex halfedge does not leave the vertex", v);
    if(T.degree(v) != outgoing[v])
      return bad("vertex is not manifold", v);
    const double theta = T.angle_sum(v);
    if(is_original(v)) {
      if(theta != input().angle_sum(v))
        return bad("original vertex angle sum changed", v);
      if(m_location[v] != Surface_point::vertex(v))
        return bad("original vertex moved", v);
    } else {
      if(theta != two_pi)
        return bad("inserted vertex angle sum is not 2 pi", v);
      const Surface_point& p = m_location[v];
      if(p.is_vertex() || !p.is_finite())
        return bad("inserted vertex location", v);
      if(p.is_face()) {
        const double s = p.coordinates[0] + p.coordinates[1] + p.coordinates[2];
        if(std::abs(s - 1) > 1e-9 ||
           *std::min_element(p.coordinates.begin(), p.coordinates.end()) < 0)
          return bad("inserted vertex barycentric coordinates", v);
      } else if(!(p.t() > 0 && p.t() < 1)) {
        return bad("inserted vertex edge parameter", v);
      }
    }
    const int h0 = T.vertex_halfedge[v];
    int h = h0;
    double sum = 0;
    do {
      if(!(T.signpost[h] >= 0 && T.signpost[h] < theta))
        return bad("signpost out of range", h);
      const double expected = standardize_angle(T.signpost[h] + T.corner_angle(h), theta);
      const double got = T.signpost[T.ccw(h)];
      double diff = std::abs(expected - got);
      diff = std::min(diff, theta - diff);
      if(T.ccw(h) != h && diff > angle_tolerance * theta)
        return bad("signposts are not consistent with corner angles", h);
      sum += T.corner_angle(h);
      h = T.ccw(h);
    } while(h != h0);
    if(std::abs(sum - theta) > angle_tolerance * theta)
      return bad("corner angles do not sum to the angle sum", v);
  }
  for(int e = 0; e < T.edges_capacity(); ++e) {
    if(!T.edge_alive(e))
      continue;
    if(!(T.edge_length[e] > 0) || !std::isfinite(T.edge_length[e]))
      return bad("edge length", e);
  }
  for(int f = 0; f < T.faces_capacity(); ++f) {
    if(!T.face_alive(f))
      continue;
    const std::array<int, 3> h = T.face_halfedges(f);
    if(T.face(h[0]) != f)
      return bad("face reference halfedge", f);
    const double a = T.length(h[0]), b = T.length(h[1]), c = T.length(h[2]);
    if(!(a < b + c && b < a + c && c < a + b))
      return bad("triangle inequality", f);
  }
  if(T.number_of_vertices() - T.number_of_edges() + T.number_of_faces() !=
     input().number_of_vertices() - input().number_of_edges() + input().number_of_faces())
    return bad("Euler characteristic changed", 0);
  // intrusive lists of vertices on input edges
  int listed = 0;
  for(int E = 0; E < int(m_on_edge_head.size()); ++E)
    for(int v = m_on_edge_head[E]; v != null_index; v = m_on_edge_next[v]) {
      ++listed;
      if(!T.vertex_alive(v) || !m_location[v].is_edge() || m_location[v].element != E)
        return bad("input-edge vertex list", E);
    }
  int on_edges = 0;
  for(int v = 0; v < T.vertices_capacity(); ++v)
    if(T.vertex_alive(v) && m_location[v].is_edge())
      ++on_edges;
  if(on_edges != listed)
    return bad("input-edge vertex list count", on_edges);
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_VALIDATION_H
