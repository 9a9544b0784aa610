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

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_types.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/input_mesh.h>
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

template <class LayoutKernel>
class Signpost_core
{
public:
  typedef typename LayoutKernel::Point_2 Point_2;

  Signpost_core() = default;

  /// starts as a copy of the input mesh
  void reset(std::shared_ptr<const Input_geometry> input) {
    m_input = std::move(input);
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
  double input_halfedge_angle(int h) const {
    const Triangulation& I = input();
    const int f = I.face(h);
    return Geodesic_tracer::halfedge_angle_in_face(I.face_layout(f), I.index_in_face(h));
  }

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
  int shared_input_edge(int f, int g) const {
    for(int h : input().face_halfedges(f))
      if(input().face(h ^ 1) == g)
        return h >> 1;
    return null_index;
  }

  /// re-expresses direction `a` given in the frame of point `from` in the frame of point `to`,
  /// where both points are edge or face points of the input mesh in the same face or in two
  /// faces sharing an edge. Returns false if the frames are not related that way.
  bool convert_direction(const Surface_point& from, const Surface_point& to, double& a) const {
    if(from.kind == Surface_point::VERTEX || to.kind == Surface_point::VERTEX)
      return false;
    const Triangulation& I = input();
    // go to a face frame first
    int f_from;
    double a_face;
    std::array<int, 2> cand_from;
    int ncand = 0;
    if(from.is_face()) {
      cand_from[ncand++] = from.element;
    } else {
      cand_from[ncand++] = I.face(2 * from.element);
      cand_from[ncand++] = I.face(2 * from.element + 1);
    }
    std::array<int, 2> cand_to;
    int mcand = 0;
    if(to.is_face()) {
      cand_to[mcand++] = to.element;
    } else {
      cand_to[mcand++] = I.face(2 * to.element);
      cand_to[mcand++] = I.face(2 * to.element + 1);
    }
    // prefer a common face, then two faces across an edge
    for(int pass = 0; pass < 2; ++pass)
      for(int i = 0; i < ncand; ++i)
        for(int j = 0; j < mcand; ++j) {
          const int f = cand_from[i], g = cand_to[j];
          int across = null_index;
          if(pass == 0 ? f != g : (f == g || (across = shared_input_edge(f, g)) == null_index))
            continue;
          f_from = f;
          a_face = from.is_face() ? a : edge_to_face_angle(from.element, f_from, a);
          if(pass == 1)
            a_face = edge_to_face_angle(across, g, face_to_edge_angle(f, across, a_face));
          a = to.is_face() ? standardize_angle(a_face, two_pi)
                           : face_to_edge_angle(g, to.element, a_face);
          return true;
        }
    return false;
  }

  // ================================================================ tracing
  /// traces on the input mesh; `angle` is unscaled in the start's frame
  Trace_result trace_on_input(const Surface_point& start,
                              double angle,
                              double length,
                              std::vector<Surface_point>* path = nullptr,
                              int max_crossings = 0) const {
    return Geodesic_tracer(input()).trace(start, angle, length, path, max_crossings);
  }
  /// traces on the intrinsic mesh
  Trace_result trace_on_intrinsic(const Surface_point& start,
                                  double angle,
                                  double length,
                                  std::vector<Surface_point>* path = nullptr) const {
    return Geodesic_tracer(m_tri).trace(start, angle, length, path, 0);
  }

  /// traces intrinsic halfedge `h` over the input mesh (untrimmed). Returns the trace result
  Trace_result trace_halfedge_raw(int h, std::vector<Surface_point>* path) const {
    return trace_on_input(m_location[m_tri.source(h)], m_tri.signpost[h], m_tri.length(h), path,
                          10 * m_tri.number_of_faces() + 10);
  }

  /// traces halfedge `h` over the input mesh: [loc(source), crossings..., loc(target)].
  /// A partially original edge gives its two end locations. With `trim`, the end of a trace
  /// toward a vertex or edge-point target is replaced by the exact target (see the manual).
  /// Returns the 3D distance between the untrimmed trace end and loc(target).
  double trace_halfedge(int h, std::vector<Surface_point>& path, bool trim = true) const {
    const Surface_point& src = m_location[m_tri.source(h)];
    const Surface_point& dst = m_location[m_tri.target(h)];
    if(partially_original_segment(h >> 1)) {
      path.assign({src, dst});
      return 0;
    }
    const Trace_result r = trace_halfedge_raw(h, &path);
    const double err = distance(r.end, dst);
    if(!trim || dst.is_face())
      return err;
    std::size_t n = path.size();
    auto droppable = [&](const Surface_point& p) {
      if(p.is_face() || p.is_vertex())
        return true;
      if(dst.is_vertex()) {
        const Triangulation& I = input();
        return I.source(2 * p.element) == dst.element || I.target(2 * p.element) == dst.element;
      }
      return p.element == dst.element; // crossing of the target's own edge
    };
    while(n > 1 && droppable(path[n - 1]))
      --n;
    if(n >= 1 && adjacent(path[n - 1], dst)) {
      path.resize(n);
      path.push_back(dst);
    }
    return err;
  }

  /// traces every intrinsic edge (canonical halfedge) over the input mesh
  void trace_all_edges(Edge_traces& out, bool trim = true) const {
    const int ne = m_tri.edges_capacity();
    out.offsets.assign(ne + 1, 0);
    out.points.clear();
    out.errors.assign(ne, 0);
    std::vector<Surface_point> path;
    for(int e = 0; e < ne; ++e) {
      out.offsets[e] = int(out.points.size());
      if(!m_tri.edge_alive(e))
        continue;
      out.errors[e] = trace_halfedge(2 * e, path, trim);
      out.points.insert(out.points.end(), path.begin(), path.end());
    }
    out.offsets[ne] = int(out.points.size());
  }

  /// 3D distance between two points of the input mesh
  double distance(const Surface_point& a, const Surface_point& b) const {
    const std::array<double, 3> p = m_input->position(a), q = m_input->position(b);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                     (p[2] - q[2]) * (p[2] - q[2]));
  }

  /// signpost error of edge e: distance between the end of its traced canonical halfedge and
  /// the location of its target
  double signpost_error(int e) const {
    if(partially_original_segment(e))
      return 0;
    const Trace_result r = trace_halfedge_raw(2 * e, nullptr);
    return distance(r.end, m_location[m_tri.target(2 * e)]);
  }

  // ================================================================ surface point utilities
  /// reduces points lying exactly on lower-dimensional elements of triangulation T
  static Surface_point reduce(const Triangulation& T, const Surface_point& p) {
    if(p.is_edge()) {
      if(p.t() == 0)
        return Surface_point::vertex(T.source(2 * p.element));
      if(p.t() == 1)
        return Surface_point::vertex(T.target(2 * p.element));
      return p;
    }
    if(p.is_face()) {
      const std::array<int, 3> h = T.face_halfedges(p.element);
      for(int i = 0; i < 3; ++i)
        if(p.coordinates[i] == 1)
          return Surface_point::vertex(T.source(h[i]));
      for(int i : {2, 0, 1}) {
        if(p.coordinates[i] != 0)
          continue;
        // the edge opposite corner i is halfedge (i+1): from corner i+1 to corner i+2
        const int he = h[(i + 1) % 3];
        const double w_src = p.coordinates[(i + 1) % 3], w_dst = p.coordinates[(i + 2) % 3];
        const double t = w_dst / (w_src + w_dst);
        return Surface_point::edge(he >> 1, (he & 1) ? 1.0 - t : t);
      }
    }
    return p;
  }

  /// expresses point p (vertex, edge or face point of T) as barycentric coordinates of face f
  static bool
  in_face(const Triangulation& T, const Surface_point& p, int f, std::array<double, 3>& b) {
    return point_in_face(T, p, f, b);
  }

  /// whether two points of the input mesh lie in a common closed face (a vertex is not
  /// adjacent to itself)
  bool adjacent(const Surface_point& p, const Surface_point& q) const {
    if(p.is_vertex() && q.is_vertex() && p.element == q.element)
      return false;
    const Triangulation& I = input();
    std::array<double, 3> b;
    auto test = [&](int f) { return in_face(I, q, f, b); };
    switch(p.kind) {
    case Surface_point::FACE:
      return test(p.element);
    case Surface_point::EDGE:
      return test(I.face(2 * p.element)) || test(I.face(2 * p.element + 1));
    case Surface_point::VERTEX: {
      const int h0 = I.vertex_halfedge[p.element];
      int h = h0;
      do {
        if(test(I.face(h)))
          return true;
        h = I.ccw(h);
      } while(h != h0);
      return false;
    }
    }
    return false;
  }

  // ================================================================ originality
  /// the input edge joining input vertices a and b whose length is closest to `len`, or null
  int input_edge_between(int a, int b, double len) const {
    const Triangulation& I = input();
    const int h0 = I.vertex_halfedge[a];
    int best = null_index;
    double best_gap = 0;
    int h = h0;
    do {
      if(I.target(h) == b) {
        const double gap = std::abs(I.length(h) - len);
        if(best == null_index || gap < best_gap) {
          best = h >> 1;
          best_gap = gap;
        }
      }
      h = I.ccw(h);
    } while(h != h0);
    return best;
  }

