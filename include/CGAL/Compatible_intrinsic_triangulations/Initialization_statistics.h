// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZATION_STATISTICS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZATION_STATISTICS_H

#include <array>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// counts how often each stage and subroutine of
/// `Compatible_intrinsic_triangulation_3::initialize()` acted, and how long each stage took
/// (wall-clock seconds).
struct Initialization_statistics
{
  long insertions = 0;     ///< vertices inserted (images that are not input vertices)
  long delaunay_flips = 0; ///< flips of the restricted intrinsic Delaunay stage
  long nearby_merges = 0;  ///< collapses of nearby (original, inserted) pairs
  /// images moved apart before their insertion because they coincided, in double precision,
  /// with another image or a merged vertex
  /// (`Initialization_options::separate_coinciding_images`)
  long separated_images = 0;
  long simple_flips = 0;       ///< FlipToCompatible: SimpleFlip flips
  long simple_co_flips = 0;    ///< FlipToCompatible: SimpleCoFlip flips
  long flip_compatible = 0;    ///< FlipToCompatible: FlipCompatible flips
  long flat_polygon_flips = 0; ///< FlipToCompatible: FlipFlatPolygon flips
  long double_flips = 0;       ///< FlipToCompatible: DoubleFlipCompatible flips
  long ftc_rounds = 0;         ///< rounds of FlipToCompatible over all its calls
  /// flips of incompatible edges toward the Delaunay triangulation in the other model's metric
  long other_metric_flips = 0;
  long exploration_flips = 0; ///< pair flips tried by ExploreVariations
  /// merges by pattern, in the order tried: paper patterns 1, 2, 3, hourglass (5), 4
  std::array<long, 5> merge_patterns{{0, 0, 0, 0, 0}};
  long relocations = 0;          ///< vertices moved by the convexification of concave patches
  long splits = 0;               ///< merged vertices split apart
  long min_angle_flips = 0;      ///< pair flips raising the minimum angle
  long energy_flips = 0;         ///< pair flips lowering the distortion energy
  long orientation_switches = 0; ///< halfedge side switches of the orientation normalization
  long repair_rounds =
      0; ///< rounds of patch repair (`Initialization_options::patch_repair_rounds`)
  long repaired_patches = 0;         ///< incompatible patches whose interior images were replaced
  long repaired_images = 0;          ///< vertex images replaced by the patch repair
  double seconds_insert = 0;         ///< insertion of the vertex images
  double seconds_delaunay = 0;       ///< restricted Delaunay flipping
  double seconds_merge_nearby = 0;   ///< merging nearby vertex pairs
  double seconds_ftc = 0;            ///< all calls of FlipToCompatible
  double seconds_explore = 0;        ///< ExploreVariations (including its FlipToCompatible calls)
  double seconds_merge_patterns = 0; ///< matching and collapsing merge patterns
  double seconds_convexify = 0;      ///< convexification of concave patches
  double seconds_split = 0;          ///< splitting merged vertices
  double seconds_min_angle = 0;      ///< max-min-angle flips (and the energy flips)
  double seconds_total = 0;          ///< the whole `initialize()`
};

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INITIALIZATION_STATISTICS_H
