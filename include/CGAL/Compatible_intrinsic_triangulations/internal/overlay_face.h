// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_FACE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_FACE_H

// Steps 3 and 4 of the overlay (paper Sec. 5.2) in one intrinsic face: its border (corners and
// events), the chords of both sides (overlay_chords.h), their crossings decided from the cyclic
// order of the chord ends and ordered along each chord by nesting, then the planar graph of the
// face with its rotation system and the face walk that gives the polygons (overlay_polygons.h).
// Member functions of Overlay_builder (internal/overlay_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Overlay_builder<Layout>::build_face(int f, std::string& message) {
  collect_border(f);
  // ---- chords of both sides
  m_chords.clear();
  for(int P = 0; P < 2; ++P)
    if(!find_chords(P, message))
      return false;
  // ---- crossings
  find_crossings();
  place_crossings();
  order_crossings_along_chords();
  // record the chords for the edge images
  record_chords();
  if(m_edge_images_only)
    return true;
  // ---- planar graph: nodes 0..m-1 border, m..m+nx-1 crossings
  build_darts();
  if(!build_rotation_system(message))
    return false;
  // ---- face walk
  return walk_polygons(f, message);
}

template <class Layout>
void Overlay_builder<Layout>::collect_border(int f) {
  const Triangulation& T = m_sp[0]->intrinsic();
  const std::array<int, 3> hs = T.face_halfedges(f);
  const std::array<Vec2, 3> L = T.face_layout(f);
  m_face_halfedges = hs;
  m_border.clear();
  for(int i = 0; i < 3; ++i) {
    const int h = hs[i];
    const int e = h >> 1;
    Border_item c{T.source(h), i, -1, -1, 0, 0, i, -1, L[i]};
    m_border.push_back(c);
    const int b = m_event_offsets[e], n = m_event_offsets[e + 1] - b;
    for(int r = 0; r < n; ++r) {
      const int k = (h & 1) ? n - 1 - r : r;
      const Event& x = m_events[b + k];
      const double sh = (h & 1) ? 1 - x.s : x.s;
      Border_item it;
      it.vertex = m_first_event_vertex + b + k;
      it.corner = -1;
      it.side = x.side;
      it.E = x.E;
      it.t = x.t;
      it.dir = (h & 1) ? -x.dir : x.dir;
      it.f_side = i;
      it.merged = k;
      it.layout = (1 - sh) * L[i] + sh * L[(i + 1) % 3];
      m_border.push_back(it);
    }
  }
}

template <class Layout>
bool Overlay_builder<Layout>::inside(int x, int from, int to) const {
  const int m = int(m_border.size());
  return x != from && cyc(x - from, m) < cyc(to - from, m);
}

template <class Layout>
void Overlay_builder<Layout>::find_crossings() {
  m_crossings.clear();
  std::array<std::vector<int>, 2> of_side;
  for(int c = 0; c < int(m_chords.size()); ++c)
    of_side[m_chords[c].side].push_back(c);
  for(int ia : of_side[0])
    for(int ib : of_side[1]) {
      const Chord& a = m_chords[ia];
      const Chord& b = m_chords[ib];
      if(a.b0 == b.b0 || a.b0 == b.b1 || a.b1 == b.b0 || a.b1 == b.b1)
        continue;
      if(inside(b.b0, a.b0, a.b1) == inside(b.b1, a.b0, a.b1))
        continue;
      m_crossings.push_back(Crossing{ia, ib, -1, Vec2()});
    }
}