  /// parameter of a point on input edge E: 0/1 for its end vertices, t for an edge point of E
  std::optional<double> parameter_on_input_edge(const Surface_point& p, int E) const {
    const Triangulation& I = input();
    if(p.is_edge())
      return p.element == E ? std::optional<double>(p.t()) : std::nullopt;
    if(p.is_vertex()) {
      if(I.source(2 * E) == p.element)
        return 0.0;
      if(I.target(2 * E) == p.element)
        return 1.0;
    }
    return std::nullopt;
  }

  /// if intrinsic edge e runs along (part of) an input edge, the segment it covers
  std::optional<Input_edge_segment> partially_original_segment(int e) const {
    const Surface_point& p = m_location[m_tri.source(2 * e)];
    const Surface_point& q = m_location[m_tri.target(2 * e)];
    if(p.is_face() || q.is_face())
      return std::nullopt;
    const double len = m_tri.edge_length[e];
    int E = null_index;
    if(p.is_edge())
      E = p.element;
    else if(q.is_edge())
      E = q.element;
    else
      E = input_edge_between(p.element, q.element, len);
    if(E == null_index)
      return std::nullopt;
    const std::optional<double> t0 = parameter_on_input_edge(p, E);
    const std::optional<double> t1 = parameter_on_input_edge(q, E);
    if(!t0 || !t1 || *t0 == *t1)
      return std::nullopt;
    const double expected = std::abs(*t1 - *t0) * input().edge_length[E];
    const double tol = m_tol.edge_originality;
    if(!(len < (1 + tol) * expected && len > (1 - tol) * expected))
      return std::nullopt;
    return Input_edge_segment{E, *t0, *t1};
  }

  /// whether intrinsic edge e is an input edge (both ends at its input vertices)
  std::optional<int> original_input_edge(int e) const {
    const std::optional<Input_edge_segment> s = partially_original_segment(e);
    if(!s || std::min(s->t_source, s->t_target) != 0 || std::max(s->t_source, s->t_target) != 1)
      return std::nullopt;
    return s->input_edge;
  }

  /// the intrinsic edge point equal to the input edge point (E, t), if that part of E is an
  /// intrinsic edge (or the intrinsic vertex there)
  std::optional<Surface_point> preserved_input_edge_point(int E, double t) const {
    const Triangulation& I = input();
    // nearest intrinsic vertices on E below and above t
    int lo = I.source(2 * E), hi = I.target(2 * E);
    double t_lo = 0, t_hi = 1;
    if(t == 0)
      return Surface_point::vertex(lo);
    if(t == 1)
      return Surface_point::vertex(hi);
    for(int v = m_on_edge_head[E]; v != null_index; v = m_on_edge_next[v]) {
      const double tv = m_location[v].t();
      if(tv == t)
        return Surface_point::vertex(v);
      if(tv < t && tv > t_lo) {
        t_lo = tv;
        lo = v;
      } else if(tv > t && tv < t_hi) {
        t_hi = tv;
        hi = v;
      }
    }
    const int h0 = m_tri.vertex_halfedge[lo];
    int h = h0;
    do {
      if(m_tri.target(h) == hi) {
        const std::optional<Input_edge_segment> s = partially_original_segment(h >> 1);
        if(s && s->input_edge == E) {
          const double s_param = (t - s->t_source) / (s->t_target - s->t_source);
          return Surface_point::edge(h >> 1, std::clamp(s_param, 0.0, 1.0));
        }
      }
      h = m_tri.ccw(h);
    } while(h != h0);
    return std::nullopt;
  }

  /// whether the whole input edge E is an intrinsic edge
  bool is_input_edge_preserved(int E) const {
    const Triangulation& I = input();
    const int a = I.source(2 * E), b = I.target(2 * E);
    const int h0 = m_tri.vertex_halfedge[a];
    int h = h0;
    do {
      if(m_tri.target(h) == b && original_input_edge(h >> 1) == std::optional<int>(E))
        return true;
      h = m_tri.ccw(h);
    } while(h != h0);
    return false;
  }

  // ================================================================ equivalent points
  /// maps a point of the input mesh to the same point expressed on the intrinsic mesh
  Surface_point equivalent_point_on_intrinsic(const Surface_point& p_in) const {
    const Triangulation& I = input();
    Surface_point p = reduce(I, p_in);
    if(p.is_vertex())
      return p; // original vertex i is intrinsic vertex i
    if(p.is_edge()) {
      if(std::optional<Surface_point> q = preserved_input_edge_point(p.element, p.t()))
        return *q;
      std::array<double, 3> b;
      in_face(I, p, I.face(2 * p.element), b);
      p = Surface_point::face(I.face(2 * p.element), b[0], b[1], b[2]);
    }
    // trace from the nearest corner of the input face over the intrinsic mesh
    int corner;
    double angle, len;
    shortest_corner_vector(I, p, corner, angle, len);
    const int h = I.face_halfedges(p.element)[corner];
    const int v = I.source(h);
    const Trace_result r =
        trace_on_intrinsic(Surface_point::vertex(v),
                           I.signpost[h] + angle * I.signpost_span(h) / I.corner_angle(h), len);
    return r.end;
  }

  /// maps a point of the intrinsic mesh to the same point on the input mesh
  Surface_point equivalent_point_on_input(const Surface_point& p_int) const {
    Surface_point p = reduce(m_tri, p_int);
    if(p.is_vertex())
      return m_location[p.element];
    if(p.is_edge()) {
      if(std::optional<Input_edge_segment> s = partially_original_segment(p.element)) {
        const double t = (1 - p.t()) * s->t_source + p.t() * s->t_target;
        return reduce(input(), Surface_point::edge(s->input_edge, t));
      }
      std::array<double, 3> b;
      const int f = m_tri.face(2 * p.element);
      in_face(m_tri, p, f, b);
      p = Surface_point::face(f, b[0], b[1], b[2]);
    }
    int corner;
    double angle, len;
    shortest_corner_vector(m_tri, p, corner, angle, len);
    const int h = m_tri.face_halfedges(p.element)[corner];
    const int v = m_tri.source(h);
    const double a = m_tri.signpost[h] + angle * m_tri.signpost_span(h) / m_tri.corner_angle(h);
    return trace_on_input(m_location[v], a, len).end;
  }

  // ================================================================ geometry queries
  double total_area() const {
    double a = 0;
    for(int f = 0; f < m_tri.faces_capacity(); ++f)
      if(m_tri.face_alive(f))
        a += m_tri.face_area(f);
    return a;
  }
  double minimum_angle() const {
    double m = pi;
    for(int h = 0; h < m_tri.halfedges_capacity(); ++h)
      if(m_tri.next_halfedge[h] != null_index)
        m = std::min(m, m_tri.corner_angle(h));
    return m;
  }
  bool is_delaunay(int e) const { return !(m_tri.edge_cotan_weight(e) < -m_tol.delaunay); }

  // ================================================================ flips
  /// lays out the diamond of edge e: i = source(2e), j = target(2e), k opposite in face(2e),
  /// l opposite in face(2e+1)
  void diamond_layout(int e, Vec2& i, Vec2& j, Vec2& k, Vec2& l) const {
    const int h = 2 * e, t = 2 * e + 1;
    const double len = m_tri.edge_length[e];
    i = Vec2(0, 0);
    j = Vec2(len, 0);
    k = third_corner(len, m_tri.length(m_tri.next(h)), m_tri.length(m_tri.prev(h)));
    const Vec2 lm = third_corner(len, m_tri.length(m_tri.prev(t)), m_tri.length(m_tri.next(t)));
    l = Vec2(lm.x, -lm.y);
  }

  static Point_2 P(const Vec2& v) { return Point_2(v.x, v.y); }
  /// the strict triangle inequality of three lengths: the invariant of every face. An operation
  /// checks it on the lengths it would store, since a triangle whose layout is a strict left turn
  /// may still round to lengths that violate it when it is nearly flat
  static bool strict_triangle(double a, double b, double c) {
    return a < b + c && b < a + c && c < a + b;
  }
  static bool left_turn(const Vec2& a, const Vec2& b, const Vec2& c) {
    return typename LayoutKernel::Orientation_2()(P(a), P(b), P(c)) == CGAL::LEFT_TURN;
  }

  /// combinatorial flippability (two distinct faces, both ends keep degree >= 1)
  bool is_combinatorially_flippable(int e) const {
    const int h = 2 * e;
    if(m_tri.face(h) == m_tri.face(h ^ 1))
      return false;
    return m_tri.degree_at_least(m_tri.source(h), 2) && m_tri.degree_at_least(m_tri.target(h), 2);
  }

