// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_SPLIT_MERGED_VERTICES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_SPLIT_MERGED_VERTICES_H

// Splitting merged vertices (paper Sec. 4.7): every merged pair that is not an anchor is split
// apart again along a direction that keeps both sides' one-rings valid. Member functions of
// Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
double Cit_core<Layout>::min_height_at(int side, int v) const {
  const Triangulation& t = T(side);
  double m = std::numeric_limits<double>::infinity();
  const int h0 = t.vertex_halfedge[v];
  int h = h0;
  do {
    const double opp = t.length(t.next(h));
    m = std::min(m, 2 * t.face_area(t.face(h)) / opp);
    h = t.ccw(h);
  } while(h != h0);
  return m;
}

template <class Layout>
bool Cit_core<Layout>::split_merged_vertices() {
  std::vector<int> merged;
  for(int v = 0; v < T(0).vertices_capacity(); ++v)
    if(T(0).vertex_alive(v) && is_merged(0, v) && !is_anchor(0, v))
      merged.push_back(v);
  for(int vA : merged) {
    const Vertex_id m = id[0][vA];
    const std::pair<int, int> ab = decode_merged(m);
    const Vertex_id uA = plain_id(0, ab.first), uB = plain_id(1, ab.second);
    moved[0][ab.first] = moved[1][ab.second] = 1;
    const int vB = vertex_of[1].at(m);
    // the pair of edges most opposite in both models
    std::vector<int> out;
    int h = T(0).vertex_halfedge[vA], h0 = h;
    do {
      out.push_back(h);
      h = T(0).ccw(h);
    } while(h != h0);
    double best = std::numeric_limits<double>::infinity();
    int b0 = -1, b1 = -1;
    for(std::size_t i = 0; i < out.size(); ++i)
      for(std::size_t j = i + 1; j < out.size(); ++j) {
        const int gi = partner_halfedge(0, out[i]), gj = partner_halfedge(0, out[j]);
        if(gi == null_index || gj == null_index)
          return false;
        auto sep = [](double x, double y) {
          const double d = standardize_angle(x - y, two_pi);
          return std::min(d, two_pi - d);
        };
        const double cost = (pi - sep(rescaled_angle(0, out[i]), rescaled_angle(0, out[j]))) +
                            (pi - sep(rescaled_angle(1, gi), rescaled_angle(1, gj)));
        if(cost < best) {
          best = cost;
          b0 = out[i];
          b1 = out[j];
        }
      }
    if(b0 < 0)
      return false;
    const std::array<int, 2> hv0{{b0, partner_halfedge(0, b0)}};
    const std::array<int, 2> hv1{{b1, partner_halfedge(0, b1)}};
    const std::array<int, 2> vv{{vA, vB}};
    for(int s = 0; s < 2; ++s) {
      double t0 = rescaled_angle(s, hv0[s]), t1 = rescaled_angle(s, hv1[s]);
      if(t0 > t1)
        t1 += two_pi;
      double dir = 0.55 * t0 + 0.45 * t1;
      if(s == 1)
        dir += pi;
      dir = standardize_angle(dir, two_pi);
      const double len = 0.1 * min_height_at(s, vv[s]);
      const double unscaled = dir * T(s).angle_sum(vv[s]) / two_pi;
      unregister_star(s, vv[s]);
      vertex_of[s].erase(m);
      Error_code ec = OK;
      const int hn = tri[s].split_vertex(hv0[s], hv1[s], unscaled, len, &ec);
      if(hn == null_index) {
        register_star(s, vv[s]);
        vertex_of[s][m] = vv[s];
        return false;
      }
      const int nv = T(s).target(hn);
      if(int(id[s].size()) <= nv)
        id[s].resize(nv + 1, -1);
      id[s][vv[s]] = s == 0 ? uA : uB; // the old vertex keeps its model's own id
      id[s][nv] = s == 0 ? uB : uA;    // the new one is the other model's vertex
      register_vertex(s, vv[s]);
      register_vertex(s, nv);
      register_star(s, vv[s]);
      register_star(s, nv);
    }
    ++stats.splits;
  }
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_SPLIT_MERGED_VERTICES_H
