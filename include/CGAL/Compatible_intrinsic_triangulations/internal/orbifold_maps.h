// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MAPS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MAPS_H

// The maps between the two orbifold embeddings (paper Sec. 7.1): every vertex of one mesh located
// in the other's tiling (cones and matched landmarks exactly), the trial of one cone choice that
// holds both directions, and its landmark errors.

#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_embedding.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Locates every vertex of `from` in the tiling of `to`: face index of `to` and weights. Cone
// vertices, and the vertices of `exact` (pairs of a vertex of `from` and one of `to`: the matched
// landmarks), are mapped exactly onto their partners. Returns the number of points located at
// the nearest triangle only.
inline std::size_t map_vertices(const Embedding& from,
                                const Embedding& to,
                                const std::vector<std::pair<int, int>>& exact,
                                std::vector<std::pair<int, std::array<double, 3>>>& images) {
  const std::size_t nv = num_vertices(from.mesh->sm);
  images.assign(nv, std::make_pair(-1, std::array<double, 3>{{1, 0, 0}}));
  // one uv per vertex of `from`: any corner (copies on the seam are equivalent in the orbifold)
  std::vector<std::array<double, 2>> uv(nv);
  std::vector<char> done(nv, 0);
  for(std::size_t f = 0; f < from.uv.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const int v = from.mesh->corners[f][std::size_t(k)];
      if(!done[std::size_t(v)]) {
        done[std::size_t(v)] = 1;
        uv[std::size_t(v)] = from.uv[f][std::size_t(k)];
      }
    }
  // cones and matched landmarks: a face of `to` around the partner
  std::vector<int> cone_of(nv, -1);
  for(std::size_t i = 0; i < from.cones.size(); ++i)
    cone_of[std::size_t(from.cones[i])] = to.cones[i];
  for(const auto& p : exact)
    cone_of[std::size_t(p.first)] = p.second;
  std::vector<std::pair<int, int>> corner_of(num_vertices(to.mesh->sm), std::make_pair(-1, 0));
  for(std::size_t f = 0; f < to.mesh->corners.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(corner_of[std::size_t(to.mesh->corners[f][std::size_t(k)])].first < 0)
        corner_of[std::size_t(to.mesh->corners[f][std::size_t(k)])] = std::make_pair(int(f), k);
  std::size_t unlocated = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    if(cone_of[v] >= 0) {
      const auto c = corner_of[std::size_t(cone_of[v])];
      std::array<double, 3> w = {{0, 0, 0}};
      w[std::size_t(c.second)] = 1;
      images[v] = std::make_pair(c.first, w);
      continue;
    }
    int f = -1;
    std::array<double, 3> w = {{1, 0, 0}};
    if(!to.locate(uv[v][0], uv[v][1], f, w))
      ++unlocated;
    for(double& x : w)
      x = (std::min)(1., (std::max)(0., x));
    const double s = w[0] + w[1] + w[2];
    for(double& x : w)
      x /= s;
    images[v] = std::make_pair(f, w);
  }
  return unlocated;
}

// Both directions of one cone choice.
struct Trial
{
  std::vector<std::size_t> cones; // positions in the landmark lists
  Embedding emb[2];
  std::vector<std::pair<int, std::array<double, 3>>> images[2];
  std::size_t unlocated[2] = {0, 0};
  std::size_t error_count = 0;
  double error_mean = 0, error_max = 0;
};

// The mean and largest distance between the images of the non-cone landmarks and their partners,
// both directions, relative to the target's diagonal.
inline void landmark_errors(const Plain_mesh (&pm)[2],
                            const std::vector<std::size_t>* const (&lm)[2],
                            Trial& t) {
  double sum = 0;
  t.error_count = 0;
  t.error_max = 0;
  for(std::size_t i = 0; i < lm[0]->size(); ++i) {
    if(std::find(t.cones.begin(), t.cones.end(), i) != t.cones.end())
      continue;
    ++t.error_count;
    for(int s = 0; s < 2; ++s) {
      const auto& img = t.images[s][(*lm[s])[i]];
      const P3 p = point_on(pm[1 - s], img.first, img.second);
      const double d =
          std::sqrt(CGAL::squared_distance(p, pm[1 - s].sm.point(Sv((*lm[1 - s])[i])))) /
          pm[1 - s].diagonal;
      sum += d;
      t.error_max = (std::max)(t.error_max, d);
    }
  }
  t.error_mean = t.error_count > 0 ? sum / double(2 * t.error_count) : 0.;
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MAPS_H