  /// geometric flippability: the diamond is strictly convex (exact orientation predicates on
  /// its layout), each new triangle holds at least `min_rel_area` of the diamond's area
  bool is_flippable(int e, double min_rel_area) const {
    if(!is_combinatorially_flippable(e))
      return false;
    Vec2 i, j, k, l;
    diamond_layout(e, i, j, k, l);
    if(!left_turn(k, l, j) || !left_turn(l, k, i))
      return false;
    const double a1 = cross(l - k, j - k), a2 = cross(k - l, i - l);
    const double s = a1 + a2;
    if(a1 < min_rel_area * s || a2 < min_rel_area * s)
      return false;
    return std::isfinite((k - l).norm());
  }

  /// flips e unconditionally (the caller checked feasibility). Afterwards the canonical
  /// halfedge 2e runs from the old opposite vertex of face(2e) to that of face(2e+1).
  void flip(int e) {
    Vec2 pi_, pj, pk, pl;
    diamond_layout(e, pi_, pj, pk, pl);
    flip(e, pk, pl);
  }
  /// the same with the opposite corners k and l of the diamond as laid out by diamond_layout()
  void flip(int e, const Vec2& pk, const Vec2& pl) {
    const int h = 2 * e, t = 2 * e + 1;
    const int h1 = m_tri.next(h), h2 = m_tri.next(h1);
    const int t1 = m_tri.next(t), t2 = m_tri.next(t1);
    const int i = m_tri.source(h), j = m_tri.target(h);
    const int k = m_tri.target(h1), l = m_tri.target(t1);
    const int f1 = m_tri.face(h), f2 = m_tri.face(t);
    m_tri.make_face(f1, h, t2, h1);
    m_tri.make_face(f2, t, h2, t1);
    m_tri.target_vertex[h] = l;
    m_tri.target_vertex[t] = k;
    if(m_tri.vertex_halfedge[i] == h)
      m_tri.vertex_halfedge[i] = t1;
    if(m_tri.vertex_halfedge[j] == t)
      m_tri.vertex_halfedge[j] = h1;
    m_tri.edge_length[e] = (pk - pl).norm();
    m_tri.update_signpost_from_cw(h);
    m_tri.update_signpost_from_cw(t);
  }

  /// flips e if feasible (and allowed by `allowed`); returns whether it flipped
  template <class Predicate>
  bool flip_if_possible(int e, double min_rel_area, const Predicate& allowed) {
    if(!is_flippable(e, min_rel_area) || !allowed(e))
      return false;
    flip(e);
    return true;
  }

  /// flips to an intrinsic Delaunay triangulation (edges rejected by `allowed` stay);
  /// returns the number of flips
  template <class Predicate>
  int flip_to_delaunay(const Predicate& allowed) {
    const int ne = m_tri.edges_capacity();
    std::vector<char> queued(ne, 0);
    std::deque<int> queue;
    for(int e = 0; e < ne; ++e)
      if(m_tri.edge_alive(e)) {
        queue.push_back(e);
        queued[e] = 1;
      }
    int flips = 0;
    while(!queue.empty()) {
      const int e = queue.front();
      queue.pop_front();
      queued[e] = 0;
      if(is_delaunay(e) || !is_combinatorially_flippable(e) || !allowed(e))
        continue;
      Vec2 i, j, k, l;
      diamond_layout(e, i, j, k, l);
      if(!left_turn(k, l, j) || !left_turn(l, k, i))
        continue; // round-off on a nearly degenerate diamond: leave it
      flip(e, k, l);
      ++flips;
      for(int g :
          {m_tri.next(2 * e), m_tri.prev(2 * e), m_tri.next(2 * e + 1), m_tri.prev(2 * e + 1)}) {
        const int ge = g >> 1;
        if(!queued[ge]) {
          queued[ge] = 1;
          queue.push_back(ge);
        }
      }
    }
    return flips;
  }

  /// swaps the roles of the two halfedges of edge e, so that the canonical halfedge 2e runs the
  /// other way. Pure relabeling: geometry, faces, layouts and face points are unchanged.
  void switch_halfedge_sides(int e) {
    const int a = 2 * e, b = 2 * e + 1;
    const int pa = m_tri.prev(a), pb = m_tri.prev(b);
    // next pointers into a and b (a self-loop face may have pa == b or pb == a)
    auto swap_index = [&](int& x) {
      if(x == a)
        x = b;
      else if(x == b)
        x = a;
    };
    std::swap(m_tri.next_halfedge[a], m_tri.next_halfedge[b]);
    swap_index(m_tri.next_halfedge[a]);
    swap_index(m_tri.next_halfedge[b]);
    if(pa != a && pa != b)
      m_tri.next_halfedge[pa] = b;
    if(pb != a && pb != b)
      m_tri.next_halfedge[pb] = a;
    std::swap(m_tri.target_vertex[a], m_tri.target_vertex[b]);
    std::swap(m_tri.incident_face[a], m_tri.incident_face[b]);
    std::swap(m_tri.signpost[a], m_tri.signpost[b]);
    // (a self-loop has one vertex, an edge inside a single face one face: swap once)
    swap_index(m_tri.vertex_halfedge[m_tri.source(a)]);
    if(m_tri.source(b) != m_tri.source(a))
      swap_index(m_tri.vertex_halfedge[m_tri.source(b)]);
    swap_index(m_tri.face_halfedge[m_tri.face(a)]);
    if(m_tri.face(b) != m_tri.face(a))
      swap_index(m_tri.face_halfedge[m_tri.face(b)]);
  }

  // ================================================================ insertion
  /// inserts a vertex at point (f, b) of intrinsic face f; `target` is the requested location
  /// on the input mesh if known (used to store the location exactly). Returns the new vertex,
  /// or null_index (nothing changed) if a new triangle's lengths would violate the strict
  /// triangle inequality (the point is, in double precision, on an edge or at a corner of f).
  int insert_in_face(int f, const std::array<double, 3>& b, const Surface_point* target = nullptr) {
    const std::array<Vec2, 3> c = m_tri.face_layout(f);
    const Vec2 q = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
    const std::array<int, 3> h = m_tri.face_halfedges(f);
    const std::array<int, 3> corner = m_tri.face_vertices(f);
    std::array<double, 3> spoke;
    for(int k = 0; k < 3; ++k)
      spoke[k] = (q - c[k]).norm();
    for(int k = 0; k < 3; ++k) // the triangle on h[k]: corners k, k + 1 and the new vertex
      if(!strict_triangle(m_tri.length(h[k]), spoke[(k + 1) % 3], spoke[k]))
        return null_index;
    const int v = new_vertex();
    std::array<int, 3> out, in; // out[k] = v -> corner k
    for(int k = 0; k < 3; ++k) {
      const int e = m_tri.new_edge();
      out[k] = 2 * e;
      in[k] = 2 * e + 1;
      m_tri.target_vertex[out[k]] = corner[k];
      m_tri.target_vertex[in[k]] = v;
      m_tri.edge_length[e] = spoke[k];
    }
    const int f1 = m_tri.new_face(), f2 = m_tri.new_face();
    m_tri.make_face(f, h[0], in[1], out[0]);
    m_tri.make_face(f1, h[1], in[2], out[1]);
    m_tri.make_face(f2, h[2], in[0], out[2]);
    m_tri.vertex_halfedge[v] = out[0];
    m_tri.vertex_angle_sum[v] = two_pi;
    for(int k = 0; k < 3; ++k)
      m_tri.update_signpost_from_cw(in[k]);
    resolve_vertex(v, target);
    return v;
  }

