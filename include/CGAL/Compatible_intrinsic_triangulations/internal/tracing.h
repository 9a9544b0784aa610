// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRACING_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRACING_H

// Straightest-geodesic tracing on a Triangulation (the input mesh or an intrinsic mesh).
//
// Frames. A direction is an angle measured in the tangent frame of the start point:
//  - vertex v: unscaled polar angle in [0, angle_sum(v)), as the signposts of v's halfedges;
//  - edge e:   angle from the canonical halfedge 2e, (0, pi) pointing into face(2e);
//  - face f:   angle in the face layout (reference halfedge along +x).
// Passing exactly through a vertex and running exactly along an edge are handled explicitly:
// a geodesic reaching a vertex leaves it "straight", with equal angles on both sides (the
// rescaled direction turned by pi), and a direction equal to a signpost runs along that edge.
//
// Decisions. Inside a face, every combinatorial decision is an orientation predicate of the
// layout kernel (Layout::orientation) on the face's layout: whether the segment ends in the
// closed face (the side of its end point from each edge it may leave by), and where it leaves:
// across the one edge its end is beyond, or, if the end is beyond two edges, as the line of the
// segment passes their common corner (on its left, on its right, or exactly through it). A
// start at a corner whose direction the predicate does not put strictly inside the corner runs
// along the side it rounds onto. The crossing's
// parameters along the edge and along the segment are then constructed in doubles and clamped
// to agree with the predicates: a crossing strictly inside an edge never rounds to its ends.

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

struct Trace_result
{
  Surface_point end;
  /// direction of travel at the end, in the end point's frame (see above)
  double arrival_angle = 0;
  /// the face in which the trace ended (for an edge or vertex end: the last face crossed, or
  /// null if no face was entered)
  int last_face = null_index;
  /// true if the trace stopped early (crossing cap or no progress)
  bool truncated = false;
};

/// angle of the halfedge vector of the `i`-th halfedge of a face, in its layout `c`
inline double layout_halfedge_angle(const std::array<Vec2, 3>& c, int i) {
  return (c[(i + 1) % 3] - c[i]).arg();
}

/// traces straightest geodesics on a Triangulation; `Layout` is a Layout_predicates class
/// (internal/layout_predicates.h), whose orientation predicate takes the decisions in each face
template <class Layout>
class Geodesic_tracer
{
public:
  /// a trace that enters a face across an edge must move into the face: its barycentric step
  /// toward the opposite corner is raised to at least this fraction of the step's size (the
  /// direction, rotated into the new face's frame, can point back along the edge by rounding)
  static constexpr double min_inward_step = 1e-12;
  /// the direction of a trace across an edge, in radians from the edge, is kept within
  /// [min_crossing_angle, pi - min_crossing_angle], so that it enters the next face
  static constexpr double min_crossing_angle = 1e-12;
  /// a crossing that the predicates put strictly inside an edge has its parameter along the
  /// edge kept in [smallest_edge_parameter, 1 - smallest_edge_parameter], so that its rounding
  /// never makes it the edge's end vertex
  static constexpr double smallest_edge_parameter = std::numeric_limits<double>::epsilon();

  Geodesic_tracer(const Triangulation& t, const Layout& layout)
    : T(t)
    , m_layout(layout) {}

  /// traces a geodesic of the given `length` from `start` in direction `angle` (start frame).
  /// If `path` is not null it receives [start, crossings (edge points or vertex points), end].
  /// `max_crossings` <= 0 means no cap other than the internal no-progress guard.
  Trace_result trace(const Surface_point& start,
                     double angle,
                     double length,
                     std::vector<Surface_point>* path = nullptr,
                     int max_crossings = 0) const {
    m_path = path;
    if(m_path) {
      m_path->clear();
      m_path->push_back(start);
    }
    m_budget = max_crossings > 0 ? max_crossings : 8 * T.halfedges_capacity() + 64;
    m_capped = max_crossings > 0;
    m_last_face = null_index;
    Trace_result r;
    if(!(length > 0)) {
      r.end = start;
      r.arrival_angle = angle;
      finish(r);
      return r;
    }
    switch(start.kind) {
    case Surface_point::VERTEX:
      r = from_vertex(start.element, angle, length);
      break;
    case Surface_point::EDGE:
      r = from_edge(start.element, start.t(), angle, length);
      break;
    case Surface_point::FACE:
      r = in_face(start.element, {start.coordinates[0], start.coordinates[1], start.coordinates[2]},
                  angle, length, Entry{});
      break;
    }
    finish(r);
    return r;
  }

private:
  struct Entry
  {
    enum Kind { NONE, FROM_VERTEX, FROM_EDGE } kind = NONE;
    int index = -1; // corner (FROM_VERTEX) or halfedge position in face (FROM_EDGE)
  };

