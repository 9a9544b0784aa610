// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_OPTIONS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_OPTIONS_H

// The options and the outcome of compute_orbifold_initial_images() (orbifold_initialization.h),
// apart from the function so that its stages (internal/orbifold_*.h) can take them.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>

#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// what `initialize_from_landmarks()` reports after each CIT build, through
/// `Orbifold_initialization_options::cit_build_progress`: a search over cone subsets,
/// conductivity targets and distortion stages can take minutes, and builds a CIT at every step.
struct Landmark_initialization_progress
{
  /// the CIT builds so far, this one included
  std::size_t cit_builds = 0;
  /// the cone subset of the images built from (0: the first; the others are tried only with
  /// automatic cones)
  std::size_t cone_subset = 0;
  /// the conductivity updates' target of the images built from
  double reweighting_target_area_ratio = 0;
  /// whether the images built from are a stage of the distortion minimization (otherwise Tutte
  /// images)
  bool distortion_minimization = false;
  /// with `distortion_minimization`: whether every landmark is matched (`match_landmarks`), or
  /// the cones only
  bool landmarks_matched = false;
  /// with `landmarks_matched`: how many landmarks are left unmatched
  /// (`Orbifold_initialization_options::unmatched_landmarks`)
  std::size_t unmatched_landmarks = 0;
  /// the outcome of this build
  Error_code cit_status = ERROR_NOT_COMPATIBLE;
  /// the energy of the CIT if it built, otherwise 0
  double cit_energy = 0;
  /// the incompatible edges left if it did not build with `ERROR_INCOMPATIBLE_CONNECTIVITY`,
  /// otherwise 0
  std::size_t incompatible_edges = 0;
  /// the seconds since `initialize_from_landmarks()` began
  double seconds = 0;
};