  /// inserts a vertex on intrinsic edge e at parameter s along its canonical halfedge. Returns
  /// the new vertex, or null_index (nothing changed) if a new triangle's lengths would violate
  /// the strict triangle inequality (s rounds to an end of e, or the point is, in double
  /// precision, on another edge of the two faces).
  int insert_on_edge(int e, double s, const Surface_point* target = nullptr) {
    const int h = 2 * e, t = 2 * e + 1;
    const int h1 = m_tri.next(h), h2 = m_tri.next(h1); // j->k, k->i
    const int t1 = m_tri.next(t), t2 = m_tri.next(t1); // i->l, l->j
    const int i = m_tri.source(h), j = m_tri.target(h);
    const int k = m_tri.target(h1), l = m_tri.target(t1);
    const int fa = m_tri.face(h), fc = m_tri.face(t);
    const std::optional<Input_edge_segment> seg = partially_original_segment(e);
    Vec2 pi_, pj, pk, pl;
    diamond_layout(e, pi_, pj, pk, pl);
    const Vec2 q = (1 - s) * pi_ + s * pj;
    const double len = m_tri.edge_length[e];
    const double phi_ji = m_tri.signpost[t];
    {
      const double to_i = s * len, to_j = (1 - s) * len, to_k = (q - pk).norm(),
                   to_l = (q - pl).norm();
      if(!strict_triangle(to_i, to_k, m_tri.length(h2)) ||
         !strict_triangle(to_j, m_tri.length(h1), to_k) ||
         !strict_triangle(to_j, to_l, m_tri.length(t2)) ||
         !strict_triangle(to_i, m_tri.length(t1), to_l))
        return null_index;
    }

    const int m = new_vertex();
    const int e2 = m_tri.new_edge(); // m -> j (canonical)
    const int e3 = m_tri.new_edge(); // m -> k
    const int e4 = m_tri.new_edge(); // m -> l
    const int fb = m_tri.new_face(), fd = m_tri.new_face();
    // edge e becomes i -> m: h = i->m, t = m->i
    m_tri.target_vertex[h] = m;
    m_tri.target_vertex[t] = i;
    m_tri.target_vertex[2 * e2] = j;
    m_tri.target_vertex[2 * e2 + 1] = m;
    m_tri.target_vertex[2 * e3] = k;
    m_tri.target_vertex[2 * e3 + 1] = m;
    m_tri.target_vertex[2 * e4] = l;
    m_tri.target_vertex[2 * e4 + 1] = m;
    m_tri.edge_length[e] = s * len;
    m_tri.edge_length[e2] = (1 - s) * len;
    m_tri.edge_length[e3] = (q - pk).norm();
    m_tri.edge_length[e4] = (q - pl).norm();
    // faces: (i, m, k), (m, j, k), (j, m, l), (m, i, l)
    m_tri.make_face(fa, h, 2 * e3, h2);
    m_tri.make_face(fb, 2 * e2, h1, 2 * e3 + 1);
    m_tri.make_face(fc, 2 * e2 + 1, 2 * e4, t2);
    m_tri.make_face(fd, t, t1, 2 * e4 + 1);
    if(m_tri.vertex_halfedge[j] == t)
      m_tri.vertex_halfedge[j] = 2 * e2 + 1;
    m_tri.vertex_halfedge[m] = 2 * e2;
    m_tri.vertex_angle_sum[m] = two_pi;
    m_tri.signpost[2 * e2 + 1] = phi_ji;       // j -> m keeps the direction of j -> i
    m_tri.update_signpost_from_cw(2 * e3 + 1); // k -> m
    m_tri.update_signpost_from_cw(2 * e4 + 1); // l -> m
    if(seg) {
      // along an input edge: exact location, no tracing
      const double tE = (1 - s) * seg->t_source + s * seg->t_target;
      if(target && target->is_edge() && target->element == seg->input_edge)
        set_location(m, *target); // the requested point, exactly
      else
        set_location(m, reduce(input(), Surface_point::edge(seg->input_edge, tE)));
      const bool aligned = seg->t_target > seg->t_source;
      m_tri.signpost[2 * e2] = aligned ? 0.0 : pi; // m -> j
      m_tri.accumulate_signposts_ccw(2 * e2);
      if(m_location[m].is_vertex()) // s hit an input vertex exactly: not expected
        CGAL_assertion(false);
    } else {
      resolve_vertex(m, target);
    }
    return m;
  }

  /// inserts a vertex at a point of the input mesh; returns the new vertex, the existing
  /// intrinsic vertex if the point is one, or null_index (nothing changed) if no insertion
  /// keeps the strict triangle inequality (the point is, in double precision, at a vertex)
  int insert_input_point(const Surface_point& p_in) {
    const Surface_point p = reduce(input(), p_in);
    if(p.is_vertex())
      return p.element;
    const Surface_point q = reduce(m_tri, equivalent_point_on_intrinsic(p));
    if(q.is_vertex())
      return q.element;
    if(q.is_edge())
      return insert_on_edge(q.element, q.t(), &p);
    const int v = insert_in_face(q.element, q.coordinates, &p);
    if(v != null_index)
      return v;
    // the point is, in double precision, on an edge of its intrinsic face (or the face is so
    // thin that a split would be degenerate): on the edge opposite its smallest coordinate
    const std::array<double, 3>& b = q.coordinates;
    const int k = int(std::min_element(b.begin(), b.end()) - b.begin());
    const int hk = m_tri.face_halfedges(q.element)[(k + 1) % 3]; // corner k+1 -> corner k+2
    const double to_target = b[(k + 2) % 3] / (b[(k + 1) % 3] + b[(k + 2) % 3]);
    const double s = hk % 2 == 0 ? to_target : 1 - to_target;
    if(!(s > 0 && s < 1))
      return null_index;
    return insert_on_edge(hk >> 1, s, &p);
  }

  // ================================================================ removal
  /// removes inserted vertex v: flips its edges until it has degree 3 (or 4, when no flip is
  /// possible, e.g. for a vertex between two collinear neighbours), then merges its faces
  Error_code remove_vertex(int v) {
    if(is_original(v))
      return ERROR_NOT_INSERTED_VERTEX;
    int deg = m_tri.degree(v);
    int budget = 10 * deg + 10;
    while(deg > 3 && budget-- > 0) {
      bool flipped = false;
      for(double margin : {m_tol.flip_min_relative_area, 0.0}) {
        const int h0 = m_tri.vertex_halfedge[v];
        int h = h0;
        do {
          if(m_tri.source(h) != m_tri.target(h) && is_flippable(h >> 1, margin)) {
            flip(h >> 1);
            flipped = true;
            break;
          }
          h = m_tri.ccw(h);
        } while(h != h0);
        if(flipped)
          break;
      }
      if(!flipped)
        break;
      deg = m_tri.degree(v);
    }
    if(deg == 4)
      return remove_degree_four_vertex(v);
    if(deg != 3)
      return ERROR_INFEASIBLE_OPERATION;
    const int s0 = m_tri.vertex_halfedge[v];
    const int s1 = m_tri.ccw(s0), s2 = m_tri.ccw(s1);
    const int o0 = m_tri.next(s0), o1 = m_tri.next(s1), o2 = m_tri.next(s2);
    const int f0 = m_tri.face(s0), f1 = m_tri.face(s1), f2 = m_tri.face(s2);
    m_tri.make_face(f0, o0, o1, o2);
    for(int o : {o0, o1, o2})
      m_tri.vertex_halfedge[m_tri.source(o)] = o;
    m_tri.delete_face(f1);
    m_tri.delete_face(f2);
    for(int s : {s0, s1, s2})
      m_tri.delete_edge(s >> 1);
    delete_vertex(v);
    return OK;
  }

  /// removes a degree-4 inserted vertex, replacing its four faces by two along a diagonal of
  /// its flat one-ring (chosen by exact orientation tests)
  Error_code remove_degree_four_vertex(int v) {
    std::array<int, 4> s;
    std::array<Vec2, 4> pos;
    s[0] = m_tri.vertex_halfedge[v];
    double a = 0;
    for(int k = 0; k < 4; ++k) {
      if(k > 0)
        s[k] = m_tri.ccw(s[k - 1]);
      pos[k] = Vec2::polar(m_tri.length(s[k]), a);
      a += m_tri.corner_angle(s[k]);
    }
    for(int r = 0; r < 2; ++r) {
      // diagonal from x_r to x_{r+2}
      const Vec2 &x0 = pos[r], &x1 = pos[r + 1], &x2 = pos[(r + 2) % 4], &x3 = pos[(r + 3) % 4];
      if(!left_turn(x0, x1, x2) || !left_turn(x2, x3, x0))
        continue;
      const int s0 = s[r], s1 = s[r + 1], s2 = s[(r + 2) % 4], s3 = s[(r + 3) % 4];
      const int o0 = m_tri.next(s0), o1 = m_tri.next(s1), o2 = m_tri.next(s2), o3 = m_tri.next(s3);
      const int F0 = m_tri.face(s0), F1 = m_tri.face(s1), F2 = m_tri.face(s2), F3 = m_tri.face(s3);
      const int xv0 = m_tri.target(s0), xv2 = m_tri.target(s2);
      // the edge of s0 becomes the diagonal: d = x2 -> x0, d ^ 1 = x0 -> x2
      const int d = s0;
      m_tri.target_vertex[d] = xv0;
      m_tri.target_vertex[d ^ 1] = xv2;
      m_tri.make_face(F0, o0, o1, d);
      m_tri.make_face(F2, o2, o3, d ^ 1);
      for(int o : {o0, o1, o2, o3})
        m_tri.vertex_halfedge[m_tri.source(o)] = o;
      m_tri.edge_length[d >> 1] = (x2 - x0).norm();
      m_tri.delete_face(F1);
      m_tri.delete_face(F3);
      for(int k : {s1, s2, s3})
        m_tri.delete_edge(k >> 1);
      delete_vertex(v);
      m_tri.update_signpost_from_cw(d);
      m_tri.update_signpost_from_cw(d ^ 1);
      return OK;
    }
    return ERROR_INFEASIBLE_OPERATION;
  }

