// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CORE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CORE_H

// The overlay mesh (common refinement of A and B under the map of a CIT; paper Sec. 5), on
// index-based data.
//
// Construction, per intrinsic face f (indices of A's intrinsic mesh; B's faces correspond):
//  1. Every intrinsic edge is traced on both input meshes. The crossings of the trace on side P
//     with P's input edges are "P-events" on the edge, at the arc-length fraction s of the
//     trace. The A- and B-events of an edge are merged by s and become overlay vertices shared
//     by the two faces of the edge.
//  2. Inside f no input vertex of either mesh lies in the interior (every input vertex is a CIT
//     vertex), so the input edges of P cut f along chords whose ends are P-events on the border
//     of f, or corners of f lying on that input edge. The chords are found by walking each input
//     edge in its own parameter t: a crossing where the edge enters f pairs with the next event
//     of the same edge along t.
//  3. Crossings and their order are decided combinatorially from the cyclic order of the chord
//     ends along the border of f: two chords with four distinct ends cross if and only if their
//     ends interleave, and along a chord the crossing chords are ordered by how they nest. This
//     is what exact orientation predicates compute for points in convex position, and unlike
//     predicates on rounded border points it can never produce an inconsistent arrangement. No
//     constructed parameter is ever compared; positions are computed afterwards (doubles).
//  4. The planar graph of f (border pieces, chord pieces, crossings) with its rotation system
//     gives the polygons by the usual face walk. Each polygon lies in one input face of A and
//     one of B, found from its sides (a border piece lies in one face of each trace gap, a
//     chord piece has the face of its input edge on its left); its corners get barycentric
//     coordinates in these two faces, which keeps texture seams.
//  5. Edge images: the chord pieces and the intrinsic edges running along an input edge,
//     chained along the input edge.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_types.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// barycentric weight below which a face point counts as lying on the opposite edge when the
/// overlay is assembled (a CIT vertex within rounding of an input edge)
constexpr double overlay_near_edge_weight = 1e-9;

// the parameter of point p on input edge E: exact for its end vertices and its edge points,
// and the projection for a face point of a face of E within overlay_near_edge_weight of E
inline std::optional<double>
parameter_near_input_edge(const Triangulation& I, const Surface_point& p, int E) {
  if(p.is_edge())
    return p.element == E ? std::optional<double>(p.t()) : std::nullopt;
  if(p.is_vertex()) {
    if(I.source(2 * E) == p.element)
      return 0.0;
    if(I.target(2 * E) == p.element)
      return 1.0;
    return std::nullopt;
  }
  for(int h : {2 * E, 2 * E + 1}) {
    if(I.face(h) != p.element)
      continue;
    const int i = I.index_in_face(h);
    if(p.coordinates[(i + 2) % 3] > overlay_near_edge_weight)
      return std::nullopt;
    const double w_src = p.coordinates[i], w_dst = p.coordinates[(i + 1) % 3];
    const double t = w_dst / (w_src + w_dst);
    return (h & 1) ? 1 - t : t;
  }
  return std::nullopt;
}

// barycentric coordinates of p in input face F: exact when p lies in F, else the projection
// on their common edge of a face point within overlay_near_edge_weight of it
static bool
express_in_face(const Triangulation& I, const Surface_point& p, int F, std::array<double, 3>& b) {
  if(point_in_face(I, p, F, b))
    return true;
  if(!p.is_face())
    return false;
  for(int h : I.face_halfedges(F)) {
    if(I.face(h ^ 1) != p.element)
      continue;
    const std::optional<double> t = parameter_near_input_edge(I, p, h >> 1);
    if(!t)
      continue;
    return point_in_face(I, Surface_point::edge(h >> 1, *t), F, b);
  }
  return false;
}

/// the input face containing both points p and q of input mesh I, or null
inline int
common_input_face(const Triangulation& I, const Surface_point& p, const Surface_point& q) {
  std::array<double, 3> b;
  auto test = [&](int f) { return point_in_face(I, q, f, b); };
  switch(p.kind) {
  case Surface_point::FACE:
    return test(p.element) ? p.element : null_index;
  case Surface_point::EDGE:
    for(int h : {2 * p.element, 2 * p.element + 1})
      if(test(I.face(h)))
        return I.face(h);
    return null_index;
  case Surface_point::VERTEX: {
    const int h0 = I.vertex_halfedge[p.element];
    int h = h0;
    do {
      if(test(I.face(h)))
        return I.face(h);
      h = I.ccw(h);
    } while(h != h0);
    return null_index;
  }
  }
  return null_index;
}

/// the result of the overlay construction
struct Overlay_data
{
  /// kinds of overlay vertices
  enum Vertex_kind : unsigned char {
    INTRINSIC_VERTEX = 0, ///< a vertex of the CIT (an input vertex of A or B, or an anchor)
    A_EDGE_CROSSING = 1,  ///< an input edge of A crossing an intrinsic edge
    B_EDGE_CROSSING = 2,  ///< an input edge of B crossing an intrinsic edge
    AB_CROSSING = 3       ///< an input edge of A crossing one of B inside an intrinsic face
  };

  // ---------------------------------------------------------------- vertices
  /// per overlay vertex: its location on A's input mesh and on B's (reduced surface points)
  std::vector<std::array<Surface_point, 2>> location;
  std::vector<unsigned char> kind;
  /// per overlay vertex of kind INTRINSIC_VERTEX: the vertex of A's intrinsic mesh, else -1
  std::vector<int> intrinsic_vertex;

  // ---------------------------------------------------------------- polygons (CSR)
  std::vector<int> polygon_offsets{0};
  std::vector<int> corner_vertex; ///< per corner: its overlay vertex
  /// per polygon: its input face on A and on B
  std::vector<std::array<int, 2>> polygon_input_face;
  /// per polygon: its face of A's intrinsic mesh
  std::vector<int> polygon_intrinsic_face;
  /// regions of no area bounded by two segments between the same two overlay vertices (an input
  /// edge along an intrinsic edge, within rounding): not polygons, their sides glued
  int skipped_digons = 0;

