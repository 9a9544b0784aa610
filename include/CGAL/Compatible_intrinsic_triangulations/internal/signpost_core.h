// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORE_H

// The signpost intrinsic triangulation on index-based data, independent of the CGAL mesh type.
// The public class Signpost_intrinsic_triangulation_3 wraps it.
//
// Data: the intrinsic Triangulation (connectivity, lengths, signposts, angle sums), one
// location on the input mesh per intrinsic vertex, and for each input edge an intrusive list
// of the intrinsic vertices located on it (so that "is this input edge point preserved?" costs
// O(vertices on that edge) instead of a scan of all edges). Everything is a flat vector, so a
// copy of the whole state is a handful of memcpy's; the input geometry is shared.
//
// Core invariant: tracing on the input mesh from loc(source(h)) along signpost(h) for
// length(h) arrives at loc(target(h)).
//
// This header holds the class: its state, the accessors and the declarations. The member
// functions are defined one header per concern, included at the end of this one: the core
// operations (signpost_geometry.h, signpost_tracing.h, signpost_originality.h, signpost_flips.h,
// signpost_insertion.h), the operations only the CIT needs (signpost_cit_operations.h), and
// signpost_correction.h, signpost_validation.h, signpost_state_io.h.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_types.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/input_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/layout_predicates.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/tracing.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <CGAL/enum.h>

#include <cstdint>
#include <deque>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

using Compatible_intrinsic_triangulations::Edge_traces;
using Compatible_intrinsic_triangulations::Input_edge_segment;
using Compatible_intrinsic_triangulations::Signpost_tolerances;

template <class Layout>
class Signpost_core
{
public:
  Signpost_core() = default;

  /// starts as a copy of the input mesh; `layout` decides every orientation on 2D layouts
  void reset(std::shared_ptr<const Input_geometry> input, const Layout& layout) {
    m_input = std::move(input);
    m_layout = layout;
    m_tri = m_input->mesh;
    const int nv = m_tri.vertices_capacity();
    m_num_original_vertices = nv;
    m_location.resize(nv);
    for(int v = 0; v < nv; ++v)
      m_location[v] = Surface_point::vertex(v);
    m_on_edge_head.assign(m_input->mesh.edges_capacity(), null_index);
    m_on_edge_next.assign(nv, null_index);
  }

  const Triangulation& intrinsic() const { return m_tri; }
  /// direct access to the intrinsic data, for tests that perturb it (keeps no invariant)
  Triangulation& intrinsic_data_for_testing() { return m_tri; }
  const Triangulation& input() const { return m_input->mesh; }
  const Input_geometry& input_geometry() const { return *m_input; }
  Signpost_tolerances& tolerances() { return m_tol; }
  const Signpost_tolerances& tolerances() const { return m_tol; }
  int number_of_original_vertices() const { return m_num_original_vertices; }
  bool is_original(int v) const { return v < m_num_original_vertices; }
  const Surface_point& location(int v) const { return m_location[v]; }

  // ================================================================ frames on the input mesh
  /// angle of halfedge `h` of the input mesh in the layout of its face
  double input_halfedge_angle(int h) const;

  /// converts a direction given in the frame of face `f` to the frame of input edge `e` (an
  /// edge of `f`)
  double face_to_edge_angle(int f, int e, double a) const {
    const int h = input().face(2 * e) == f ? 2 * e : 2 * e + 1;
    return standardize_angle(a - input_halfedge_angle(h) + ((h & 1) ? pi : 0.0), two_pi);
  }
  /// converts a direction given in the frame of input edge `e` to the frame of its face `f`
  double edge_to_face_angle(int e, int f, double a) const {
    const int h = input().face(2 * e) == f ? 2 * e : 2 * e + 1;
    return standardize_angle(a + input_halfedge_angle(h) - ((h & 1) ? pi : 0.0), two_pi);
  }
  /// the input edge shared by two input faces, or null
  int shared_input_edge(int f, int g) const;

  /// re-expresses direction `a` given in the frame of point `from` in the frame of point `to`,
  /// where both points are edge or face points of the input mesh in the same face or in two
  /// faces sharing an edge. Returns false if the frames are not related that way.
  bool convert_direction(const Surface_point& from, const Surface_point& to, double& a) const;

