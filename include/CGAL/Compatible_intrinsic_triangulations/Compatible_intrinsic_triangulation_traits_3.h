// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_TRAITS_3_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_TRAITS_3_H

#include <CGAL/Default.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// is the default traits class of the package, a model of
/// `CompatibleIntrinsicTriangulationTraits_3` made of two kernels.
///
/// The 3D part comes from the kernel `K` of the input meshes (exact or inexact): it reads the
/// coordinates of the input points and decides whether an input face is degenerate
/// (`Collinear_3`, exact with an exact-predicates kernel); it constructs points on the input
/// surface from barycentric weights. Intrinsic geometry (lengths, angles, layouts) is irrational,
/// so it is kept in `double`; the combinatorial decisions taken on 2D layouts (orientation of
/// new triangles, flip legality, visibility in flattened polygons, crossings tested by the
/// signpost correction, point location in the overlay) go through `Orientation_2` of
/// `LayoutKernel`.
///
/// With the default `LayoutKernel`, `CGAL::Exact_predicates_inexact_constructions_kernel`, every
/// one of these decisions is exact for the double coordinates of the layout. Any other kernel
/// whose `Point_2` is constructible from two `double`s works: `CGAL::Simple_cartesian<double>`
/// decides them in floating point (faster, but a near-degenerate layout may then be accepted as
/// a valid triangle, or two decisions on the same layout may contradict each other);
/// `CGAL::Exact_predicates_exact_constructions_kernel` decides them exactly as the default does,
/// at a higher cost, since layouts are constructed in `double` anyway.
///
/// \tparam K a model of `Kernel`, the kernel of the input mesh points
/// \tparam LayoutKernel a model of `Kernel` whose `Point_2` is constructible from two `double`s
/// \cgalModels `CompatibleIntrinsicTriangulationTraits_3`
template <class K, class LayoutKernel = CGAL::Exact_predicates_inexact_constructions_kernel>
class Compatible_intrinsic_triangulation_traits_3
{
public:
  /// \name Types
  /// @{

  /// the kernel of the input meshes
  typedef K Kernel;
  /// the kernel of the 2D layouts
  typedef LayoutKernel Layout_kernel;
  /// the number type of the input meshes
  typedef typename K::FT FT;
  /// the 3D point type of the input meshes
  typedef typename K::Point_3 Point_3;
  /// returns the x coordinate of a `Point_3`
  typedef typename K::Compute_x_3 Compute_x_3;
  /// returns the y coordinate of a `Point_3`
  typedef typename K::Compute_y_3 Compute_y_3;
  /// returns the z coordinate of a `Point_3`
  typedef typename K::Compute_z_3 Compute_z_3;
  /// the collinearity predicate of three `Point_3` (the degenerate-face test)
  typedef typename K::Collinear_3 Collinear_3;
  /// constructs the barycentric combination of three `Point_3` with `FT` weights
  typedef typename K::Construct_barycenter_3 Construct_barycenter_3;
  /// a 2D layout point
  typedef typename Layout_kernel::Point_2 Point_2;
  /// the orientation predicate on layout points
  typedef typename Layout_kernel::Orientation_2 Orientation_2;

  /// @}

  /// creates the traits from the two kernel objects
  explicit Compatible_intrinsic_triangulation_traits_3(
      const K& kernel = K(), const LayoutKernel& layout_kernel = LayoutKernel())
    : m_kernel(kernel)
    , m_layout_kernel(layout_kernel) {}

  /// \name Operations
  /// @{

  /// returns the x-coordinate functor of `K`
  Compute_x_3 compute_x_3_object() const { return m_kernel.compute_x_3_object(); }
  /// returns the y-coordinate functor of `K`
  Compute_y_3 compute_y_3_object() const { return m_kernel.compute_y_3_object(); }
  /// returns the z-coordinate functor of `K`
  Compute_z_3 compute_z_3_object() const { return m_kernel.compute_z_3_object(); }
  /// returns the collinearity predicate of `K`
  Collinear_3 collinear_3_object() const { return m_kernel.collinear_3_object(); }
  /// returns the barycenter construction of `K`
  Construct_barycenter_3 construct_barycenter_3_object() const {
    return m_kernel.construct_barycenter_3_object();
  }
  /// returns the orientation predicate of `LayoutKernel`
  Orientation_2 orientation_2_object() const { return m_layout_kernel.orientation_2_object(); }

