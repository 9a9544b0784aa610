// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CONE_CHOICE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CONE_CHOICE_H

// The cones of the orbifold initialization (paper Sec. 7.1 uses given cones; the automatic choice
// is ours): the landmark lists checked, the candidate cone lists (given, all landmarks, or
// well-spread subsets of tips in seam order), and both meshes embedded with each candidate, the
// best trial kept and the candidates ranked.

#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_maps.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_tutte.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Sets `status` and `message` to the outcome of a failed stage; returns false.
inline bool
stage_failed(Error_code s, const std::string& what, Error_code& status, std::string& message) {
  status = s;
  message = what;
  return false;
}

// Checks the landmark lists against both meshes: equally long, at least as many landmarks as the
// orbifold has cones (and 3), every one a vertex, none twice. Returns false with the reason.
inline bool check_landmarks(const Plain_mesh (&pm)[2],
                            const std::vector<std::size_t>* const (&lm)[2],
                            const Orbifold_initialization_options& options,
                            Error_code& status,
                            std::string& message) {
  if(lm[0]->size() != lm[1]->size())
    return stage_failed(ERROR_INVALID_LANDMARKS,
                        "the landmark lists differ in length (A: " + std::to_string(lm[0]->size()) +
                            ", B: " + std::to_string(lm[1]->size()) + ")",
                        status, message);
  const std::size_t k = number_of_orbifold_cones(options.orbifold_type);
  const std::size_t n = lm[0]->size();
  if(n < 3 || n < k)
    return stage_failed(ERROR_INVALID_LANDMARKS,
                        "too few landmarks: " + std::to_string(n) + " (the " +
                            orbifold_type_name(options.orbifold_type) +
                            " orbifold needs at least " +
                            std::to_string((std::max)(std::size_t(3), k)) + ")",
                        status, message);
  for(std::size_t i : options.unmatched_landmarks)
    if(i >= n)
      return stage_failed(ERROR_INVALID_LANDMARKS,
                          "unmatched landmark " + std::to_string(i) + " is out of range (" +
                              std::to_string(n) + " landmarks)",
                          status, message);
  for(int s = 0; s < 2; ++s) {
    const char* side = s == 0 ? "A" : "B";
    std::unordered_map<std::size_t, std::size_t> seen;
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t v = (*lm[s])[i];
      if(v >= num_vertices(pm[s].sm))
        return stage_failed(ERROR_INVALID_LANDMARKS,
                            std::string("landmark ") + std::to_string(i) + " of " + side +
                                ": vertex " + std::to_string(v) + " is out of range (" +
                                std::to_string(num_vertices(pm[s].sm)) + " vertices)",
                            status, message);
      const auto ins = seen.emplace(v, i);
      if(!ins.second)
        return stage_failed(ERROR_INVALID_LANDMARKS,
                            std::string("landmarks ") + std::to_string(ins.first->second) +
                                " and " + std::to_string(i) + " of " + side +
                                " are the same vertex " + std::to_string(v),
                            status, message);
    }
  }
  return true;
}

// The distance between landmarks i and j on mesh s, relative to its bounding-box diagonal.
inline double landmark_distance(const Plain_mesh (&pm)[2],
                                const std::vector<std::size_t>* const (&lm)[2],
                                int s,
                                std::size_t i,
                                std::size_t j) {
  const P3& p = pm[s].sm.point(Sv((*lm[s])[i]));
  const P3& q = pm[s].sm.point(Sv((*lm[s])[j]));
  return std::sqrt(CGAL::squared_distance(p, q)) / pm[s].diagonal;
}

// Every subset of as many landmarks as the orbifold has cones, with its score, best first: well
// separated (smallest pairwise distance at least `min_cone_separation` on both meshes) subsets of
// tips (landmarks far from the centroid) first, by decreasing sum of the tip distances; then the
// others by separation.
inline std::vector<std::pair<double, std::vector<std::size_t>>>
score_cone_subsets(const Plain_mesh (&pm)[2],
                   const std::vector<std::size_t>* const (&lm)[2],
                   const Orbifold_initialization_options& options) {
  const std::size_t k = number_of_orbifold_cones(options.orbifold_type);
  const std::size_t n = lm[0]->size();
  std::vector<double> tip(n, 0.);
  for(int s = 0; s < 2; ++s) {
    double c[3] = {0, 0, 0};
    for(auto v : vertices(pm[s].sm))
      for(int i = 0; i < 3; ++i)
        c[i] += pm[s].sm.point(v)[i] / double(num_vertices(pm[s].sm));
    for(std::size_t i = 0; i < n; ++i)
      tip[i] +=
          std::sqrt(CGAL::squared_distance(pm[s].sm.point(Sv((*lm[s])[i])), P3(c[0], c[1], c[2]))) /
          pm[s].diagonal;
  }
  std::vector<std::pair<double, std::vector<std::size_t>>> scored;
  std::vector<std::size_t> idx(k);
  std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t depth, std::size_t from) {
    if(depth == k) {
      double score = std::numeric_limits<double>::infinity();
      for(std::size_t i = 0; i < k; ++i)
        for(std::size_t j = 0; j < i; ++j)
          score = (std::min)(score, (std::min)(landmark_distance(pm, lm, 0, idx[i], idx[j]),
                                               landmark_distance(pm, lm, 1, idx[i], idx[j])));
      double tips = 0;
      for(std::size_t i : idx)
        tips += tip[i];
      scored.emplace_back(score >= options.min_cone_separation ? 10 + tips : score, idx);
      return;
    }
    for(std::size_t i = from; i < n; ++i) {
      idx[depth] = i;
      rec(depth + 1, i + 1);
    }
  };
  rec(0, 0);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  return scored;
}