  void finish(Trace_result& r) const {
    if(m_path)
      m_path->push_back(r.end);
    if(r.last_face == null_index)
      r.last_face = m_last_face;
  }

  static Surface_point edge_point_on_halfedge(int h, double t_along_h) {
    return (h & 1) ? Surface_point::edge(h >> 1, 1.0 - t_along_h)
                   : Surface_point::edge(h >> 1, t_along_h);
  }

  // Travel along halfedge h starting at parameter `t0` along h (0 = at its source).
  Trace_result along_edge(int h, double t0, double length) const {
    const double l = T.length(h);
    const double remaining = (1.0 - t0) * l;
    if(length < remaining) {
      Trace_result r;
      r.end = edge_point_on_halfedge(h, t0 + length / l);
      r.arrival_angle = (h & 1) ? pi : 0.0;
      return r;
    }
    const int w = T.target(h);
    const double left = length - remaining;
    const double back = T.signpost[T.twin(h)];
    return through_vertex(w, back, left);
  }

  // Arrived at vertex w, coming from direction `back` (unscaled angle at w pointing backwards).
  Trace_result through_vertex(int w, double back, double length) const {
    const double theta = T.angle_sum(w);
    const double forward = standardize_angle(back + 0.5 * theta, theta);
    if(!(length > 0) || --m_budget < 0) {
      Trace_result r;
      r.end = Surface_point::vertex(w);
      r.arrival_angle = forward;
      r.truncated = length > 0;
      return r;
    }
    if(m_path)
      m_path->push_back(Surface_point::vertex(w));
    return from_vertex(w, forward, length);
  }

  Trace_result from_vertex(int v, double angle, double length) const {
    const double theta = T.angle_sum(v);
    angle = standardize_angle(angle, theta);
    // the outgoing halfedge whose signpost is the closest below the direction
    const int h0 = T.vertex_halfedge[v];
    int best = h0;
    double best_rel = theta + 1;
    int h = h0;
    do {
      const double rel = standardize_angle(angle - T.signpost[h], theta);
      if(rel < best_rel) {
        best_rel = rel;
        best = h;
      }
      h = T.ccw(h);
    } while(h != h0);
    if(best_rel == 0)
      return along_edge(best, 0.0, length);
    // map the signpost wedge linearly onto the actual corner of face(best)
    const double corner = T.corner_angle(best);
    const double span = T.signpost_span(best);
    const double flat = std::min(best_rel * corner / span, corner);
    if(flat >= corner) // exactly along the next halfedge
      return along_edge(T.ccw(best), 0.0, length);
    const int f = T.face(best);
    const int i = T.index_in_face(best);
    const std::array<Vec2, 3> c = T.face_layout(f);
    std::array<double, 3> b{{0, 0, 0}};
    b[i] = 1;
    return in_face(f, b, layout_halfedge_angle(c, i) + flat, length, Entry{Entry::FROM_VERTEX, i});
  }

  Trace_result from_edge(int e, double t, double angle, double length) const {
    angle = standardize_angle(angle, two_pi);
    if(angle == 0)
      return along_edge(2 * e, t, length);
    if(angle == pi)
      return along_edge(2 * e + 1, 1.0 - t, length);
    const bool canonical_side = angle < pi;
    const int h = canonical_side ? 2 * e : 2 * e + 1;
    const double t_h = canonical_side ? t : 1.0 - t; // parameter along h
    const double rel = canonical_side ? angle : angle - pi;
    const int f = T.face(h);
    const int i = T.index_in_face(h);
    const std::array<Vec2, 3> c = T.face_layout(f);
    std::array<double, 3> b{{0, 0, 0}};
    b[i] = 1.0 - t_h;
    b[(i + 1) % 3] = t_h;
    if(t_h == 0)
      return in_face(f, b, layout_halfedge_angle(c, i) + rel, length, Entry{Entry::FROM_VERTEX, i});
    if(t_h == 1) {
      // the start is the halfedge's target: the direction is measured from the reversed next
      // halfedge's frame; express it at that corner
      const int j = (i + 1) % 3;
      return in_face(f, b, layout_halfedge_angle(c, i) + rel, length, Entry{Entry::FROM_VERTEX, j});
    }
    return in_face(f, b, layout_halfedge_angle(c, i) + rel, length, Entry{Entry::FROM_EDGE, i});
  }

