// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INCREMENTAL_MOVES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INCREMENTAL_MOVES_H

// Incremental moves: the images of vertices relocated inside the current CIT (line-search trials
// of the optimizer, issue 18) instead of a rebuild, each move checked by tracing its spokes.
// Member functions of Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Cit_core<Layout>::relocate_images(const std::array<std::vector<Surface_point>, 2>& images,
                                       int& relocations,
                                       std::vector<std::pair<int, int>>* held) {
  relocations = 0;
  if(held)
    held->clear();
  std::vector<std::pair<int, int>> pending; // (side of the image, input vertex)
  for(int from = 0; from < 2; ++from) {
    const int to = 1 - from;
    for(int i = 0; i < n[from]; ++i) {
      const Surface_point& target = images[from][i];
      auto it = vertex_of[to].find(plain_id(from, i));
      if(it == vertex_of[to].end()) {
        // merged with a vertex of the other model (original vertex i of `from` has the
        // merged id): it sits on that input vertex and stays
        auto m = vertex_of[to].find(id[from][i]);
        if(m == vertex_of[to].end() || !(tri[to].location(m->second) == target))
          return false;
        continue;
      }
      if(!(tri[to].location(it->second) == target))
        pending.push_back({from, i});
    }
  }
  while(!pending.empty()) {
    std::vector<std::pair<int, int>> later;
    for(const auto& fi : pending) {
      const int from = fi.first, to = 1 - from;
      const int v = vertex_of[to].at(plain_id(from, fi.second));
      const Surface_point& target = images[from][fi.second];
      if(target.is_vertex()) { // an image on an input vertex would merge two vertices: it
        later.push_back(fi);   // never moves (held, or the move fails)
        continue;
      }
      bool done = false;
      // an image just outside the star: the pair flip of the link edge it lies beyond
      // takes the face it is in into the star (at most a few times per vertex)
      for(int attempt = 0; attempt < 4 && !done; ++attempt) {
        const Surface_point p = tri[to].equivalent_point_on_intrinsic(target);
        if(relocate_checked(to, v, p, target))
          done = true;
        else if(!open_star_towards(to, v, p))
          break;
      }
      if(done) {
        moved[from][fi.second] = 0; // at its image again
        ++relocations;
      } else
        later.push_back(fi);
    }
    if(later.size() == pending.size()) {
      if(!held)
        return false;
      *held = std::move(later);
      break;
    }
    pending.swap(later);
  }
  return true;
}

template <class Layout>
bool Cit_core<Layout>::relocate_checked(int side,
                                        int v,
                                        const Surface_point& p,
                                        const Surface_point& target) {
  Tri& S = tri[side];
  const Triangulation& t = T(side);
  // the state relocate() changes: spoke lengths, the signposts at both ends of every
  // spoke, v's location
  struct Saved
  {
    int h;
    double length, out, in;
  };
  std::vector<Saved> saved;
  const int h0 = t.vertex_halfedge[v];
  int h = h0;
  do {
    saved.push_back({h, t.length(h), t.signpost[h], t.signpost[h ^ 1]});
    h = t.ccw(h);
  } while(h != h0);
  const Surface_point old_location = S.location(v);
  if(S.relocate(v, p, false, &target) != OK)
    return false; // refused before anything changed
  bool traced = true;
  std::vector<Surface_point> path;
  for(const Saved& x : saved) {
    for(int g : {x.h, x.h ^ 1}) {
      const double err = S.trace_halfedge(g, path, true);
      const Surface_point& dst = S.location(t.target(g));
      if(dst.is_face() ? !(err <= relocation_trace_tolerance * t.length(g))
                       : path.size() < 2 || path.back() != dst)
      {
        traced = false;
        break;
      }
    }
    if(!traced)
      break;
  }
  if(traced)
    return true;
  S.restore_star(v, old_location, [&](auto&& set) {
    for(const Saved& x : saved)
      set(x.h, x.length, x.out, x.in);
  });
  return false;
}

template <class Layout>
bool Cit_core<Layout>::open_star_towards(int side, int v, const Surface_point& p) {
  const Triangulation& t = T(side);
  const Surface_point q = Tri::reduce(t, p);
  if(q.is_vertex())
    return false;
  const int f0 = q.is_face() ? q.element : t.face(2 * q.element);
  const int f1 = q.is_face() ? q.element : t.face(2 * q.element + 1);
  const int h0 = t.vertex_halfedge[v];
  int h = h0;
  do {
    const int link = t.next(h); // opposite v in face(h)
    const int far = t.face(link ^ 1);
    if(far == f0 || far == f1) {
      const int e = link >> 1, g = partner_edge(side, e);
      if(g == null_index || !flippable(side, e) || !flippable(1 - side, g))
        return false;
      do_flip(side, e);
      do_flip(1 - side, g);
      return true;
    }
    h = t.ccw(h);
  } while(h != h0);
  return false;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INCREMENTAL_MOVES_H