  // ================================================================ collapse
  /// collapses h, keeping source(h) and deleting target(h) (an inserted vertex)
  Error_code collapse(int h, bool check_only) {
    const int u = m_tri.source(h), w = m_tri.target(h);
    if(is_original(w))
      return ERROR_NOT_INSERTED_VERTEX;
    const int hp = h ^ 1;
    if(u == w || m_tri.face(h) == m_tri.face(hp) || m_tri.degree(w) < 3)
      return ERROR_INFEASIBLE_OPERATION;
    // w's one ring, counterclockwise from w->u, laid out isometrically around w
    std::vector<int> spokes;
    std::vector<Vec2> pos;
    {
      double a = 0;
      int s = hp;
      do {
        spokes.push_back(s);
        pos.push_back(Vec2::polar(m_tri.length(s), a));
        a += m_tri.corner_angle(s);
        s = m_tri.ccw(s);
      } while(s != hp);
    }
    const int m = int(spokes.size());
    // spokes[1] = w->b, spokes[m-1] = w->a; ring edges (x_k, x_k+1) for k = 1 .. m-2
    for(int k = 1; k + 1 < m; ++k)
      if(!left_turn(pos[0], pos[k], pos[k + 1]))
        return ERROR_INFEASIBLE_OPERATION;
    for(int k = 1; k < m; ++k)
      if(m_tri.target(spokes[k]) == u)
        return ERROR_INFEASIBLE_OPERATION; // would create a self-edge at u
    // the lengths of u's spokes after the collapse, to x_1 .. x_m-1 (to b and a: those of the
    // kept edges u-b and u-a), and the strict triangle inequality of the new faces
    std::vector<double> spoke_length(m, 0.0);
    for(int k = 2; k + 1 < m; ++k)
      spoke_length[k] = (pos[k] - pos[0]).norm();
    spoke_length[1] = m_tri.length(m_tri.next(hp));
    spoke_length[m - 1] = m_tri.length(m_tri.next(m_tri.next(h)));
    for(int k = 1; k + 1 < m; ++k)
      if(!strict_triangle(spoke_length[k], spoke_length[k + 1],
                          m_tri.length(m_tri.next(spokes[k]))))
        return ERROR_INFEASIBLE_OPERATION;
    if(check_only)
      return OK;

    const int h1 = m_tri.next(h), h2 = m_tri.next(h1);  // w->a, a->u
    const int g1 = m_tri.next(hp), g2 = m_tri.next(g1); // u->b, b->w
    const int a = m_tri.target(h1), b = m_tri.target(g1);
    const int f1 = m_tri.face(h), f2 = m_tri.face(hp);
    const double phi_ua = m_tri.signpost[h2 ^ 1], phi_au = m_tri.signpost[h2];
    const double phi_ub = m_tri.signpost[g1], phi_bu = m_tri.signpost[g1 ^ 1];
    const double len_ua = m_tri.length(h2), len_ub = m_tri.length(g1);
    // h1 (w->a) takes the place of u->a, g2 (b->w) the place of b->u
    replace_in_face(h2 ^ 1, h1);
    replace_in_face(g1 ^ 1, g2);
    // every halfedge pointing to w now points to u
    for(int k = 1; k < m; ++k)
      m_tri.target_vertex[spokes[k] ^ 1] = u;
    if(m_tri.vertex_halfedge[u] == h || m_tri.vertex_halfedge[u] == g1 ||
       m_tri.vertex_halfedge[u] == (h2 ^ 1))
      m_tri.vertex_halfedge[u] = h1;
    if(m_tri.vertex_halfedge[a] == h2)
      m_tri.vertex_halfedge[a] = h1 ^ 1;
    if(m_tri.vertex_halfedge[b] == (g1 ^ 1))
      m_tri.vertex_halfedge[b] = g2;
    // kept edges u-a and u-b keep their geometry
    m_tri.edge_length[h1 >> 1] = len_ua;
    m_tri.signpost[h1] = phi_ua;
    m_tri.signpost[h1 ^ 1] = phi_au;
    m_tri.edge_length[g2 >> 1] = len_ub;
    m_tri.signpost[g2 ^ 1] = phi_ub;
    m_tri.signpost[g2] = phi_bu;
    for(int k = 2; k + 1 < m; ++k)
      m_tri.edge_length[spokes[k] >> 1] = spoke_length[k];
    m_tri.delete_face(f1);
    m_tri.delete_face(f2);
    m_tri.delete_edge(h >> 1);
    m_tri.delete_edge(h2 >> 1);
    m_tri.delete_edge(g1 >> 1);
    delete_vertex(w);
    // signposts of the re-attached spokes, counterclockwise from u->b, and at their far ends
    for(int k = 2; k + 1 < m; ++k) {
      m_tri.update_signpost_from_cw(spokes[k]);
      m_tri.update_signpost_from_cw(spokes[k] ^ 1);
    }
    return OK;
  }

  /// puts halfedge `by` where `old` is in old's face (same source and target vertices)
  void replace_in_face(int old, int by) {
    const int f = m_tri.face(old);
    const int p = m_tri.prev(old), n = m_tri.next(old);
    m_tri.next_halfedge[p] = by;
    m_tri.next_halfedge[by] = n;
    m_tri.incident_face[by] = f;
    if(m_tri.face_halfedge[f] == old)
      m_tri.face_halfedge[f] = by;
  }

  // ================================================================ vertex split
  /// splits source(hA) = source(hB) along hA and hB: a new vertex at the tip of the tangent
  /// vector `d` (angle `d_angle` unscaled at the vertex, length `d_len`) takes the spokes
  /// strictly between hA and hB. Returns the new halfedge v -> n, or null on failure.
  int split_vertex(int hA, int hB, double d_angle, double d_len, Error_code* error = nullptr) {
    auto fail = [&](Error_code c) {
      if(error)
        *error = c;
      return null_index;
    };
    const int v = m_tri.source(hA);
    if(m_tri.source(hB) != v || hA == hB || !(d_len > 0))
      return fail(ERROR_INFEASIBLE_OPERATION);
    const double theta = m_tri.angle_sum(v);
    // order: counterclockwise from hA one meets d, then hB
    const double rel_d = standardize_angle(d_angle - m_tri.signpost[hA], theta);
    const double rel_b = standardize_angle(m_tri.signpost[hB] - m_tri.signpost[hA], theta);
    if(rel_b < rel_d)
      std::swap(hA, hB);
    // fan from hA to hB, laid out with hA on +x
    std::vector<int> fan; // outgoing halfedges hA .. hB
    std::vector<Vec2> pos;
    double a = 0;
    for(int s = hA;; s = m_tri.ccw(s)) {
      fan.push_back(s);
      pos.push_back(Vec2::polar(m_tri.length(s), a));
      if(s == hB)
        break;
      a += m_tri.corner_angle(s);
      if(fan.size() > std::size_t(m_tri.halfedges_capacity()))
        return fail(ERROR_INFEASIBLE_OPERATION);
    }
    if(!(a < two_pi))
      return fail(ERROR_INFEASIBLE_OPERATION);
    // the new position, in the fan's layout (the fan is flat around v)
    const double span = standardize_angle(m_tri.signpost[hB] - m_tri.signpost[hA], theta);
    const double rel = standardize_angle(d_angle - m_tri.signpost[hA], theta);
    if(!(rel > 0 && rel < span))
      return fail(ERROR_INFEASIBLE_OPERATION);
    const Vec2 p = Vec2::polar(d_len, rel * a / span);
    for(std::size_t k = 0; k + 1 < fan.size(); ++k)
      if(!left_turn(p, pos[k], pos[k + 1]))
        return fail(ERROR_INFEASIBLE_OPERATION);
    if(!left_turn(Vec2(0, 0), pos.front(), p) || !left_turn(Vec2(0, 0), p, pos.back()))
      return fail(ERROR_INFEASIBLE_OPERATION);
    // the lengths of the new vertex's edges (to the fan's vertices, and to v), and the strict
    // triangle inequality of its faces: the fan's and the two new ones at v
    std::vector<double> to_new(fan.size());
    for(std::size_t k = 0; k < fan.size(); ++k)
      to_new[k] = (pos[k] - p).norm();
    const double v_to_new = p.norm();
    for(std::size_t k = 0; k + 1 < fan.size(); ++k)
      if(!strict_triangle(to_new[k], to_new[k + 1], m_tri.length(m_tri.next(fan[k]))))
        return fail(ERROR_INFEASIBLE_OPERATION);
    if(!strict_triangle(v_to_new, m_tri.length(hA), to_new.front()) ||
       !strict_triangle(v_to_new, m_tri.length(hB), to_new.back()))
      return fail(ERROR_INFEASIBLE_OPERATION);

    const int K = int(fan.size()) - 1; // fan faces 0 .. K-1
    std::vector<int> mid(K), in(K), fan_face(K);
    for(int i = 0; i < K; ++i) {
      mid[i] = m_tri.next(fan[i]);
      in[i] = m_tri.next(mid[i]);
      fan_face[i] = m_tri.face(fan[i]);
    }
    const int ya = m_tri.target(hA), yb = m_tri.target(hB);
    const int n = new_vertex();
    const int E1 = m_tri.new_edge(), E2 = m_tri.new_edge(), E3 = m_tri.new_edge();
    const int pv = 2 * E1, pn = 2 * E1 + 1; // v->n, n->v
    const int q = 2 * E2, qr = 2 * E2 + 1;  // n->ya, ya->n
    const int r = 2 * E3, rr = 2 * E3 + 1;  // n->yb, yb->n
    m_tri.target_vertex[pv] = n;
    m_tri.target_vertex[pn] = v;
    m_tri.target_vertex[q] = ya;
    m_tri.target_vertex[qr] = n;
    m_tri.target_vertex[r] = yb;
    m_tri.target_vertex[rr] = n;
    for(int i = 0; i < K; ++i) {
      const int first = i == 0 ? q : fan[i];
      const int last = i == K - 1 ? rr : in[i];
      m_tri.make_face(fan_face[i], first, mid[i], last);
      if(i < K - 1)
        m_tri.target_vertex[in[i]] = n; // twin of fan[i+1], which now leaves n
    }
    const int G1 = m_tri.new_face(), G2 = m_tri.new_face();
    m_tri.make_face(G1, pn, hA, qr);
    m_tri.make_face(G2, pv, r, hB ^ 1);
    m_tri.vertex_halfedge[v] = pv;
    m_tri.vertex_halfedge[n] = pn;
    m_tri.vertex_angle_sum[n] = two_pi;
    // lengths from the fan layout
    m_tri.edge_length[E1] = v_to_new;
    m_tri.edge_length[E2] = to_new.front();
    m_tri.edge_length[E3] = to_new.back();
    for(int i = 1; i < K; ++i)
      m_tri.edge_length[fan[i] >> 1] = to_new[i];
    // signposts: v -> n from hA, then n is resolved by tracing from v
    m_tri.update_signpost_from_cw(pv);
    resolve_vertex(n, nullptr, v);
    if(error)
      *error = OK;
    return pv;
  }

