// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORRECTION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORRECTION_H

// Signpost correction: after a long sequence of operations the stored signposts of a vertex are
// re-derived from traces so that every edge trace keeps landing on its endpoint. Member functions
// of Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
int Signpost_core<Layout>::correct_signposts(double threshold) {
  int corrected = 0;
  std::vector<Surface_point> path;
  for(int e = 0; e < m_tri.edges_capacity(); ++e) {
    if(!m_tri.edge_alive(e))
      continue;
    if(std::optional<Input_edge_segment> seg = partially_original_segment(e)) {
      if(correct_original_edge(e, *seg))
        ++corrected;
      continue;
    }
    for(int h : {2 * e, 2 * e + 1}) {
      const Trace_result r = trace_halfedge_raw(h, &path);
      const Surface_point& dst = m_location[m_tri.target(h)];
      if(distance(r.end, dst) <= threshold)
        continue;
      if(reaim_halfedge(h, path, dst))
        ++corrected;
    }
  }
  return corrected;
}

template <class Layout>
bool Signpost_core<Layout>::correct_original_edge(int e, const Input_edge_segment& seg) {
  const double len = std::abs(seg.t_target - seg.t_source) * input().edge_length[seg.input_edge];
  bool changed = m_tri.edge_length[e] != len;
  m_tri.edge_length[e] = len;
  for(int h : {2 * e, 2 * e + 1}) {
    const int v = m_tri.source(h);
    const Surface_point& loc = m_location[v];
    const bool forward = (h == 2 * e) == (seg.t_target > seg.t_source);
    double phi;
    if(loc.is_vertex()) {
      const int H =
          2 * seg.input_edge + (input().source(2 * seg.input_edge) == loc.element ? 0 : 1);
      phi = input().signpost[H];
    } else {
      phi = forward ? 0.0 : pi;
    }
    if(m_tri.signpost[h] != phi) {
      m_tri.signpost[h] = phi;
      changed = true;
    }
  }
  return changed;
}

template <class Layout>
int Signpost_core<Layout>::face_towards(const Surface_point& p, int E) const {
  const Triangulation& I = input();
  std::array<double, 3> b;
  for(int f : {I.face(2 * E), I.face(2 * E + 1)})
    if(in_face(I, p, f, b))
      return f;
  return null_index;
}

template <class Layout>
bool Signpost_core<Layout>::reaim_halfedge(int h,
                                           const std::vector<Surface_point>& path,
                                           const Surface_point& dst) {
  const Triangulation& I = input();
  const Surface_point& src = m_location[m_tri.source(h)];
  if(path.size() < 2)
    return false;
  for(std::size_t k = 1; k + 1 < path.size(); ++k)
    if(!path[k].is_edge())
      return false;
  // the first face of the strip
  int f = null_index;
  if(path.size() == 2) {
    // no crossing: a common face of src and dst
    if(src.is_face())
      f = src.element;
    else if(dst.is_face())
      f = dst.element;
    else
      return false;
  } else {
    f = face_towards(src, path[1].element);
  }
  if(f == null_index)
    return false;
  std::array<double, 3> b;
  std::array<Vec2, 3> cur = I.face_layout(f);
  if(!in_face(I, src, f, b))
    return false;
  const int f0 = f;
  const Vec2 start = b[0] * cur[0] + b[1] * cur[1] + b[2] * cur[2];
  std::vector<std::pair<Vec2, Vec2>> portals;
  for(std::size_t k = 1; k + 1 < path.size(); ++k) {
    if(in_face(I, dst, f, b))
      break; // the strip reached a face of the target (a trace may circle a vertex target)
    const int E = path[k].element;
    const std::array<int, 3> fh = I.face_halfedges(f);
    int i = -1;
    for(int j = 0; j < 3; ++j)
      if((fh[j] >> 1) == E)
        i = j;
    if(i < 0)
      return false;
    const Vec2 A = cur[i], B = cur[(i + 1) % 3]; // halfedge fh[i] runs from A to B
    portals.push_back({A, B});
    const int g = fh[i] ^ 1;
    const int fg = I.face(g);
    const int jg = I.index_in_face(g);
    const std::array<Vec2, 3> cg = I.face_layout(fg);
    // rigid motion taking g's source to B and g's target to A
    const Vec2 gs = cg[jg], gt = cg[(jg + 1) % 3];
    const double rot = (A - B).arg() - (gt - gs).arg();
    const double cr = std::cos(rot), sr = std::sin(rot);
    for(int j = 0; j < 3; ++j) {
      const Vec2 d = cg[j] - gs;
      cur[j] = B + Vec2(cr * d.x - sr * d.y, sr * d.x + cr * d.y);
    }
    f = fg;
  }
  if(!in_face(I, dst, f, b))
    return false;
  const Vec2 end = b[0] * cur[0] + b[1] * cur[1] + b[2] * cur[2];
  for(const auto& pr : portals) {
    const CGAL::Orientation oa = m_layout.orientation(start, end, pr.first);
    const CGAL::Orientation ob = m_layout.orientation(start, end, pr.second);
    if(oa == CGAL::COLLINEAR || ob == CGAL::COLLINEAR || oa == ob)
      return false;
  }
  const double len = (end - start).norm();
  if(!(len > 0))
    return false;
  const double angle_face = (end - start).arg();
  double a;
  if(src.is_face()) {
    a = standardize_angle(angle_face, two_pi);
  } else if(src.is_edge()) {
    a = face_to_edge_angle(f0, src.element, angle_face);
  } else {
    // polar angle at an input vertex from the corner of the first face
    const std::array<int, 3> fh = I.face_halfedges(f0);
    int i = 0;
    while(I.source(fh[i]) != src.element)
      ++i;
    const std::array<Vec2, 3> c0 = I.face_layout(f0);
    const double ca = I.corner_angle(fh[i]);
    double rel = standardize_angle(angle_face - layout_halfedge_angle(c0, i), two_pi);
    if(rel > pi + 0.5 * ca)
      rel = 0;
    rel = std::clamp(rel, 0.0, ca);
    a = standardize_angle(I.signpost[fh[i]] + rel * I.signpost_span(fh[i]) / ca,
                          I.angle_sum(src.element));
  }
  m_tri.signpost[h] = a;
  m_tri.edge_length[h >> 1] = len;
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORRECTION_H
