// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H

// Initial vertex images of two closed genus-0 meshes from matching landmarks (paper Sec. 7.1,
// with Euclidean orbifold Tutte embeddings instead of hyperbolic ones):
// `compute_orbifold_initial_images()`, which runs the stages in order. Its options and outcome are
// in Orbifold_initialization_options.h, the stages in internal/orbifold_*.h: the mesh copies
// (orbifold_mesh.h),
// the cut paths (orbifold_cuts.h), the embedding and its point location (orbifold_embedding.h),
// the conductivity updates (orbifold_reweighting.h), the orbifold Tutte solve
// (orbifold_tutte.h), the maps between the embeddings (orbifold_maps.h), the cone choice
// (orbifold_cone_choice.h), the seamless meshes and the distortion minimization
// (orbifold_seamless.h, orbifold_distortion.h), and the outcome (orbifold_results.h).

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_traits_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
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

#ifndef DOXYGEN_RUNNING
namespace internal {
// compute_orbifold_initial_images() with the traits of each mesh (the input checks of the copy
// use their coordinates and collinearity predicate)
template <class TriangleMesh,
          class ImageMapA,
          class ImageMapB,
          class VPMA,
          class VPMB,
          class TraitsA,
          class TraitsB>
Orbifold_initialization_result
compute_orbifold_initial_images_impl(const TriangleMesh& a,
                                     const TriangleMesh& b,
                                     const std::vector<std::size_t>& landmarks_a,
                                     const std::vector<std::size_t>& landmarks_b,
                                     ImageMapA a_to_b,
                                     ImageMapB b_to_a,
                                     const Orbifold_initialization_options& options,
                                     VPMA vpm_a,
                                     VPMB vpm_b,
                                     const TraitsA& traits_a,
                                     const TraitsB& traits_b,
                                     const std::function<Orbifold_stage_assessment()>& assess) {
  namespace O = internal::Orbifold;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Orbifold_initialization_result r;
  r.orbifold_type = options.orbifold_type;
  auto fail = [&](Error_code s, const std::string& message) {
    r.error = s;
    r.message = message;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };

  O::Plain_mesh pm[2];
  {
    Outcome copied = O::copy_mesh(a, vpm_a, traits_a, pm[0]);
    if(!copied)
      return fail(copied.error, "mesh A: " + copied.message);
    copied = O::copy_mesh(b, vpm_b, traits_b, pm[1]);
    if(!copied)
      return fail(copied.error, "mesh B: " + copied.message);
    r.copy_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }

  // landmarks
  const std::vector<std::size_t>* const lm[2] = {&landmarks_a, &landmarks_b};
  std::string error;
  Error_code status = OK;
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
  r.error = OK;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}
} // namespace internal
#endif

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
  typedef typename internal::Traits_or_default<
      CGAL::Default, typename boost::property_traits<VPMA>::value_type>::type Traits_a;
  typedef typename internal::Traits_or_default<
      CGAL::Default, typename boost::property_traits<VPMB>::value_type>::type Traits_b;
  return internal::compute_orbifold_initial_images_impl(a, b, landmarks_a, landmarks_b, a_to_b,
                                                        b_to_a, options, vpm_a, vpm_b, Traits_a(),
                                                        Traits_b(), assess);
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
