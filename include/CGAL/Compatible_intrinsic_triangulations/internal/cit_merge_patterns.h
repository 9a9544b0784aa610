// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_PATTERNS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_PATTERNS_H

// Merge patterns (paper Sec. 4.6.2, Fig. 5) that resolve an incompatible patch pair by merging
// vertex pairs, and the convexification of concave patches (Sec. 4.6.3). Member functions of
// Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Cit_core<Layout>::collapse_group(const std::vector<int>& group) {
  for(int h : group) {
    if(!T(0).edge_alive(h >> 1) || partner_edge(0, h >> 1) == null_index)
      continue;
    const int u = T(0).source(h), w = T(0).target(h);
    if(is_merged(0, u) || is_merged(0, w))
      continue;
    const bool uo = u < n[0], wo = w < n[0];
    if(uo == wo)
      continue;
    const int hA = uo ? h : h ^ 1;
    const int hB = partner_halfedge(0, hA) ^ 1; // B: original b -> inserted copy of a
    if(T(1).source(hB) >= n[1] || T(1).target(hB) < n[1])
      continue;
    if(merge_pair(hA, hB))
      return true;
  }
  return false;
}

template <class Layout>
bool Cit_core<Layout>::is_face_reversed(int side, int f) const {
  std::array<int, 3> g;
  if(!partner_halfedges(side, f, g))
    return false;
  const Triangulation& U = T(1 - side);
  // the twins chain in reverse order
  return U.next(g[0] ^ 1) == (g[2] ^ 1) && U.next(g[2] ^ 1) == (g[1] ^ 1);
}

template <class Layout>
int Cit_core<Layout>::halfedge_between(int side, int u, int v) const {
  const Triangulation& t = T(side);
  int h = t.vertex_halfedge[u], h0 = h;
  do {
    if(t.target(h) == v)
      return h;
    h = t.ccw(h);
  } while(h != h0);
  return null_index;
}

// hourglass (pattern 5 of the paper, patches joined at vertices): 4 faces, 3 interior edges, 6
// boundary edges, 1 interior vertex, 5 boundary vertices; the interior vertex merges with the
// boundary vertex on 4 boundary edges
template <class Layout>
bool Cit_core<Layout>::match_hourglass(const Patch& PA,
                                       std::vector<std::vector<int>>& groups) const {
  const Triangulation& A = T(0);
  if(PA.faces.size() == 4 && PA.interior_edges.size() == 3 && PA.boundary_edges.size() == 6 &&
     PA.interior_vertices.size() == 1 && PA.boundary_vertices.size() == 5)
  {
    const int c = PA.interior_vertices[0];
    for(int v : PA.boundary_vertices) {
      int count = 0;
      int g = A.vertex_halfedge[v], g0 = g;
      do {
        if(std::find(PA.boundary_edges.begin(), PA.boundary_edges.end(), g >> 1) !=
           PA.boundary_edges.end())
          ++count;
        g = A.ccw(g);
      } while(g != g0);
      if(count == 4) {
        const int h = halfedge_between(0, c, v);
        if(h == null_index)
          return false;
        groups.push_back({h});
        return true;
      }
    }
  }
  return false;
}

// pattern 1: no interior vertex, one reflex boundary vertex on each side
template <class Layout>
bool Cit_core<Layout>::match_reflex_pair(const Patch& PA,
                                         const Patch& PB,
                                         std::vector<std::vector<int>>& groups) const {
  if(PA.interior_vertices.empty()) {
    int a = null_index, b = null_index, na = 0, nb = 0;
    for(int v : PA.boundary_vertices)
      if(is_reflex(PA, v)) {
        a = v;
        ++na;
      }
    for(int v : PB.boundary_vertices)
      if(is_reflex(PB, v)) {
        b = v;
        ++nb;
      }
    if(na == 1 && nb == 1) {
      const int bA = vertex_with_id_like(1, b, 0);
      const int h = bA == null_index ? null_index : halfedge_between(0, a, bA);
      if(h != null_index && std::find(PA.boundary_edges.begin(), PA.boundary_edges.end(), h >> 1) !=
                                PA.boundary_edges.end())
      {
        groups.push_back({h});
        return true;
      }
    }
  }
  return false;
}

