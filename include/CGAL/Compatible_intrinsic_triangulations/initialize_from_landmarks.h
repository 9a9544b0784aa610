// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From two closed genus-0 meshes and matching landmarks to a compatible intrinsic triangulation:
// orbifold initial images, then the CIT, with fallbacks when the CIT cannot be built.

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZE_FROM_LANDMARKS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZE_FROM_LANDMARKS_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// reports the outcome of `initialize_from_landmarks()`: `error` is the orbifold
/// initialization's error if no images could be computed, otherwise the outcome of the last CIT
/// build (`cit_status`).
struct Landmark_initialization_result : Outcome
{
  /// the orbifold initialization of the images left in the image maps (the last computed
  /// successfully); with automatic cones it keeps the automatic choice's fields
  /// (`cones_chosen_automatically`, `cone_trials`, `cone_subsets_by_preference`)
  Orbifold_initialization_result orbifold;
  /// the outcome of the last CIT build (`ERROR_NOT_COMPATIBLE` if none was attempted)
  Error_code cit_status = ERROR_NOT_COMPATIBLE;
  /// number of CIT builds attempted
  std::size_t cit_builds = 0;
  /// number of cone subsets tried after the first (automatic cones only)
  std::size_t cone_retries = 0;
  /// number of image computations with a fallback reweighting target
  /// (`Orbifold_initialization_options::fallback_reweighting_target_area_ratios`)
  std::size_t reweighting_fallbacks = 0;
  /// the `reweighting_target_area_ratio` of the images left in the image maps
  double reweighting_target_area_ratio = 0;
  /// with `Orbifold_initialization_options::minimize_distortion` and `match_landmarks`: the
  /// number of times a cone subset's stages were computed again with the landmarks of the
  /// incompatible patches left unmatched, over all subsets tried
  /// (`Orbifold_initialization_options::landmark_unmatching_rounds`)
  std::size_t unmatching_rounds = 0;
  /// the positions in the landmark lists of the landmarks left unmatched in the images returned
  /// by those rounds (empty if every landmark is matched, or if matching was abandoned)
  std::vector<std::size_t> unmatched_landmarks;
  /// with `Orbifold_initialization_options::minimize_distortion` and `match_landmarks`: no stage
  /// of any cone subset gave a CIT with every landmark matched, and the minimization was run
  /// again with the cones as the only matched landmarks (the other landmarks are then not
  /// anchors; `orbifold.landmark_error_mean` says how far they are from their partners)
  bool landmark_matching_abandoned = false;
  /// with `Orbifold_initialization_options::minimize_distortion`: no stage of any cone subset
  /// gave a CIT (with the landmarks matched or not), and the images were computed again without
  /// the minimization (the orbifold Tutte images, with their own fallbacks)
  bool distortion_minimization_abandoned = false;
  /// wall-clock time of the whole call, in seconds
  double seconds = 0;
};

