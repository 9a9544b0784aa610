// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_ORIGINALITY_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_ORIGINALITY_H

// Originality: which intrinsic edges run along input edges, and where input edge points are
// preserved as intrinsic vertices or edge points. Member functions of Signpost_core
// (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
int Signpost_core<Layout>::input_edge_between(int a, int b, double len) const {
  const Triangulation& I = input();
  const int h0 = I.vertex_halfedge[a];
  int best = null_index;
  double best_gap = 0;
  int h = h0;
  do {
    if(I.target(h) == b) {
      const double gap = std::abs(I.length(h) - len);
      if(best == null_index || gap < best_gap) {
        best = h >> 1;
        best_gap = gap;
      }
    }
    h = I.ccw(h);
  } while(h != h0);
  return best;
}

template <class Layout>
std::optional<double> Signpost_core<Layout>::parameter_on_input_edge(const Surface_point& p,
                                                                     int E) const {
  return parameter_on_edge(input(), p, E);
}

template <class Layout>
std::optional<Input_edge_segment> Signpost_core<Layout>::partially_original_segment(int e) const {
  const Surface_point& p = m_location[m_tri.source(2 * e)];
  const Surface_point& q = m_location[m_tri.target(2 * e)];
  if(p.is_face() || q.is_face())
    return std::nullopt;
  const double len = m_tri.edge_length[e];
  int E = null_index;
  if(p.is_edge())
    E = p.element;
  else if(q.is_edge())
    E = q.element;
  else
    E = input_edge_between(p.element, q.element, len);
  if(E == null_index)
    return std::nullopt;
  const std::optional<double> t0 = parameter_on_input_edge(p, E);
  const std::optional<double> t1 = parameter_on_input_edge(q, E);
  if(!t0 || !t1 || *t0 == *t1)
    return std::nullopt;
  const double expected = std::abs(*t1 - *t0) * input().edge_length[E];
  const double tol = m_tol.edge_originality;
  if(!(len < (1 + tol) * expected && len > (1 - tol) * expected))
    return std::nullopt;
  return Input_edge_segment{E, *t0, *t1};
}

template <class Layout>
std::optional<int> Signpost_core<Layout>::original_input_edge(int e) const {
  const std::optional<Input_edge_segment> s = partially_original_segment(e);
  if(!s || std::min(s->t_source, s->t_target) != 0 || std::max(s->t_source, s->t_target) != 1)
    return std::nullopt;
  return s->input_edge;
}

template <class Layout>
std::optional<Surface_point> Signpost_core<Layout>::preserved_input_edge_point(int E,
                                                                               double t) const {
  const Triangulation& I = input();
  // nearest intrinsic vertices on E below and above t
  int lo = I.source(2 * E), hi = I.target(2 * E);
  double t_lo = 0, t_hi = 1;
  if(t == 0)
    return Surface_point::vertex(lo);
  if(t == 1)
    return Surface_point::vertex(hi);
  for(int v = m_on_edge_head[E]; v != null_index; v = m_on_edge_next[v]) {
    const double tv = m_location[v].t();
    if(tv == t)
      return Surface_point::vertex(v);
    if(tv < t && tv > t_lo) {
      t_lo = tv;
      lo = v;
    } else if(tv > t && tv < t_hi) {
      t_hi = tv;
      hi = v;
    }
  }
  const int h0 = m_tri.vertex_halfedge[lo];
  int h = h0;
  do {
    if(m_tri.target(h) == hi) {
      const std::optional<Input_edge_segment> s = partially_original_segment(h >> 1);
      if(s && s->input_edge == E) {
        const double s_param = (t - s->t_source) / (s->t_target - s->t_source);
        return Surface_point::edge(h >> 1, std::clamp(s_param, 0.0, 1.0));
      }
    }
    h = m_tri.ccw(h);
  } while(h != h0);
  return std::nullopt;
}

template <class Layout>
bool Signpost_core<Layout>::is_input_edge_preserved(int E) const {
  const Triangulation& I = input();
  const int a = I.source(2 * E), b = I.target(2 * E);
  const int h0 = m_tri.vertex_halfedge[a];
  int h = h0;
  do {
    if(m_tri.target(h) == b && original_input_edge(h >> 1) == std::optional<int>(E))
      return true;
    h = m_tri.ccw(h);
  } while(h != h0);
  return false;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_ORIGINALITY_H