  // ================================================================ relocation
  Error_code relocate(int v, const Surface_point& p_int, bool check_only) {
    return relocate(v, p_int, check_only, nullptr);
  }
  /// moves inserted vertex v to the intrinsic point p (in a face incident to v, or on an edge
  /// incident to v); with `input_target`, the same point on the input mesh, the vertex is
  /// located there exactly (instead of where tracing from a neighbour ends)
  Error_code
  relocate(int v, const Surface_point& p_int, bool check_only, const Surface_point* input_target) {
    if(is_original(v))
      return ERROR_NOT_INSERTED_VERTEX;
    const Surface_point p = reduce(m_tri, p_int);
    if(p.is_vertex())
      return ERROR_INFEASIBLE_OPERATION;
    // ring layout around v
    std::vector<int> spokes;
    std::vector<Vec2> pos;
    double a = 0;
    const int h0 = m_tri.vertex_halfedge[v];
    int s = h0;
    do {
      spokes.push_back(s);
      pos.push_back(Vec2::polar(m_tri.length(s), a));
      a += m_tri.corner_angle(s);
      s = m_tri.ccw(s);
    } while(s != h0);
    const int m = int(spokes.size());
    Vec2 r;
    bool found = false;
    for(int k = 0; k < m && !found; ++k) {
      const int sk = spokes[k];
      if(p.is_face() && m_tri.face(sk) == p.element) {
        // corners of face(sk): v, x_k, x_k+1 in the ring layout
        const std::array<int, 3> fh = m_tri.face_halfedges(p.element);
        r = Vec2(0, 0);
        for(int c = 0; c < 3; ++c) {
          Vec2 cp =
              fh[c] == sk ? Vec2(0, 0) : (m_tri.next(sk) == fh[c] ? pos[k] : pos[(k + 1) % m]);
          r = r + p.coordinates[c] * cp;
        }
        found = true;
      } else if(p.is_edge() && (sk >> 1) == p.element) {
        const double frac = (sk & 1) ? 1.0 - p.t() : p.t();
        r = frac * pos[k];
        found = true;
      }
    }
    if(!found)
      return ERROR_INFEASIBLE_OPERATION;
    // the spokes' lengths after the move, and the strict triangle inequality of the star
    std::vector<double> spoke_length(m);
    for(int k = 0; k < m; ++k)
      spoke_length[k] = (pos[k] - r).norm();
    for(int k = 0; k < m; ++k)
      if(!left_turn(r, pos[k], pos[(k + 1) % m]) ||
         !strict_triangle(spoke_length[k], spoke_length[(k + 1) % m],
                          m_tri.length(m_tri.next(spokes[k]))))
        return ERROR_INFEASIBLE_OPERATION;
    if(check_only)
      return OK;
    for(int k = 0; k < m; ++k)
      m_tri.edge_length[spokes[k] >> 1] = spoke_length[k];
    resolve_vertex(v, input_target);
    return OK;
  }

  /// undoes a relocation of inserted vertex v: `for_each_spoke(set)` calls
  /// set(spoke halfedge, length, signpost of the spoke, signpost of its twin) for every spoke
  template <class ForEachSpoke>
  void restore_star(int v, const Surface_point& location, const ForEachSpoke& for_each_spoke) {
    for_each_spoke([&](int h, double length, double out, double in) {
      m_tri.edge_length[h >> 1] = length;
      m_tri.signpost[h] = out;
      m_tri.signpost[h ^ 1] = in;
    });
    set_location(v, location);
  }

  // ================================================================ resolving a vertex
  /// sets the signposts around v and its location by tracing from a neighbour (`from`, or the
  /// best neighbour if null). If `target` is given and the trace ends in a face that contains
  /// it or touches it, the location is set to `target` exactly.
  void resolve_vertex(int v, const Surface_point* target, int from = null_index) {
    // directions at the far ends of the spokes
    const int h0 = m_tri.vertex_halfedge[v];
    int s = h0;
    do {
      if(m_tri.target(s) != from)
        m_tri.update_signpost_from_cw(s ^ 1);
      s = m_tri.ccw(s);
    } while(s != h0);
    // choose the neighbour to trace from: located at an input vertex first, then shortest
    int best = null_index;
    s = h0;
    do {
      const int u = m_tri.target(s);
      if(u != v) {
        if(from != null_index) {
          if(u == from && best == null_index)
            best = s;
        } else if(best == null_index) {
          best = s;
        } else {
          const bool u_vertex = m_location[u].is_vertex();
          const bool b_vertex = m_location[m_tri.target(best)].is_vertex();
          if((u_vertex && !b_vertex) ||
             (u_vertex == b_vertex && m_tri.length(s) < m_tri.length(best)))
            best = s;
        }
      }
      s = m_tri.ccw(s);
    } while(s != h0);
    CGAL_assertion(best != null_index);
    const int back = best ^ 1; // u -> v
    const int u = m_tri.target(best);
    Trace_result tr = trace_on_input(m_location[u], m_tri.signpost[back], m_tri.length(back));
    if(tr.end.is_vertex()) // landed exactly on an input vertex: stop just before it
      tr = trace_on_input(m_location[u], m_tri.signpost[back], m_tri.length(back) * (1 - 1e-9));
    Surface_point loc = tr.end;
    double arrival = tr.arrival_angle;
    if(target && !target->is_vertex() && *target != loc) {
      double a = arrival;
      if(convert_direction(loc, *target, a)) {
        loc = *target;
        arrival = a;
      }
    }
    set_location(v, loc);
    m_tri.signpost[best] = standardize_angle(arrival + pi, two_pi);
    m_tri.accumulate_signposts_ccw(best);
  }

  // ================================================================ signpost correction
  /// re-aims the canonical signposts of edges whose trace misses its target by more than
  /// `threshold` (3D distance) and sets partially original edges exactly. Returns the number
  /// of edges corrected.
  int correct_signposts(double threshold) {
    int corrected = 0;
    std::vector<Surface_point> path;
    for(int e = 0; e < m_tri.edges_capacity(); ++e) {
      if(!m_tri.edge_alive(e))
        continue;
      if(std::optional<Input_edge_segment> seg = partially_original_segment(e)) {
        if(correct_original_edge(e, *seg))
          ++corrected;
        continue;
      }
      for(int h : {2 * e, 2 * e + 1}) {
        const Trace_result r = trace_halfedge_raw(h, &path);
        const Surface_point& dst = m_location[m_tri.target(h)];
        if(distance(r.end, dst) <= threshold)
          continue;
        if(reaim_halfedge(h, path, dst))
          ++corrected;
      }
    }
    return corrected;
  }