  // ---------------------------------------------------------------- point location
  /// per side and input face of that side: the polygons lying in it (CSR)
  std::array<std::vector<int>, 2> face_polygon_offsets, face_polygons;

  // ---------------------------------------------------------------- edge images
  /// per side and input edge of that side: the overlay vertices along it, from its source to
  /// its target (CSR)
  std::array<std::vector<int>, 2> edge_image_offsets, edge_image_vertices;

  /// seconds spent tracing and merging events, assembling the faces, building the point
  /// location and the edge images
  std::array<double, 4> stage_seconds{{0, 0, 0, 0}};

  /// the two input meshes (owned by the triangulations the overlay was built from)
  std::array<const Triangulation*, 2> input{{nullptr, nullptr}};

  /// barycentric coordinates of corner k of polygon p in the polygon's input face of `side`
  std::array<double, 3> corner_barycentric(int side, int p, int k) const {
    std::array<double, 3> b{{0, 0, 0}};
    express_in_face(*input[side], location[corner_vertex[k]][side], polygon_input_face[p][side], b);
    return b;
  }

  int number_of_vertices() const { return int(location.size()); }
  int number_of_polygons() const { return int(polygon_offsets.size()) - 1; }
  int polygon_begin(int p) const { return polygon_offsets[p]; }
  int polygon_end(int p) const { return polygon_offsets[p + 1]; }
  int polygon_size(int p) const { return polygon_offsets[p + 1] - polygon_offsets[p]; }
};

/// builds an Overlay_data from two compatible signpost triangulations
///
/// `corresponding_vertex[v]`: the vertex of B's intrinsic mesh corresponding to vertex v of A's;
/// `corresponding_halfedge[h]`: the halfedge of B corresponding to halfedge h of A (same
/// source and target), for every live halfedge.
template <class LayoutKernel>
class Overlay_builder
{
public:
  typedef Signpost_core<LayoutKernel> Tri;

  Overlay_builder(const Tri& a,
                  const Tri& b,
                  const std::vector<int>& corresponding_vertex,
                  const std::vector<int>& corresponding_halfedge)
    : m_sp{{&a, &b}}
    , m_vertex_b(corresponding_vertex)
    , m_halfedge_b(corresponding_halfedge) {}

  /// builds the overlay; on failure returns an error code and sets `message`. With
  /// `edge_images_only`, only the vertices (with the crossings inside intrinsic faces) and the
  /// edge images are built, the same as in the whole overlay: no polygons, no point location
  /// (the optimizer's preconditioner needs no more).
  Error_code build(Overlay_data& out, std::string& message, bool edge_images_only = false) {
    m_edge_images_only = edge_images_only;
    m_out = &out;
    out = Overlay_data();
    out.input = {{&input(0), &input(1)}};
    for(int P = 0; P < 2; ++P) {
      m_stored_chords[P].clear();
      m_chord_vertices[P].clear();
    }
    const Triangulation& T = m_sp[0]->intrinsic();
    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&t0]() {
      const auto t1 = std::chrono::steady_clock::now();
      const double s = std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
      return s;
    };
    if(!collect_events(message))
      return ERROR_OVERLAY_FAILED;
    out.stage_seconds[0] = lap();
    for(int f = 0; f < T.faces_capacity(); ++f)
      if(T.face_alive(f) && !build_face(f, message))
        return ERROR_OVERLAY_FAILED;
    out.stage_seconds[1] = lap();
    if(!edge_images_only && !build_point_location(message))
      return ERROR_OVERLAY_FAILED;
    out.stage_seconds[2] = lap();
    if(!build_edge_images(message))
      return ERROR_OVERLAY_FAILED;
    out.stage_seconds[3] = lap();
    return OK;
  }