/// \ingroup PkgCITRef
/// holds the options of `compute_orbifold_initial_images()`.
struct Orbifold_initialization_options
{
  /// the orbifold of both embeddings: `Parallelogram` uses 4 cones, the others 3
  CGAL::Surface_mesh_parameterization::Orbifold_type orbifold_type =
      CGAL::Surface_mesh_parameterization::Parallelogram;
  /// the Laplacian weights: `Mean_value` (always positive) or `Cotangent`
  CGAL::Surface_mesh_parameterization::Weight_type weight_type =
      CGAL::Surface_mesh_parameterization::Mean_value;
  /// positions in the landmark lists of the landmarks used as cones, in seam order (the seam runs
  /// from the first cone through the others to the last). Empty: if there are exactly as many
  /// landmarks as cones, all of them in file order; otherwise they are chosen automatically.
  std::vector<std::size_t> cones;
  /// number of well-spread cone subsets tried by the automatic choice (the one with the lowest
  /// mean landmark error on the other landmarks is kept); at least 1
  std::size_t number_of_cone_trials = 6;
  /// the automatic choice first tries subsets whose landmarks are at least this far apart
  /// (relative to the bounding-box diagonal, on both meshes), preferring tips (landmarks far
  /// from the centroid)
  double min_cone_separation = 0.15;
  /// largest number of flipped (negatively oriented, not collapsed) embedding triangles accepted
  /// per mesh; more is an error (`ERROR_EMBEDDING_FOLDED`)
  std::size_t max_flipped_triangles = 0;
  /// an embedding triangle whose absolute area is below this fraction of the mean triangle area
  /// is counted as collapsed, not flipped (exact zero-area triangles always count). Collapsed
  /// triangles appear where a protrusion without a cone shrinks exponentially; they are reported,
  /// not rejected, and points are never located in them.
  double collapsed_relative_area = 1e-14;
  /// largest number of conductivity updates of an embedding with collapsed or much shrunk
  /// triangles (see `reweighting_target_area_ratio`): the Laplacian weight of each edge is
  /// scaled by the conductivities of its ends, lowered where the embedding shrinks the surface
  /// (see the manual); the weights stay positive, so that the embedding stays a bijective
  /// orbifold Tutte embedding. 0 disables the updates.
  std::size_t max_reweighting_iterations = 40;
  /// the updates stop once no triangle is collapsed and every face's share of the embedding's
  /// area is at least this fraction of its share of the surface's area
  double reweighting_target_area_ratio = 1e-6;
  /// used by `initialize_from_landmarks()` only: when no CIT can be built from the images, they
  /// are computed again with each of these values of `reweighting_target_area_ratio` in turn
  /// (0: the updates stop as soon as no triangle is collapsed). The conductivity updates lower
  /// the distortion of each embedding, but where a protrusion stays shrunk in one embedding and
  /// is enlarged in the other, the map between them can get too uneven for the CIT construction;
  /// fewer updates can then give a map from which it succeeds (SHREC 381 and 385). Not used with
  /// `minimize_distortion`, whose minimization starts from the Tutte embedding of the first
  /// target.
  std::vector<double> fallback_reweighting_target_area_ratios = {0.};
  /// start from the orbifold Tutte embeddings and lower their distortion: the symmetric
  /// Dirichlet energy of both embeddings is minimized by Newton steps that never flip or
  /// collapse a triangle, with the seams exact (the embeddings stay seamless and bijective), and,
  /// with `match_landmarks`, every non-cone landmark pair is pulled onto one point of the
  /// orbifold (see `distortion_area_weights` for the energy). Off (the default): the orbifold
  /// Tutte embeddings (with conductivity updates) are the result. Opt-in for now: it takes about
  /// a minute on pairs of 10k faces and has been measured on few pairs (see the user manual).
  bool minimize_distortion = false;
  /// with `minimize_distortion`: make every landmark map exactly onto its partner (not only the
  /// cones), so that all landmarks become vertex-to-vertex images (anchors of the CIT)
  bool match_landmarks = true;
  /// with `match_landmarks`: positions in the landmark lists whose pairs are not pulled onto
  /// each other (cones are always matched). `initialize_from_landmarks()` fills it when matching
  /// a landmark prevents the CIT from building (see `landmark_unmatching_rounds`).
  std::vector<std::size_t> unmatched_landmarks;
  /// with `minimize_distortion` and `match_landmarks`, used by `initialize_from_landmarks()`: if
  /// no stage of a cone subset builds a CIT, the landmarks that are anchors of the incompatible
  /// patches left by that subset's builds are left unmatched and its stages are computed again,
  /// at most this many times (each time with the landmarks of the new patches added), before
  /// the next subset is tried; if no subset builds, the matching of every non-cone landmark is
  /// abandoned
  std::size_t landmark_unmatching_rounds = 3;
  /// the energy of the distortion minimization. Empty: the symmetric Dirichlet energy. Otherwise
  /// a conformal energy, Hormann and Greiner's MIPS \f$\sigma_1/\sigma_2 + \sigma_2/\sigma_1\f$
  /// plus \f$w (\sigma_1\sigma_2 + 1/(\sigma_1\sigma_2))\f$ for the area distortion, minimized
  /// for each weight \f$w\f$ of the list in turn, each stage starting from the previous one.
  /// A CIT is built most easily from a map that preserves angles (the intrinsic Delaunay
  /// triangulations of corresponding points then agree), and a map that also preserves areas has
  /// a lower energy: `initialize_from_landmarks()` builds the CIT from each stage until one
  /// builds without the patch repair, and keeps the stage whose CIT has the lowest energy.
  /// Without a CIT to test, the images of the last stage are the result. No stage with
  /// \f$w = 0\f$ by default: MIPS alone lets a shrunk protrusion shrink further (it differs from
  /// \f$w = 10^{-6}\f$ only where areas are distorted by \f$10^3\f$ and more), and it was
  /// measured to be by far the slowest stage.
  std::vector<double> distortion_area_weights = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
  /// largest number of Newton iterations of the distortion minimization before the landmarks
  /// are pulled together (each penalty stage then has at most a fifth of it)
  std::size_t max_distortion_iterations = 300;
  /// called by `initialize_from_landmarks()` after each CIT build, in the calling thread (for
  /// example to print a progress line); not called by `compute_orbifold_initial_images()`.
  /// Empty by default.
  std::function<void(const Landmark_initialization_progress&)> cit_build_progress;
};

