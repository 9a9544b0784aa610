// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H

// Initial vertex images of two closed genus-0 meshes from matching landmarks (paper Sec. 7.1,
// with Euclidean orbifold Tutte embeddings instead of hyperbolic ones): the options, the outcome
// and `compute_orbifold_initial_images()`, which runs the stages in order. The stages are in
// internal/orbifold_*.h, included below the types they use: the mesh copies (orbifold_mesh.h),
// the cut paths (orbifold_cuts.h), the embedding and its point location (orbifold_embedding.h),
// the conductivity updates (orbifold_reweighting.h), the orbifold Tutte solve
// (orbifold_tutte.h), the maps between the embeddings (orbifold_maps.h), the cone choice
// (orbifold_cone_choice.h), the seamless meshes and the distortion minimization
// (orbifold_seamless.h, orbifold_distortion.h), and the outcome (orbifold_results.h).

#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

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
  /// per mesh; more is an error (`ORBIFOLD_EMBEDDING_FOLDED`)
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
};

/// \ingroup PkgCITRef
/// lists the outcomes of `compute_orbifold_initial_images()`.
enum Orbifold_initialization_status {
  ORBIFOLD_OK = 0,            ///< success
  ORBIFOLD_INVALID_MESH,      ///< a mesh is not a closed, connected, genus-0 triangle mesh
  ORBIFOLD_INVALID_LANDMARKS, ///< out of range, duplicates, too few, counts differ
  ORBIFOLD_INVALID_CONES,     ///< the cone positions are wrong (count, range, duplicates)
  ORBIFOLD_NO_SEAM,           ///< no disjoint cut paths between the cones were found
  ORBIFOLD_EMBEDDING_FAILED,  ///< the linear solve of the orbifold Tutte embedding failed
  ORBIFOLD_EMBEDDING_FOLDED   ///< more than `max_flipped_triangles` flipped triangles
};

/// \ingroup PkgCITRef
/// reports the outcome of `compute_orbifold_initial_images()`. Errors are relative to the
/// bounding-box diagonal of the mesh the distance is measured on.
struct Orbifold_initialization_result
{
  /// `true` on success
  bool ok = false;
  /// the outcome
  Orbifold_initialization_status status = ORBIFOLD_OK;
  /// what went wrong on failure; on success empty, or why the distortion was not lowered (with
  /// `Orbifold_initialization_options::minimize_distortion`: the Tutte images are then kept)
  std::string message;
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

