// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_PATCHES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_PATCHES_H

// Incompatible patches (paper Sec. 4.6): the components of non-compatible faces, their boundary
// loops and corner angles, the pairing of the patches of both sides, and ExploreVariations
// (Sec. 4.6.1). Member functions of Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Cit_core<Layout>::is_alive(const Patch& P) const {
  const Triangulation& t = T(P.side);
  for(int f : P.faces)
    if(!t.face_alive(f))
      return false;
  for(int v : P.vertices) // the interior and boundary vertices
    if(!t.vertex_alive(v))
      return false;
  for(const std::vector<int>* v : {&P.interior_edges, &P.boundary_edges}) // loops: boundary
    for(int e : *v)
      if(!t.edge_alive(e))
        return false;
  return true;
}

template <class Layout>
std::vector<char> Cit_core<Layout>::face_compatibility(int side) const {
  const Triangulation& t = T(side);
  std::vector<char> c(t.faces_capacity(), 0);
  for(int f = 0; f < t.faces_capacity(); ++f)
    c[f] = t.face_alive(f) && is_face_compatible(side, f);
  return c;
}

template <class Layout>
template <class Compatible>
auto Cit_core<Layout>::grow_patch(int side,
                                  int seed,
                                  bool vertex_adjacency,
                                  const Compatible& compatible,
                                  std::vector<char>& taken) const -> Patch {
  const Triangulation& t = T(side);
  Patch P;
  P.side = side;
  std::vector<int> stack{seed};
  taken[seed] = 1;
  while(!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    P.faces.push_back(f);
    for(int h : t.face_halfedges(f)) {
      auto visit = [&](int g) {
        if(!compatible(g) && !taken[g]) {
          taken[g] = 1;
          stack.push_back(g);
        }
      };
      if(vertex_adjacency) {
        int g = h, g0 = h;
        do {
          visit(t.face(g));
          g = t.ccw(g);
        } while(g != g0);
      } else {
        visit(t.face(h ^ 1));
      }
    }
  }
  analyse_patch(P);
  return P;
}

template <class Layout>
void Cit_core<Layout>::analyse_patch(Patch& P) const {
  const Triangulation& t = T(P.side);
  std::unordered_map<int, char> inside;
  for(int f : P.faces)
    inside[f] = 1;
  auto in = [&](int f) { return inside.count(f) > 0; };
  std::vector<int> boundary_halfedges;
  for(int f : P.faces)
    for(int h : t.face_halfedges(f)) {
      if(in(t.face(h ^ 1))) {
        P.interior_edges.push_back(h >> 1);
      } else {
        P.boundary_edges.push_back(h >> 1);
        boundary_halfedges.push_back(h);
      }
      const int v = t.source(h);
      P.normalized_angle[v] += t.corner_angle(h);
    }
  std::sort(P.interior_edges.begin(), P.interior_edges.end());
  P.interior_edges.erase(std::unique(P.interior_edges.begin(), P.interior_edges.end()),
                         P.interior_edges.end());
  std::sort(P.boundary_edges.begin(), P.boundary_edges.end());
  P.boundary_edges.erase(std::unique(P.boundary_edges.begin(), P.boundary_edges.end()),
                         P.boundary_edges.end());
  for(auto& kv : P.normalized_angle) {
    const int v = kv.first;
    P.vertices.push_back(v);
    kv.second *= two_pi / t.angle_sum(v);
    bool all = true;
    int g = t.vertex_halfedge[v], g0 = g;
    do {
      all = all && in(t.face(g));
      g = t.ccw(g);
    } while(g != g0);
    (all ? P.interior_vertices : P.boundary_vertices).push_back(v);
  }
  std::sort(P.vertices.begin(), P.vertices.end());
  // boundary loops
  std::unordered_map<int, char> used;
  for(int h0 : boundary_halfedges) {
    if(used.count(h0))
      continue;
    std::vector<int> loop;
    int h = h0;
    for(std::size_t guard = 0; guard <= boundary_halfedges.size(); ++guard) {
      used[h] = 1;
      loop.push_back(h);
      int g = t.next(h);
      while(in(t.face(g ^ 1)))
        g = t.next(g ^ 1);
      h = g;
      if(h == h0)
        break;
    }
    P.loops.push_back(loop);
  }
}

template <class Layout>
bool Cit_core<Layout>::sizes_consistent(const Patch& a, const Patch& b) {
  if(a.loops.size() != b.loops.size())
    return false;
  for(std::size_t i = 0; i < a.loops.size(); ++i)
    if(a.loops[i].size() != b.loops[i].size())
      return false;
  return a.faces.size() == b.faces.size() && a.vertices.size() == b.vertices.size() &&
         a.interior_edges.size() == b.interior_edges.size() &&
         a.boundary_edges.size() == b.boundary_edges.size() &&
         a.interior_vertices.size() == b.interior_vertices.size();
}

template <class Layout>
auto Cit_core<Layout>::extract_patches(bool vertex_adjacency) const
    -> std::vector<std::pair<Patch, Patch>> {
  std::vector<std::pair<Patch, Patch>> pairs;
  const std::vector<char> cA = face_compatibility(0), cB = face_compatibility(1);
  std::vector<char> takenA(cA.size(), 0), takenB(cB.size(), 0);
  const Triangulation& t = T(0);
  for(int e = 0; e < t.edges_capacity(); ++e) {
    if(!t.edge_alive(e))
      continue;
    const int f0 = t.face(2 * e), f1 = t.face(2 * e + 1);
    if(cA[f0] == cA[f1] || partner_edge(0, e) == null_index)
      continue;
    const int hA = cA[f0] ? 2 * e + 1 : 2 * e; // the halfedge in the non-compatible face
    const int hB = partner_halfedge(0, hA);
    const int fB = T(1).face(hB);
    if(cB[fB] || takenA[t.face(hA)] || takenB[fB])
      continue;
    Patch PA = grow_patch(
        0, t.face(hA), vertex_adjacency, [&](int f) { return cA[f] != 0; }, takenA);
    Patch PB = grow_patch(
        1, fB, vertex_adjacency, [&](int f) { return cB[f] != 0; }, takenB);
    pairs.emplace_back(std::move(PA), std::move(PB));
  }
  return pairs;
}

template <class Layout>
int Cit_core<Layout>::explore_variations() {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<char> tried(T(0).edges_capacity(), 0);
  int total = 0;
  for(bool progress = true; progress;) {
    progress = false;
    for(auto& pp : extract_patches(false)) {
      for(int e : pp.first.interior_edges) {
        if(e >= int(tried.size()))
          tried.resize(e + 1, 0);
        if(tried[e] || !T(0).edge_alive(e))
          continue;
        const int eB = partner_edge(0, e);
        if(eB == null_index || !flippable(0, e) || !flippable(1, eB))
          continue;
        const Key oA = opposite_key(0, e), oB = opposite_key(1, eB);
        if(oA != oB && (edge_between_ids(0, oB.first, oB.second) == null_index ||
                        edge_between_ids(1, oA.first, oA.second) == null_index))
          continue;
        do_flip(0, e);
        do_flip(1, eB);
        tried[e] = 1;
        ++stats.exploration_flips;
        ++total;
        if(flip_to_compatible() > 0) {
          progress = true;
          break;
        }
      }
      if(progress)
        break;
    }
  }
  stats.seconds_explore += seconds_since(t0);
  return total;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_PATCHES_H