private:
  // ================================================================ events on intrinsic edges
  struct Event
  {
    double s;   // arc-length fraction along A's canonical halfedge
    int E;      // the input edge crossed (of side `side`)
    double t;   // parameter on E's canonical halfedge
    int side;   // 0: an input edge of A, 1: of B
    int dir;    // +1 if E's parameter grows when E enters the face left of the canonical
                // halfedge, -1 otherwise
    int gap[2]; // per side: the trace gap (index of the input face segment) containing it
  };

  // per edge of A's intrinsic mesh and side: the trace (in A's canonical direction) and what
  // is derived from it
  struct Side_trace
  {
    std::optional<Input_edge_segment> along; // set if the edge runs along an input edge
    std::vector<int> gap_face;               // per gap between path points: the input face
  };

  const Triangulation& input(int side) const { return m_sp[side]->input(); }

  // replaces the approximate end of a trace toward a face-point target `dst` by `dst` itself
  static void end_trace_at_face_point(const Triangulation& I,
                                      const Tri& S,
                                      std::vector<Surface_point>& path,
                                      const Surface_point& dst) {
    const Surface_point end = path.back();
    while(path.size() > 1 && path.back().is_face())
      path.pop_back();
    if(common_input_face(I, path.back(), dst) != null_index) {
      path.push_back(dst);
      return;
    }
    // the trace ended in a face next to the target's (the target lies within rounding of
    // their common edge): cross that edge at the target's projection on it
    int after = null_index;
    if(end.is_face())
      after = end.element;
    else if(path.back().is_edge() && path.size() >= 2) {
      const int E = path.back().element;
      const int before = common_input_face(I, path[path.size() - 2], path.back());
      after = I.face(2 * E) == before ? I.face(2 * E + 1) : I.face(2 * E);
    }
    if(after == null_index)
      return;
    const int shared = S.shared_input_edge(after, dst.element);
    if(shared == null_index)
      return;
    std::array<double, 3> bd;
    Tri::in_face(I, dst, dst.element, bd);
    const int hs = I.face(2 * shared) == dst.element ? 2 * shared : 2 * shared + 1;
    const int i = I.index_in_face(hs);
    const double w_src = bd[i], w_dst = bd[(i + 1) % 3];
    double t = w_src + w_dst > 0 ? w_dst / (w_src + w_dst) : 0.5;
    if(hs & 1)
      t = 1 - t;
    path.push_back(Surface_point::edge(shared, t));
    path.push_back(dst);
  }

  bool fail(std::string& message, const std::string& what) {
    message = what;
    return false;
  }

  // traces every intrinsic edge on both sides and merges the events by arc length
  bool collect_events(std::string& message) {
    const Triangulation& T = m_sp[0]->intrinsic();
    const int ne = T.edges_capacity();
    Overlay_data& out = *m_out;
    // overlay vertices 0..nv-1 are the intrinsic vertices (dead slots are unused)
    const int nv = T.vertices_capacity();
    out.location.assign(nv, {{Surface_point(), Surface_point()}});
    out.kind.assign(nv, Overlay_data::INTRINSIC_VERTEX);
    out.intrinsic_vertex.assign(nv, -1);
    for(int v = 0; v < nv; ++v)
      if(T.vertex_alive(v)) {
        out.location[v][0] = Tri::reduce(input(0), m_sp[0]->location(v));
        out.location[v][1] = Tri::reduce(input(1), m_sp[1]->location(m_vertex_b[v]));
        out.intrinsic_vertex[v] = v;
      }
    m_event_offsets.assign(ne + 1, 0);
    m_events.clear();
    for(int s = 0; s < 2; ++s)
      m_side[s].assign(ne, Side_trace());

    std::vector<Surface_point> path;
    std::vector<double> cum;
    std::array<std::vector<Event>, 2> ev;
    std::array<std::vector<double>, 2> path_s; // arc-length fraction of every path point
    std::array<std::vector<Surface_point>, 2> paths;
    for(int e = 0; e < ne; ++e) {
      m_event_offsets[e] = int(m_events.size());
      if(!T.edge_alive(e))
        continue;
      for(int s = 0; s < 2; ++s) {
        ev[s].clear();
        const Tri& S = *m_sp[s];
        const Triangulation& I = input(s);
        const int h = s == 0 ? 2 * e : m_halfedge_b[2 * e];
        if(h == null_index)
          return fail(message, "an intrinsic edge of A has no partner on B");
        const int es = h >> 1;
        const bool reversed = (h & 1) != 0; // A's canonical direction is the twin of es's
        Side_trace& st = m_side[s][e];
        st.along = S.partially_original_segment(es);
        if(st.along && reversed)
          std::swap(st.along->t_source, st.along->t_target);
        S.trace_halfedge(2 * es, path, true);
        const Surface_point src = S.location(S.intrinsic().source(2 * es));
        const Surface_point dst = S.location(S.intrinsic().target(2 * es));
        if(dst.is_face() && !path.empty() && path.back() != dst)
          end_trace_at_face_point(I, S, path, dst);
        if(path.size() < 2 || path.front() != src || path.back() != dst) {
          std::ostringstream os;
          os << "the trace of intrinsic edge " << e << " on " << (s == 0 ? "A" : "B")
             << " does not end at its endpoint (signpost error too large)";
          return fail(message, os.str());
        }
        if(reversed)
          std::reverse(path.begin(), path.end());
        // arc lengths
        cum.assign(path.size(), 0);
        for(std::size_t k = 1; k < path.size(); ++k)
          cum[k] = cum[k - 1] + S.distance(path[k - 1], path[k]);
        const double L = cum.back();
        path_s[s].resize(path.size());
        for(std::size_t k = 0; k < path.size(); ++k)
          path_s[s][k] = L > 0 ? cum[k] / L : double(k) / double(path.size() - 1);
        path_s[s].back() = 1;
        st.gap_face.resize(path.size() - 1);
        for(std::size_t k = 0; k + 1 < path.size(); ++k) {
          st.gap_face[k] = common_input_face(I, path[k], path[k + 1]);
          if(st.gap_face[k] == null_index && !st.along)
            return fail(message, "two consecutive points of a traced intrinsic edge share no "
                                 "input face");
        }
        for(std::size_t k = 1; k + 1 < path.size(); ++k) {
          const Surface_point& p = path[k];
          if(!p.is_edge())
            return fail(message, "a traced intrinsic edge passes through an input vertex");
          const int F1 = st.gap_face[k - 1];
          const int hE = I.face(2 * p.element) == F1 ? 2 * p.element : 2 * p.element + 1;
          Event x;
          x.s = path_s[s][k];
          x.E = p.element;
          x.t = p.t();
          x.side = s;
          x.dir = (hE & 1) ? -1 : +1;
          ev[s].push_back(x);
        }
        paths[s] = path;
      }
      // merge by s (ties: A first), and locate every event on the other side
      std::size_t i = 0, j = 0;
      while(i < ev[0].size() || j < ev[1].size()) {
        const bool take_a = j == ev[1].size() || (i < ev[0].size() && ev[0][i].s <= ev[1][j].s);
        Event x = take_a ? ev[0][i] : ev[1][j];
        x.gap[0] = int(i) + (take_a ? 1 : 0); // a P-event k sits at path point k+1 ...
        x.gap[1] = int(j) + (take_a ? 0 : 1);
        // ... and the gap of the other side is the number of its events before
        std::array<Surface_point, 2> loc;
        const int own = x.side, other = 1 - x.side;
        loc[own] = Tri::reduce(input(own), Surface_point::edge(x.E, x.t));
        loc[other] = point_at(other, e, paths[other], path_s[other], x.gap[other], x.s);
        out.location.push_back(loc);
        out.kind.push_back(own == 0 ? Overlay_data::A_EDGE_CROSSING
                                    : Overlay_data::B_EDGE_CROSSING);
        out.intrinsic_vertex.push_back(-1);
        m_events.push_back(x);
        if(take_a)
          ++i;
        else
          ++j;
      }
    }
    m_event_offsets[ne] = int(m_events.size());
    m_first_event_vertex = nv;
    return true;
  }

  // the point at arc-length fraction s of intrinsic edge e on side P, inside trace gap g
  // (between path points g and g+1; for an event of side P itself g is its own path index)
  Surface_point point_at(int P,
                         int e,
                         const std::vector<Surface_point>& path,
                         const std::vector<double>& ps,
                         int g,
                         double s) const {
    const Side_trace& st = m_side[P][e];
    const Triangulation& I = input(P);
    if(st.along) {
      const double t = (1 - s) * st.along->t_source + s * st.along->t_target;
      return Tri::reduce(I, Surface_point::edge(st.along->input_edge, t));
    }
    // g = number of P-events before the point: the segment [path[g], path[g+1]]
    const int k = std::min(std::max(g, 0), int(path.size()) - 2);
    const int F = st.gap_face[k];
    std::array<double, 3> b0, b1;
    Tri::in_face(I, path[k], F, b0);
    Tri::in_face(I, path[k + 1], F, b1);
    const double span = ps[k + 1] - ps[k];
    double lambda = span > 0 ? (s - ps[k]) / span : 0.5;
    lambda = std::min(1.0, std::max(0.0, lambda));
    std::array<double, 3> b;
    for(int c = 0; c < 3; ++c)
      b[c] = (1 - lambda) * b0[c] + lambda * b1[c];
    // keep exact zeros of both ends (the segment lies on that side of the face)
    for(int c = 0; c < 3; ++c)
      if(b0[c] == 0 && b1[c] == 0)
        b[c] = 0;
    const double sum = b[0] + b[1] + b[2];
    for(int c = 0; c < 3; ++c)
      b[c] /= sum;
    return Tri::reduce(I, Surface_point::face(F, b[0], b[1], b[2]));
  }

  // ================================================================ one intrinsic face
  struct Border_item
  {
    int vertex;  // overlay vertex
    int corner;  // 0..2 for a corner of f, -1 for an event
    int side;    // event: side of its input edge
    int E;       // event: input edge
    double t;    // event: parameter on E
    int dir;     // event: +1 if E's parameter grows into f
    int f_side;  // the side of f (0..2) this item starts or lies on
    int merged;  // event: index in the edge's merged event list (A's canonical order)
    Vec2 layout; // position in f's layout on A
  };
  struct Chord
  {
    int side;
    int E;
    int b0, b1;    // border positions, E's parameter grows from b0 to b1
    double t0, t1; // parameters at the ends
  };
  struct Crossing
  {
    int chord_a, chord_b; // chords of side 0 and side 1
    int vertex;           // overlay vertex
    Vec2 layout;
  };
  struct Dart
  {
    int from, to;
    int twin;
    int kind;  // 0: border forward, 1: border backward, 2: chord up (t grows), 3: chord down
    int chord; // chord darts
    int piece; // border darts: the border position of the piece's start (forward direction)
  };

  static int cyc(int x, int m) { return ((x % m) + m) % m; }

  bool build_face(int f, std::string& message) {
    const Triangulation& T = m_sp[0]->intrinsic();
    const std::array<int, 3> hs = T.face_halfedges(f);
    const std::array<Vec2, 3> L = T.face_layout(f);
    m_face_halfedges = hs;
    // ---- border
    m_border.clear();
    for(int i = 0; i < 3; ++i) {
      const int h = hs[i];
      const int e = h >> 1;
      Border_item c{T.source(h), i, -1, -1, 0, 0, i, -1, L[i]};
      m_border.push_back(c);
      const int b = m_event_offsets[e], n = m_event_offsets[e + 1] - b;
      for(int r = 0; r < n; ++r) {
        const int k = (h & 1) ? n - 1 - r : r;
        const Event& x = m_events[b + k];
        const double sh = (h & 1) ? 1 - x.s : x.s;
        Border_item it;
        it.vertex = m_first_event_vertex + b + k;
        it.corner = -1;
        it.side = x.side;
        it.E = x.E;
        it.t = x.t;
        it.dir = (h & 1) ? -x.dir : x.dir;
        it.f_side = i;
        it.merged = k;
        it.layout = (1 - sh) * L[i] + sh * L[(i + 1) % 3];
        m_border.push_back(it);
      }
    }
    const int m = int(m_border.size());
    // ---- chords of both sides
    m_chords.clear();
    for(int P = 0; P < 2; ++P)
      if(!find_chords(P, message))
        return false;
    // ---- crossings
    m_crossings.clear();
    std::array<std::vector<int>, 2> of_side;
    for(int c = 0; c < int(m_chords.size()); ++c)
      of_side[m_chords[c].side].push_back(c);
    auto inside = [&](int x, int from, int to) { // x in the open ccw interval (from, to)
      return x != from && cyc(x - from, m) < cyc(to - from, m);
    };
    for(int ia : of_side[0])
      for(int ib : of_side[1]) {
        const Chord& a = m_chords[ia];
        const Chord& b = m_chords[ib];
        if(a.b0 == b.b0 || a.b0 == b.b1 || a.b1 == b.b0 || a.b1 == b.b1)
          continue;
        if(inside(b.b0, a.b0, a.b1) == inside(b.b1, a.b0, a.b1))
          continue;
        m_crossings.push_back(Crossing{ia, ib, -1, Vec2()});
      }
    const int nx = int(m_crossings.size());
    for(int x = 0; x < nx; ++x) {
      Crossing& X = m_crossings[x];
      const Chord& a = m_chords[X.chord_a];
      const Chord& b = m_chords[X.chord_b];
      // position: intersection of the two chords in f's layout on A
      const Vec2 p0 = m_border[a.b0].layout, p1 = m_border[a.b1].layout;
      const Vec2 q0 = m_border[b.b0].layout, q1 = m_border[b.b1].layout;
      const Vec2 d = p1 - p0, g = q1 - q0, w = q0 - p0;
      const double den = d.x * g.y - d.y * g.x;
      double la = 0.5, mu = 0.5;
      if(den != 0) {
        la = (w.x * g.y - w.y * g.x) / den;
        mu = (w.x * d.y - w.y * d.x) / den;
      }
      la = std::min(1.0, std::max(0.0, la));
      mu = std::min(1.0, std::max(0.0, mu));
      X.layout = p0 + la * d;
      X.vertex = int(m_out->location.size());
      std::array<Surface_point, 2> loc;
      loc[0] = Tri::reduce(input(0), Surface_point::edge(a.E, a.t0 + la * (a.t1 - a.t0)));
      loc[1] = Tri::reduce(input(1), Surface_point::edge(b.E, b.t0 + mu * (b.t1 - b.t0)));
      m_out->location.push_back(loc);
      m_out->kind.push_back(Overlay_data::AB_CROSSING);
      m_out->intrinsic_vertex.push_back(-1);
    }
    // the crossings of every chord (CSR), ordered along it by the nesting of the crossing chords
    const int nc = int(m_chords.size());
    m_cross_offsets.assign(nc + 1, 0);
    for(const Crossing& X : m_crossings) {
      ++m_cross_offsets[X.chord_a + 1];
      ++m_cross_offsets[X.chord_b + 1];
    }
    for(int c = 0; c < nc; ++c)
      m_cross_offsets[c + 1] += m_cross_offsets[c];
    m_cross_list.resize(2 * std::size_t(nx));
    m_fill.assign(m_cross_offsets.begin(), m_cross_offsets.end() - 1);
    for(int x = 0; x < nx; ++x) {
      m_cross_list[m_fill[m_crossings[x].chord_a]++] = x;
      m_cross_list[m_fill[m_crossings[x].chord_b]++] = x;
    }
    auto cross_begin = [&](int c) { return m_cross_list.begin() + m_cross_offsets[c]; };
    auto cross_end = [&](int c) { return m_cross_list.begin() + m_cross_offsets[c + 1]; };
    for(int ci = 0; ci < nc; ++ci) {
      const Chord& c = m_chords[ci];
      if(m_cross_offsets[ci + 1] - m_cross_offsets[ci] < 2)
        continue;
      auto key = [&](int x) {
        const Crossing& X = m_crossings[x];
        const Chord& o = m_chords[c.side == 0 ? X.chord_b : X.chord_a];
        const bool o0_right = inside(o.b0, c.b0, c.b1);
        const int right = o0_right ? o.b0 : o.b1, left = o0_right ? o.b1 : o.b0;
        return std::make_pair(cyc(right - c.b0, m), cyc(c.b0 - left, m));
      };
      std::sort(cross_begin(ci), cross_end(ci), [&](int x, int y) { return key(x) < key(y); });
    }
    // record the chords for the edge images
    for(int ci = 0; ci < nc; ++ci) {
      const Chord& c = m_chords[ci];
      std::vector<int>& cv = m_chord_vertices[c.side];
      const int begin = int(cv.size());
      cv.push_back(m_border[c.b0].vertex);
      for(auto it = cross_begin(ci); it != cross_end(ci); ++it)
        cv.push_back(m_crossings[*it].vertex);
      cv.push_back(m_border[c.b1].vertex);
      m_stored_chords[c.side].push_back(Stored_chord{c.E, c.t0, begin, int(cv.size())});
    }
    if(m_edge_images_only)
      return true;
    // ---- planar graph: nodes 0..m-1 border, m..m+nx-1 crossings
    const int nn = m + nx;
    m_darts.clear();
    auto add_edge = [&](int u, int v, int kind_uv, int kind_vu, int chord, int piece) {
      const int d = int(m_darts.size());
      m_darts.push_back(Dart{u, v, d + 1, kind_uv, chord, piece});
      m_darts.push_back(Dart{v, u, d, kind_vu, chord, piece});
    };
    for(int b = 0; b < m; ++b)
      add_edge(b, cyc(b + 1, m), 0, 1, -1, b);
    for(int c = 0; c < int(m_chords.size()); ++c) {
      const Chord& C = m_chords[c];
      int prev = C.b0;
      for(auto it = cross_begin(c); it != cross_end(c); ++it) {
        const int x = *it;
        add_edge(prev, m + x, 2, 3, c, -1);
        prev = m + x;
      }
      add_edge(prev, C.b1, 2, 3, c, -1);
    }
    // rotation system: CCW order of the darts leaving each node
    m_rot_offsets.assign(nn + 1, 0);
    for(const Dart& d : m_darts)
      ++m_rot_offsets[d.from + 1];
    for(int u = 0; u < nn; ++u)
      m_rot_offsets[u + 1] += m_rot_offsets[u];
    m_rot.assign(m_darts.size(), -1);
    m_fill.assign(m_rot_offsets.begin(), m_rot_offsets.end() - 1);
    for(int d = 0; d < int(m_darts.size()); ++d)
      m_rot[m_fill[m_darts[d].from]++] = d;
    // the other end of a chord dart leaving border node b
    auto far_end = [&](int d) {
      const Chord& C = m_chords[m_darts[d].chord];
      return m_darts[d].kind == 2 ? C.b1 : C.b0;
    };
    for(int u = 0; u < nn; ++u) {
      int* first = m_rot.data() + m_rot_offsets[u];
      int* last = m_rot.data() + m_rot_offsets[u + 1];
      if(u < m) {
        // forward border dart, chords by the ccw position of their far end, backward dart
        auto rank = [&](int d) {
          const Dart& D = m_darts[d];
          if(D.kind == 0)
            return -1;
          if(D.kind == 1)
            return m + 1;
          return cyc(far_end(d) - u, m);
        };
        std::sort(first, last, [&](int x, int y) { return rank(x) < rank(y); });
      } else {
        // crossing of chord a (side 0) and b (side 1): a forward, b toward a's left, a
        // backward, b toward a's right
        const Crossing& X = m_crossings[u - m];
        const Chord& a = m_chords[X.chord_a];
        const Chord& b = m_chords[X.chord_b];
        const bool b0_right = inside(b.b0, a.b0, a.b1);
        auto rank = [&](int d) {
          const Dart& D = m_darts[d];
          if(D.chord == X.chord_a)
            return D.kind == 2 ? 0 : 2;
          // b's darts: kind 2 goes toward b.b1
          const bool toward_b1 = D.kind == 2;
          const bool toward_left = b0_right ? toward_b1 : !toward_b1;
          return toward_left ? 1 : 3;
        };
        if(last - first != 4)
          return fail(message, "a crossing of the overlay does not have four sides");
        std::sort(first, last, [&](int x, int y) { return rank(x) < rank(y); });
      }
    }
    m_pos.assign(m_darts.size(), 0);
    for(int u = 0; u < nn; ++u)
      for(int k = m_rot_offsets[u]; k < m_rot_offsets[u + 1]; ++k)
        m_pos[m_rot[k]] = k;
    auto next = [&](int d) {
      const int t = m_darts[d].twin;
      const int u = m_darts[t].from;
      const int lo = m_rot_offsets[u], deg = m_rot_offsets[u + 1] - lo;
      return m_rot[lo + cyc(m_pos[t] - lo - 1, deg)];
    };
    // ---- face walk
    m_visited.assign(m_darts.size(), 0);
    const int max_steps = int(m_darts.size());
    for(int d0 = 0; d0 < int(m_darts.size()); ++d0) {
      if(m_visited[d0] || m_darts[d0].kind == 1)
        continue;
      m_poly.clear();
      int d = d0, steps = 0;
      do {
        if(m_darts[d].kind == 1 || m_visited[d] || ++steps > max_steps)
          return fail(message, "the overlay polygons of an intrinsic face do not close");
        m_visited[d] = 1;
        m_poly.push_back(d);
        d = next(d);
      } while(d != d0);
      if(!emit_polygon(f, m, message))
        return false;
    }
    return true;
  }

  // chords of side P in the current face
  bool find_chords(int P, std::string& message) {
    const int m = int(m_border.size());
    m_items.clear();
    for(int b = 0; b < m; ++b)
      if(m_border[b].corner < 0 && m_border[b].side == P)
        m_items.push_back(Item{m_border[b].E, m_border[b].t, b, m_border[b].dir});
    if(m_items.empty())
      return true;
    // corners lying on one of the input edges seen
    const std::size_t n_events = m_items.size();
    m_edges_seen.clear();
    for(std::size_t k = 0; k < n_events; ++k)
      m_edges_seen.push_back(m_items[k].E);
    std::sort(m_edges_seen.begin(), m_edges_seen.end());
    m_edges_seen.erase(std::unique(m_edges_seen.begin(), m_edges_seen.end()), m_edges_seen.end());
    for(int b = 0; b < m; ++b) {
      if(m_border[b].corner < 0)
        continue;
      const Surface_point& loc = m_out->location[m_border[b].vertex][P];
      for(int E : m_edges_seen)
        if(std::optional<double> t = parameter_near_input_edge(input(P), loc, E))
          m_items.push_back(Item{E, *t, b, 0});
    }
    std::sort(m_items.begin(), m_items.end(),
              [](const Item& x, const Item& y) { return x.E != y.E ? x.E < y.E : x.t < y.t; });
    auto bad = [&]() {
      return fail(message, "an input edge enters an intrinsic face without leaving it "
                           "(inconsistent crossings)");
    };
    // per input edge: with one entering and one leaving event (the usual case, also when the
    // two crossings are within rounding of each other near a corner) they pair whatever their
    // parameters; a single event pairs with a corner on the edge; otherwise the parameter
    // order along the edge decides
    for(std::size_t g0 = 0; g0 < m_items.size();) {
      std::size_t g1 = g0;
      int n_plus = 0, n_minus = 0;
      while(g1 < m_items.size() && m_items[g1].E == m_items[g0].E) {
        n_plus += m_items[g1].dir == +1;
        n_minus += m_items[g1].dir == -1;
        ++g1;
      }
      const int E = m_items[g0].E;
      if(n_plus == 1 && n_minus == 1) {
        const Item *in = nullptr, *out = nullptr;
        for(std::size_t k = g0; k < g1; ++k) {
          if(m_items[k].dir == +1)
            in = &m_items[k];
          else if(m_items[k].dir == -1)
            out = &m_items[k];
        }
        m_chords.push_back(Chord{P, E, in->b, out->b, in->t, out->t});
      } else if(n_plus + n_minus == 1) {
        const Item* x = nullptr;
        for(std::size_t k = g0; k < g1; ++k)
          if(m_items[k].dir != 0)
            x = &m_items[k];
        // the corner next to the event in the direction the edge goes into the face, or the
        // nearest corner if rounding put all corners on the other side. A straight input edge
        // through a corner cannot cross a side at that corner anywhere but at the corner itself,
        // so the corner opposite the event's side comes first: an event within rounding of a
        // corner of its own side (a vertex within rounding of the input edge, whose trace
        // crosses the edge at once) would otherwise pair with that corner, a chord of no length
        // that puts the region next to it in the wrong input face.
        const int x_side = m_border[x->b].f_side;
        const auto opposite = [&](const Item& c) {
          const int k = m_border[c.b].corner;
          return k != x_side && k != (x_side + 1) % 3;
        };
        const Item* best = nullptr;
        double best_gap = 0;
        bool best_ahead = false, best_opposite = false;
        for(std::size_t k = g0; k < g1; ++k) {
          const Item& c = m_items[k];
          if(c.dir != 0)
            continue;
          const double gap = (c.t - x->t) * x->dir;
          const bool ahead = gap > 0, opp = opposite(c);
          const bool better =
              !best || (opp && !best_opposite) ||
              (opp == best_opposite &&
               ((ahead && !best_ahead) || (ahead == best_ahead && std::abs(gap) < best_gap)));
          if(better) {
            best = &c;
            best_gap = std::abs(gap);
            best_ahead = ahead;
            best_opposite = opp;
          }
        }
        if(!best)
          return bad();
        if(x->dir == +1)
          m_chords.push_back(Chord{P, E, x->b, best->b, x->t, best->t});
        else
          m_chords.push_back(Chord{P, E, best->b, x->b, best->t, x->t});
      } else {
        for(std::size_t k = g0; k < g1; ++k) {
          const Item& it = m_items[k];
          if(it.dir == +1) {
            if(k + 1 >= g1 || m_items[k + 1].dir == +1)
              return bad();
            const Item& o = m_items[k + 1];
            m_chords.push_back(Chord{P, E, it.b, o.b, it.t, o.t});
          } else if(it.dir == -1) {
            if(k == g0 || m_items[k - 1].dir == -1)
              return bad();
            const Item& o = m_items[k - 1];
            if(o.dir == 0)
              m_chords.push_back(Chord{P, E, o.b, it.b, o.t, it.t});
          }
        }
      }
      g0 = g1;
    }
    return true;
  }

  // the input face of side P containing the region left of dart d, or null if d does not tell
  int face_left_of(int d, int P) const {
    const Dart& D = m_darts[d];
    if(D.kind == 2 || D.kind == 3) {
      const Chord& C = m_chords[D.chord];
      if(C.side != P)
        return null_index;
      return input(P).face(D.kind == 2 ? 2 * C.E : 2 * C.E + 1);
    }
    // forward border piece starting at border position D.piece
    const Border_item& it = m_border[D.piece];
    const int i = it.f_side;
    const int h = m_face_halfedges[i];
    const int e = h >> 1;
    const Side_trace& st = m_side[P][e];
    if(st.along) {
      // the input halfedge along h has f on its left
      const bool along_canonical_e = st.along->t_target > st.along->t_source;
      const bool h_canonical = (h & 1) == 0;
      const int E = st.along->input_edge;
      return input(P).face(along_canonical_e == h_canonical ? 2 * E : 2 * E + 1);
    }
    // number of P-events of e before the piece, in e's canonical order
    const int b = m_event_offsets[e], n = m_event_offsets[e + 1] - b;
    int lower; // merged index of the last event at or before the piece start, canonical order
    if(h & 1) {
      // traversing against the canonical order: the piece [item, next item] corresponds to
      // canonical interval [merged(next), merged(item)]
      lower = it.corner >= 0 ? n - 1 : it.merged - 1;
    } else {
      lower = it.corner >= 0 ? -1 : it.merged;
    }
    // P-events among merged[0..lower]
    int g;
    if(lower < 0)
      g = 0;
    else {
      const Event& x = m_events[b + lower];
      g = x.gap[P]; // events of P before x, +1 if x itself is of side P
    }
    if(g >= int(st.gap_face.size()))
      return null_index;
    return st.gap_face[g];
  }

  bool emit_polygon(int f, int m, std::string& message) {
    Overlay_data& out = *m_out;
    // A region bounded by two darts joins the same two nodes by two straight segments in the
    // layout of the face (a chord and a border piece, or chords of both sides): it has no area.
    // It arises where an input edge runs along an intrinsic edge or through a corner and the
    // traces put a crossing within rounding of the corner. It is not emitted: its two sides
    // then bound the polygons on either side, which Euler::add_face glues along the vertex pair.
    if(m_poly.size() == 2) {
      const Dart& d0 = m_darts[m_poly[0]];
      const Dart& d1 = m_darts[m_poly[1]];
      if(d0.from == d1.to && d0.to == d1.from) {
        ++m_out->skipped_digons;
        return true;
      }
    }
    if(m_poly.size() < 3)
      return fail(message, "an overlay polygon has fewer than three corners");
    std::array<int, 2> face{{null_index, null_index}};
    for(int P = 0; P < 2; ++P)
      for(int d : m_poly) {
        const int g = face_left_of(d, P);
        if(g == null_index)
          continue;
        if(face[P] == null_index)
          face[P] = g;
        else if(face[P] != g)
          return fail(message, "an overlay polygon lies in two input faces");
      }
    if(face[0] == null_index || face[1] == null_index)
      return fail(message, "an overlay polygon has no input face");
    for(int d : m_poly) {
      const int u = m_darts[d].from;
      const int w = u < m ? m_border[u].vertex : m_crossings[u - m].vertex;
      std::array<double, 3> bary;
      for(int P = 0; P < 2; ++P)
        if(!express_in_face(input(P), out.location[w][P], face[P], bary))
          return fail(message, "an overlay vertex is not on the input face of its polygon");
      out.corner_vertex.push_back(w);
    }
    out.polygon_offsets.push_back(int(out.corner_vertex.size()));
    out.polygon_input_face.push_back(face);
    out.polygon_intrinsic_face.push_back(f);
    return true;
  }

  // ================================================================ point location, edge images
  bool build_point_location(std::string&) {
    Overlay_data& out = *m_out;
    for(int P = 0; P < 2; ++P) {
      const int nf = input(P).faces_capacity();
      std::vector<int>& off = out.face_polygon_offsets[P];
      std::vector<int>& pol = out.face_polygons[P];
      off.assign(nf + 1, 0);
      for(const std::array<int, 2>& fp : out.polygon_input_face)
        ++off[fp[P] + 1];
      for(int f = 0; f < nf; ++f)
        off[f + 1] += off[f];
      pol.assign(out.polygon_input_face.size(), -1);
      std::vector<int> fill(off.begin(), off.end() - 1);
      for(int p = 0; p < out.number_of_polygons(); ++p)
        pol[fill[out.polygon_input_face[p][P]]++] = p;
    }
    return true;
  }

  struct Piece
  {
    int E;
    double t0;
    int begin, end; // range in m_piece_vertices, ordered by growing t
  };

  bool build_edge_images(std::string& message) {
    Overlay_data& out = *m_out;
    const Triangulation& T = m_sp[0]->intrinsic();
    for(int P = 0; P < 2; ++P) {
      std::vector<Piece> pieces;
      // the chords recorded by build_face
      for(const Stored_chord& c : m_stored_chords[P])
        pieces.push_back(Piece{c.E, c.t0, c.begin, c.end});
      // intrinsic edges along input edges of P: corners and events of the other side
      for(int e = 0; e < T.edges_capacity(); ++e) {
        if(!T.edge_alive(e) || !m_side[P][e].along)
          continue;
        const Input_edge_segment& seg = *m_side[P][e].along;
        const int begin = int(m_chord_vertices[P].size());
        std::vector<int>& cv = m_chord_vertices[P];
        cv.push_back(T.source(2 * e));
        for(int k = m_event_offsets[e]; k < m_event_offsets[e + 1]; ++k)
          cv.push_back(m_first_event_vertex + k);
        cv.push_back(T.target(2 * e));
        if(seg.t_target < seg.t_source)
          std::reverse(cv.begin() + begin, cv.end());
        pieces.push_back(
            Piece{seg.input_edge, std::min(seg.t_source, seg.t_target), begin, int(cv.size())});
      }
      std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) {
        return x.E != y.E ? x.E < y.E : x.t0 < y.t0;
      });
      const Triangulation& I = input(P);
      const int nE = I.edges_capacity();
      std::vector<int>& off = out.edge_image_offsets[P];
      std::vector<int>& img = out.edge_image_vertices[P];
      off.assign(nE + 1, 0);
      img.clear();
      std::size_t k = 0;
      const std::vector<int>& cv = m_chord_vertices[P];
      for(int E = 0; E < nE; ++E) {
        off[E] = int(img.size());
        if(!I.edge_alive(E))
          continue;
        bool first = true;
        for(; k < pieces.size() && pieces[k].E == E; ++k) {
          // Pieces with equal parameters (an input edge through a corner of an intrinsic face
          // within rounding gives pieces of no length there) sort in any order: the piece that
          // continues the image (the first: that starts at the edge's source) is taken.
          const auto continues = [&](const Piece& pc) {
            if(!first)
              return img.back() == cv[pc.begin];
            const Surface_point& s = out.location[cv[pc.begin]][P];
            return s.is_vertex() && s.element == I.source(2 * E);
          };
          if(!continues(pieces[k]))
            for(std::size_t j = k + 1; j < pieces.size() && pieces[j].E == E; ++j)
              if(continues(pieces[j])) {
                std::swap(pieces[k], pieces[j]);
                break;
              }
          const Piece& pc = pieces[k];
          if(!first && img.back() != cv[pc.begin])
            return fail(message, "the image of an input edge is not connected");
          for(int i = pc.begin + (first ? 0 : 1); i < pc.end; ++i)
            img.push_back(cv[i]);
          first = false;
        }
        if(first)
          return fail(message, "an input edge has no image");
        const Surface_point a = out.location[img[off[E]]][P];
        const Surface_point b = out.location[img.back()][P];
        if(!(a.is_vertex() && a.element == I.source(2 * E) && b.is_vertex() &&
             b.element == I.target(2 * E)))
          return fail(message, "the image of an input edge does not join its endpoints");
      }
      off[nE] = int(img.size());
    }
    return true;
  }

  // a chord recorded for the edge images: its vertices are m_chord_vertices[side][begin, end)
  struct Stored_chord
  {
    int E;
    double t0;
    int begin, end;
  };

  std::array<const Tri*, 2> m_sp;
  bool m_edge_images_only = false;
  const std::vector<int>& m_vertex_b;
  const std::vector<int>& m_halfedge_b;
  Overlay_data* m_out = nullptr;

  std::vector<int> m_event_offsets;
  std::vector<Event> m_events;
  int m_first_event_vertex = 0;
  std::array<std::vector<Side_trace>, 2> m_side;

  // per face scratch
  std::vector<Border_item> m_border;
  std::vector<Chord> m_chords;
  std::vector<Crossing> m_crossings;
  std::vector<Dart> m_darts;
  std::vector<int> m_rot_offsets, m_rot, m_pos, m_fill;
  std::vector<int> m_cross_offsets, m_cross_list; // per chord: its crossings, in order
  std::vector<char> m_visited;
  std::vector<int> m_poly;
  std::array<int, 3> m_face_halfedges{{0, 0, 0}};

  // an end candidate of a chord: an event on the border, or a corner on the input edge
  struct Item
  {
    int E;
    double t;
    int b;   // border position
    int dir; // +1 / -1 for an event (see Border_item), 0 for a corner
  };
  std::vector<Item> m_items;
  std::vector<int> m_edges_seen;

  // edge images
  std::array<std::vector<Stored_chord>, 2> m_stored_chords;
  std::array<std::vector<int>, 2> m_chord_vertices;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CORE_H