template <class Layout>
void Overlay_builder<Layout>::place_crossings() {
  const int nx = int(m_crossings.size());
  for(int x = 0; x < nx; ++x) {
    Crossing& X = m_crossings[x];
    const Chord& a = m_chords[X.chord_a];
    const Chord& b = m_chords[X.chord_b];
    // position: intersection of the two chords in f's layout on A
    const Vec2 p0 = m_border[a.b0].layout, p1 = m_border[a.b1].layout;
    const Vec2 q0 = m_border[b.b0].layout, q1 = m_border[b.b1].layout;
    const Vec2 d = p1 - p0, g = q1 - q0, w = q0 - p0;
    const double den = d.x * g.y - d.y * g.x;
    double la = 0.5, mu = 0.5;
    if(den != 0) {
      la = (w.x * g.y - w.y * g.x) / den;
      mu = (w.x * d.y - w.y * d.x) / den;
    }
    la = std::min(1.0, std::max(0.0, la));
    mu = std::min(1.0, std::max(0.0, mu));
    X.layout = p0 + la * d;
    X.vertex = int(m_out->location.size());
    std::array<Surface_point, 2> loc;
    loc[0] = Tri::reduce(input(0), Surface_point::edge(a.E, a.t0 + la * (a.t1 - a.t0)));
    loc[1] = Tri::reduce(input(1), Surface_point::edge(b.E, b.t0 + mu * (b.t1 - b.t0)));
    m_out->location.push_back(loc);
    m_out->kind.push_back(Overlay_data::AB_CROSSING);
    m_out->intrinsic_vertex.push_back(-1);
  }
}

template <class Layout>
void Overlay_builder<Layout>::order_crossings_along_chords() {
  const int m = int(m_border.size());
  const int nx = int(m_crossings.size());
  const int nc = int(m_chords.size());
  m_cross_offsets.assign(nc + 1, 0);
  for(const Crossing& X : m_crossings) {
    ++m_cross_offsets[X.chord_a + 1];
    ++m_cross_offsets[X.chord_b + 1];
  }
  for(int c = 0; c < nc; ++c)
    m_cross_offsets[c + 1] += m_cross_offsets[c];
  m_cross_list.resize(2 * std::size_t(nx));
  m_fill.assign(m_cross_offsets.begin(), m_cross_offsets.end() - 1);
  for(int x = 0; x < nx; ++x) {
    m_cross_list[m_fill[m_crossings[x].chord_a]++] = x;
    m_cross_list[m_fill[m_crossings[x].chord_b]++] = x;
  }
  for(int ci = 0; ci < nc; ++ci) {
    const Chord& c = m_chords[ci];
    if(m_cross_offsets[ci + 1] - m_cross_offsets[ci] < 2)
      continue;
    auto key = [&](int x) {
      const Crossing& X = m_crossings[x];
      const Chord& o = m_chords[c.side == 0 ? X.chord_b : X.chord_a];
      const bool o0_right = inside(o.b0, c.b0, c.b1);
      const int right = o0_right ? o.b0 : o.b1, left = o0_right ? o.b1 : o.b0;
      return std::make_pair(cyc(right - c.b0, m), cyc(c.b0 - left, m));
    };
    std::sort(cross_begin(ci), cross_end(ci), [&](int x, int y) { return key(x) < key(y); });
  }
}

template <class Layout>
void Overlay_builder<Layout>::record_chords() {
  const int nc = int(m_chords.size());
  for(int ci = 0; ci < nc; ++ci) {
    const Chord& c = m_chords[ci];
    std::vector<int>& cv = m_chord_vertices[c.side];
    const int begin = int(cv.size());
    cv.push_back(m_border[c.b0].vertex);
    for(auto it = cross_begin(ci); it != cross_end(ci); ++it)
      cv.push_back(m_crossings[*it].vertex);
    cv.push_back(m_border[c.b1].vertex);
    m_stored_chords[c.side].push_back(Stored_chord{c.E, c.t0, begin, int(cv.size())});
  }
}

template <class Layout>
void Overlay_builder<Layout>::build_darts() {
  const int m = int(m_border.size());
  m_darts.clear();
  auto add_edge = [&](int u, int v, int kind_uv, int kind_vu, int chord, int piece) {
    const int d = int(m_darts.size());
    m_darts.push_back(Dart{u, v, d + 1, kind_uv, chord, piece});
    m_darts.push_back(Dart{v, u, d, kind_vu, chord, piece});
  };
  for(int b = 0; b < m; ++b)
    add_edge(b, cyc(b + 1, m), 0, 1, -1, b);
  for(int c = 0; c < int(m_chords.size()); ++c) {
    const Chord& C = m_chords[c];
    int prev = C.b0;
    for(auto it = cross_begin(c); it != cross_end(c); ++it) {
      const int x = *it;
      add_edge(prev, m + x, 2, 3, c, -1);
      prev = m + x;
    }
    add_edge(prev, C.b1, 2, 3, c, -1);
  }
}

