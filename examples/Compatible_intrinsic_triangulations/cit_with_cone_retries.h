// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_with_cone_retries.h: the CIT build from orbifold initial images shared by the examples
// cit_map and landmarks_to_map (not part of the library). When the cones were chosen
// automatically and no CIT can be built from the preferred subset's images, the next subsets
// (Orbifold_initialization_result::cone_subsets_by_preference) are tried in order.

#ifndef CIT_EXAMPLES_CIT_WITH_CONE_RETRIES_H
#define CIT_EXAMPLES_CIT_WITH_CONE_RETRIES_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/orbifold_initialization.h>

#include <cstddef>
#include <vector>

namespace cit_examples {

// Builds `cit` from the images in `a_to_b` and `b_to_a`, which `r` describes (computed with
// `options`). On failure with automatic cones, the images of the next cone subsets are
// computed into the same maps and tried, until a CIT builds or the subsets run out; `r` then
// describes the last images computed successfully (keeping the automatic choice's fields),
// `retries` counts the subsets tried after the first. Returns the last build's error code.
template <class Cit, class Mesh, class ImageMapA, class ImageMapB>
CGAL::Compatible_intrinsic_triangulations::Error_code build_cit_trying_cone_subsets(
    Cit& cit,
    const Mesh& a,
    const Mesh& b,
    const std::vector<std::size_t>& landmarks_a,
    const std::vector<std::size_t>& landmarks_b,
    ImageMapA a_to_b,
    ImageMapB b_to_a,
    CGAL::Compatible_intrinsic_triangulations::Orbifold_initialization_options options,
    const CGAL::Compatible_intrinsic_triangulations::Initialization_options& init,
    CGAL::Compatible_intrinsic_triangulations::Orbifold_initialization_result& r,
    std::size_t& retries) {
  namespace CIT = CGAL::Compatible_intrinsic_triangulations;
  retries = 0;
  CIT::Error_code ec = cit.initialize(a_to_b, b_to_a, init);
  if(!r.ok || !r.cones_chosen_automatically)
    return ec;
  const std::vector<std::vector<std::size_t>> ranked = r.cone_subsets_by_preference;
  const std::size_t trials = r.cone_trials;
  for(std::size_t k = 1; ec != CIT::OK && k < ranked.size(); ++k) {
    options.cones = ranked[k];
    CIT::Orbifold_initialization_result next = CIT::compute_orbifold_initial_images(
        a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, options);
    ++retries;
    if(!next.ok)
      break;
    r = next;
    r.cones_chosen_automatically = true;
    r.cone_trials = trials;
    r.cone_subsets_by_preference = ranked;
    ec = cit.initialize(a_to_b, b_to_a, init);
  }
  return ec;
}

} // namespace cit_examples

#endif // CIT_EXAMPLES_CIT_WITH_CONE_RETRIES_H
