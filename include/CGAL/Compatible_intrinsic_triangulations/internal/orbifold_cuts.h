// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CUTS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CUTS_H

// The cut of a mesh for its orbifold embedding (paper Sec. 7.1): shortest paths from each cone to
// the next, disjoint but for their shared cones, along which the mesh is opened into a disk.

#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Shortest vertex path from s to t (Dijkstra on edge lengths), avoiding `blocked` vertices
// (s and t excepted). Empty if there is none.
inline std::vector<int>
shortest_path(const Smesh& sm, int s, int t, const std::vector<char>& blocked) {
  const std::size_t n = num_vertices(sm);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> pred(n, -1);
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[std::size_t(s)] = 0;
  queue.push(Item(0., s));
  while(!queue.empty()) {
    const Item it = queue.top();
    queue.pop();
    const int v = it.second;
    if(it.first > dist[std::size_t(v)])
      continue;
    if(v == t)
      break;
    for(Sh h : halfedges_around_source(Sv(v), sm)) {
      const int w = int(std::size_t(target(h, sm)));
      if(w != t && blocked[std::size_t(w)])
        continue;
      const double d =
          it.first + std::sqrt(CGAL::squared_distance(sm.point(Sv(v)), sm.point(Sv(w))));
      if(d < dist[std::size_t(w)]) {
        dist[std::size_t(w)] = d;
        pred[std::size_t(w)] = v;
        queue.push(Item(d, w));
      }
    }
  }
  std::vector<int> path;
  if(pred[std::size_t(t)] < 0)
    return path;
  for(int v = t; v != -1; v = pred[std::size_t(v)])
    path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

// Cut paths from each cone to the next (seam order), each avoiding the earlier paths and the
// other cones, as mesh edges (vertex pairs). Returns an empty string or an error message.
inline std::string cut_paths(const Smesh& sm,
                             const std::vector<int>& cones,
                             std::vector<std::pair<int, int>>& seam,
                             std::vector<std::vector<int>>& paths) {
  std::vector<char> blocked(num_vertices(sm), 0);
  for(int c : cones)
    blocked[std::size_t(c)] = 1;
  seam.clear();
  paths.clear();
  for(std::size_t i = 0; i + 1 < cones.size(); ++i) {
    const std::vector<int> path = shortest_path(sm, cones[i], cones[i + 1], blocked);
    if(path.empty())
      return "no cut path from cone " + std::to_string(cones[i]) + " to cone " +
             std::to_string(cones[i + 1]) + " avoids the earlier paths and the other cones";
    for(std::size_t k = 0; k + 1 < path.size(); ++k) {
      seam.emplace_back(path[k], path[k + 1]);
      blocked[std::size_t(path[k])] = 1;
    }
    paths.push_back(path);
  }
  return std::string();
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CUTS_H
