// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_FLIPS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_FLIPS_H

// Intrinsic edge flips: diamond layouts, the strict triangle inequality, combinatorial and
// geometric flippability (exact orientation predicates of the layout kernel), the flip with its
// signpost update, and intrinsic Delaunay flipping. Member functions of Signpost_core
// (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
void Signpost_core<Layout>::diamond_layout(int e, Vec2& i, Vec2& j, Vec2& k, Vec2& l) const {
  const int h = 2 * e, t = 2 * e + 1;
  const double len = m_tri.edge_length[e];
  i = Vec2(0, 0);
  j = Vec2(len, 0);
  k = third_corner(len, m_tri.length(m_tri.next(h)), m_tri.length(m_tri.prev(h)));
  const Vec2 lm = third_corner(len, m_tri.length(m_tri.prev(t)), m_tri.length(m_tri.next(t)));
  l = Vec2(lm.x, -lm.y);
}

template <class Layout>
bool Signpost_core<Layout>::is_combinatorially_flippable(int e) const {
  const int h = 2 * e;
  if(m_tri.face(h) == m_tri.face(h ^ 1))
    return false;
  return m_tri.degree_at_least(m_tri.source(h), 2) && m_tri.degree_at_least(m_tri.target(h), 2);
}

template <class Layout>
bool Signpost_core<Layout>::is_flippable(int e, double min_rel_area) const {
  if(!is_combinatorially_flippable(e))
    return false;
  Vec2 i, j, k, l;
  diamond_layout(e, i, j, k, l);
  if(!left_turn(k, l, j) || !left_turn(l, k, i))
    return false;
  const double a1 = cross(l - k, j - k), a2 = cross(k - l, i - l);
  const double s = a1 + a2;
  if(a1 < min_rel_area * s || a2 < min_rel_area * s)
    return false;
  return std::isfinite((k - l).norm());
}

template <class Layout>
void Signpost_core<Layout>::flip(int e) {
  Vec2 pi_, pj, pk, pl;
  diamond_layout(e, pi_, pj, pk, pl);
  flip(e, pk, pl);
}

template <class Layout>
void Signpost_core<Layout>::flip(int e, const Vec2& pk, const Vec2& pl) {
  const int h = 2 * e, t = 2 * e + 1;
  const int h1 = m_tri.next(h), h2 = m_tri.next(h1);
  const int t1 = m_tri.next(t), t2 = m_tri.next(t1);
  const int i = m_tri.source(h), j = m_tri.target(h);
  const int k = m_tri.target(h1), l = m_tri.target(t1);
  const int f1 = m_tri.face(h), f2 = m_tri.face(t);
  m_tri.make_face(f1, h, t2, h1);
  m_tri.make_face(f2, t, h2, t1);
  m_tri.target_vertex[h] = l;
  m_tri.target_vertex[t] = k;
  if(m_tri.vertex_halfedge[i] == h)
    m_tri.vertex_halfedge[i] = t1;
  if(m_tri.vertex_halfedge[j] == t)
    m_tri.vertex_halfedge[j] = h1;
  m_tri.edge_length[e] = (pk - pl).norm();
  m_tri.update_signpost_from_cw(h);
  m_tri.update_signpost_from_cw(t);
}

template <class Layout>
template <class Predicate>
bool Signpost_core<Layout>::flip_if_possible(int e, double min_rel_area, const Predicate& allowed) {
  if(!is_flippable(e, min_rel_area) || !allowed(e))
    return false;
  flip(e);
  return true;
}

template <class Layout>
template <class Predicate>
int Signpost_core<Layout>::flip_to_delaunay(const Predicate& allowed) {
  const int ne = m_tri.edges_capacity();
  std::vector<char> queued(ne, 0);
  std::deque<int> queue;
  for(int e = 0; e < ne; ++e)
    if(m_tri.edge_alive(e)) {
      queue.push_back(e);
      queued[e] = 1;
    }
  int flips = 0;
  while(!queue.empty()) {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if(is_delaunay(e) || !is_combinatorially_flippable(e) || !allowed(e))
      continue;
    Vec2 i, j, k, l;
    diamond_layout(e, i, j, k, l);
    if(!left_turn(k, l, j) || !left_turn(l, k, i))
      continue; // round-off on a nearly degenerate diamond: leave it
    flip(e, k, l);
    ++flips;
    for(int g :
        {m_tri.next(2 * e), m_tri.prev(2 * e), m_tri.next(2 * e + 1), m_tri.prev(2 * e + 1)}) {
      const int ge = g >> 1;
      if(!queued[ge]) {
        queued[ge] = 1;
        queue.push_back(ge);
      }
    }
  }
  return flips;
}

template <class Layout>
void Signpost_core<Layout>::switch_halfedge_sides(int e) {
  const int a = 2 * e, b = 2 * e + 1;
  const int pa = m_tri.prev(a), pb = m_tri.prev(b);
  // next pointers into a and b (a self-loop face may have pa == b or pb == a)
  auto swap_index = [&](int& x) {
    if(x == a)
      x = b;
    else if(x == b)
      x = a;
  };
  std::swap(m_tri.next_halfedge[a], m_tri.next_halfedge[b]);
  swap_index(m_tri.next_halfedge[a]);
  swap_index(m_tri.next_halfedge[b]);
  if(pa != a && pa != b)
    m_tri.next_halfedge[pa] = b;
  if(pb != a && pb != b)
    m_tri.next_halfedge[pb] = a;
  std::swap(m_tri.target_vertex[a], m_tri.target_vertex[b]);
  std::swap(m_tri.incident_face[a], m_tri.incident_face[b]);
  std::swap(m_tri.signpost[a], m_tri.signpost[b]);
  // (a self-loop has one vertex, an edge inside a single face one face: swap once)
  swap_index(m_tri.vertex_halfedge[m_tri.source(a)]);
  if(m_tri.source(b) != m_tri.source(a))
    swap_index(m_tri.vertex_halfedge[m_tri.source(b)]);
  swap_index(m_tri.face_halfedge[m_tri.face(a)]);
  if(m_tri.face(b) != m_tri.face(a))
    swap_index(m_tri.face_halfedge[m_tri.face(b)]);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_FLIPS_H
