// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_RESULTS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_RESULTS_H

// The outcome of the orbifold initialization: the images of the trial kept written into the
// caller's maps, its figures into the result, and the stage of lowest cost among those offered to
// the caller's assessment (see `compute_orbifold_initial_images()`).

#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_maps.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Writes the images of `best` into the caller's maps (`fd`: the faces of A and B in order).
template <class TriangleMesh, class FaceDescriptor, class ImageMapA, class ImageMapB>
void write_images(const TriangleMesh& a,
                  const TriangleMesh& b,
                  const std::vector<FaceDescriptor> (&fd)[2],
                  const Trial& best,
                  ImageMapA& a_to_b,
                  ImageMapB& b_to_a) {
  typedef typename boost::property_traits<ImageMapA>::value_type Face_location;
  typedef typename Face_location::second_type::value_type FT;
  std::size_t i = 0;
  for(auto v : vertices(a)) {
    const auto& img = best.images[0][i++];
    put(a_to_b, v,
        Face_location(fd[1][std::size_t(img.first)],
                      {{FT(img.second[0]), FT(img.second[1]), FT(img.second[2])}}));
  }
  i = 0;
  for(auto v : vertices(b)) {
    const auto& img = best.images[1][i++];
    put(b_to_a, v,
        Face_location(fd[0][std::size_t(img.first)],
                      {{FT(img.second[0]), FT(img.second[1]), FT(img.second[2])}}));
  }
}

// The figures of `best` into `r`, marked a success.
inline void record_figures(const Trial& best, Orbifold_initialization_result& r) {
  r.cones = best.cones;
  for(int s = 0; s < 2; ++s) {
    r.flipped_triangles[std::size_t(s)] = best.emb[s].flipped;
    r.collapsed_triangles[std::size_t(s)] = best.emb[s].collapsed;
    r.min_area_ratio[std::size_t(s)] = best.emb[s].min_area_ratio;
    r.collapsed_before_reweighting[std::size_t(s)] = best.emb[s].collapsed_before_reweighting;
    r.reweighting_iterations[std::size_t(s)] = best.emb[s].reweighting_iterations;
    r.unlocated_points[std::size_t(s)] = best.unlocated[s];
  }
  r.number_of_error_landmarks = best.error_count;
  r.landmark_error_mean = best.error_mean;
  r.landmark_error_max = best.error_max;
  r.error = OK;
}

// The usable stage of lowest cost among the stages offered: its figures and images.
struct Kept_stage
{
  bool have = false;
  double cost = 0;
  Orbifold_initialization_result result;
  std::vector<std::pair<int, std::array<double, 3>>> images[2];

  // keeps the stage just published (figures `r`, images of `best`) if `verdict` makes it the
  // usable stage of lowest cost so far (of equal costs the earlier); returns `verdict.stop`
  bool offer(const Orbifold_stage_assessment& verdict,
             const Orbifold_initialization_result& r,
             const Trial& best) {
    if(verdict.usable && (!have || verdict.cost < cost)) {
      have = true;
      cost = verdict.cost;
      result = r;
      for(int s = 0; s < 2; ++s)
        images[s] = best.images[s];
    }
    return verdict.stop;
  }
};

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_RESULTS_H
