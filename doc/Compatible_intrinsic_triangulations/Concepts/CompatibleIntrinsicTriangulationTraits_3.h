// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgCITConcepts
\cgalConcept

The concept `CompatibleIntrinsicTriangulationTraits_3` lists every geometric type, predicate and
construction that the algorithms of this package take from their traits. A traits object is
passed as the named parameter `geom_traits` (of `Signpost_intrinsic_triangulation_3::initialize()`,
of the constructor of `Compatible_intrinsic_triangulation_3`, of `compute_overlay_positions()`
and of `IO::read_landmarks()`); the triangulations store it and use it for every decision. A
class missing one of the members below is refused at compile time with a message that names it.

It has two parts.

The 3D part describes the input mesh. It is used once, when a triangulation reads its mesh: the
coordinates of every point are read with `Compute_x_3`, `Compute_y_3`, `Compute_z_3` and
converted to `double` with `CGAL::to_double()`, and a face whose corners are collinear by
`Collinear_3` is refused as degenerate. From then on the intrinsic geometry (edge lengths,
signpost angles, layout coordinates) is stored as `double`, because it involves square roots and
trigonometric functions that no kernel computes exactly. `Construct_barycenter_3` gives the
points of the input surface at barycentric locations (`compute_overlay_positions()`).

The 2D part decides validity. Every local operation that changes the connectivity under a
geometric condition (edge flip, Delaunay flip, removal of a degree-4 vertex, edge collapse,
vertex split, vertex relocation, the fans of FlipToCompatible in a flattened polygon, the
embeddings of patch repair) lays the triangles involved out isometrically in the plane, computed
once in `double`, and asks `Orientation_2` whether each new triangle is positively oriented; the
correction of a signpost asks it whether a re-aimed segment crosses each edge of its strip of
faces, the tracing of geodesics asks it whether a segment ends in each face it crosses and
through which edge or corner it leaves, and the map between the surfaces (`Compatible_intrinsic_triangulation_3::map_to_b()`)
asks it in which overlay triangle a point lies. With an exact `Orientation_2` (the default) these
decisions are exact for the given double coordinates, so two decisions on one layout never
contradict each other. No tolerance is used in a validity test.

\cgalHasModel
`CGAL::Compatible_intrinsic_triangulations::Compatible_intrinsic_triangulation_traits_3`
\cgalHasModel
any CGAL kernel, such as `CGAL::Exact_predicates_inexact_constructions_kernel`: it has every
member, and is then its own layout kernel (with EPECK, the layouts' orientation predicate is
filtered in the same way as with EPICK; its constructions are not used for layouts)

\sa `CGAL::Exact_predicates_inexact_constructions_kernel`
*/
class CompatibleIntrinsicTriangulationTraits_3
{
public:
  /// \name Types
  /// @{

  /// the number type of the input points and of the barycentric weights of public surface
  /// points (`Face_location`), a model of `FieldNumberType` for which `CGAL::to_double()` is
  /// defined.
  typedef unspecified_type FT;

  /// the point type of the input meshes (the value type of their vertex point maps).
  typedef unspecified_type Point_3;

  /// a function object: `FT operator()(const Point_3& p)` returns the x coordinate of `p`.
  typedef unspecified_type Compute_x_3;

  /// a function object: `FT operator()(const Point_3& p)` returns the y coordinate of `p`.
  typedef unspecified_type Compute_y_3;

  /// a function object: `FT operator()(const Point_3& p)` returns the z coordinate of `p`.
  typedef unspecified_type Compute_z_3;

  /// a function object: `bool operator()(const Point_3& p, const Point_3& q, const Point_3& r)`
  /// returns whether the three points are collinear (the degenerate-face test).
  typedef unspecified_type Collinear_3;

  /// a function object:
  /// `Point_3 operator()(const Point_3& p, FT wp, const Point_3& q, FT wq, const Point_3& r, FT
  /// wr)` returns the barycenter of the three points with the three weights (whose sum is not 0).
  typedef unspecified_type Construct_barycenter_3;

  /// the layout point type, constructible from two `double`s.
  typedef unspecified_type Point_2;

  /// a function object:
  /// `CGAL::Orientation operator()(const Point_2& p, const Point_2& q, const Point_2& r)` returns
  /// `CGAL::LEFT_TURN`, `CGAL::RIGHT_TURN` or `CGAL::COLLINEAR`. The package treats
  /// `CGAL::COLLINEAR` as invalid (degenerate). Exact in the default traits.
  typedef unspecified_type Orientation_2;

  /// @}

  /// \name Creation
  /// @{

  /// default constructor. The traits class is also copy assignable: the triangulations store
  /// a copy of the object they are given.
  CompatibleIntrinsicTriangulationTraits_3();

  /// @}

  /// \name Operations
  /// @{

  /// returns the x-coordinate functor.
  Compute_x_3 compute_x_3_object() const;
  /// returns the y-coordinate functor.
  Compute_y_3 compute_y_3_object() const;
  /// returns the z-coordinate functor.
  Compute_z_3 compute_z_3_object() const;
  /// returns the collinearity predicate.
  Collinear_3 collinear_3_object() const;
  /// returns the barycenter construction.
  Construct_barycenter_3 construct_barycenter_3_object() const;
  /// returns the orientation predicate of layouts.
  Orientation_2 orientation_2_object() const;

  /// @}
};
