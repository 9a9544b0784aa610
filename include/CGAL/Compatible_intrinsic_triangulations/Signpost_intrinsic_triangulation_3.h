// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_SIGNPOST_INTRINSIC_TRIANGULATION_3_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_SIGNPOST_INTRINSIC_TRIANGULATION_3_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_traits_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Surface_point.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/input_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

#include <CGAL/Default.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITSignpost
/// is a signpost intrinsic triangulation over a closed triangle mesh: a triangulation with its
/// own connectivity whose edges are geodesics of the input surface, described by edge lengths
/// and by the direction of every halfedge at its source (its *signpost*), and whose vertices
/// are located on the input mesh.
///
/// Initially it equals the input mesh. Original vertex `i` (the `i`-th vertex of `vertices(tm)`)
/// stays intrinsic vertex `i`; inserted vertices get indices of at least the number of input
/// vertices. Edges and faces are numbered by the structure itself; edge `e` owns halfedges
/// `2e` (its canonical halfedge) and `2e+1`. Deleted elements leave free slots that later
/// insertions reuse.
///
/// Directions at a vertex are unscaled angles in `[0, angle_sum(v))`; the tangent vector of a
/// halfedge uses the rescaled angle `signpost * 2 pi / angle_sum`, in which a full turn is
/// `2 pi`. Directions at an edge point are measured from the edge's canonical halfedge, those
/// at a face point in the face's layout (its reference halfedge along +x).
///
/// Invariants kept by every operation (all but the last checked by `is_valid()`, the last
/// measured by `signpost_error()`): the connectivity is a valid
/// closed triangulation with the input's Euler characteristic; lengths satisfy the strict
/// triangle inequality; the signposts around a vertex increase counterclockwise by the corner
/// angles; original vertices keep their input angle sums, inserted vertices have `2 pi`;
/// tracing a halfedge's signpost over the input mesh arrives at its target's location
/// (up to round-off, see `signpost_error()`).
///
/// Combinatorial decisions on 2D layouts (flip legality, folding tests of collapse, split and
/// relocation) use `Traits::Orientation_2` (exact with the default traits); lengths and angles
/// are `double`. The traits object passed as the named parameter `geom_traits` of `initialize()`
/// is stored and used for every predicate.
///
/// Copying a triangulation is cheap: the state is a few flat arrays and the input geometry is
/// shared between copies.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam Traits a model of `CompatibleIntrinsicTriangulationTraits_3`; the default is
///         `Compatible_intrinsic_triangulation_traits_3` on the kernel of the mesh's points
template <class TriangleMesh, class Traits_ = CGAL::Default>
class Signpost_intrinsic_triangulation_3
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh>::const_type Default_vpm;
  typedef typename boost::property_traits<Default_vpm>::value_type Default_point;

public:
  /// the traits class
  typedef typename internal::Traits_or_default<Traits_, Default_point>::type Traits;
#ifndef DOXYGEN_RUNNING
  static_assert(internal::Check_traits<Traits>::value, "");
  /// the predicates the intrinsic layers decide 2D layouts with
  typedef typename internal::Layout_predicates_of<Traits>::type Layout;
  typedef internal::Signpost_core<Layout> Core;