// pattern 2: one interior vertex and one reversed face touching it with two
// halfedges
template <class Layout>
bool Cit_core<Layout>::match_reversed_face(const Patch& PA,
                                           std::vector<std::vector<int>>& groups) const {
  const Triangulation& A = T(0);
  if(PA.interior_vertices.size() == 1) {
    const int v = PA.interior_vertices[0];
    int reversed = null_index, count = 0;
    for(int f : PA.faces)
      if(is_face_reversed(0, f)) {
        reversed = f;
        ++count;
      }
    if(count == 1) {
      std::vector<int> touching;
      for(int h : A.face_halfedges(reversed))
        if(A.source(h) == v)
          touching.push_back(h);
        else if(A.target(h) == v)
          touching.push_back(h ^ 1);
      if(touching.size() == 2) {
        auto rel = [&](int h) {
          const int g0 = partner_halfedge(0, touching[0]), g1 = partner_halfedge(0, touching[1]);
          const int g = partner_halfedge(0, h);
          if(g0 == null_index || g1 == null_index || g == null_index)
            return std::numeric_limits<double>::infinity();
          return A.length(h) / (A.length(touching[0]) + A.length(touching[1])) +
                 T(1).length(g) / (T(1).length(g0) + T(1).length(g1));
        };
        if(rel(touching[1]) < rel(touching[0]))
          std::swap(touching[0], touching[1]);
        groups.push_back(touching);
        return true;
      }
    }
  }
  return false;
}

// pattern 3: edges between two reversed faces (compatible pairs whose opposite vertices are
// inside are flipped first)
template <class Layout>
bool Cit_core<Layout>::match_reversed_pairs(const Patch& PA,
                                            const Patch& PB,
                                            std::vector<std::vector<int>>& groups) {
  const Triangulation& A = T(0);
  if(PA.interior_vertices.size() % 2 == 0) {
    for(int e : std::vector<int>(PA.interior_edges)) {
      if(!A.edge_alive(e) || !is_compatible(0, e))
        continue;
      if(!is_face_reversed(0, A.face(2 * e)) || !is_face_reversed(0, A.face(2 * e + 1)))
        continue;
      const int u = A.source(2 * e), w = A.target(2 * e);
      const int uB = vertex_with_id_like(0, u, 1), wB = vertex_with_id_like(0, w, 1);
      if(PA.is_interior_vertex(u) && PA.is_interior_vertex(w) && PB.is_interior_vertex(uB) &&
         PB.is_interior_vertex(wB))
      {
        groups.push_back({2 * e});
        continue;
      }
      const int eB = partner_edge(0, e);
      if(!flippable(0, e) || !flippable(1, eB) || opposite_key(0, e) != opposite_key(1, eB))
        continue;
      const int k = A.target(A.next(2 * e)), l = A.target(A.next(2 * e + 1));
      const int kB = vertex_with_id_like(0, k, 1), lB = vertex_with_id_like(0, l, 1);
      if(!(PA.is_interior_vertex(k) && PA.is_interior_vertex(l) && PB.is_interior_vertex(kB) &&
           PB.is_interior_vertex(lB)))
        continue;
      do_flip(0, e);
      do_flip(1, eB);
      groups.push_back({2 * e});
    }
    if(!groups.empty()) {
      return true;
    }
  }
  return false;
}

// pattern 4 of the paper: no interior vertex, one interior edge pairing reflex ends (may flip a B
// edge)
template <class Layout>
bool Cit_core<Layout>::match_reflex_edge(const Patch& PA,
                                         const Patch& PB,
                                         std::vector<std::vector<int>>& groups) {
  const Triangulation& A = T(0);
  if(PA.interior_vertices.empty()) {
    int found = null_index, qualifying = 0;
    for(int e : std::vector<int>(PA.interior_edges)) {
      if(!A.edge_alive(e))
        continue;
      const int u = A.source(2 * e), w = A.target(2 * e);
      const int uB = vertex_with_id_like(0, u, 1), wB = vertex_with_id_like(0, w, 1);
      if(uB == null_index || wB == null_index)
        continue;
      if(!(is_reflex(PA, u) && is_reflex(PA, w) && is_reflex(PB, uB) && is_reflex(PB, wB)))
        continue;
      if(partner_edge(0, e) == null_index) {
        // flip the B edge whose opposite vertices are u and w
        bool flipped = false;
        for(int eB : PB.interior_edges)
          if(T(1).edge_alive(eB) && !is_compatible(1, eB) &&
             opposite_key(1, eB) == key_of(id[0][u], id[0][w]) && flippable(1, eB))
          {
            do_flip(1, eB);
            flipped = true;
            break;
          }
        if(!flipped)
          continue;
      }
      found = 2 * e;
      ++qualifying;
    }
    if(qualifying == 1) {
      groups.push_back({found});
      return true;
    }
  }
  return false;
}