  Trace_result
  in_face(int f, std::array<double, 3> b, double dir, double length, Entry entry) const {
    for(;;) {
      m_last_face = f;
      const std::array<Vec2, 3> c = T.face_layout(f);
      const Vec2 d = Vec2::polar(length, dir);
      // barycentric displacement of the vector d (c[0] is the origin, c[1] on +x)
      std::array<double, 3> delta;
      delta[2] = d.y / c[2].y;
      delta[1] = (d.x - delta[2] * c[2].x) / c[1].x;
      delta[0] = -delta[1] - delta[2];
      // a face whose layout is not a triangle: the trace stops where it is
      const auto stop_here = [&]() {
        Trace_result r;
        r.end = Surface_point::face(f, b[0], b[1], b[2]);
        r.arrival_angle = dir;
        r.truncated = true;
        return r;
      };
      if(!(std::isfinite(delta[0]) && std::isfinite(delta[1]) && std::isfinite(delta[2])))
        return stop_here();                             // degenerate face
      std::array<bool, 3> hittable{{true, true, true}}; // edge opposite corner i
      if(entry.kind == Entry::FROM_VERTEX) {
        const int k = entry.index;
        hittable[(k + 1) % 3] = hittable[(k + 2) % 3] = false;
        // the direction lies in the corner: the other two weights may only grow
        for(int j = 0; j < 3; ++j)
          if(j != k)
            delta[j] = std::max(delta[j], 0.0);
        delta[k] = -(delta[(k + 1) % 3] + delta[(k + 2) % 3]);
      } else if(entry.kind == Entry::FROM_EDGE) {
        const int o = (entry.index + 2) % 3; // corner opposite to the entry halfedge
        hittable[o] = false;
        const double scale = std::abs(delta[0]) + std::abs(delta[1]) + std::abs(delta[2]);
        if(delta[o] < min_inward_step * scale) {
          const double fix = min_inward_step * scale - delta[o];
          delta[o] += fix;
          const int a = (o + 1) % 3, bb = (o + 2) % 3;
          delta[a] -= 0.5 * fix;
          delta[bb] -= 0.5 * fix;
        }
      }
      std::array<double, 3> q{{b[0] + delta[0], b[1] + delta[1], b[2] + delta[2]}};
      // the segment from the start P to the end Q in the face's layout
      const Vec2 P = entry.kind == Entry::FROM_VERTEX ? c[entry.index] : combine(c, b);
      const Vec2 Q = combine(c, q);
      // from a corner, a direction that the layout does not put strictly inside the corner runs
      // along the corner's side (or is rounded onto it)
      if(entry.kind == Entry::FROM_VERTEX) {
        const int k = entry.index, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        if(m_layout.orientation(P, Q, c[k1]) != CGAL::RIGHT_TURN)
          return along_edge(T.face_halfedges(f)[k], 0.0, length);
        if(m_layout.orientation(P, Q, c[k2]) != CGAL::LEFT_TURN)
          return along_edge(T.twin(T.face_halfedges(f)[k2]), 0.0, length);
      }
      // does the segment end in the closed face: Q is not on the outer side of an edge that it
      // may leave by (the entry edge and the sides of the entry corner cannot be left)
      bool leaves = false;
      std::array<CGAL::Orientation, 3> end_side{
          {CGAL::LEFT_TURN, CGAL::LEFT_TURN, CGAL::LEFT_TURN}};
      for(int i = 0; i < 3; ++i)
        if(hittable[i]) {
          end_side[i] = m_layout.orientation(c[(i + 1) % 3], c[(i + 2) % 3], Q);
          leaves = leaves || end_side[i] == CGAL::RIGHT_TURN;
        }
      if(!leaves) {
        // the end lies in this closed face; on an edge's line, it is on the edge
        for(int i = 0; i < 3; ++i)
          q[i] = end_side[i] == CGAL::COLLINEAR ? 0.0 : std::max(q[i], 0.0);
        const double sum = q[0] + q[1] + q[2];
        Trace_result r;
        r.end = Surface_point::face(f, q[0] / sum, q[1] / sum, q[2] / sum);
        r.arrival_angle = dir;
        return r;
      }
      // where it leaves: across the one edge that Q is beyond, or, if Q is beyond two edges (in
      // the angle opposite their common corner), as the line of the segment passes that corner
      int hit = -1, corner = -1;
      int beyond[2], n_beyond = 0;
      for(int i = 0; i < 3; ++i)
        if(end_side[i] == CGAL::RIGHT_TURN)
          beyond[std::min(n_beyond++, 1)] = i;
      if(n_beyond == 1)
        hit = beyond[0];
      else if(n_beyond == 2) {
        const int x = beyond[0], y = beyond[1], shared = 3 - x - y;
        // the edge opposite x runs from corner x + 1 to corner x + 2: it ends at the shared
        // corner if x + 2 is that corner, and is left there when the corner is on the left of PQ
        const CGAL::Orientation side = m_layout.orientation(P, Q, c[shared]);
        const bool x_ends_at_shared = (x + 2) % 3 == shared;
        if(side == CGAL::COLLINEAR)
          corner = shared;
        else
          hit = (side == CGAL::LEFT_TURN) == x_ends_at_shared ? x : y;
      } else // beyond the three edges
        return stop_here();
      if(corner >= 0) {
        // the segment runs exactly through a corner
        const Vec2 PQ = Q - P;
        const double s = std::clamp(dot(c[corner] - P, PQ) / dot(PQ, PQ), 0.0, 1.0);
        return reach_corner(f, c, corner, dir, (1.0 - s) * length);
      }
      // it crosses the edge opposite corner `hit`, strictly inside it
      const double s_min = q[hit] < 0 ? std::clamp(b[hit] / (b[hit] - q[hit]), 0.0, 1.0) : 1.0;
      const double left = (1.0 - s_min) * length;
      std::array<double, 3> p;
      for(int i = 0; i < 3; ++i)
        p[i] = b[i] + s_min * delta[i];
      const int i1 = (hit + 1) % 3, i2 = (hit + 2) % 3;
      const double denom = std::max(p[i1], 0.0) + std::max(p[i2], 0.0);
      double t = denom > 0 ? std::max(p[i2], 0.0) / denom : 0.5;
      t = std::clamp(t, smallest_edge_parameter, 1.0 - smallest_edge_parameter);
      const int h = T.face_halfedges(f)[i1];                 // halfedge from corner i1 to corner i2
      const double rel = dir - layout_halfedge_angle(c, i1); // in (-pi, 0) mod 2pi
      if(!(left > 0) || --m_budget < 0) {
        Trace_result r;
        r.end = edge_point_on_halfedge(h, t);
        r.arrival_angle = standardize_angle((h & 1) ? rel + pi : rel, two_pi);
        r.truncated = left > 0;
        return r;
      }
      if(m_path)
        m_path->push_back(edge_point_on_halfedge(h, t));
      // continue in the face across h
      const int g = T.twin(h);
      const int fg = T.face(g);
      const int j = T.index_in_face(g);
      const std::array<Vec2, 3> cg = T.face_layout(fg);
      b = {{0, 0, 0}};
      b[j] = t;                 // source of g = target of h
      b[(j + 1) % 3] = 1.0 - t; // target of g = source of h
      double rel_g = standardize_angle(rel + pi, two_pi);
      rel_g = std::clamp(rel_g, min_crossing_angle, pi - min_crossing_angle);
      dir = layout_halfedge_angle(cg, j) + rel_g;
      f = fg;
      length = left;
      entry = Entry{Entry::FROM_EDGE, j};
    }
  }