#endif
  /// the number type of the input mesh
  typedef typename Traits::FT FT;
  /// the vertex descriptor of the input mesh
  typedef typename GT::vertex_descriptor vertex_descriptor;
  /// the face descriptor of the input mesh
  typedef typename GT::face_descriptor face_descriptor;
  /// a point of the input mesh given by a face and barycentric weights (PMP's `Face_location`;
  /// weight 0 belongs to `source(halfedge(f))`)
  typedef std::pair<face_descriptor, std::array<FT, 3>> Face_location;
  /// index of an intrinsic vertex, edge, halfedge or face (-1 is the null index)
  typedef int Index;
  /// the part of an input edge that an intrinsic edge runs along
  typedef Compatible_intrinsic_triangulations::Input_edge_segment Input_edge_segment;
  /// traces of all intrinsic edges over the input mesh
  typedef Compatible_intrinsic_triangulations::Edge_traces Edge_traces;
  /// the named tolerances of the layer
  typedef Signpost_tolerances Tolerances;

  /// the null index
  static constexpr Index null_index() { return internal::null_index; }

  /// \name Construction
  /// @{

  /// creates an empty triangulation; call `initialize()`
  Signpost_intrinsic_triangulation_3() = default;

  /// creates the triangulation of `tm` (see `initialize()`; check `error_code()`)
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Signpost_intrinsic_triangulation_3(
      const TriangleMesh& tm, const NamedParameters& np = parameters::default_values()) {
    m_error = initialize(tm, np);
  }

  /// reads the geometry of `tm` once and makes the intrinsic triangulation equal to it.
  /// `tm` must stay alive and unchanged while this object (or a copy) converts locations.
  /// Returns an error (and leaves the object empty) for a mesh that is empty, not a triangle
  /// mesh, not closed, not manifold, with a non-finite coordinate or a degenerate face.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{the traits object, stored and used for every predicate}
  ///     \cgalParamType{`Traits`}
  ///     \cgalParamDefault{`Traits()`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <class NamedParameters = parameters::Default_named_parameters>
  Error_code initialize(const TriangleMesh& tm,
                        const NamedParameters& np = parameters::default_values()) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    m_traits = choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits));
    auto in = std::make_shared<internal::Input_mesh<TriangleMesh>>();
    m_error = in->read(tm, vpm, m_traits);
    if(m_error != OK) {
      m_input.reset();
      m_core = Core();
      return m_error;
    }
    m_input = in;
    m_core.reset(in, internal::Layout_predicates_of<Traits>::make(m_traits));
    return OK;
  }

  /// returns the traits object (the one passed to `initialize()`, or a default one)
  const Traits& geom_traits() const { return m_traits; }

  /// returns the result of the last `initialize()`
  Error_code error_code() const { return m_error; }

  /// @}

  /// \name Connectivity
  /// @{

  /// returns the number of live vertices
  int number_of_vertices() const { return tri().number_of_vertices(); }
  /// returns the number of live edges
  int number_of_edges() const { return tri().number_of_edges(); }
  /// returns the number of live faces
  int number_of_faces() const { return tri().number_of_faces(); }
  /// returns one more than the largest vertex index ever used
  int vertex_capacity() const { return tri().vertices_capacity(); }
  /// returns one more than the largest edge index ever used
  int edge_capacity() const { return tri().edges_capacity(); }
  /// returns one more than the largest face index ever used
  int face_capacity() const { return tri().faces_capacity(); }
  /// returns whether vertex `v` exists
  bool is_vertex_alive(Index v) const { return tri().vertex_alive(v); }
  /// returns whether edge `e` exists
  bool is_edge_alive(Index e) const { return tri().edge_alive(e); }
  /// returns whether face `f` exists
  bool is_face_alive(Index f) const { return tri().face_alive(f); }
  /// returns the number of input vertices (= the number of original intrinsic vertices)
  int number_of_original_vertices() const { return m_core.number_of_original_vertices(); }
  /// returns whether `v` is an original vertex (located at the input vertex of the same index)
  bool is_original_vertex(Index v) const { return m_core.is_original(v); }

  /// returns the next halfedge of `h` in its face
  Index next(Index h) const { return tri().next(h); }
  /// returns the previous halfedge of `h` in its face
  Index prev(Index h) const { return tri().prev(h); }
  /// returns the opposite halfedge of `h`
  static Index opposite(Index h) { return h ^ 1; }
  /// returns the edge of `h`
  static Index edge(Index h) { return h >> 1; }
  /// returns the canonical halfedge of `e`
  static Index halfedge_of_edge(Index e) { return 2 * e; }
  /// returns the source vertex of `h`
  Index source(Index h) const { return tri().source(h); }
  /// returns the target vertex of `h`
  Index target(Index h) const { return tri().target(h); }
  /// returns the face of `h` (on its left)
  Index face(Index h) const { return tri().face(h); }
  /// returns an outgoing halfedge of `v`
  Index halfedge_of_vertex(Index v) const { return tri().vertex_halfedge[v]; }
  /// returns the reference halfedge of `f` (its layout and barycentric order start there)
  Index halfedge_of_face(Index f) const { return tri().face_halfedge[f]; }
  /// returns the next outgoing halfedge counterclockwise around the source of `h`
  Index next_around_source(Index h) const { return tri().ccw(h); }
  /// returns the number of halfedges leaving `v`
  int degree(Index v) const { return tri().degree(v); }

  /// @}

  /// \name Geometry
  /// @{

  /// returns the intrinsic length of edge `e`
  double edge_length(Index e) const { return tri().edge_length[e]; }
  /// returns the signpost of `h`: its unscaled direction at its source, in `[0, angle_sum)`
  double signpost_angle(Index h) const { return tri().signpost[h]; }
  /// returns the angle sum of vertex `v` (the input angle sum for original vertices, `2 pi` for
  /// inserted ones)
  double angle_sum(Index v) const { return tri().angle_sum(v); }
  /// returns the tangent vector of `h` at its source, in the rescaled tangent space of the
  /// source (a full turn is 2 pi)
  std::array<double, 2> tangent_vector(Index h) const {
    const double a = tri().signpost[h] * internal::two_pi / tri().angle_sum(source(h));
    return {{tri().length(h) * std::cos(a), tri().length(h) * std::sin(a)}};
  }
  /// returns the angle of face(h) at the source of `h`
  double corner_angle(Index h) const { return tri().corner_angle(h); }
  /// returns the area of face `f`
  double face_area(Index f) const { return tri().face_area(f); }
  /// returns the sum of the face areas
  double total_area() const { return m_core.total_area(); }
  /// returns the smallest corner angle
  double minimum_angle() const { return m_core.minimum_angle(); }
  /// returns the cotan weight of edge `e` (half the sum of the cotangents of the two opposite
  /// angles)
  double cotan_weight(Index e) const { return tri().edge_cotan_weight(e); }
  /// returns whether edge `e` is Delaunay: its cotan weight is at least `-tolerances().delaunay`
  bool is_delaunay(Index e) const { return m_core.is_delaunay(e); }
  /// returns the corners of face `f` laid out in the plane (reference halfedge along +x)
  std::array<std::array<double, 2>, 3> face_layout(Index f) const {
    const std::array<internal::Vec2, 3> c = tri().face_layout(f);
    return {{{{c[0].x, c[0].y}}, {{c[1].x, c[1].y}}, {{c[2].x, c[2].y}}}};
  }
  /// gives access to the named tolerances (Delaunay test, flip area margin, originality)
  Tolerances& tolerances() { return m_core.tolerances(); }
  /// gives access to the named tolerances
  const Tolerances& tolerances() const { return m_core.tolerances(); }

  /// @}

  /// \name Locations on the input mesh
  /// @{

  /// returns the location of intrinsic vertex `v` on the input mesh (a vertex point for
  /// original vertices, an edge or face point for inserted ones), as indices of the input mesh
  const Surface_point& location(Index v) const { return m_core.location(v); }

  /// converts a point of the input mesh to a `Face_location`
  Face_location to_face_location(const Surface_point& p) const {
    const internal::Triangulation& I = m_core.input();
    int f;
    if(p.is_face())
      f = p.element;
    else if(p.is_edge())
      f = I.face(2 * p.element);
    else
      f = I.face(I.vertex_halfedge[p.element]);
    std::array<double, 3> b;
    Core::in_face(I, p, f, b);
    return {m_input->face_descriptors[f], {{FT(b[0]), FT(b[1]), FT(b[2])}}};
  }

  /// returns whether `loc` is a point of the input mesh: its face is a face of the mesh (not
  /// the null face, a removed face or a face of another mesh) and its weights are finite and
  /// non-negative with a positive sum. `to_surface_point()` requires this.
  bool is_valid_location(const Face_location& loc) const {
    if(!m_input || m_input->checked_index(loc.first) == internal::null_index)
      return false;
    double sum = 0;
    for(const FT& w : loc.second) {
      const double d = CGAL::to_double(w);
      if(!std::isfinite(d) || d < 0)
        return false;
      sum += d;
    }
    return sum > 0 && std::isfinite(sum);
  }

  /// converts a `Face_location` on the input mesh to a reduced `Surface_point`: the weights are
  /// divided by their sum, and exact zero and one weights turn it into an edge or vertex point
  /// \pre `is_valid_location(loc)`
  Surface_point to_surface_point(const Face_location& loc) const {
    const int f = m_input->index(loc.first);
    std::array<double, 3> b{{CGAL::to_double(loc.second[0]), CGAL::to_double(loc.second[1]),
                             CGAL::to_double(loc.second[2])}};
    const double sum = b[0] + b[1] + b[2];
    CGAL_precondition(b[0] >= 0 && b[1] >= 0 && b[2] >= 0 && sum > 0);
    if(sum != 1)
      for(double& w : b)
        w /= sum;
    return Core::reduce(m_core.input(), Surface_point::face(f, b[0], b[1], b[2]));
  }

  /// returns the location of `v` as a `Face_location`
  Face_location face_location(Index v) const { return to_face_location(location(v)); }

  /// returns the 3D position (in doubles) of a point of the input mesh
  std::array<double, 3> position(const Surface_point& p) const {
    return m_core.input_geometry().position(p);
  }

  /// returns the input vertex of index `i`
  vertex_descriptor input_vertex(Index i) const { return m_input->vertex_descriptors[i]; }
  /// returns the input face of index `i`
  face_descriptor input_face(Index i) const { return m_input->face_descriptors[i]; }
  /// returns the index of input vertex `v`
  Index input_index(vertex_descriptor v) const { return m_input->index(v); }
  /// returns the index of input face `f`
  Index input_index(face_descriptor f) const { return m_input->index(f); }

  /// maps a point of the input mesh to the same point of the intrinsic mesh (a vertex, an
  /// intrinsic edge point when the point lies on a preserved part of an input edge, otherwise
  /// an intrinsic face point found by tracing from the nearest corner of its input face)
  Surface_point equivalent_point_on_intrinsic(const Surface_point& input_point) const {
    return m_core.equivalent_point_on_intrinsic(input_point);
  }
  /// maps a point of the intrinsic mesh to the same point of the input mesh
  Surface_point equivalent_point_on_input(const Surface_point& intrinsic_point) const {
    return m_core.equivalent_point_on_input(intrinsic_point);
  }

  /// @}

  /// \name Edge flips
  /// @{

  /// returns whether edge `e` can be flipped: its two faces are distinct, its ends have degree
  /// at least two, the diamond is strictly convex (exact orientation predicates on its layout)
  /// and each new triangle holds at least `tolerances().flip_min_relative_area` of its area
  bool is_flippable(Index e) const {
    return m_core.is_flippable(e, tolerances().flip_min_relative_area);
  }

  /// flips edge `e` if `is_flippable(e)`. Afterwards the canonical halfedge runs from the old
  /// opposite vertex of face(2e) to that of face(2e+1). Lengths and signposts of the two
  /// halfedges are recomputed; no other data changes.
  Error_code flip_edge(Index e) {
    return m_core.flip_if_possible(e, tolerances().flip_min_relative_area, [](int) { return true; })
               ? OK
               : ERROR_NOT_FLIPPABLE;
  }

  /// flips edge `e` if `is_flippable(e)` and `allowed(e)` (a caller-supplied predicate)
  template <class Predicate>
  Error_code flip_edge(Index e, const Predicate& allowed) {
    return m_core.flip_if_possible(e, tolerances().flip_min_relative_area, allowed)
               ? OK
               : ERROR_NOT_FLIPPABLE;
  }

  /// flips non-Delaunay edges (cotan weight below `-tolerances().delaunay`) until all are
  /// Delaunay, using a FIFO queue; returns the number of flips
  int flip_to_delaunay() {
    return m_core.flip_to_delaunay([](int) { return true; });
  }

  /// makes the other halfedge of `e` its canonical halfedge: afterwards halfedge `2e` runs the
  /// other way. Only labels change (lengths, signposts, faces and their layouts stay), so
  /// intrinsic points of faces remain valid; edge points of `e` must be re-expressed with
  /// `1 - t`.
  void switch_halfedge_sides(Index e) { m_core.switch_halfedge_sides(e); }

  /// flips to Delaunay, skipping edges for which `allowed(e)` is false
  template <class Predicate>
  int flip_to_delaunay(const Predicate& allowed) {
    return m_core.flip_to_delaunay(allowed);
  }

  /// @}

  /// \name Vertex insertion and removal
  /// @{

  /// inserts a vertex at a point of the input mesh and returns it. If the point is an input
  /// vertex, or an existing intrinsic vertex, that vertex is returned and nothing changes.
  /// The new vertex's location is the requested point exactly (when the trace from its
  /// neighbour ends in a face touching it, which is the case up to round-off). A point that is,
  /// in double precision, on an edge of its intrinsic face is inserted on that edge. Returns
  /// `-1` and changes nothing if every insertion would make a triangle whose edge lengths
  /// violate the strict triangle inequality (the point is numerically at a vertex).
  Index insert_vertex(const Surface_point& input_point) {
    return m_core.insert_input_point(input_point);
  }

  /// inserts a vertex at a `Face_location` of the input mesh
  Index insert_vertex(const Face_location& loc) { return insert_vertex(to_surface_point(loc)); }

  /// inserts a vertex at barycentric point `b` of intrinsic face `f` (1-to-3 split; the weights
  /// are divided by their sum). Returns `-1` and changes nothing if a new triangle's edge
  /// lengths would violate the strict triangle inequality (the point is, in double precision,
  /// on an edge of `f`).
  /// \pre every weight of `b` is positive
  Index insert_vertex_in_face(Index f, const std::array<double, 3>& b) {
    CGAL_precondition(b[0] > 0 && b[1] > 0 && b[2] > 0);
    const double sum = b[0] + b[1] + b[2];
    return m_core.insert_in_face(f, {{b[0] / sum, b[1] / sum, b[2] / sum}});
  }

  /// inserts a vertex on intrinsic edge `e` at parameter `s` along its canonical halfedge
  /// (2-to-4 split). If the edge runs along an input edge the new vertex's location is computed
  /// exactly, without tracing. Returns `-1` and changes nothing if a new triangle's edge lengths
  /// would violate the strict triangle inequality. \pre 0 < s < 1
  Index insert_vertex_on_edge(Index e, double s) {
    CGAL_precondition(s > 0 && s < 1);
    return m_core.insert_on_edge(e, s);
  }

  /// removes inserted vertex `v`, flipping its edges until it has degree three
  Error_code remove_vertex(Index v) { return m_core.remove_vertex(v); }

  /// @}

  /// \name Merging, splitting and moving vertices
  /// @{

  /// collapses the edge of `h` into its source: the target (an inserted vertex) disappears and
  /// its other edges are re-attached to the source, whose location and angle sum are unchanged.
  /// Refused if the re-attached fan would fold (exact orientation test in the target's flat
  /// one-ring) or if the lengths it would store break the strict triangle inequality in a new
  /// face (a nearly flat one). With `check_only` nothing changes.
  Error_code collapse_edge(Index h, bool check_only = false) {
    return m_core.collapse(h, check_only);
  }

  /// splits the source `v` of `hA` and `hB` (the inverse of `collapse_edge()`): a new vertex at
  /// the end of the tangent vector `d` (rescaled tangent space of `v`) takes the edges strictly
  /// between `hA` and `hB` on the side of `d`, and is joined to `v` and to the targets of
  /// `hA` and `hB`. Returns the new halfedge from `v` to the new vertex, or `null_index()` if
  /// the split would fold a triangle or store lengths breaking the strict triangle inequality
  /// (`error` then receives the reason).
  Index
  split_vertex(Index hA, Index hB, const std::array<double, 2>& d, Error_code* error = nullptr) {
    const Index v = source(hA);
    const double a = internal::standardize_angle(std::atan2(d[1], d[0]), internal::two_pi) *
                     angle_sum(v) / internal::two_pi;
    return m_core.split_vertex(hA, hB, a, std::hypot(d[0], d[1]), error);
  }

  /// moves inserted vertex `v` to the intrinsic point `p`, which must lie in a face incident to
  /// `v` or on an edge incident to `v`. Refused if a triangle of the star would fold or get
  /// lengths breaking the strict triangle inequality. The
  /// location and signposts of `v` are re-traced.
  Error_code relocate_vertex(Index v, const Surface_point& p, bool check_only = false) {
    return m_core.relocate(v, p, check_only);
  }

  /// @}

  /// \name Originality
  /// @{

  /// returns the input edge that intrinsic edge `e` coincides with, if any
  std::optional<Index> original_input_edge(Index e) const { return m_core.original_input_edge(e); }
  /// returns whether intrinsic edge `e` coincides with an input edge
  bool is_original_edge(Index e) const { return bool(original_input_edge(e)); }
  /// returns the part of an input edge that intrinsic edge `e` runs along, if any: both ends
  /// lie on one input edge (as its end vertices or as points of it) and the length matches
  /// within `tolerances().edge_originality`
  std::optional<Input_edge_segment> partially_original_segment(Index e) const {
    return m_core.partially_original_segment(e);
  }
  /// returns whether input edge `E` (input index) is an intrinsic edge
  bool is_input_edge_preserved(Index E) const { return m_core.is_input_edge_preserved(E); }
  /// returns the intrinsic point equal to the input edge point `(E, t)` if that part of the
  /// input edge is preserved (an intrinsic edge point, or a vertex), else nothing
  std::optional<Surface_point> preserved_input_edge_point(Index E, double t) const {
    return m_core.preserved_input_edge_point(E, t);
  }

  /// @}

  /// \name Tracing
  /// @{

  /// traces a geodesic on the input mesh from `start` along the tangent vector `v` (in the
  /// rescaled tangent space of a vertex, the frame of an edge or the layout of a face). Passing
  /// exactly through a vertex continues straight (equal angles on both sides) and a direction
  /// equal to an edge's runs along it. If `path` is given it receives the start, every crossing
  /// (edge points, or vertex points where the geodesic passes a vertex) and the end.
  Surface_point trace_on_input(const Surface_point& start,
                               const std::array<double, 2>& v,
                               std::vector<Surface_point>* path = nullptr) const {
    double a = std::atan2(v[1], v[0]);
    if(start.is_vertex())
      a = internal::standardize_angle(a, internal::two_pi) *
          m_core.input().angle_sum(start.element) / internal::two_pi;
    return m_core.trace_on_input(start, a, std::hypot(v[0], v[1]), path).end;
  }

  /// traces a geodesic of length `length` on the input mesh from `start` in direction `angle`,
  /// given unscaled in the start's frame (for a vertex, in `[0, angle sum)` like the signposts
  /// of the input mesh, so that the signpost of an input halfedge runs exactly along it)
  Surface_point trace_on_input(const Surface_point& start,
                               double angle,
                               double length,
                               std::vector<Surface_point>* path = nullptr) const {
    return m_core.trace_on_input(start, angle, length, path).end;
  }

  /// traces intrinsic halfedge `h` over the input mesh into `path`: the location of its source,
  /// its crossings with input edges in order, and the location of its target. With `trim`, a
  /// trace toward a vertex or edge-point target ends exactly there (the last points near the
  /// target are replaced). Returns the untrimmed distance to the target (the signpost error).
  double trace_halfedge(Index h, std::vector<Surface_point>& path, bool trim = true) const {
    return m_core.trace_halfedge(h, path, trim);
  }

  /// traces every intrinsic edge's canonical halfedge
  void trace_all_edges(Edge_traces& traces, bool trim = true) const {
    m_core.trace_all_edges(traces, trim);
  }

  /// returns the signpost error of edge `e`: the 3D distance between the end of its traced
  /// canonical halfedge and the location of its target
  double signpost_error(Index e) const { return m_core.signpost_error(e); }

  /// returns the largest signpost error over all edges
  double max_signpost_error() const {
    double m = 0;
    for(int e = 0; e < edge_capacity(); ++e)
      if(is_edge_alive(e))
        m = (std::max)(m, signpost_error(e));
    return m;
  }

  /// corrects signposts: edges along input edges get their exact length and directions; a
  /// halfedge whose trace misses its target by more than `threshold` is re-aimed along the
  /// straight line in the unfolded strip of faces it crosses. Returns the number of corrected
  /// edges or halfedges.
  int correct_signposts(double threshold) { return m_core.correct_signposts(threshold); }

  /// @}

  /// \name Validity
  /// @{

  /// checks the invariants listed above (connectivity, lengths, angle consistency within
  /// `angle_tolerance` relative to the angle sum, locations); writes the first problem to `os`
  bool is_valid(std::ostream* os = nullptr, double angle_tolerance = 1e-6) const {
    return m_core.is_valid(os, angle_tolerance);
  }

  /// @}

  /// \name Low-level access
  /// @{

#ifndef DOXYGEN_RUNNING
  const Core& core() const { return m_core; }
  Core& core() { return m_core; }
#endif

  /// @}

private:
  const internal::Triangulation& tri() const { return m_core.intrinsic(); }

  std::shared_ptr<const internal::Input_mesh<TriangleMesh>> m_input;
  Traits m_traits;
  Core m_core;
  Error_code m_error = ERROR_EMPTY_MESH;
};

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_SIGNPOST_INTRINSIC_TRIANGULATION_3_H