  /// returns `ok`
  explicit operator bool() const { return ok; }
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

// the stages, after the options and the outcome they take
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_cone_choice.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_cuts.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_distortion.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_embedding.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_maps.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_results.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_reweighting.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_seamless.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_tutte.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// computes initial vertex images of two closed genus-0 triangle meshes from matching landmark
/// lists, with orbifold Tutte embeddings (Aigerman and Lipman 2015, CGAL's
/// `Orbifold_Tutte_parameterizer_3`).
///
/// Both meshes are cut along disjoint shortest paths through the cone landmarks (in seam order;
/// each path avoids the earlier paths and the other cones) and embedded into the same orbifold.
/// Every vertex of A is then located in B's embedding, in B's cut disk or in one of its copies
/// rotated about the cones (the two disks are different fundamental domains of the same tiling),
/// and vice versa. The two maps are therefore consistent by construction, and the cone landmarks
/// map exactly onto each other (vertex-to-vertex images, anchors for the CIT).
///
/// When more landmarks are given than the orbifold has cones and `options.cones` is empty, the
/// cones are chosen among the landmarks: the `number_of_cone_trials` subsets whose smallest
/// pairwise distance is largest (on both meshes), each ordered along its shortest open path, are
/// embedded, and the one with the lowest mean error on the other landmarks is kept.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam ImageMapA a writable property map from the vertices of A to
///   `std::pair<face_descriptor, std::array<FT, 3>>` (PMP's `Face_location`) on B
/// \tparam ImageMapB the same from B to A
///
/// \param a, b the meshes (closed, connected, genus 0, triangles)
/// \param landmarks_a, landmarks_b vertex indices (0-based, in `vertices()` order); entry `i` of
///   both lists correspond
/// \param a_to_b, b_to_a receive the images; unchanged on failure
/// \param options orbifold type, weights, cones, tolerances
/// \param vpm_a, vpm_b the vertex point maps
/// \param assess if not empty, called each time images are written into the maps (after each
///   stage of the distortion minimization, see
///   `Orbifold_initialization_options::distortion_area_weights`, or once for the Tutte images).
///   The result is the usable stage of lowest cost (`initialize_from_landmarks()` builds the CIT
///   from each stage and uses its energy as the cost); without a usable stage, the last one. The
///   minimization stops at a stage assessed with `stop`. If the stage kept is not the last one
///   offered, its images are written into the maps again and offered once more, so that a
///   caller's state built from the offered images (the CIT) is that of the result
///
/// \returns the outcome, the cones used and the quality figures
template <class TriangleMesh, class ImageMapA, class ImageMapB, class VPMA, class VPMB>
Orbifold_initialization_result
compute_orbifold_initial_images(const TriangleMesh& a,
                                const TriangleMesh& b,
                                const std::vector<std::size_t>& landmarks_a,
                                const std::vector<std::size_t>& landmarks_b,
                                ImageMapA a_to_b,
                                ImageMapB b_to_a,
                                const Orbifold_initialization_options& options,
                                VPMA vpm_a,
                                VPMB vpm_b,
                                const std::function<Orbifold_stage_assessment()>& assess = {}) {
  namespace O = internal::Orbifold;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Orbifold_initialization_result r;
  r.orbifold_type = options.orbifold_type;
  auto fail = [&](Orbifold_initialization_status s, const std::string& message) {
    r.ok = false;
    r.status = s;
    r.message = message;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };

  O::Plain_mesh pm[2];
  {
    std::string error = O::copy_mesh(a, vpm_a, pm[0]);
    if(!error.empty())
      return fail(ORBIFOLD_INVALID_MESH, "mesh A: " + error);
    error = O::copy_mesh(b, vpm_b, pm[1]);
    if(!error.empty())
      return fail(ORBIFOLD_INVALID_MESH, "mesh B: " + error);
  }

  // landmarks
  const std::vector<std::size_t>* const lm[2] = {&landmarks_a, &landmarks_b};
  std::string error;
  Orbifold_initialization_status status = ORBIFOLD_OK;
  if(!O::check_landmarks(pm, lm, options, status, error))
    return fail(status, error);

  // candidate cone lists
  std::vector<std::vector<std::size_t>> candidates;
  if(!O::candidate_cones(pm, lm, options, candidates, r.cones_chosen_automatically, status, error))
    return fail(status, error);

  // embed each candidate, keep the lowest mean landmark error
  O::Trial best;
  if(!O::embed_candidates(pm, lm, options, candidates, best, r, status, error))
    return fail(status, error);

  // the images of `best` into the maps, its figures into r
  std::vector<face_descriptor> fd[2];
  for(face_descriptor f : faces(a))
    fd[0].push_back(f);
  for(face_descriptor f : faces(b))
    fd[1].push_back(f);
  auto publish = [&]() {
    O::landmark_errors(pm, lm, best);
    O::write_images(a, b, fd, best, a_to_b, b_to_a);
    O::record_figures(best, r);
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  };

  // lower the distortion, match the landmarks; each stage's images are published and offered
  for(int s = 0; s < 2; ++s)
    r.tutte_energy[std::size_t(s)] = r.embedding_energy[std::size_t(s)] =
        std::numeric_limits<double>::infinity();
  r.matched_landmarks = best.cones.size();
  // the usable stage of lowest cost: its images and figures
  O::Kept_stage kept;
  auto offer = [&]() {
    publish();
    return kept.offer(assess ? assess() : Orbifold_stage_assessment(), r, best);
  };
  const std::string distortion_error = O::minimize_distortion(
      pm, lm, options, best, r.tutte_energy, r.embedding_energy, r.distortion_iterations,
      r.matched_landmarks, r.distortion_area_weight, [&]() {
        r.distortion_stage_kept = ++r.distortion_stages;
        return offer();
      });
  if(!distortion_error.empty() && options.minimize_distortion)
    r.message = "the distortion was not lowered: " + distortion_error;
  if(r.distortion_stages == 0) // the Tutte images
    offer();
  else if(kept.have && kept.result.distortion_stage_kept != r.distortion_stages) { // not the last
    const std::size_t stages = r.distortion_stages, iterations = r.distortion_iterations;
    const std::string message = r.message;
    for(int s = 0; s < 2; ++s)
      best.images[s] = std::move(kept.images[s]);
    publish(); // the images into the maps; the figures are those of the stage kept:
    r = kept.result;
    r.distortion_stages = stages;
    r.distortion_iterations = iterations;
    r.message = message;
    if(assess)
      assess();
  }
  r.ok = true;
  r.status = ORBIFOLD_OK;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

/// \ingroup PkgCITRef
/// calls `compute_orbifold_initial_images()` with the internal vertex point maps of `a` and `b`.
template <class TriangleMesh, class ImageMapA, class ImageMapB>
Orbifold_initialization_result compute_orbifold_initial_images(
    const TriangleMesh& a,
    const TriangleMesh& b,
    const std::vector<std::size_t>& landmarks_a,
    const std::vector<std::size_t>& landmarks_b,
    ImageMapA a_to_b,
    ImageMapB b_to_a,
    const Orbifold_initialization_options& options = Orbifold_initialization_options()) {
  return compute_orbifold_initial_images(a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, options,
                                         get(CGAL::vertex_point, a), get(CGAL::vertex_point, b));
}

/// \ingroup PkgCITRef
/// calls `compute_orbifold_initial_images()` with a test that accepts or refuses each stage's
/// images: the first stage for which `accept` returns `true` is the result (the minimization
/// stops there), else the last stage.
template <class TriangleMesh, class ImageMapA, class ImageMapB, class VPMA, class VPMB>
Orbifold_initialization_result
compute_orbifold_initial_images(const TriangleMesh& a,
                                const TriangleMesh& b,
                                const std::vector<std::size_t>& landmarks_a,
                                const std::vector<std::size_t>& landmarks_b,
                                ImageMapA a_to_b,
                                ImageMapB b_to_a,
                                const Orbifold_initialization_options& options,
                                VPMA vpm_a,
                                VPMB vpm_b,
                                const std::function<bool()>& accept) {
  return compute_orbifold_initial_images(a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, options,
                                         vpm_a, vpm_b,
                                         std::function<Orbifold_stage_assessment()>([&accept]() {
                                           Orbifold_stage_assessment verdict;
                                           verdict.usable = verdict.stop = accept && accept();
                                           return verdict;
                                         }));
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H
