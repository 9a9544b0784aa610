// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERPOLATE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERPOLATE_H

/// \file interpolate.h
/// Linear interpolation of per-vertex and per-corner attributes of a triangle mesh at a
/// `Face_location`, to carry attributes (texture coordinates, colours, scalar fields) across
/// the map of a compatible intrinsic triangulation.

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

namespace internal {

template <class T, class = void>
struct Has_kernel_point_2 : std::false_type
{
};
template <class T>
struct Has_kernel_point_2<T, std::void_t<typename T::R::Point_2>>
  : std::is_same<T, typename T::R::Point_2>
{
};
template <class T, class = void>
struct Has_kernel_point_3 : std::false_type
{
};
template <class T>
struct Has_kernel_point_3<T, std::void_t<typename T::R::Point_3>>
  : std::is_same<T, typename T::R::Point_3>
{
};

// w0 a + w1 b + w2 c for CGAL points (through their coordinates), arithmetic values, and
// anything with + and scalar *
template <class Value, class FT>
Value combine(const Value& a, const Value& b, const Value& c, const std::array<FT, 3>& w) {
  if constexpr(Has_kernel_point_2<Value>::value) {
    return Value(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(),
                 w[0] * a.y() + w[1] * b.y() + w[2] * c.y());
  } else if constexpr(Has_kernel_point_3<Value>::value) {
    return Value(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(),
                 w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                 w[0] * a.z() + w[1] * b.z() + w[2] * c.z());
  } else {
    return a * w[0] + b * w[1] + c * w[2];
  }
}

} // namespace internal

/// \ingroup PkgCITRef
/// returns the value at `loc` of the per-vertex attribute `values` of `tm`, interpolated
/// linearly in the face of `loc` (weight `i` goes with the `i`-th corner counted from
/// `source(halfedge(f))`, as in `CGAL::Polygon_mesh_processing::Face_location`).
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceLocation `std::pair<face_descriptor, std::array<FT, 3>>`
/// \tparam VertexValueMap a readable property map from vertices of `tm` to a value type that is
///         a CGAL `Point_2` or `Point_3`, an arithmetic type, or a type with `+` and a
///         multiplication by `FT` (e.g. a CGAL vector or an Eigen vector)
template <class TriangleMesh, class FaceLocation, class VertexValueMap>
typename boost::property_traits<VertexValueMap>::value_type
interpolate(const FaceLocation& loc, const TriangleMesh& tm, const VertexValueMap& values) {
  const auto h = halfedge(loc.first, tm);
  return internal::combine(get(values, source(h, tm)), get(values, target(h, tm)),
                           get(values, target(next(h, tm), tm)), loc.second);
}

/// \ingroup PkgCITRef
/// returns the value at `loc` of a per-corner attribute of `tm`, such as texture coordinates
/// with seams: `values` maps halfedge `h` to the value of the corner `target(h)` in the face
/// `face(h)` (the convention of `IO::read_OBJ_with_texture_coordinates()`). With the corner
/// locations written by `extract_overlay_mesh()`, seams of the attribute stay seams on the
/// overlay.
///
/// \tparam HalfedgeValueMap a readable property map from halfedges of `tm` to a value type as
///         for `interpolate()`
template <class TriangleMesh, class FaceLocation, class HalfedgeValueMap>
typename boost::property_traits<HalfedgeValueMap>::value_type interpolate_corner(
    const FaceLocation& loc, const TriangleMesh& tm, const HalfedgeValueMap& values) {
  const auto h = halfedge(loc.first, tm);
  // corner 0 = source(h) = target(prev(h)), corner 1 = target(h), corner 2 = target(next(h))
  return internal::combine(get(values, prev(h, tm)), get(values, h), get(values, next(h, tm)),
                           loc.second);
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERPOLATE_H
