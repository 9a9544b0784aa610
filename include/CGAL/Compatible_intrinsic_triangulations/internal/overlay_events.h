// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EVENTS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EVENTS_H

// Step 1 of the overlay (paper Sec. 5.1): every intrinsic edge traced on both input meshes, its
// crossings with the input edges of each side ("events") merged by arc length into the overlay
// vertices shared by the two faces of the edge. Member functions of Overlay_builder
// (internal/overlay_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
void Overlay_builder<Layout>::end_trace_at_face_point(const Triangulation& I,
                                                      const Tri& S,
                                                      std::vector<Surface_point>& path,
                                                      const Surface_point& dst) {
  const Surface_point end = path.back();
  while(path.size() > 1 && path.back().is_face())
    path.pop_back();
  if(common_input_face(I, path.back(), dst) != null_index) {
    path.push_back(dst);
    return;
  }
  // the trace ended in a face next to the target's (the target lies within rounding of
  // their common edge): cross that edge at the target's projection on it
  int after = null_index;
  if(end.is_face())
    after = end.element;
  else if(path.back().is_edge() && path.size() >= 2) {
    const int E = path.back().element;
    const int before = common_input_face(I, path[path.size() - 2], path.back());
    after = I.face(2 * E) == before ? I.face(2 * E + 1) : I.face(2 * E);
  }
  if(after == null_index)
    return;
  const int shared = S.shared_input_edge(after, dst.element);
  if(shared == null_index)
    return;
  std::array<double, 3> bd;
  Tri::in_face(I, dst, dst.element, bd);
  const int hs = I.face(2 * shared) == dst.element ? 2 * shared : 2 * shared + 1;
  const int i = I.index_in_face(hs);
  const double w_src = bd[i], w_dst = bd[(i + 1) % 3];
  double t = w_src + w_dst > 0 ? w_dst / (w_src + w_dst) : 0.5;
  if(hs & 1)
    t = 1 - t;
  path.push_back(Surface_point::edge(shared, t));
  path.push_back(dst);
}

template <class Layout>
bool Overlay_builder<Layout>::collect_events(std::string& message) {
  const Triangulation& T = m_sp[0]->intrinsic();
  const int ne = T.edges_capacity();
  const int nv = T.vertices_capacity();
  add_intrinsic_vertices();
  std::vector<Surface_point> path;
  std::vector<double> cum;
  std::array<std::vector<Event>, 2> ev;
  std::array<std::vector<double>, 2> path_s; // arc-length fraction of every path point
  std::array<std::vector<Surface_point>, 2> paths;
  for(int e = 0; e < ne; ++e) {
    m_event_offsets[e] = int(m_events.size());
    if(!T.edge_alive(e))
      continue;
    for(int s = 0; s < 2; ++s) {
      if(!trace_edge(e, s, path, cum, ev[s], path_s[s], message))
        return false;
      paths[s] = path;
    }
    merge_events(e, ev, paths, path_s);
  }
  m_event_offsets[ne] = int(m_events.size());
  m_first_event_vertex = nv;
  return true;
}

template <class Layout>
void Overlay_builder<Layout>::add_intrinsic_vertices() {
  const Triangulation& T = m_sp[0]->intrinsic();
  const int ne = T.edges_capacity();
  Overlay_data& out = *m_out;
  // overlay vertices 0..nv-1 are the intrinsic vertices (dead slots are unused)
  const int nv = T.vertices_capacity();
  out.location.assign(nv, {{Surface_point(), Surface_point()}});
  out.kind.assign(nv, Overlay_data::INTRINSIC_VERTEX);
  out.intrinsic_vertex.assign(nv, -1);
  for(int v = 0; v < nv; ++v)
    if(T.vertex_alive(v)) {
      out.location[v][0] = Tri::reduce(input(0), m_sp[0]->location(v));
      out.location[v][1] = Tri::reduce(input(1), m_sp[1]->location(m_vertex_b[v]));
      out.intrinsic_vertex[v] = v;
    }
  m_event_offsets.assign(ne + 1, 0);
  m_events.clear();
  for(int s = 0; s < 2; ++s)
    m_side[s].assign(ne, Side_trace());
}