  /// sets the length and end signposts of an edge running along an input edge exactly
  bool correct_original_edge(int e, const Input_edge_segment& seg) {
    const double len = std::abs(seg.t_target - seg.t_source) * input().edge_length[seg.input_edge];
    bool changed = m_tri.edge_length[e] != len;
    m_tri.edge_length[e] = len;
    for(int h : {2 * e, 2 * e + 1}) {
      const int v = m_tri.source(h);
      const Surface_point& loc = m_location[v];
      const bool forward = (h == 2 * e) == (seg.t_target > seg.t_source);
      double phi;
      if(loc.is_vertex()) {
        const int H =
            2 * seg.input_edge + (input().source(2 * seg.input_edge) == loc.element ? 0 : 1);
        phi = input().signpost[H];
      } else {
        phi = forward ? 0.0 : pi;
      }
      if(m_tri.signpost[h] != phi) {
        m_tri.signpost[h] = phi;
        changed = true;
      }
    }
    return changed;
  }

  /// the face around input point `p` that also contains input edge `E` (or p itself, if p is
  /// a face point); null if none
  int face_towards(const Surface_point& p, int E) const {
    const Triangulation& I = input();
    std::array<double, 3> b;
    for(int f : {I.face(2 * E), I.face(2 * E + 1)})
      if(in_face(I, p, f, b))
        return f;
    return null_index;
  }

  /// unfolds the strip of input faces crossed by `path` (the trace of h) and re-aims h's
  /// signpost and length at `dst` when the straight segment crosses every edge of the strip
  /// strictly inside (exact orientation predicates). Only h's signpost and length change.
  bool reaim_halfedge(int h, const std::vector<Surface_point>& path, const Surface_point& dst) {
    const Triangulation& I = input();
    const Surface_point& src = m_location[m_tri.source(h)];
    if(path.size() < 2)
      return false;
    for(std::size_t k = 1; k + 1 < path.size(); ++k)
      if(!path[k].is_edge())
        return false;
    // the first face of the strip
    int f = null_index;
    if(path.size() == 2) {
      // no crossing: a common face of src and dst
      if(src.is_face())
        f = src.element;
      else if(dst.is_face())
        f = dst.element;
      else
        return false;
    } else {
      f = face_towards(src, path[1].element);
    }
    if(f == null_index)
      return false;
    std::array<double, 3> b;
    std::array<Vec2, 3> cur = I.face_layout(f);
    if(!in_face(I, src, f, b))
      return false;
    const int f0 = f;
    const Vec2 start = b[0] * cur[0] + b[1] * cur[1] + b[2] * cur[2];
    std::vector<std::pair<Vec2, Vec2>> portals;
    for(std::size_t k = 1; k + 1 < path.size(); ++k) {
      if(in_face(I, dst, f, b))
        break; // the strip reached a face of the target (a trace may circle a vertex target)
      const int E = path[k].element;
      const std::array<int, 3> fh = I.face_halfedges(f);
      int i = -1;
      for(int j = 0; j < 3; ++j)
        if((fh[j] >> 1) == E)
          i = j;
      if(i < 0)
        return false;
      const Vec2 A = cur[i], B = cur[(i + 1) % 3]; // halfedge fh[i] runs from A to B
      portals.push_back({A, B});
      const int g = fh[i] ^ 1;
      const int fg = I.face(g);
      const int jg = I.index_in_face(g);
      const std::array<Vec2, 3> cg = I.face_layout(fg);
      // rigid motion taking g's source to B and g's target to A
      const Vec2 gs = cg[jg], gt = cg[(jg + 1) % 3];
      const double rot = (A - B).arg() - (gt - gs).arg();
      const double cr = std::cos(rot), sr = std::sin(rot);
      for(int j = 0; j < 3; ++j) {
        const Vec2 d = cg[j] - gs;
        cur[j] = B + Vec2(cr * d.x - sr * d.y, sr * d.x + cr * d.y);
      }
      f = fg;
    }
    if(!in_face(I, dst, f, b))
      return false;
    const Vec2 end = b[0] * cur[0] + b[1] * cur[1] + b[2] * cur[2];
    typename LayoutKernel::Orientation_2 orient;
    for(const auto& pr : portals) {
      const CGAL::Orientation oa = orient(P(start), P(end), P(pr.first));
      const CGAL::Orientation ob = orient(P(start), P(end), P(pr.second));
      if(oa == CGAL::COLLINEAR || ob == CGAL::COLLINEAR || oa == ob)
        return false;
    }
    const double len = (end - start).norm();
    if(!(len > 0))
      return false;
    const double angle_face = (end - start).arg();
    double a;
    if(src.is_face()) {
      a = standardize_angle(angle_face, two_pi);
    } else if(src.is_edge()) {
      a = face_to_edge_angle(f0, src.element, angle_face);
    } else {
      // polar angle at an input vertex from the corner of the first face
      const std::array<int, 3> fh = I.face_halfedges(f0);
      int i = 0;
      while(I.source(fh[i]) != src.element)
        ++i;
      const std::array<Vec2, 3> c0 = I.face_layout(f0);
      const double ca = I.corner_angle(fh[i]);
      double rel =
          standardize_angle(angle_face - Geodesic_tracer::halfedge_angle_in_face(c0, i), two_pi);
      if(rel > pi + 0.5 * ca)
        rel = 0;
      rel = std::clamp(rel, 0.0, ca);
      a = standardize_angle(I.signpost[fh[i]] + rel * I.signpost_span(fh[i]) / ca,
                            I.angle_sum(src.element));
    }
    m_tri.signpost[h] = a;
    m_tri.edge_length[h >> 1] = len;
    return true;
  }

  // ================================================================ validity
  /// checks the combinatorial and geometric invariants; writes the first problem to `os`
  bool is_valid(std::ostream* os = nullptr, double angle_tolerance = 1e-6) const {
    auto bad = [&](const char* what, int i) {
      if(os)
        *os << "invalid signpost triangulation: " << what << " (element " << i << ")\n";
      return false;
    };
    const Triangulation& T = m_tri;
    std::vector<int> outgoing(T.vertices_capacity(), 0);
    for(int h = 0; h < T.halfedges_capacity(); ++h) {
      if(T.next_halfedge[h] == null_index)
        continue;
      if(T.next(T.next(T.next(h))) != h)
        return bad("face is not a triangle", h);
      if(T.face(T.next(h)) != T.face(h) || !T.face_alive(T.face(h)))
        return bad("halfedge face mismatch", h);
      if(T.source(T.next(h)) != T.target(h))
        return bad("next does not start at target", h);
      if(T.next_halfedge[h ^ 1] == null_index)
        return bad("halfedge without twin", h);
      if(!T.vertex_alive(T.target(h)))
        return bad("halfedge points to a dead vertex", h);
      ++outgoing[T.source(h)];
    }
    for(int v = 0; v < T.vertices_capacity(); ++v) {
      if(!T.vertex_alive(v))
        continue;
      if(T.source(T.vertex_halfedge[v]) != v)
        return bad("vertex halfedge does not leave the vertex", v);
      if(T.degree(v) != outgoing[v])
        return bad("vertex is not manifold", v);
      const double theta = T.angle_sum(v);
      if(is_original(v)) {
        if(theta != input().angle_sum(v))
          return bad("original vertex angle sum changed", v);
        if(m_location[v] != Surface_point::vertex(v))
          return bad("original vertex moved", v);
      } else {
        if(theta != two_pi)
          return bad("inserted vertex angle sum is not 2 pi", v);
        const Surface_point& p = m_location[v];
        if(p.is_vertex() || !p.is_finite())
          return bad("inserted vertex location", v);
        if(p.is_face()) {
          const double s = p.coordinates[0] + p.coordinates[1] + p.coordinates[2];
          if(std::abs(s - 1) > 1e-9 ||
             *std::min_element(p.coordinates.begin(), p.coordinates.end()) < 0)
            return bad("inserted vertex barycentric coordinates", v);
        } else if(!(p.t() > 0 && p.t() < 1)) {
          return bad("inserted vertex edge parameter", v);
        }
      }
      const int h0 = T.vertex_halfedge[v];
      int h = h0;
      double sum = 0;
      do {
        if(!(T.signpost[h] >= 0 && T.signpost[h] < theta))
          return bad("signpost out of range", h);
        const double expected = standardize_angle(T.signpost[h] + T.corner_angle(h), theta);
        const double got = T.signpost[T.ccw(h)];
        double diff = std::abs(expected - got);
        diff = std::min(diff, theta - diff);
        if(T.ccw(h) != h && diff > angle_tolerance * theta)
          return bad("signposts are not consistent with corner angles", h);
        sum += T.corner_angle(h);
        h = T.ccw(h);
      } while(h != h0);
      if(std::abs(sum - theta) > angle_tolerance * theta)
        return bad("corner angles do not sum to the angle sum", v);
    }
    for(int e = 0; e < T.edges_capacity(); ++e) {
      if(!T.edge_alive(e))
        continue;
      if(!(T.edge_length[e] > 0) || !std::isfinite(T.edge_length[e]))
        return bad("edge length", e);
    }
    for(int f = 0; f < T.faces_capacity(); ++f) {
      if(!T.face_alive(f))
        continue;
      const std::array<int, 3> h = T.face_halfedges(f);
      if(T.face(h[0]) != f)
        return bad("face reference halfedge", f);
      const double a = T.length(h[0]), b = T.length(h[1]), c = T.length(h[2]);
      if(!(a < b + c && b < a + c && c < a + b))
        return bad("triangle inequality", f);
    }
    if(T.number_of_vertices() - T.number_of_edges() + T.number_of_faces() !=
       input().number_of_vertices() - input().number_of_edges() + input().number_of_faces())
      return bad("Euler characteristic changed", 0);
    // intrusive lists of vertices on input edges
    int listed = 0;
    for(int E = 0; E < int(m_on_edge_head.size()); ++E)
      for(int v = m_on_edge_head[E]; v != null_index; v = m_on_edge_next[v]) {
        ++listed;
        if(!T.vertex_alive(v) || !m_location[v].is_edge() || m_location[v].element != E)
          return bad("input-edge vertex list", E);
      }
    int on_edges = 0;
    for(int v = 0; v < T.vertices_capacity(); ++v)
      if(T.vertex_alive(v) && m_location[v].is_edge())
        ++on_edges;
    if(on_edges != listed)
      return bad("input-edge vertex list count", on_edges);
    return true;
  }

private:
  int new_vertex() {
    const int v = m_tri.new_vertex();
    if(v >= int(m_location.size())) {
      m_location.resize(v + 1);
      m_on_edge_next.resize(v + 1, null_index);
    }
    m_location[v] = Surface_point::face(0, 1.0 / 3, 1.0 / 3, 1.0 / 3);
    m_on_edge_next[v] = null_index;
    return v;
  }
  void delete_vertex(int v) {
    unlink(v);
    m_tri.delete_vertex(v);
  }
  void unlink(int v) {
    const Surface_point& p = m_location[v];
    if(!p.is_edge())
      return;
    int* link = &m_on_edge_head[p.element];
    while(*link != null_index && *link != v)
      link = &m_on_edge_next[*link];
    if(*link == v)
      *link = m_on_edge_next[v];
    m_on_edge_next[v] = null_index;
  }

public:
  /// sets the location of inserted vertex v (keeps the input-edge lists current)
  void set_location(int v, const Surface_point& p) {
    unlink(v);
    m_location[v] = p;
    if(p.is_edge()) {
      m_on_edge_next[v] = m_on_edge_head[p.element];
      m_on_edge_head[p.element] = v;
    }
  }