  // ================================================================ tracing
  /// traces on the input mesh; `angle` is unscaled in the start's frame
  Trace_result trace_on_input(const Surface_point& start,
                              double angle,
                              double length,
                              std::vector<Surface_point>* path = nullptr,
                              int max_crossings = 0) const;
  /// traces on the intrinsic mesh
  Trace_result trace_on_intrinsic(const Surface_point& start,
                                  double angle,
                                  double length,
                                  std::vector<Surface_point>* path = nullptr) const;

  /// traces intrinsic halfedge `h` over the input mesh (untrimmed). Returns the trace result
  Trace_result trace_halfedge_raw(int h, std::vector<Surface_point>* path) const {
    return trace_on_input(m_location[m_tri.source(h)], m_tri.signpost[h], m_tri.length(h), path,
                          10 * m_tri.number_of_faces() + 10);
  }

  /// traces halfedge `h` over the input mesh: [loc(source), crossings..., loc(target)].
  /// A partially original edge gives its two end locations. With `trim`, the end of a trace
  /// toward a vertex or edge-point target is replaced by the exact target (see the manual).
  /// Returns the 3D distance between the untrimmed trace end and loc(target).
  double trace_halfedge(int h, std::vector<Surface_point>& path, bool trim = true) const;

  /// traces every intrinsic edge (canonical halfedge) over the input mesh
  void trace_all_edges(Edge_traces& out, bool trim = true) const;

  /// 3D distance between two points of the input mesh
  double distance(const Surface_point& a, const Surface_point& b) const;

  /// signpost error of edge e: distance between the end of its traced canonical halfedge and
  /// the location of its target
  double signpost_error(int e) const;

  // ================================================================ surface point utilities
  /// reduces points lying exactly on lower-dimensional elements of triangulation T
  static Surface_point reduce(const Triangulation& T, const Surface_point& p);

  /// expresses point p (vertex, edge or face point of T) as barycentric coordinates of face f
  static bool
  in_face(const Triangulation& T, const Surface_point& p, int f, std::array<double, 3>& b) {
    return point_in_face(T, p, f, b);
  }

  /// whether two points of the input mesh lie in a common closed face (a vertex is not
  /// adjacent to itself)
  bool adjacent(const Surface_point& p, const Surface_point& q) const;

  // ================================================================ originality
  /// the input edge joining input vertices a and b whose length is closest to `len`, or null
  int input_edge_between(int a, int b, double len) const;

  /// parameter of a point on input edge E: 0/1 for its end vertices, t for an edge point of E
  std::optional<double> parameter_on_input_edge(const Surface_point& p, int E) const;

  /// if intrinsic edge e runs along (part of) an input edge, the segment it covers
  std::optional<Input_edge_segment> partially_original_segment(int e) const;

  /// whether intrinsic edge e is an input edge (both ends at its input vertices)
  std::optional<int> original_input_edge(int e) const;

  /// the intrinsic edge point equal to the input edge point (E, t), if that part of E is an
  /// intrinsic edge (or the intrinsic vertex there)
  std::optional<Surface_point> preserved_input_edge_point(int E, double t) const;

  /// whether the whole input edge E is an intrinsic edge
  bool is_input_edge_preserved(int E) const;

  // ================================================================ equivalent points
  /// maps a point of the input mesh to the same point expressed on the intrinsic mesh
  Surface_point equivalent_point_on_intrinsic(const Surface_point& p_in) const;

  /// maps a point of the intrinsic mesh to the same point on the input mesh
  Surface_point equivalent_point_on_input(const Surface_point& p_int) const;

  // ================================================================ geometry queries
  double total_area() const;
  double minimum_angle() const;
  bool is_delaunay(int e) const { return !(m_tri.edge_cotan_weight(e) < -m_tol.delaunay); }

  // ================================================================ flips
  /// lays out the diamond of edge e: i = source(2e), j = target(2e), k opposite in face(2e),
  /// l opposite in face(2e+1)
  void diamond_layout(int e, Vec2& i, Vec2& j, Vec2& k, Vec2& l) const;

