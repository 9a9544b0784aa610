// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLAT_POLYGONS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLAT_POLYGONS_H

// Flat polygons (paper Sec. 4.5, subroutine FlipFlatPolygon): a disk of non-compatible faces
// without an interior vertex is laid out flat and re-triangulated on both sides as a fan from a
// corner that sees the whole polygon (exact orientation predicates of the layout kernel). Member
// functions of Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
auto Cit_core<Layout>::flat_polygons(int side) const -> std::vector<Flat_polygon> {
  std::vector<Flat_polygon> out;
  const Triangulation& t = T(side);
  // the compatibility of the faces the patches reach (they are few and small), not of all
  std::vector<signed char> known(t.faces_capacity(), -1);
  auto compatible = [&](int f) {
    if(known[f] < 0)
      known[f] = t.face_alive(f) && is_face_compatible(side, f);
    return known[f] != 0;
  };
  std::vector<char> taken(t.faces_capacity(), 0);
  for(int e = 0; e < t.edges_capacity(); ++e) {
    if(!t.edge_alive(e) || is_compatible(side, e) || taken[t.face(2 * e)])
      continue;
    Patch P = grow_patch(side, t.face(2 * e), false, compatible, taken);
    if(!P.interior_vertices.empty() || P.loops.size() != 1 || P.interior_edges.empty() ||
       P.loops[0].size() != P.boundary_vertices.size() ||
       P.boundary_vertices.size() != P.vertices.size())
      continue;
    Flat_polygon F;
    F.interior_edges = P.interior_edges;
    for(int h : P.loops[0])
      F.boundary.push_back(t.source(h));
    // layout: the first interior edge on the x axis, then unfold across interior edges
    std::unordered_map<int, char> inside, placed;
    for(int f : P.faces)
      inside[f] = 1;
    const int h0 = 2 * F.interior_edges[0];
    F.pos[t.source(h0)] = Vec2(0, 0);
    F.pos[t.target(h0)] = Vec2(t.length(h0), 0);
    std::vector<int> stack{h0, h0 ^ 1};
    bool ok = true;
    while(!stack.empty() && ok) {
      const int h = stack.back(); // a halfedge whose ends are placed, its face to place
      stack.pop_back();
      const int f = t.face(h);
      if(!inside.count(f) || placed.count(f))
        continue;
      placed[f] = 1;
      const Vec2 a = F.pos[t.source(h)], b = F.pos[t.target(h)];
      const Vec2 c = third_corner(t.length(h), t.length(t.next(h)), t.length(t.prev(h)));
      const Vec2 u = (1 / t.length(h)) * (b - a);
      const Vec2 w = a + Vec2(u.x * c.x - u.y * c.y, u.y * c.x + u.x * c.y);
      const int x = t.target(t.next(h));
      if(!F.pos.count(x))
        F.pos[x] = w;
      for(int g : {t.next(h), t.prev(h)})
        stack.push_back(g ^ 1);
    }
    if(placed.size() != P.faces.size())
      continue;
    // ids, rotated so that the smallest comes first
    const std::size_t m = F.boundary.size();
    std::size_t first = 0;
    for(std::size_t i = 1; i < m; ++i)
      if(id[side][F.boundary[i]] < id[side][F.boundary[first]])
        first = i;
    std::rotate(F.boundary.begin(), F.boundary.begin() + first, F.boundary.end());
    for(int v : F.boundary)
      F.ids.push_back(id[side][v]);
    out.push_back(std::move(F));
  }
  return out;
}

template <class Layout>
bool Cit_core<Layout>::sees_whole_polygon(const Flat_polygon& F, std::size_t k) const {
  const std::size_t m = F.boundary.size();
  const Vec2 c = F.pos.at(F.boundary[k]);
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    if(i == k || j == k)
      continue;
    const Vec2 p = F.pos.at(F.boundary[i]), q = F.pos.at(F.boundary[j]);
    if(!tri[0].left_turn(c, p, q))
      return false;
    const Vec2 a = p - c, b = q - c;
    if(cross(a, b) / (a.norm() * b.norm()) <= fan_apex_min_sine)
      return false;
  }
  return true;
}

template <class Layout>
bool Cit_core<Layout>::fan_to(int side,
                              const std::vector<int>& interior_edges,
                              int c,
                              std::vector<int>& flipped_edges) {
  const Triangulation& t = T(side);
  for(;;) {
    bool all_good = true, flipped = false;
    for(int e : interior_edges) {
      if(t.source(2 * e) == c || t.target(2 * e) == c)
        continue;
      all_good = false;
      const int k = t.target(t.next(2 * e)), l = t.target(t.next(2 * e + 1));
      if((k == c || l == c) && flip_if_flippable(side, e)) {
        flipped = true;
        flipped_edges.push_back(e);
      }
    }
    if(all_good)
      return true;
    if(!flipped)
      return false;
  }
}

template <class Layout>
int Cit_core<Layout>::flip_flat_polygons() {
  const std::vector<Flat_polygon> PA = flat_polygons(0);
  if(PA.empty())
    return 0;
  const std::vector<Flat_polygon> PB = flat_polygons(1);
  std::map<std::vector<Vertex_id>, const Flat_polygon*> by_ids;
  for(const Flat_polygon& F : PB)
    by_ids[F.ids] = &F;
  const long before = flip_counter;
  for(const Flat_polygon& A : PA) {
    auto it = by_ids.find(A.ids);
    if(it == by_ids.end())
      continue;
    const Flat_polygon& B = *it->second;
    if(A.interior_edges.size() != B.interior_edges.size())
      continue;
    for(std::size_t k = 0; k < A.boundary.size(); ++k) {
      if(!sees_whole_polygon(A, k) || !sees_whole_polygon(B, k))
        continue;
      std::array<std::vector<int>, 2> flipped;
      if(fan_to(0, A.interior_edges, A.boundary[k], flipped[0]) &&
         fan_to(1, B.interior_edges, B.boundary[k], flipped[1]))
        break;
      // a side that could not be fanned: both sides are rolled back, so that a polygon that no
      // apex fans on both sides keeps the triangulations it had
      for(int s = 0; s < 2; ++s)
        for(auto e = flipped[std::size_t(s)].rbegin(); e != flipped[std::size_t(s)].rend(); ++e)
          do_flip(s, *e);
    }
  }
  const int flips = int(flip_counter - before);
  stats.flat_polygon_flips += flips;
  return flips;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_FLAT_POLYGONS_H
