// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_H

// Merging vertex pairs (paper Sec. 4.4): a compatible edge between an original vertex and
// the inserted copy of its partner is collapsed on both sides at once, with the correspondence
// maps updated around the collapse; the nearby-pair merge after the Delaunay flips. Member
// functions of Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
void Cit_core<Layout>::unregister_star(int side, int v) {
  const Triangulation& t = T(side);
  const int h0 = t.vertex_halfedge[v];
  int h = h0;
  do {
    unregister_edge(side, h >> 1);
    h = t.ccw(h);
  } while(h != h0);
}

template <class Layout>
void Cit_core<Layout>::register_star(int side, int v) {
  const Triangulation& t = T(side);
  const int h0 = t.vertex_halfedge[v];
  int h = h0;
  do {
    register_edge(side, h >> 1);
    h = t.ccw(h);
  } while(h != h0);
}

template <class Layout>
bool Cit_core<Layout>::collapse_degrees_ok(int side, int h) const {
  const Triangulation& t = T(side);
  const int u = t.source(h), w = t.target(h);
  if(t.degree(u) + t.degree(w) - 4 < 3)
    return false;
  const int k = t.target(t.next(h)), l = t.target(t.next(h ^ 1));
  return t.degree_at_least(k, 4) && t.degree_at_least(l, 4) && k != l;
}

template <class Layout>
bool Cit_core<Layout>::link_condition(int side, int h) const {
  const Triangulation& t = T(side);
  const int u = t.source(h), w = t.target(h);
  std::vector<int> nu;
  int g = t.vertex_halfedge[u], g0 = g;
  do {
    nu.push_back(t.target(g));
    g = t.ccw(g);
  } while(g != g0);
  int shared = 0;
  g = g0 = t.vertex_halfedge[w];
  do {
    if(std::find(nu.begin(), nu.end(), t.target(g)) != nu.end())
      ++shared;
    g = t.ccw(g);
  } while(g != g0);
  return shared == 2;
}

template <class Layout>
bool Cit_core<Layout>::merge_pair(int hA, int hB) {
  const std::array<int, 2> h{{hA, hB}};
  for(int s = 0; s < 2; ++s) {
    if(!collapse_degrees_ok(s, h[s]) || !link_condition(s, h[s]))
      return false;
    if(tri[s].collapse(h[s], true) != OK)
      return false;
  }
  const int a = T(0).source(hA), b = T(1).source(hB);
  const Vertex_id m = merged_id(a, b);
  moved[0][a] = moved[1][b] = 1;
  for(int s = 0; s < 2; ++s) {
    const int u = T(s).source(h[s]), w = T(s).target(h[s]);
    unregister_star(s, u);
    unregister_star(s, w);
    vertex_of[s].erase(id[s][u]);
    vertex_of[s].erase(id[s][w]);
    const Error_code ec = tri[s].collapse(h[s], false);
    CGAL_assertion(ec == OK);
    CGAL_USE(ec);
    id[s][u] = m;
    id[s][w] = -1;
    register_vertex(s, u);
    register_star(s, u);
  }
  return true;
}

template <class Layout>
int Cit_core<Layout>::merge_nearby_vertex_pairs() {
  int merges = 0;
  for(bool again = true; again;) {
    again = false;
    for(int e = 0; e < T(0).edges_capacity(); ++e) {
      if(!T(0).edge_alive(e))
        continue;
      const int eB = partner_edge(0, e);
      if(eB == null_index)
        continue;
      int hA = 2 * e;
      int u = T(0).source(hA), w = T(0).target(hA);
      if(is_merged(0, u) || is_merged(0, w))
        continue;
      const bool u_orig = u < n[0], w_orig = w < n[0];
      if(u_orig == w_orig)
        continue;
      if(!u_orig) {
        hA ^= 1;
        std::swap(u, w);
      }
      // A: a = u original, b' = w inserted (copy of B's vertex b); B: b original, a' inserted
      const int hB0 = partner_halfedge(0, hA); // B: a' -> b
      const int hB = hB0 ^ 1;                  // B: b -> a'
      const int b = T(1).source(hB), a_copy = T(1).target(hB);
      if(b >= n[1] || a_copy < n[1])
        continue;
      const std::pair<bool, bool> closeA = near_vertex(0, w, u), closeB = near_vertex(1, a_copy, b);
      if(!(closeA.first || closeB.first) || !closeA.second || !closeB.second)
        continue;
      if(merge_pair(hA, hB)) {
        ++merges;
        ++stats.nearby_merges;
        again = true;
      }
    }
  }
  return merges;
}

template <class Layout>
std::pair<bool, bool> Cit_core<Layout>::near_vertex(int side, int v, int orig) const {
  const Surface_point& p = tri[side].location(v);
  const Triangulation& I = tri[side].input();
  int f;
  if(p.is_face())
    f = p.element;
  else if(p.is_edge())
    f = I.face(2 * p.element);
  else
    return {false, false};
  std::array<double, 3> b;
  Tri::in_face(I, p, f, b);
  const int k = int(std::max_element(b.begin(), b.end()) - b.begin());
  const std::array<int, 3> c = I.face_vertices(f);
  return {b[k] >= 1 - snap_threshold, c[k] == orig};
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_H
