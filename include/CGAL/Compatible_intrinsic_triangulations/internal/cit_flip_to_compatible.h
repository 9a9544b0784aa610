// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLIP_TO_COMPATIBLE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLIP_TO_COMPATIBLE_H

// FlipToCompatible (paper Sec. 4.5, Appendix A): SimpleFlip, SimpleCoFlip, FlipCompatible and
// DoubleFlipCompatible, run until none of them flips. Member functions of Cit_core
// (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
int Cit_core<Layout>::simple_flip() {
  int flips = 0;
  for(int s = 0; s < 2; ++s)
    for(int e = 0; e < T(s).edges_capacity(); ++e) {
      if(!T(s).edge_alive(e) || is_compatible(s, e))
        continue;
      const Key o = opposite_key(s, e);
      if(edge_between_ids(1 - s, o.first, o.second) != null_index && flip_if_flippable(s, e))
        ++flips;
    }
  stats.simple_flips += flips;
  return flips;
}

template <class Layout>
int Cit_core<Layout>::simple_co_flip() {
  Id_pair_map by_opposite;
  by_opposite.reserve(std::size_t(T(1).number_of_edges()));
  for(int e = 0; e < T(1).edges_capacity(); ++e)
    if(T(1).edge_alive(e) && !is_compatible(1, e))
      by_opposite[opposite_key(1, e)] = e;
  int flips = 0;
  for(int e = 0; e < T(0).edges_capacity(); ++e) {
    if(!T(0).edge_alive(e) || is_compatible(0, e))
      continue;
    auto it = by_opposite.find(opposite_key(0, e));
    if(it == by_opposite.end())
      continue;
    const int eB = it->second;
    if(!T(1).edge_alive(eB) || is_compatible(1, eB) || opposite_key(1, eB) != it->first)
      continue;
    if(flippable(0, e) && flippable(1, eB)) {
      do_flip(0, e);
      do_flip(1, eB);
      by_opposite.erase(it);
      flips += 2;
    }
  }
  stats.simple_co_flips += flips;
  return flips;
}

template <class Layout>
int Cit_core<Layout>::edge_flipping_to(int side, Vertex_id a, Vertex_id b) const {
  auto ia = vertex_of[side].find(a), ib = vertex_of[side].find(b);
  if(ia == vertex_of[side].end() || ib == vertex_of[side].end())
    return null_index;
  const Triangulation& t = T(side);
  const int va = ia->second, vb = ib->second;
  const int h0 = t.vertex_halfedge[va];
  int h = h0;
  do {
    const int opp = t.next(h); // edge opposite va in face(h)
    if(t.target(t.next(opp ^ 1)) == vb)
      return opp >> 1;
    h = t.ccw(h);
  } while(h != h0);
  return null_index;
}

template <class Layout>
int Cit_core<Layout>::flip_compatible() {
  int flips = 0;
  for(int e = 0; e < T(0).edges_capacity(); ++e) {
    if(!T(0).edge_alive(e))
      continue;
    const int eB = partner_edge(0, e);
    if(eB == null_index)
      continue;
    const Key oA = opposite_key(0, e), oB = opposite_key(1, eB);
    if(oA == oB)
      continue; // a plain pair flip keeps them compatible: left to other stages
    // in s, an incompatible edge joins c, or an incompatible flippable edge flips to c
    auto test = [&](int s, const Key& c) {
      const int j = edge_between_ids(s, c.first, c.second);
      if(j != null_index)
        return !is_compatible(s, j);
      const int g = edge_flipping_to(s, c.first, c.second);
      return g != null_index && !is_compatible(s, g) && flippable(s, g);
    };
    if(test(0, oB) && test(1, oA) && flippable(0, e) && flippable(1, eB)) {
      do_flip(0, e);
      do_flip(1, eB);
      flips += 2;
    }
  }
  stats.flip_compatible += flips;
  return flips;
}

template <class Layout>
Id_pair_map Cit_core<Layout>::compatible_edges_by_opposite(int side) const {
  Id_pair_map m;
  m.reserve(std::size_t(T(side).number_of_edges()));
  for(int e = 0; e < T(side).edges_capacity(); ++e)
    if(T(side).edge_alive(e) && is_compatible(side, e))
      m[opposite_key(side, e)] = e;
  return m;
}

template <class Layout>
int Cit_core<Layout>::double_flip_compatible() {
  int flips = 0;
  Id_pair_map b_by_opposite = compatible_edges_by_opposite(1);
  for(int e0 = 0; e0 < T(0).edges_capacity(); ++e0) {
    if(!T(0).edge_alive(e0))
      continue;
    const int b0 = partner_edge(0, e0);
    if(b0 == null_index)
      continue;
    // e1's partner b1 must have the opposite vertices of e0
    const Key oA0 = opposite_key(0, e0);
    auto it = b_by_opposite.find(oA0);
    if(it == b_by_opposite.end())
      continue;
    const int b1 = it->second;
    if(!T(1).edge_alive(b1) || b1 == b0 || opposite_key(1, b1) != oA0)
      continue;
    const int e1 = partner_edge(1, b1);
    if(e1 == null_index || e1 == e0)
      continue;
    const Key oB0 = opposite_key(1, b0), oA1 = opposite_key(0, e1);
    if(edge_between_ids(0, oB0.first, oB0.second) == null_index ||
       edge_between_ids(1, oA1.first, oA1.second) == null_index)
      continue;
    if(!flippable(0, e0) || !flippable(1, b0) || !flippable(0, e1) || !flippable(1, b1))
      continue;
    // flip A e0, A e1, B e0', B e1'; undo on the way if one becomes infeasible
    std::vector<std::pair<int, int>> done;
    bool ok = true;
    for(auto se : {std::make_pair(0, e0), std::make_pair(0, e1), std::make_pair(1, b0),
                   std::make_pair(1, b1)})
    {
      if(!flip_if_flippable(se.first, se.second)) {
        ok = false;
        break;
      }
      done.push_back(se);
    }
    if(!ok) {
      for(auto r = done.rbegin(); r != done.rend(); ++r)
        do_flip(r->first, r->second); // flipping back restores the connectivity
      continue;
    }
    flips += 4;
    b_by_opposite = compatible_edges_by_opposite(1);
  }
  stats.double_flips += flips;
  return flips;
}

template <class Layout>
int Cit_core<Layout>::flip_to_compatible() {
  const auto t0 = std::chrono::steady_clock::now();
  int total = 0;
  for(int round = 0; round < 10000; ++round) {
    ++stats.ftc_rounds;
    int f = simple_flip();
    if(f == 0)
      f = simple_co_flip();
    if(f == 0)
      f = flip_compatible();
    if(f == 0)
      f = flip_flat_polygons();
    if(f == 0)
      f = double_flip_compatible();
    if(f == 0)
      break;
    total += f;
  }
  stats.seconds_ftc += seconds_since(t0);
  return total;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLIP_TO_COMPATIBLE_H