namespace internal {

// `v` sorted, without repeated values.
inline std::vector<std::size_t> sorted_unique(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// The input vertices of A that are anchors in the incompatible patches left by a failed build
// of `cit` (on either side: the anchor of a pair of patches is inside the region of one side),
// sorted.
template <class Cit>
std::vector<std::size_t> anchors_in_incompatible_patches(const Cit& cit) {
  std::vector<std::size_t> out;
  for(const auto& patch : cit.incompatible_patches())
    for(int side = 0; side < 2; ++side) {
      const auto& tri = cit.triangulation(side).core().intrinsic();
      for(const auto f : side == 0 ? patch.faces_a : patch.faces_b) {
        int h = tri.face_halfedge[std::size_t(f)];
        for(int k = 0; k < 3; ++k, h = tri.next(h)) {
          const int v = tri.target(h);
          if(cit.vertex_kind(side, v) == Cit::ANCHOR)
            out.push_back(std::size_t(cit.input_vertex_of(side, v).second));
        }
      }
    }
  return sorted_unique(std::move(out));
}

} // namespace internal

/// \ingroup PkgCITRef
/// returns how `initialize_from_landmarks()` assesses a stage's images from the outcome `ec` of
/// building `cit` from them: usable if the CIT built, its energy as the cost, and the
/// minimization stopped if it built without the patch repair (later stages only give up area
/// preservation, while a repaired build can be far more uneven than a later stage's).
template <class Cit>
Orbifold_stage_assessment assess_cit_build(const Cit& cit, Error_code ec) {
  Orbifold_stage_assessment verdict;
  verdict.usable = ec == OK;
  verdict.cost = verdict.usable ? cit.energy() : 0.;
  verdict.stop = verdict.usable && cit.statistics().repaired_images == 0;
  return verdict;
}

/// \ingroup PkgCITRef
/// computes initial vertex images of two closed genus-0 meshes from matching landmark lists
/// (`compute_orbifold_initial_images()`) and builds `cit` from them
/// (`Compatible_intrinsic_triangulation_3::initialize()`).
///
/// If no CIT can be built from the images, the images are computed again and the build is
/// retried, first with the same cones and each value of
/// `Orbifold_initialization_options::fallback_reweighting_target_area_ratios` in turn, then,
/// when the cones were chosen automatically, with the next cone subsets in order of preference
/// (`Orbifold_initialization_result::cone_subsets_by_preference`), each with the reweighting
/// targets again (with `Orbifold_initialization_options::minimize_distortion`, the cone subsets
/// only: the minimization starts from the Tutte embedding of the first target, the least uneven
/// one). The search stops at the first set of images from which a CIT builds; the image maps
/// then hold the images it was built from.
///
/// With `Orbifold_initialization_options::minimize_distortion`, the CIT is built from the images
/// of each stage of the minimization. If no stage of a cone subset gives a CIT, that subset is
/// tried again, before the next one, with the landmarks that were anchors of the incompatible
/// patches of its builds left unmatched
/// (`Orbifold_initialization_options::landmark_unmatching_rounds`, `unmatched_landmarks`); if no
/// subset builds either way, the whole search is run again with the cones as the only matched
/// landmarks (`landmark_matching_abandoned`), and then without the minimization
/// (`distortion_minimization_abandoned`). The first
/// stage from which it builds without the patch repair
/// (`Initialization_options::patch_repair_rounds`) ends the minimization, and of the stages that
/// built, the one whose CIT has the lowest energy is the result (its CIT is built again if it is
/// not the last).
///
/// \tparam Cit a `Compatible_intrinsic_triangulation_3` constructed on `a` and `b`
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam ImageMapA, ImageMapB as in `compute_orbifold_initial_images()`, readable as well
///
/// \param cit the CIT to build (constructed on `a` and `b`)
/// \param a, b the meshes (closed, connected, genus 0, triangles)
/// \param landmarks_a, landmarks_b vertex indices (0-based); entry `i` of both lists correspond
/// \param a_to_b, b_to_a receive the images
/// \param options the orbifold options, with the fallback reweighting targets
/// \param init the CIT construction options (the cones are vertex-to-vertex images, hence
///   anchors; set `Initialization_options::fix_anchors` to keep them merged)
/// \param np_a, np_b optional named parameters of `a` and of `b`: `vertex_point_map` (default
///   `get(CGAL::vertex_point, a)`, likewise for `b`); pass the maps `cit` was constructed with
template <class Cit,
          class TriangleMesh,
          class ImageMapA,
          class ImageMapB,
          class NamedParametersA = parameters::Default_named_parameters,
          class NamedParametersB = parameters::Default_named_parameters>
Landmark_initialization_result
initialize_from_landmarks(Cit& cit,
                          const TriangleMesh& a,
                          const TriangleMesh& b,
                          const std::vector<std::size_t>& landmarks_a,
                          const std::vector<std::size_t>& landmarks_b,
                          ImageMapA a_to_b,
                          ImageMapB b_to_a,
                          const Orbifold_initialization_options& options = {},
                          const Initialization_options& init = {},
                          const NamedParametersA& np_a = parameters::default_values(),
                          const NamedParametersB& np_b = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm_a = choose_parameter(get_parameter(np_a, internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, a));
  const auto vpm_b = choose_parameter(get_parameter(np_b, internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, b));
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Landmark_initialization_result result;
  // the CIT is built from every set of images written (each stage of the distortion
  // minimization, or the Tutte images), assessed by assess_cit_build()
  bool built = false;
  Landmark_initialization_progress progress; // the images being built from
  // the landmarks (positions in the lists) that are anchors of the incompatible patches of the
  // failed builds of the current cone subset with the landmarks matched
  std::vector<std::size_t> implicated;
  auto build = [&]() {
    ++result.cit_builds;
    result.cit_status = cit.initialize(a_to_b, b_to_a, init);
    built = result.cit_status == OK;
    if(result.cit_status == ERROR_INCOMPATIBLE_CONNECTIVITY && progress.landmarks_matched) {
      for(std::size_t v : internal::anchors_in_incompatible_patches(cit)) {
        const auto it = std::find(landmarks_a.begin(), landmarks_a.end(), v);
        if(it != landmarks_a.end())
          implicated.push_back(std::size_t(it - landmarks_a.begin()));
      }
      implicated = internal::sorted_unique(std::move(implicated));
    }
    if(options.cit_build_progress) {
      progress.cit_builds = result.cit_builds;
      progress.cit_status = result.cit_status;
      progress.cit_energy = built ? cit.energy() : 0.;
      progress.incompatible_edges = result.cit_status == ERROR_INCOMPATIBLE_CONNECTIVITY
                                        ? std::size_t(cit.number_of_incompatible_edges())
                                        : 0;
      progress.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      options.cit_build_progress(progress);
    }
    return assess_cit_build(cit, result.cit_status);
  };
  auto images = [&](const Orbifold_initialization_options& o) {
    progress.reweighting_target_area_ratio = o.reweighting_target_area_ratio;
    progress.distortion_minimization = o.minimize_distortion;
    progress.landmarks_matched = o.minimize_distortion && o.match_landmarks;
    progress.unmatched_landmarks = progress.landmarks_matched ? o.unmatched_landmarks.size() : 0;
    return internal::compute_orbifold_initial_images_impl(
        a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, o, vpm_a, vpm_b,
        cit.triangulation(0).geom_traits(), cit.triangulation(1).geom_traits(),
        std::function<Orbifold_stage_assessment()>(build));
  };
  result.orbifold = images(options);
  result.reweighting_target_area_ratio = options.reweighting_target_area_ratio;
  auto finish = [&]() {
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    result.error = result.orbifold.ok() ? result.cit_status : result.orbifold.error;
    result.message =
        result.orbifold.ok()
            ? (result.cit_status == OK ? std::string() : get_error_message(result.cit_status))
            : result.orbifold.message;
    return result;
  };
  if(!result.orbifold.ok() || built)
    return finish();
  const Orbifold_initialization_result first = result.orbifold;
  // the result takes `next`, computed with reweighting target `target`, keeping the fields of
  // the automatic cone choice (made by the first computation only)
  auto keep = [&](const Orbifold_initialization_result& next, double target) {
    result.orbifold = next;
    result.orbifold.cones_chosen_automatically = first.cones_chosen_automatically;
    result.orbifold.cone_trials = first.cone_trials;
    result.orbifold.cone_subsets_by_preference = first.cone_subsets_by_preference;
    result.reweighting_target_area_ratio = target;
  };
  // the cone subsets to try: the first (given or chosen), then, for automatic cones, the others
  std::vector<std::vector<std::size_t>> subsets(1, first.cones);
  if(first.cones_chosen_automatically)
    for(const auto& s : first.cone_subsets_by_preference)
      if(s != first.cones)
        subsets.push_back(s);
  // the fallback targets stop the conductivity updates earlier, which gives more uneven Tutte
  // images; the distortion minimization starts from the Tutte embedding and only needs it free
  // of collapsed triangles, which the default target gives first: no fallback then
  std::vector<double> targets(1, options.reweighting_target_area_ratio);
  if(!options.minimize_distortion)
    for(double t : options.fallback_reweighting_target_area_ratios)
      targets.push_back(t);
  const bool unmatching = options.minimize_distortion && options.match_landmarks;
  const std::vector<std::size_t> given_unmatched =
      internal::sorted_unique(options.unmatched_landmarks);
  for(std::size_t k = 0; k < subsets.size(); ++k) {
    progress.cone_subset = k;
    for(std::size_t j = 0; j < targets.size(); ++j) {
      if(k > 0 || j > 0) {
        Orbifold_initialization_options o = options;
        o.cones = subsets[k];
        o.reweighting_target_area_ratio = targets[j];
        const Orbifold_initialization_result next = images(o);
        if(j > 0)
          ++result.reweighting_fallbacks;
        if(!next.ok())
          continue; // the maps are unchanged on failure: they keep the last images computed
        keep(next, targets[j]);
        if(built)
          return finish();
      }
    }
    if(unmatching) {
      // no stage of this subset built. Matching a landmark is what most often prevents it: a
      // landmark pulled onto its partner drags a small neighbourhood with it (the energies are
      // nearly scale invariant), the map is crushed around the anchor, and the anchor ends up
      // inside a different triangle on each side: a pair of small incompatible patches holding
      // it. The subset is tried again with those landmarks left unmatched, before the next
      // subset: the subsets come in order of preference, and the later ones tend to fail with
      // far larger patches, each of their builds taking minutes on pairs of 20k faces.
      std::vector<std::size_t> left = given_unmatched;
      for(std::size_t round = 0; round < options.landmark_unmatching_rounds; ++round) {
        const std::size_t before = left.size();
        for(std::size_t i : implicated)
          if(std::find(subsets[k].begin(), subsets[k].end(), i) == subsets[k].end())
            left.push_back(i);
        left = internal::sorted_unique(std::move(left));
        if(left.size() == before)
          break; // no new landmark in the patches
        Orbifold_initialization_options o = options;
        o.cones = subsets[k];
        o.unmatched_landmarks = left;
        const Orbifold_initialization_result next = images(o);
        ++result.unmatching_rounds;
        if(!next.ok())
          break;
        keep(next, options.reweighting_target_area_ratio);
        if(built) {
          result.unmatched_landmarks = left;
          return finish();
        }
      }
      implicated.clear();
    }
    if(k + 1 < subsets.size())
      ++result.cone_retries;
  }
  if(options.minimize_distortion) {
    // still none: the minimization with the cones as the only matched landmarks, then the
    // Tutte images (more uneven, but a CIT that the optimizer can start from is better than
    // none)
    Orbifold_initialization_options o = options;
    const bool drop_matching = options.match_landmarks;
    if(drop_matching)
      o.match_landmarks = false;
    else
      o.minimize_distortion = false;
    const std::size_t builds = result.cit_builds, retries = result.cone_retries,
                      rounds = result.unmatching_rounds;
    if(options.cit_build_progress) { // the builds and the time go on from this search's
      const double before = std::chrono::duration<double>(Clock::now() - t0).count();
      o.cit_build_progress = [&options, builds, before](const Landmark_initialization_progress& p) {
        Landmark_initialization_progress q = p;
        q.cit_builds += builds;
        q.seconds += before;
        options.cit_build_progress(q);
      };
    }
    const Orbifold_initialization_result minimized = result.orbifold;
    result = initialize_from_landmarks(cit, a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, o, init,
                                       np_a, np_b);
    if(!result.orbifold.ok()) // the maps keep the last minimized images
      result.orbifold = minimized;
    if(drop_matching)
      result.landmark_matching_abandoned = true;
    else
      result.distortion_minimization_abandoned = true;
    result.cit_builds += builds;
    result.cone_retries += retries;
    result.unmatching_rounds += rounds;
  }
  return finish();
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZE_FROM_LANDMARKS_H