/// \ingroup PkgCITRef
/// reports the outcome of `compute_orbifold_initial_images()`. Errors are relative to the
/// bounding-box diagonal of the mesh the distance is measured on.
///
/// `error` is `ERROR_INVALID_LANDMARKS`, `ERROR_INVALID_CONES`, `ERROR_NO_SEAM`,
/// `ERROR_EMBEDDING_FAILED`, `ERROR_EMBEDDING_FOLDED`, or the input-mesh codes
/// (`ERROR_NOT_TRIANGLE_MESH`, `ERROR_NOT_CLOSED`, `ERROR_NOT_GENUS_ZERO`, ...) on failure. On
/// success `message` is empty, or says why the distortion was not lowered (with
/// `Orbifold_initialization_options::minimize_distortion`: the Tutte images are then kept).
struct Orbifold_initialization_result : Outcome
{
  /// the orbifold type used
  CGAL::Surface_mesh_parameterization::Orbifold_type orbifold_type =
      CGAL::Surface_mesh_parameterization::Parallelogram;
  /// positions in the landmark lists of the cones used, in seam order
  std::vector<std::size_t> cones;
  /// whether the cones were chosen automatically
  bool cones_chosen_automatically = false;
  /// number of cone subsets embedded (1 unless chosen automatically)
  std::size_t cone_trials = 0;
  /// the cone subsets whose embeddings succeeded, best first (`cones` is the first): if no CIT
  /// can be built from the images, the next subsets can be tried by passing them as
  /// `Orbifold_initialization_options::cones` (as `cit_map` does)
  std::vector<std::vector<std::size_t>> cone_subsets_by_preference;
  /// flipped (negatively oriented) embedding triangles of A and B
  std::array<std::size_t, 2> flipped_triangles = {{0, 0}};
  /// collapsed embedding triangles (zero area, or below `collapsed_relative_area`) of A and B
  std::array<std::size_t, 2> collapsed_triangles = {{0, 0}};
  /// smallest embedding triangle area relative to the mean, for A and B
  std::array<double, 2> min_area_ratio = {{0, 0}};
  /// collapsed embedding triangles of A and B before the conductivity updates (equal to
  /// `collapsed_triangles` when there were none)
  std::array<std::size_t, 2> collapsed_before_reweighting = {{0, 0}};
  /// conductivity updates kept for A and B (0 when the plain embedding already had no collapsed
  /// triangle and met `Orbifold_initialization_options::reweighting_target_area_ratio`)
  std::array<std::size_t, 2> reweighting_iterations = {{0, 0}};
  /// points of A (resp. B) not inside any triangle of the other tiling, located at the
  /// nearest triangle instead
  std::array<std::size_t, 2> unlocated_points = {{0, 0}};
  /// number of non-cone landmarks the error is measured on (per direction)
  std::size_t number_of_error_landmarks = 0;
  /// mean and largest distance between the image of a non-cone landmark and its partner, over
  /// both directions, relative to the bounding-box diagonal of the target mesh
  double landmark_error_mean = 0;
  /// see `landmark_error_mean`
  double landmark_error_max = 0;
  /// symmetric Dirichlet energy (area-weighted mean, at least 4) of the orbifold Tutte
  /// embeddings of A and B, each scaled to the area of the surface; infinite when an embedding
  /// has a collapsed triangle
  std::array<double, 2> tutte_energy = {{0, 0}};
  /// the same energy of the embeddings the images come from (equal to `tutte_energy` without
  /// `Orbifold_initialization_options::minimize_distortion`)
  std::array<double, 2> embedding_energy = {{0, 0}};
  /// Newton iterations of the distortion minimization (0 without it)
  std::size_t distortion_iterations = 0;
  /// landmarks (cones included) whose images are exactly their partners, in both directions
  std::size_t matched_landmarks = 0;
  /// stages of the distortion minimization run (see
  /// `Orbifold_initialization_options::distortion_area_weights`)
  std::size_t distortion_stages = 0;
  /// the stage whose images are the result (1 for the first; 0 without the minimization)
  std::size_t distortion_stage_kept = 0;
  /// the area weight of the stage kept (negative: the symmetric Dirichlet energy)
  double distortion_area_weight = -1;
  /// wall-clock time of the whole call, in seconds
  double seconds = 0;
  /// of `seconds`: the copy of both meshes into `Surface_mesh`es of doubles (CGAL's
  /// `Orbifold_Tutte_parameterizer_3` works on a `Seam_mesh` over a `Surface_mesh`, and the
  /// embeddings need `double` points), whatever the mesh type and kernel given
  double copy_seconds = 0;
};

/// \ingroup PkgCITRef
/// what the caller of `compute_orbifold_initial_images()` says about a set of images offered to
/// it (each stage of the distortion minimization, or the Tutte images).
struct Orbifold_stage_assessment
{
  /// the images can be used (for example: a CIT builds from them)
  bool usable = false;
  /// among usable images, lower is better (for example: the energy of the CIT built from them);
  /// of equal costs the earlier stage is kept
  double cost = 0;
  /// offer no later stage: the minimization stops here
  bool stop = false;
};

/// \ingroup PkgCITRef
/// returns the name of `t` (`"square"`, `"diamond"`, `"triangle"`, `"parallelogram"`).
inline const char* orbifold_type_name(CGAL::Surface_mesh_parameterization::Orbifold_type t) {
  switch(t) {
  case CGAL::Surface_mesh_parameterization::Square:
    return "square";
  case CGAL::Surface_mesh_parameterization::Diamond:
    return "diamond";
  case CGAL::Surface_mesh_parameterization::Triangle:
    return "triangle";
  case CGAL::Surface_mesh_parameterization::Parallelogram:
    return "parallelogram";
  }
  return "unknown";
}

/// \ingroup PkgCITRef
/// returns the number of cones of `t`: 4 for `Parallelogram`, 3 otherwise.
inline std::size_t number_of_orbifold_cones(CGAL::Surface_mesh_parameterization::Orbifold_type t) {
  return t == CGAL::Surface_mesh_parameterization::Parallelogram ? 4 : 3;
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_OPTIONS_H