template <class Layout>
bool Overlay_builder<Layout>::build_rotation_system(std::string& message) {
  const int m = int(m_border.size());
  const int nn = m + int(m_crossings.size());
  // rotation system: CCW order of the darts leaving each node
  m_rot_offsets.assign(nn + 1, 0);
  for(const Dart& d : m_darts)
    ++m_rot_offsets[d.from + 1];
  for(int u = 0; u < nn; ++u)
    m_rot_offsets[u + 1] += m_rot_offsets[u];
  m_rot.assign(m_darts.size(), -1);
  m_fill.assign(m_rot_offsets.begin(), m_rot_offsets.end() - 1);
  for(int d = 0; d < int(m_darts.size()); ++d)
    m_rot[m_fill[m_darts[d].from]++] = d;
  // the other end of a chord dart leaving border node b
  auto far_end = [&](int d) {
    const Chord& C = m_chords[m_darts[d].chord];
    return m_darts[d].kind == 2 ? C.b1 : C.b0;
  };
  for(int u = 0; u < nn; ++u) {
    int* first = m_rot.data() + m_rot_offsets[u];
    int* last = m_rot.data() + m_rot_offsets[u + 1];
    if(u < m) {
      // forward border dart, chords by the ccw position of their far end, backward dart
      auto rank = [&](int d) {
        const Dart& D = m_darts[d];
        if(D.kind == 0)
          return -1;
        if(D.kind == 1)
          return m + 1;
        return cyc(far_end(d) - u, m);
      };
      std::sort(first, last, [&](int x, int y) { return rank(x) < rank(y); });
    } else {
      // crossing of chord a (side 0) and b (side 1): a forward, b toward a's left, a
      // backward, b toward a's right
      const Crossing& X = m_crossings[u - m];
      const Chord& a = m_chords[X.chord_a];
      const Chord& b = m_chords[X.chord_b];
      const bool b0_right = inside(b.b0, a.b0, a.b1);
      auto rank = [&](int d) {
        const Dart& D = m_darts[d];
        if(D.chord == X.chord_a)
          return D.kind == 2 ? 0 : 2;
        // b's darts: kind 2 goes toward b.b1
        const bool toward_b1 = D.kind == 2;
        const bool toward_left = b0_right ? toward_b1 : !toward_b1;
        return toward_left ? 1 : 3;
      };
      if(last - first != 4)
        return fail(message, "a crossing of the overlay does not have four sides");
      std::sort(first, last, [&](int x, int y) { return rank(x) < rank(y); });
    }
  }
  m_pos.assign(m_darts.size(), 0);
  for(int u = 0; u < nn; ++u)
    for(int k = m_rot_offsets[u]; k < m_rot_offsets[u + 1]; ++k)
      m_pos[m_rot[k]] = k;
  return true;
}

template <class Layout>
int Overlay_builder<Layout>::next_dart(int d) const {
  const int t = m_darts[d].twin;
  const int u = m_darts[t].from;
  const int lo = m_rot_offsets[u], deg = m_rot_offsets[u + 1] - lo;
  return m_rot[lo + cyc(m_pos[t] - lo - 1, deg)];
}

template <class Layout>
bool Overlay_builder<Layout>::walk_polygons(int f, std::string& message) {
  const int m = int(m_border.size());
  m_visited.assign(m_darts.size(), 0);
  const int max_steps = int(m_darts.size());
  for(int d0 = 0; d0 < int(m_darts.size()); ++d0) {
    if(m_visited[d0] || m_darts[d0].kind == 1)
      continue;
    m_poly.clear();
    int d = d0, steps = 0;
    do {
      if(m_darts[d].kind == 1 || m_visited[d] || ++steps > max_steps)
        return fail(message, "the overlay polygons of an intrinsic face do not close");
      m_visited[d] = 1;
      m_poly.push_back(d);
      d = next_dart(d);
    } while(d != d0);
    if(!emit_polygon(f, m, message))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_FACE_H