// The seam order of a cone subset: the shortest open path through its landmarks (summed over
// both meshes).
inline std::vector<std::size_t> seam_order(const Plain_mesh (&pm)[2],
                                           const std::vector<std::size_t>* const (&lm)[2],
                                           const std::vector<std::size_t>& subset) {
  const std::size_t k = subset.size();
  std::vector<std::size_t> perm = subset, best = perm;
  double best_length = std::numeric_limits<double>::infinity();
  std::sort(perm.begin(), perm.end());
  do {
    double length = 0;
    for(std::size_t i = 0; i + 1 < k; ++i)
      length += landmark_distance(pm, lm, 0, perm[i], perm[i + 1]) +
                landmark_distance(pm, lm, 1, perm[i], perm[i + 1]);
    if(length < best_length - 1e-12) {
      best_length = length;
      best = perm;
    }
  } while(std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// The candidate cone lists: the given cones (checked), all landmarks if there are as many as the
// orbifold has cones, or else the `number_of_cone_trials` best-scored subsets in seam order
// (`automatic` is then set). Returns false with the reason.
inline bool candidate_cones(const Plain_mesh (&pm)[2],
                            const std::vector<std::size_t>* const (&lm)[2],
                            const Orbifold_initialization_options& options,
                            std::vector<std::vector<std::size_t>>& candidates,
                            bool& automatic,
                            Error_code& status,
                            std::string& message) {
  const std::size_t k = number_of_orbifold_cones(options.orbifold_type);
  const std::size_t n = lm[0]->size();
  if(!options.cones.empty()) {
    if(options.cones.size() != k)
      return stage_failed(ERROR_INVALID_CONES,
                          std::string("the ") + orbifold_type_name(options.orbifold_type) +
                              " orbifold needs " + std::to_string(k) + " cones, " +
                              std::to_string(options.cones.size()) + " given",
                          status, message);
    for(std::size_t i = 0; i < k; ++i) {
      if(options.cones[i] >= n)
        return stage_failed(ERROR_INVALID_CONES,
                            "cone " + std::to_string(options.cones[i]) +
                                " is not a landmark position (" + std::to_string(n) + " landmarks)",
                            status, message);
      for(std::size_t j = 0; j < i; ++j)
        if(options.cones[i] == options.cones[j])
          return stage_failed(ERROR_INVALID_CONES,
                              "cone " + std::to_string(options.cones[i]) + " is given twice",
                              status, message);
    }
    candidates.push_back(options.cones);
  } else if(n == k) {
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t(0));
    candidates.push_back(all);
  } else {
    automatic = true;
    const std::vector<std::pair<double, std::vector<std::size_t>>> scored =
        score_cone_subsets(pm, lm, options);
    const std::size_t trials =
        (std::min)(scored.size(), (std::max)(std::size_t(1), options.number_of_cone_trials));
    for(std::size_t t = 0; t < trials; ++t)
      candidates.push_back(seam_order(pm, lm, scored[t].second));
  }
  return true;
}

// Embeds both meshes with every candidate cone list and keeps the best trial in `best` (no
// collapsed triangle first, then the lowest mean landmark error); counts the trials in
// `r.cone_trials` and lists the cone lists that embedded, best first, in
// `r.cone_subsets_by_preference`. Returns false with the reason if none embedded (or, with given
// cones, if they did not).
inline bool embed_candidates(const Plain_mesh (&pm)[2],
                             const std::vector<std::size_t>* const (&lm)[2],
                             const Orbifold_initialization_options& options,
                             const std::vector<std::vector<std::size_t>>& candidates,
                             Trial& best,
                             Orbifold_initialization_result& r,
                             Error_code& status,
                             std::string& message) {
  std::vector<std::tuple<int, double, std::vector<std::size_t>>> ranking;
  bool have_best = false;
  std::string last_error;
  Error_code last_status = OK;
  for(const auto& cand : candidates) {
    Trial trial;
    trial.cones = cand;
    bool failed = false;
    for(int s = 0; s < 2 && !failed; ++s) {
      std::vector<int> cones;
      for(std::size_t i : cand)
        cones.push_back(int((*lm[s])[i]));
      Error_code st;
      const std::string error = embed(pm[s], cones, options, trial.emb[s], st);
      if(!error.empty()) {
        last_error = std::string("mesh ") + (s == 0 ? "A" : "B") + ": " + error;
        last_status = st;
        failed = true;
      }
    }
    ++r.cone_trials;
    if(failed) {
      if(!r.cones_chosen_automatically)
        return stage_failed(last_status, last_error, status, message);
      continue;
    }
    for(int s = 0; s < 2; ++s)
      trial.unlocated[s] = map_vertices(trial.emb[s], trial.emb[1 - s], {}, trial.images[s]);
    landmark_errors(pm, lm, trial);
    // an embedding without collapsed triangles is preferred, then the lower error
    const bool collapsed = trial.emb[0].collapsed + trial.emb[1].collapsed > 0;
    ranking.push_back({collapsed ? 1 : 0, trial.error_mean, cand});
    const bool best_collapsed = have_best && best.emb[0].collapsed + best.emb[1].collapsed > 0;
    if(!have_best || (best_collapsed && !collapsed) ||
       (collapsed == best_collapsed && trial.error_mean < best.error_mean))
    {
      best = std::move(trial);
      have_best = true;
    }
  }
  if(!have_best)
    return stage_failed(last_status, "no cone choice gave a valid embedding; last: " + last_error,
                        status, message);
  std::stable_sort(ranking.begin(), ranking.end(), [](const auto& x, const auto& y) {
    return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) < std::get<0>(y)
                                            : std::get<1>(x) < std::get<1>(y);
  });
  for(const auto& t : ranking)
    r.cone_subsets_by_preference.push_back(std::get<2>(t));
  return true;
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_CONE_CHOICE_H