  /// the strict triangle inequality of three lengths: the invariant of every face. An operation
  /// checks it on the lengths it would store, since a triangle whose layout is a strict left turn
  /// may still round to lengths that violate it when it is nearly flat
  static bool strict_triangle(double a, double b, double c) {
    return a < b + c && b < a + c && c < a + b;
  }
  /// the layout predicates (the traits' orientation) of this triangulation
  const Layout& layout() const { return m_layout; }
  /// whether `a`, `b`, `c` make a strict left turn, by the traits' orientation predicate
  bool left_turn(const Vec2& a, const Vec2& b, const Vec2& c) const {
    return m_layout.left_turn(a, b, c);
  }

  /// combinatorial flippability (two distinct faces, both ends keep degree >= 1)
  bool is_combinatorially_flippable(int e) const;

  /// geometric flippability: the diamond is strictly convex (exact orientation predicates on
  /// its layout), each new triangle holds at least `min_rel_area` of the diamond's area
  bool is_flippable(int e, double min_rel_area) const;

  /// flips e unconditionally (the caller checked feasibility). Afterwards the canonical
  /// halfedge 2e runs from the old opposite vertex of face(2e) to that of face(2e+1).
  void flip(int e);
  /// the same with the opposite corners k and l of the diamond as laid out by diamond_layout()
  void flip(int e, const Vec2& pk, const Vec2& pl);

  /// flips e if feasible (and allowed by `allowed`); returns whether it flipped
  template <class Predicate>
  bool flip_if_possible(int e, double min_rel_area, const Predicate& allowed);

  /// flips to an intrinsic Delaunay triangulation (edges rejected by `allowed` stay);
  /// returns the number of flips
  template <class Predicate>
  int flip_to_delaunay(const Predicate& allowed);

  /// swaps the roles of the two halfedges of edge e, so that the canonical halfedge 2e runs the
  /// other way. Pure relabeling: geometry, faces, layouts and face points are unchanged.
  void switch_halfedge_sides(int e);

  // ================================================================ insertion
  /// inserts a vertex at point (f, b) of intrinsic face f; `target` is the requested location
  /// on the input mesh if known (used to store the location exactly). Returns the new vertex,
  /// or null_index (nothing changed) if a new triangle's lengths would violate the strict
  /// triangle inequality (the point is, in double precision, on an edge or at a corner of f).
  int insert_in_face(int f, const std::array<double, 3>& b, const Surface_point* target = nullptr);

  /// inserts a vertex on intrinsic edge e at parameter s along its canonical halfedge. Returns
  /// the new vertex, or null_index (nothing changed) if a new triangle's lengths would violate
  /// the strict triangle inequality (s rounds to an end of e, or the point is, in double
  /// precision, on another edge of the two faces).
  int insert_on_edge(int e, double s, const Surface_point* target = nullptr);

  /// inserts a vertex at a point of the input mesh; returns the new vertex, the existing
  /// intrinsic vertex if the point is one, or null_index (nothing changed) if no insertion
  /// keeps the strict triangle inequality (the point is, in double precision, at a vertex)
  int insert_input_point(const Surface_point& p_in);

  // ================================================================ removal
  /// removes inserted vertex v: flips its edges until it has degree 3 (or 4, when no flip is
  /// possible, e.g. for a vertex between two collinear neighbours), then merges its faces
  Error_code remove_vertex(int v);

  /// removes a degree-4 inserted vertex, replacing its four faces by two along a diagonal of
  /// its flat one-ring (chosen by exact orientation tests)
  Error_code remove_degree_four_vertex(int v);

  // ================================================================ collapse
  /// collapses h, keeping source(h) and deleting target(h) (an inserted vertex)
  Error_code collapse(int h, bool check_only);

  /// puts halfedge `by` where `old` is in old's face (same source and target vertices)
  void replace_in_face(int old, int by);

  // ================================================================ vertex split
  /// splits source(hA) = source(hB) along hA and hB: a new vertex at the tip of the tangent
  /// vector `d` (angle `d_angle` unscaled at the vertex, length `d_len`) takes the spokes
  /// strictly between hA and hB. Returns the new halfedge v -> n, or null on failure.
  int split_vertex(int hA, int hB, double d_angle, double d_len, Error_code* error = nullptr);