  /// the corner of face p.element nearest to p, the angle (in the face's corner) and the
  /// length of the vector from that corner to p
  static void shortest_corner_vector(
      const Triangulation& T, const Surface_point& p, int& corner, double& angle, double& len) {
    const std::array<Vec2, 3> c = T.face_layout(p.element);
    const Vec2 q = p.coordinates[0] * c[0] + p.coordinates[1] * c[1] + p.coordinates[2] * c[2];
    corner = 0;
    len = -1;
    for(int i = 0; i < 3; ++i) {
      const double d = (q - c[i]).norm();
      if(len < 0 || d <= len) {
        len = d;
        corner = i;
      }
    }
    const Vec2 side = c[(corner + 1) % 3] - c[corner];
    const Vec2 w = q - c[corner];
    angle = std::atan2(cross(side, w), dot(side, w));
    const double ca = T.corner_angle(T.face_halfedges(p.element)[corner]);
    angle = std::clamp(angle, 0.0, ca);
  }

  // ================================================================ state I/O
  /// writes the intrinsic triangulation (connectivity, lengths, signposts, locations) as
  /// binary blocks; the input mesh is not written (it is the object's own)
  void write_state(std::ostream& os) const {
    const Triangulation& t = m_tri;
    for(const std::vector<int>* v :
        {&t.next_halfedge, &t.target_vertex, &t.incident_face, &t.vertex_halfedge, &t.face_halfedge,
         &t.free_vertices, &t.free_edges, &t.free_faces, &m_on_edge_head, &m_on_edge_next})
      write_block(os, *v);
    for(const std::vector<double>* v : {&t.edge_length, &t.signpost, &t.vertex_angle_sum})
      write_block(os, *v);
    std::vector<int> kind_element;
    std::vector<double> coordinates;
    for(const Surface_point& p : m_location) {
      kind_element.push_back(int(p.kind));
      kind_element.push_back(p.element);
      coordinates.insert(coordinates.end(), p.coordinates.begin(), p.coordinates.end());
    }
    write_block(os, kind_element);
    write_block(os, coordinates);
  }
  /// reads what `write_state()` wrote for the same input mesh; false if the blocks are
  /// truncated or inconsistent with each other or with the input (the object is then left
  /// unchanged)
  bool read_state(std::istream& is) {
    Triangulation t;
    std::vector<int> head, next, kind_element;
    std::vector<double> coordinates;
    for(std::vector<int>* v :
        {&t.next_halfedge, &t.target_vertex, &t.incident_face, &t.vertex_halfedge, &t.face_halfedge,
         &t.free_vertices, &t.free_edges, &t.free_faces, &head, &next})
      if(!read_block(is, *v))
        return false;
    for(std::vector<double>* v : {&t.edge_length, &t.signpost, &t.vertex_angle_sum})
      if(!read_block(is, *v))
        return false;
    if(!read_block(is, kind_element) || !read_block(is, coordinates))
      return false;
    // sizes and index ranges (enough for the navigation never to leave the arrays)
    const std::size_t nh = t.next_halfedge.size(), nv = t.vertex_halfedge.size(),
                      nf = t.face_halfedge.size();
    if(nh % 2 != 0 || t.target_vertex.size() != nh || t.incident_face.size() != nh ||
       t.signpost.size() != nh || t.edge_length.size() != nh / 2 ||
       t.vertex_angle_sum.size() != nv || next.size() != nv || kind_element.size() != 2 * nv ||
       coordinates.size() != 3 * nv || head.size() != m_on_edge_head.size() ||
       nv < std::size_t(m_num_original_vertices))
      return false;
    auto in = [](int i, std::size_t n) {
      return i == null_index || (i >= 0 && std::size_t(i) < n);
    };
    for(std::size_t h = 0; h < nh; ++h)
      if(!in(t.next_halfedge[h], nh) || !in(t.target_vertex[h], nv) || !in(t.incident_face[h], nf))
        return false;
    for(int h : t.vertex_halfedge)
      if(!in(h, nh))
        return false;
    for(int h : t.face_halfedge)
      if(!in(h, nh))
        return false;
    for(int v : head)
      if(!in(v, nv))
        return false;
    for(int v : next)
      if(!in(v, nv))
        return false;
    if(!t.is_consistent())
      return false;
    {
      // the per-input-edge vertex lists: disjoint chains (no cycle to walk forever)
      std::vector<char> listed(nv, 0);
      for(int v : head)
        for(; v != null_index; v = next[v]) {
          if(listed[v])
            return false;
          listed[v] = 1;
        }
    }
    const Triangulation& I = input();
    std::vector<Surface_point> location(nv);
    for(std::size_t v = 0; v < nv; ++v) {
      Surface_point& p = location[v];
      const int kind = kind_element[2 * v], e = kind_element[2 * v + 1];
      if(kind < 0 || kind > 2)
        return false;
      p.kind = Surface_point::Kind(kind);
      p.element = e;
      const int cap = p.is_vertex() ? I.vertices_capacity()
                      : p.is_edge() ? I.edges_capacity()
                                    : I.faces_capacity();
      if(t.vertex_halfedge[v] != null_index && (e < 0 || e >= cap))
        return false;
      for(int c = 0; c < 3; ++c)
        p.coordinates[std::size_t(c)] = coordinates[3 * v + std::size_t(c)];
    }
    m_tri = std::move(t);
    m_location = std::move(location);
    m_on_edge_head = std::move(head);
    m_on_edge_next = std::move(next);
    return true;
  }

  /// whether `is` has at least `bytes` bytes left (true if it cannot tell): a size read from
  /// a damaged file must not make the reader allocate more than the file could hold
  static bool stream_holds(std::istream& is, std::uint64_t bytes) {
    const std::istream::pos_type here = is.tellg();
    if(here == std::istream::pos_type(-1))
      return true;
    is.seekg(0, std::ios::end);
    const std::istream::pos_type end = is.tellg();
    is.seekg(here);
    return end != std::istream::pos_type(-1) && end >= here && std::uint64_t(end - here) >= bytes;
  }

  /// one array as its size (64 bits) and its elements (native binary)
  template <class T>
  static void write_block(std::ostream& os, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    os.write(reinterpret_cast<const char*>(&n), sizeof n);
    os.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
  }
  template <class T>
  static bool read_block(std::istream& is, std::vector<T>& v) {
    std::uint64_t n = 0;
    if(!is.read(reinterpret_cast<char*>(&n), sizeof n) || n > (std::uint64_t(1) << 32) ||
       !stream_holds(is, n * sizeof(T)))
      return false;
    v.resize(std::size_t(n));
    return bool(is.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T))));
  }

private:
  std::shared_ptr<const Input_geometry> m_input;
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

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CORE_H
