// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_LAYOUT_PREDICATES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_LAYOUT_PREDICATES_H

// The one predicate the intrinsic layers decide their 2D layouts with: the orientation of three
// layout points, taken from the user's traits object (CompatibleIntrinsicTriangulationTraits_3)
// and stored by every Signpost_core. The internal layers are templated on this class rather
// than on the whole traits, so that meshes of different kernels with the same layout kernel
// share one instantiation of the intrinsic algorithms.

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <CGAL/enum.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Point_2_, class Orientation_2_>
class Layout_predicates
{
public:
  typedef Point_2_ Point_2;
  typedef Orientation_2_ Orientation_2;

  Layout_predicates() = default;
  explicit Layout_predicates(const Orientation_2& orientation)
    : m_orientation(orientation) {}

  /// makes a layout point of the traits from a double vector
  static Point_2 point(const Vec2& v) { return Point_2(v.x, v.y); }

  /// the orientation of `a`, `b`, `c` (exact for the given doubles with an exact-predicates
  /// layout kernel)
  CGAL::Orientation orientation(const Vec2& a, const Vec2& b, const Vec2& c) const {
    return m_orientation(point(a), point(b), point(c));
  }
  /// whether `a`, `b`, `c` make a strict left turn (`COLLINEAR` is not one)
  bool left_turn(const Vec2& a, const Vec2& b, const Vec2& c) const {
    return orientation(a, b, c) == CGAL::LEFT_TURN;
  }

private:
  Orientation_2 m_orientation;
};

/// the layout predicates of a traits class
template <class Traits>
struct Layout_predicates_of
{
  typedef Layout_predicates<typename Traits::Point_2, typename Traits::Orientation_2> type;
  static type make(const Traits& traits) { return type(traits.orientation_2_object()); }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_LAYOUT_PREDICATES_H