  // ================================================================ relocation
  Error_code relocate(int v, const Surface_point& p_int, bool check_only) {
    return relocate(v, p_int, check_only, nullptr);
  }
  /// moves inserted vertex v to the intrinsic point p (in a face incident to v, or on an edge
  /// incident to v); with `input_target`, the same point on the input mesh, the vertex is
  /// located there exactly (instead of where tracing from a neighbour ends)
  Error_code
  relocate(int v, const Surface_point& p_int, bool check_only, const Surface_point* input_target);

  /// undoes a relocation of inserted vertex v: `for_each_spoke(set)` calls
  /// set(spoke halfedge, length, signpost of the spoke, signpost of its twin) for every spoke
  template <class ForEachSpoke>
  void restore_star(int v, const Surface_point& location, const ForEachSpoke& for_each_spoke);

  // ================================================================ resolving a vertex
  /// sets the signposts around v and its location by tracing from a neighbour (`from`, or the
  /// best neighbour if null). If `target` is given and the trace ends in a face that contains
  /// it or touches it, the location is set to `target` exactly.
  void resolve_vertex(int v, const Surface_point* target, int from = null_index);

  // ================================================================ signpost correction
  /// re-aims the canonical signposts of edges whose trace misses its target by more than
  /// `threshold` (3D distance) and sets partially original edges exactly. Returns the number
  /// of edges corrected.
  int correct_signposts(double threshold);

  /// sets the length and end signposts of an edge running along an input edge exactly
  bool correct_original_edge(int e, const Input_edge_segment& seg);

  /// the face around input point `p` that also contains input edge `E` (or p itself, if p is
  /// a face point); null if none
  int face_towards(const Surface_point& p, int E) const;

  /// unfolds the strip of input faces crossed by `path` (the trace of h) and re-aims h's
  /// signpost and length at `dst` when the straight segment crosses every edge of the strip
  /// strictly inside (exact orientation predicates). Only h's signpost and length change.
  bool reaim_halfedge(int h, const std::vector<Surface_point>& path, const Surface_point& dst);

  // ================================================================ validity
  /// checks the combinatorial and geometric invariants; writes the first problem to `os`
  bool is_valid(std::ostream* os = nullptr, double angle_tolerance = 1e-6) const;

private:
  int new_vertex();
  void delete_vertex(int v) {
    unlink(v);
    m_tri.delete_vertex(v);
  }
  void unlink(int v);

public:
  /// sets the location of inserted vertex v (keeps the input-edge lists current)
  void set_location(int v, const Surface_point& p);

  /// the corner of face p.element nearest to p, the angle (in the face's corner) and the
  /// length of the vector from that corner to p
  static void shortest_corner_vector(
      const Triangulation& T, const Surface_point& p, int& corner, double& angle, double& len);

  // ================================================================ state I/O
  /// writes the intrinsic triangulation (connectivity, lengths, signposts, locations) as
  /// binary blocks; the input mesh is not written (it is the object's own)
  void write_state(std::ostream& os) const;
  /// reads what `write_state()` wrote for the same input mesh; false if the blocks are
  /// truncated or inconsistent with each other or with the input (the object is then left
  /// unchanged)
  bool read_state(std::istream& is);

  /// whether `is` has at least `bytes` bytes left (true if it cannot tell): a size read from
  /// a damaged file must not make the reader allocate more than the file could hold
  static bool stream_holds(std::istream& is, std::uint64_t bytes);

  /// one array as its size (64 bits) and its elements (native binary)
  template <class T>
  static void write_block(std::ostream& os, const std::vector<T>& v);
  template <class T>
  static bool read_block(std::istream& is, std::vector<T>& v);

private:
  std::shared_ptr<const Input_geometry> m_input;
  Layout m_layout;
  Triangulation m_tri;
  std::vector<Surface_point> m_location;
  std::vector<int> m_on_edge_head; // per input edge
  std::vector<int> m_on_edge_next; // per intrinsic vertex
  int m_num_original_vertices = 0;
  Signpost_tolerances m_tol;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

// the member functions of Signpost_core, one header per concern: the core operations
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_cit_operations.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_correction.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_flips.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_geometry.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_insertion.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_originality.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_state_io.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_tracing.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_validation.h>

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORE_H