template <class Layout>
std::vector<std::vector<int>>
Cit_core<Layout>::match_patterns(Patch& PA, Patch& PB, bool vertex_adjacency, int& pattern) {
  pattern = -1;
  std::vector<std::vector<int>> groups;
  if(!sizes_consistent(PA, PB))
    return groups;
  if(!vertex_adjacency && PA.boundary_edges.size() != PA.boundary_vertices.size())
    return groups;
  std::vector<Vertex_id> iA, iB;
  for(int v : PA.interior_vertices)
    iA.push_back(id[0][v]);
  for(int v : PB.interior_vertices)
    iB.push_back(id[1][v]);
  std::sort(iA.begin(), iA.end());
  std::sort(iB.begin(), iB.end());
  if(iA != iB)
    return groups;
  if(vertex_adjacency) {
    if(match_hourglass(PA, groups))
      pattern = 3;
    return groups;
  }
  // the patterns in turn; a pattern that does not match leaves `groups` empty
  if(match_reflex_pair(PA, PB, groups))
    pattern = 0;
  else if(match_reversed_face(PA, groups))
    pattern = 1;
  else if(match_reversed_pairs(PA, PB, groups))
    pattern = 2;
  else if(match_reflex_edge(PA, PB, groups))
    pattern = 4;
  return groups;
}

template <class Layout>
int Cit_core<Layout>::merge_inconsistent_vertex_pairs(bool vertex_adjacency) {
  const auto t0 = std::chrono::steady_clock::now();
  int merges = 0;
  for(auto& pp : extract_patches(vertex_adjacency)) {
    // a collapse for an earlier patch may have removed elements of this one (patches can
    // share vertices): its description is stale, so it waits for the next round
    if(!is_alive(pp.first) || !is_alive(pp.second))
      continue;
    int pattern = -1;
    const std::vector<std::vector<int>> groups =
        match_patterns(pp.first, pp.second, vertex_adjacency, pattern);
    for(const std::vector<int>& g : groups)
      if(collapse_group(g)) {
        ++merges;
        ++stats.merge_patterns[pattern];
      }
  }
  stats.seconds_merge_patterns += seconds_since(t0);
  return merges;
}

template <class Layout>
int Cit_core<Layout>::convexify_concave_patches() {
  const auto t0 = std::chrono::steady_clock::now();
  int moves = 0;
  for(auto& pp : extract_patches(false)) {
    if(!sizes_consistent(pp.first, pp.second))
      continue;
    for(Patch* P : {&pp.first, &pp.second}) {
      if(P->loops.size() != 1)
        continue;
      const int s = P->side;
      const Triangulation& t = T(s);
      const std::vector<int>& loop = P->loops[0];
      for(std::size_t i = 0; i < loop.size(); ++i) {
        const int h_in = loop[i], h_out = loop[(i + 1) % loop.size()];
        const int v1 = t.target(h_in);
        if(t.source(h_out) != v1 || v1 < n[s] || is_merged(s, v1))
          continue;
        if(P->normalized_angle[v1] < pi)
          continue;
        auto vec = [&](int h) {
          const double a = t.signpost[h] * two_pi / t.angle_sum(t.source(h));
          return Vec2::polar(t.length(h), a);
        };
        const Vec2 p0 = vec(h_in ^ 1), p2 = vec(h_out);
        const Vec2 d = p2 - p0;
        const Vec2 target = 0.5 * (p0 + p2) + 0.001 * Vec2(d.y, -d.x);
        const Trace_result r =
            tri[s].trace_on_intrinsic(Surface_point::vertex(v1), target.arg(), target.norm());
        if(tri[s].relocate(v1, r.end, false) == OK) {
          // v1 stands for an input vertex of the other model, now off its image
          const Vertex_id x = id[s][v1];
          moved[1 - s][s == 1 ? int(x) : int(x - n[0])] = 1;
          ++moves;
          ++stats.relocations;
        }
      }
    }
  }
  stats.seconds_convexify += seconds_since(t0);
  return moves;
}

template <class Layout>
std::vector<int> Cit_core<Layout>::remaining_patch_sizes() const {
  std::vector<int> sizes;
  for(auto& pp : extract_patches(false))
    sizes.push_back(int(pp.first.faces.size()));
  return sizes;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_MERGE_PATTERNS_H