  static Vec2 combine(const std::array<Vec2, 3>& c, const std::array<double, 3>& w) {
    return Vec2{w[0] * c[0].x + w[1] * c[1].x + w[2] * c[2].x,
                w[0] * c[0].y + w[1] * c[1].y + w[2] * c[2].y};
  }

  Trace_result
  reach_corner(int f, const std::array<Vec2, 3>& c, int corner, double dir, double left) const {
    const int h = T.face_halfedges(f)[corner]; // outgoing from the corner vertex
    const double out = layout_halfedge_angle(c, corner);
    const double ca = T.corner_angle(h);
    double rel = standardize_angle(dir + pi - out, two_pi);
    if(rel > pi + 0.5 * ca)
      rel = 0; // round-off below the corner's first side
    rel = std::clamp(rel, 0.0, ca);
    const double span = T.signpost_span(h);
    const double back = T.signpost[h] + (ca > 0 ? rel * span / ca : 0.0);
    const int w = T.source(h);
    return through_vertex(w, standardize_angle(back, T.angle_sum(w)), left);
  }

  const Triangulation& T;
  Layout m_layout;
  mutable std::vector<Surface_point>* m_path = nullptr;
  mutable int m_budget = 0;
  mutable bool m_capped = false;
  mutable int m_last_face = null_index;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_TRACING_H