template <class Layout>
bool Overlay_builder<Layout>::trace_edge(int e,
                                         int s,
                                         std::vector<Surface_point>& path,
                                         std::vector<double>& cum,
                                         std::vector<Event>& ev,
                                         std::vector<double>& path_s,
                                         std::string& message) {
  ev.clear();
  const Tri& S = *m_sp[s];
  const Triangulation& I = input(s);
  const int h = s == 0 ? 2 * e : m_halfedge_b[2 * e];
  if(h == null_index)
    return fail(message, "an intrinsic edge of A has no partner on B");
  const int es = h >> 1;
  const bool reversed = (h & 1) != 0; // A's canonical direction is the twin of es's
  Side_trace& st = m_side[s][e];
  st.along = S.partially_original_segment(es);
  if(st.along && reversed)
    std::swap(st.along->t_source, st.along->t_target);
  S.trace_halfedge(2 * es, path, true);
  const Surface_point src = S.location(S.intrinsic().source(2 * es));
  const Surface_point dst = S.location(S.intrinsic().target(2 * es));
  if(dst.is_face() && !path.empty() && path.back() != dst)
    end_trace_at_face_point(I, S, path, dst);
  if(path.size() < 2 || path.front() != src || path.back() != dst) {
    std::ostringstream os;
    os << "the trace of intrinsic edge " << e << " on " << (s == 0 ? "A" : "B")
       << " does not end at its endpoint (signpost error too large)";
    return fail(message, os.str());
  }
  if(reversed)
    std::reverse(path.begin(), path.end());
  // arc lengths
  cum.assign(path.size(), 0);
  for(std::size_t k = 1; k < path.size(); ++k)
    cum[k] = cum[k - 1] + S.distance(path[k - 1], path[k]);
  const double L = cum.back();
  path_s.resize(path.size());
  for(std::size_t k = 0; k < path.size(); ++k)
    path_s[k] = L > 0 ? cum[k] / L : double(k) / double(path.size() - 1);
  path_s.back() = 1;
  st.gap_face.resize(path.size() - 1);
  for(std::size_t k = 0; k + 1 < path.size(); ++k) {
    st.gap_face[k] = common_input_face(I, path[k], path[k + 1]);
    if(st.gap_face[k] == null_index && !st.along)
      return fail(message, "two consecutive points of a traced intrinsic edge share no "
                           "input face");
  }
  for(std::size_t k = 1; k + 1 < path.size(); ++k) {
    const Surface_point& p = path[k];
    if(!p.is_edge())
      return fail(message, "a traced intrinsic edge passes through an input vertex");
    const int F1 = st.gap_face[k - 1];
    const int hE = I.face(2 * p.element) == F1 ? 2 * p.element : 2 * p.element + 1;
    Event x;
    x.s = path_s[k];
    x.E = p.element;
    x.t = p.t();
    x.side = s;
    x.dir = (hE & 1) ? -1 : +1;
    ev.push_back(x);
  }
  return true;
}

template <class Layout>
void Overlay_builder<Layout>::merge_events(int e,
                                           const std::array<std::vector<Event>, 2>& ev,
                                           const std::array<std::vector<Surface_point>, 2>& paths,
                                           const std::array<std::vector<double>, 2>& path_s) {
  Overlay_data& out = *m_out;
  // merge by s (the tie rule of set_tie_rule(): by default, exact ties put A first), and
  // locate every event on the other side
  std::size_t i = 0, j = 0;
  const auto a_first = [this](double sa, double sb) {
    if(std::abs(sa - sb) <= m_tie_window) {
      ++m_ties;
      return !m_b_first_on_ties;
    }
    return sa < sb;
  };
  while(i < ev[0].size() || j < ev[1].size()) {
    const bool take_a = j == ev[1].size() || (i < ev[0].size() && a_first(ev[0][i].s, ev[1][j].s));
    Event x = take_a ? ev[0][i] : ev[1][j];
    x.gap[0] = int(i) + (take_a ? 1 : 0); // a P-event k sits at path point k+1 ...
    x.gap[1] = int(j) + (take_a ? 0 : 1);
    // ... and the gap of the other side is the number of its events before
    std::array<Surface_point, 2> loc;
    const int own = x.side, other = 1 - x.side;
    loc[own] = Tri::reduce(input(own), Surface_point::edge(x.E, x.t));
    loc[other] = point_at(other, e, paths[other], path_s[other], x.gap[other], x.s);
    out.location.push_back(loc);
    out.kind.push_back(own == 0 ? Overlay_data::A_EDGE_CROSSING : Overlay_data::B_EDGE_CROSSING);
    out.intrinsic_vertex.push_back(-1);
    m_events.push_back(x);
    if(take_a)
      ++i;
    else
      ++j;
  }
}

template <class Layout>
Surface_point Overlay_builder<Layout>::point_at(int P,
                                                int e,
                                                const std::vector<Surface_point>& path,
                                                const std::vector<double>& ps,
                                                int g,
                                                double s) const {
  const Side_trace& st = m_side[P][e];
  const Triangulation& I = input(P);
  if(st.along) {
    const double t = (1 - s) * st.along->t_source + s * st.along->t_target;
    return Tri::reduce(I, Surface_point::edge(st.along->input_edge, t));
  }
  // g = number of P-events before the point: the segment [path[g], path[g+1]]
  const int k = std::min(std::max(g, 0), int(path.size()) - 2);
  const int F = st.gap_face[k];
  std::array<double, 3> b0, b1;
  Tri::in_face(I, path[k], F, b0);
  Tri::in_face(I, path[k + 1], F, b1);
  const double span = ps[k + 1] - ps[k];
  double lambda = span > 0 ? (s - ps[k]) / span : 0.5;
  lambda = std::min(1.0, std::max(0.0, lambda));
  std::array<double, 3> b;
  for(int c = 0; c < 3; ++c)
    b[c] = (1 - lambda) * b0[c] + lambda * b1[c];
  // keep exact zeros of both ends (the segment lies on that side of the face)
  for(int c = 0; c < 3; ++c)
    if(b0[c] == 0 && b1[c] == 0)
      b[c] = 0;
  const double sum = b[0] + b[1] + b[2];
  for(int c = 0; c < 3; ++c)
    b[c] /= sum;
  return Tri::reduce(I, Surface_point::face(F, b[0], b[1], b[2]));
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EVENTS_H
