// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_DISTORTION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_DISTORTION_H

// The distortion minimization of both orbifold embeddings (opt-in, not in the paper; see
// `Orbifold_initialization_options::minimize_distortion`): the seamless meshes of both embeddings
// minimized together by internal/seamless_distortion.h, stage after stage of the area weights,
// with the non-cone landmark pairs pulled together, and the vertices mapped again after each
// stage.

#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_maps.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_seamless.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/seamless_distortion.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Lowers the distortion of both embeddings of `t` and pulls its non-cone landmark pairs onto each
// other (see `Orbifold_initialization_options::minimize_distortion`), then maps the vertices
// again, the cones and the matched landmarks exactly. Both embeddings are optimized together:
// their energies summed, each landmark link pulling both ends, so that each embedding takes half
// of every correction. `tutte_energy` receives the energies of the given embeddings (also without
// the minimization), `final_energy` those of the result. Returns an empty string, or why the
// embeddings were left as they were.
inline std::string minimize_distortion(const Plain_mesh (&pm)[2],
                                       const std::vector<std::size_t>* const (&lm)[2],
                                       const Orbifold_initialization_options& options,
                                       Trial& t,
                                       std::array<double, 2>& tutte_energy,
                                       std::array<double, 2>& final_energy,
                                       std::size_t& iterations,
                                       std::size_t& matched,
                                       double& area_weight,
                                       const std::function<bool()>& stage_done) {
  Seamless_mesh sm[2];
  std::vector<int> variable_of[2];
  std::vector<std::array<double, 2>> start[2];
  int first = 0;
  for(int s = 0; s < 2; ++s) {
    const std::string error =
        make_seamless_mesh(pm[s], t.emb[s], first, sm[s], variable_of[s], start[s]);
    if(!error.empty())
      return std::string("mesh ") + (s == 0 ? "A" : "B") + ": " + error;
    first += int(start[s].size());
  }
  Eigen::VectorXd x(2 * first);
  for(int s = 0, offset = 0; s < 2; offset += int(start[s].size()), ++s)
    for(std::size_t i = 0; i < start[s].size(); ++i) {
      x[2 * (offset + int(i))] = start[s][i][0];
      x[2 * (offset + int(i)) + 1] = start[s][i][1];
    }
  // links: landmark i of B onto the copy of it nearest to landmark i of A
  std::vector<Landmark_link> links;
  std::vector<std::pair<int, int>> pairs;
  if(options.minimize_distortion && options.match_landmarks)
    for(std::size_t i = 0; i < lm[0]->size(); ++i) {
      const int va = variable_of[0][(*lm[0])[i]], vb = variable_of[1][(*lm[1])[i]];
      if(va < 0 || vb < 0)
        continue; // a cone
      if(std::find(options.unmatched_landmarks.begin(), options.unmatched_landmarks.end(), i) !=
         options.unmatched_landmarks.end())
        continue; // left unmatched
      Landmark_link l;
      l.a = va;
      l.b = vb;
      l.length_scale = std::sqrt(sm[0].length_scale * sm[1].length_scale);
      double best = std::numeric_limits<double>::infinity();
      for(const Motion& g : t.emb[1].tiles) {
        const auto q = g.apply(x[2 * vb], x[2 * vb + 1]);
        const double d = std::hypot(q[0] - x[2 * va], q[1] - x[2 * va + 1]);
        if(d < best) {
          best = d;
          l.motion = g;
        }
      }
      links.push_back(l);
      pairs.emplace_back(int((*lm[0])[i]), int((*lm[1])[i]));
    }
  for(int s = 0; s < 2; ++s)
    tutte_energy[std::size_t(s)] = Seamless_distortion_minimizer::energy(sm[s], x, -1.);
  final_energy = tutte_energy;
  if(!options.minimize_distortion)
    return std::string();
  if(!std::isfinite(tutte_energy[0]) || !std::isfinite(tutte_energy[1]))
    return "an orbifold Tutte embedding has a collapsed triangle";
  Seamless_distortion_minimizer minimizer({&sm[0], &sm[1]}, links, std::size_t(first));
  Distortion_options o;
  o.max_iterations = options.max_distortion_iterations;
  o.max_stage_iterations = (std::max)(std::size_t(10), options.max_distortion_iterations / 5);
  // one stage per area weight (warm-started), or one symmetric Dirichlet stage
  std::vector<double> weights = options.distortion_area_weights;
  if(weights.empty())
    weights.push_back(-1.);
  for(double w : weights) {
    o.area_weight = w;
    const Distortion_report report = minimizer.minimize(x, o);
    iterations += report.iterations;
    if(!report.ok)
      return "the distortion minimization failed";
    if(report.final_penalty > 0) // the links are matched: later stages keep them so
      o.initial_penalty = report.final_penalty;
    area_weight = w;
    for(int s = 0; s < 2; ++s) {
      apply_variables(sm[s], x, options, t.emb[s]);
      final_energy[std::size_t(s)] = minimizer.mesh_energy(std::size_t(s), x, -1.);
    }
    // the links made exact map vertex to vertex
    std::vector<std::pair<int, int>> exact[2];
    for(std::size_t i = 0; i < links.size(); ++i)
      if(minimizer.link_residual(links[i], x) <= 1e-12) {
        exact[0].push_back(pairs[i]);
        exact[1].emplace_back(pairs[i].second, pairs[i].first);
      }
    matched = t.emb[0].cones.size() + exact[0].size();
    for(int s = 0; s < 2; ++s)
      t.unlocated[s] = map_vertices(t.emb[s], t.emb[1 - s], exact[s], t.images[s]);
    if(stage_done && stage_done())
      break;
  }
  return std::string();
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_DISTORTION_H
