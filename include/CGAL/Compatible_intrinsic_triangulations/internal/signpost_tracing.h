// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_TRACING_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_TRACING_H

// Tracing (SPEC-signpost-and-overlay.md): geodesics traced over the input mesh from a signpost,
// intrinsic edges traced onto the input mesh, and points moved between the input and the
// intrinsic mesh (equivalent points). Member functions of Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
Trace_result Signpost_core<Layout>::trace_on_input(const Surface_point& start,
                                                   double angle,
                                                   double length,
                                                   std::vector<Surface_point>* path,
                                                   int max_crossings) const {
  return Geodesic_tracer<Layout>(input(), m_layout)
      .trace(start, angle, length, path, max_crossings);
}

template <class Layout>
Trace_result Signpost_core<Layout>::trace_on_intrinsic(const Surface_point& start,
                                                       double angle,
                                                       double length,
                                                       std::vector<Surface_point>* path) const {
  return Geodesic_tracer<Layout>(m_tri, m_layout).trace(start, angle, length, path, 0);
}

template <class Layout>
double
Signpost_core<Layout>::trace_halfedge(int h, std::vector<Surface_point>& path, bool trim) const {
  const Surface_point& src = m_location[m_tri.source(h)];
  const Surface_point& dst = m_location[m_tri.target(h)];
  if(partially_original_segment(h >> 1)) {
    path.assign({src, dst});
    return 0;
  }
  const Trace_result r = trace_halfedge_raw(h, &path);
  const double err = distance(r.end, dst);
  if(!trim || dst.is_face())
    return err;
  std::size_t n = path.size();
  auto droppable = [&](const Surface_point& p) {
    if(p.is_face() || p.is_vertex())
      return true;
    if(dst.is_vertex()) {
      const Triangulation& I = input();
      return I.source(2 * p.element) == dst.element || I.target(2 * p.element) == dst.element;
    }
    return p.element == dst.element; // crossing of the target's own edge
  };
  while(n > 1 && droppable(path[n - 1]))
    --n;
  if(n >= 1 && adjacent(path[n - 1], dst)) {
    path.resize(n);
    path.push_back(dst);
  }
  return err;
}

template <class Layout>
void Signpost_core<Layout>::trace_all_edges(Edge_traces& out, bool trim) const {
  const int ne = m_tri.edges_capacity();
  out.offsets.assign(ne + 1, 0);
  out.points.clear();
  out.errors.assign(ne, 0);
  std::vector<Surface_point> path;
  for(int e = 0; e < ne; ++e) {
    out.offsets[e] = int(out.points.size());
    if(!m_tri.edge_alive(e))
      continue;
    out.errors[e] = trace_halfedge(2 * e, path, trim);
    out.points.insert(out.points.end(), path.begin(), path.end());
  }
  out.offsets[ne] = int(out.points.size());
}

template <class Layout>
double Signpost_core<Layout>::distance(const Surface_point& a, const Surface_point& b) const {
  const std::array<double, 3> p = m_input->position(a), q = m_input->position(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

template <class Layout>
double Signpost_core<Layout>::signpost_error(int e) const {
  if(partially_original_segment(e))
    return 0;
  const Trace_result r = trace_halfedge_raw(2 * e, nullptr);
  return distance(r.end, m_location[m_tri.target(2 * e)]);
}

template <class Layout>
Surface_point
Signpost_core<Layout>::equivalent_point_on_intrinsic(const Surface_point& p_in) const {
  const Triangulation& I = input();
  Surface_point p = reduce(I, p_in);
  if(p.is_vertex())
    return p; // original vertex i is intrinsic vertex i
  if(p.is_edge()) {
    if(std::optional<Surface_point> q = preserved_input_edge_point(p.element, p.t()))
      return *q;
    std::array<double, 3> b;
    in_face(I, p, I.face(2 * p.element), b);
    p = Surface_point::face(I.face(2 * p.element), b[0], b[1], b[2]);
  }
  // trace from the nearest corner of the input face over the intrinsic mesh
  int corner;
  double angle, len;
  shortest_corner_vector(I, p, corner, angle, len);
  const int h = I.face_halfedges(p.element)[corner];
  const int v = I.source(h);
  const Trace_result r =
      trace_on_intrinsic(Surface_point::vertex(v),
                         I.signpost[h] + angle * I.signpost_span(h) / I.corner_angle(h), len);
  return r.end;
}

template <class Layout>
Surface_point Signpost_core<Layout>::equivalent_point_on_input(const Surface_point& p_int) const {
  Surface_point p = reduce(m_tri, p_int);
  if(p.is_vertex())
    return m_location[p.element];
  if(p.is_edge()) {
    if(std::optional<Input_edge_segment> s = partially_original_segment(p.element)) {
      const double t = (1 - p.t()) * s->t_source + p.t() * s->t_target;
      return reduce(input(), Surface_point::edge(s->input_edge, t));
    }
    std::array<double, 3> b;
    const int f = m_tri.face(2 * p.element);
    in_face(m_tri, p, f, b);
    p = Surface_point::face(f, b[0], b[1], b[2]);
  }
  int corner;
  double angle, len;
  shortest_corner_vector(m_tri, p, corner, angle, len);
  const int h = m_tri.face_halfedges(p.element)[corner];
  const int v = m_tri.source(h);
  const double a = m_tri.signpost[h] + angle * m_tri.signpost_span(h) / m_tri.corner_angle(h);
  return trace_on_input(m_location[v], a, len).end;
}

template <class Layout>
void Signpost_core<Layout>::shortest_corner_vector(
    const Triangulation& T, const Surface_point& p, int& corner, double& angle, double& len) {
  const std::array<Vec2, 3> c = T.face_layout(p.element);
  const Vec2 q = p.coordinates[0] * c[0] + p.coordinates[1] * c[1] + p.coordinates[2] * c[2];
  corner = 0;
  len = -1;
  for(int i = 0; i < 3; ++i) {
    const double d = (q - c[i]).norm();
    if(len < 0 || d <= len) {
      len = d;
      corner = i;
    }
  }
  const Vec2 side = c[(corner + 1) % 3] - c[corner];
  const Vec2 w = q - c[corner];
  angle = std::atan2(cross(side, w), dot(side, w));
  const double ca = T.corner_angle(T.face_halfedges(p.element)[corner]);
  angle = std::clamp(angle, 0.0, ca);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_TRACING_H
