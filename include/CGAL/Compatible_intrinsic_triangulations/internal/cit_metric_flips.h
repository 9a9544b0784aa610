// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_METRIC_FLIPS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_METRIC_FLIPS_H

// Flips toward the other model's Delaunay triangulation (not in the paper): where the map is
// anisotropic (stretched along one direction, compressed across it), each model's intrinsic
// Delaunay triangulation of the same points differs from the other's over whole regions, which
// the local subroutines of FlipToCompatible cannot reconcile. Lawson's algorithm run on one
// model's incompatible edges, with the in-circle test taken in the *other* model's metric,
// drives that model toward the other's Delaunay triangulation of the same vertices: for a map
// that is affine over a region, each such flip is also valid on the model flipped (an affine map
// keeps a quadrilateral convex), so both end at one triangulation. The other model's metric is
// taken from the chordal distances between the vertices' locations on its input mesh, which
// needs neither a layout nor a trace. Member functions of Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

#include <array>
#include <cmath>
#include <deque>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Cit_core<Layout>::is_delaunay_in_other_metric(int side,
                                                   int e,
                                                   std::vector<std::array<double, 3>>& cache,
                                                   std::vector<char>& cached) const {
  const int other = 1 - side;
  const Triangulation& t = T(side);
  auto point = [&](int v) -> const std::array<double, 3>& {
    if(!cached[v]) {
      cache[v] = tri[other].input_geometry().position(
          tri[other].location(vertex_of[other].find(id[side][v])->second));
      cached[v] = 1;
    }
    return cache[v];
  };
  const int h = 2 * e;
  const int i = t.source(h), j = t.target(h), k = t.target(t.next(h)), l = t.target(t.next(h ^ 1));
  auto squared = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
           (p[2] - q[2]) * (p[2] - q[2]);
  };
  // cot of the corner at c of triangle (a, b, c): (|ca|^2 + |cb|^2 - |ab|^2) / (4 area)
  auto cotan = [&](int a, int b, int c, bool& degenerate) {
    const std::array<double, 3>&pa = point(a), &pb = point(b), &pc = point(c);
    const std::array<double, 3> u{{pa[0] - pc[0], pa[1] - pc[1], pa[2] - pc[2]}},
        w{{pb[0] - pc[0], pb[1] - pc[1], pb[2] - pc[2]}};
    const std::array<double, 3> n{
        {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
    const double twice_area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double dot = squared(pa, pc) + squared(pb, pc) - squared(pa, pb);
    if(!(twice_area > 1e-12 * (squared(pa, pc) + squared(pb, pc)))) {
      degenerate = true;
      return 0.0;
    }
    return dot / (2 * twice_area);
  };
  bool degenerate = false;
  const double weight = cotan(i, j, k, degenerate) + cotan(i, j, l, degenerate);
  return degenerate || !(weight < -flip_eps);
}

template <class Layout>
int Cit_core<Layout>::flip_toward_other_metric(int side) {
  const auto t0 = std::chrono::steady_clock::now();
  const Triangulation& t = T(side);
  std::vector<std::array<double, 3>> cache(t.vertices_capacity());
  std::vector<char> cached(t.vertices_capacity(), 0), queued(t.edges_capacity(), 0);
  std::deque<int> queue;
  for(int e = 0; e < t.edges_capacity(); ++e)
    if(t.edge_alive(e) && !is_compatible(side, e)) {
      queue.push_back(e);
      queued[e] = 1;
    }
  // Lawson's algorithm terminates in a flat metric; the chordal one is only nearly flat, so the
  // flips are also capped
  const long cap = 20 * long(queue.size()) + 100;
  int flips = 0;
  while(!queue.empty() && flips < cap) {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if(!t.edge_alive(e) || is_compatible(side, e) ||
       is_delaunay_in_other_metric(side, e, cache, cached) || !flip_if_flippable(side, e))
      continue;
    ++flips;
    const int h = 2 * e;
    for(int g : {t.next(h), t.prev(h), t.next(h ^ 1), t.prev(h ^ 1)}) {
      const int f = g >> 1;
      if(!queued[f] && !is_compatible(side, f)) {
        queue.push_back(f);
        queued[f] = 1;
      }
    }
  }
  stats.other_metric_flips += flips;
  stats.seconds_ftc += seconds_since(t0);
  return flips;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_METRIC_FLIPS_H