  /// @}

private:
  K m_kernel;
  LayoutKernel m_layout_kernel;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

// ---------------------------------------------------------------- the concept check
// One detector per member of CompatibleIntrinsicTriangulationTraits_3, so that a traits class
// missing one fails with a message naming it instead of deep inside the algorithms.
#define CGAL_CIT_TRAITS_HAS_TYPE(NAME)                                                             \
  template <class T, class = void>                                                                 \
  struct Traits_has_type_##NAME : std::false_type                                                  \
  {                                                                                                \
  };                                                                                               \
  template <class T>                                                                               \
  struct Traits_has_type_##NAME<T, std::void_t<typename T::NAME>> : std::true_type                 \
  {                                                                                                \
  };
#define CGAL_CIT_TRAITS_HAS_OBJECT(NAME, TYPE)                                                     \
  template <class T, class = void>                                                                 \
  struct Traits_has_object_##NAME : std::false_type                                                \
  {                                                                                                \
  };                                                                                               \
  template <class T>                                                                               \
  struct Traits_has_object_##NAME<                                                                 \
      T, std::enable_if_t<std::is_convertible<decltype(std::declval<const T&>().NAME()),           \
                                              typename T::TYPE>::value>> : std::true_type          \
  {                                                                                                \
  };

CGAL_CIT_TRAITS_HAS_TYPE(FT)
CGAL_CIT_TRAITS_HAS_TYPE(Point_3)
CGAL_CIT_TRAITS_HAS_TYPE(Compute_x_3)
CGAL_CIT_TRAITS_HAS_TYPE(Compute_y_3)
CGAL_CIT_TRAITS_HAS_TYPE(Compute_z_3)
CGAL_CIT_TRAITS_HAS_TYPE(Collinear_3)
CGAL_CIT_TRAITS_HAS_TYPE(Construct_barycenter_3)
CGAL_CIT_TRAITS_HAS_TYPE(Point_2)
CGAL_CIT_TRAITS_HAS_TYPE(Orientation_2)
CGAL_CIT_TRAITS_HAS_OBJECT(compute_x_3_object, Compute_x_3)
CGAL_CIT_TRAITS_HAS_OBJECT(compute_y_3_object, Compute_y_3)
CGAL_CIT_TRAITS_HAS_OBJECT(compute_z_3_object, Compute_z_3)
CGAL_CIT_TRAITS_HAS_OBJECT(collinear_3_object, Collinear_3)
CGAL_CIT_TRAITS_HAS_OBJECT(construct_barycenter_3_object, Construct_barycenter_3)
CGAL_CIT_TRAITS_HAS_OBJECT(orientation_2_object, Orientation_2)

#undef CGAL_CIT_TRAITS_HAS_TYPE
#undef CGAL_CIT_TRAITS_HAS_OBJECT

/// fails to compile, with one readable message per missing member, unless `Traits` has every
/// member of `CompatibleIntrinsicTriangulationTraits_3`
template <class Traits>
struct Check_traits
{
  static_assert(std::is_default_constructible<Traits>::value &&
                    std::is_copy_assignable<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: the traits class must be "
                "default constructible and copy assignable");
  static_assert(Traits_has_type_FT<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type FT");
  static_assert(Traits_has_type_Point_3<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Point_3");
  static_assert(Traits_has_type_Compute_x_3<Traits>::value &&
                    Traits_has_object_compute_x_3_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Compute_x_3 or "
                "compute_x_3_object()");
  static_assert(Traits_has_type_Compute_y_3<Traits>::value &&
                    Traits_has_object_compute_y_3_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Compute_y_3 or "
                "compute_y_3_object()");
  static_assert(Traits_has_type_Compute_z_3<Traits>::value &&
                    Traits_has_object_compute_z_3_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Compute_z_3 or "
                "compute_z_3_object()");
  static_assert(Traits_has_type_Collinear_3<Traits>::value &&
                    Traits_has_object_collinear_3_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Collinear_3 or "
                "collinear_3_object()");
  static_assert(Traits_has_type_Construct_barycenter_3<Traits>::value &&
                    Traits_has_object_construct_barycenter_3_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Construct_barycenter_3 "
                "or construct_barycenter_3_object()");
  static_assert(Traits_has_type_Point_2<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Point_2");
  static_assert(Traits_has_type_Orientation_2<Traits>::value &&
                    Traits_has_object_orientation_2_object<Traits>::value,
                "CompatibleIntrinsicTriangulationTraits_3: missing type Orientation_2 or "
                "orientation_2_object()");
  static constexpr bool value = true;
};

// ---------------------------------------------------------------- the default traits
/// `Traits`, or for `CGAL::Default` the default traits on the kernel of `Point` (computed only
/// then, so that a point type without a CGAL kernel works with a user traits class)
template <class Traits, class Point>
struct Traits_or_default
{
  typedef Traits type;
};
template <class Point>
struct Traits_or_default<CGAL::Default, Point>
{
  typedef Compatible_intrinsic_triangulation_traits_3<typename CGAL::Kernel_traits<Point>::Kernel>
      type;
};

/// the traits given by the named parameter `geom_traits` of `NamedParameters`, or the default
/// traits on the kernel of `Point`
template <class NamedParameters, class Point>
struct Traits_from_parameters
{
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t,
                                                       NamedParameters,
                                                       CGAL::Default>::type Given;
  typedef typename Traits_or_default<Given, Point>::type type;

  static type get(const NamedParameters& np) {
    return parameters::choose_parameter<type>(
        parameters::get_parameter(np, internal_np::geom_traits));
  }
};

} // namespace internal
#endif

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_COMPATIBLE_INTRINSIC_TRIANGULATION_TRAITS_3_H
