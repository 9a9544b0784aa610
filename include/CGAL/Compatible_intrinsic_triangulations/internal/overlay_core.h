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
//
// Overlay_builder keeps its state and declares its stages here; the stages are defined in one
// header per step, included at the end: overlay_events.h (1), overlay_chords.h (2),
// overlay_face.h (3 and the planar graph of 4), overlay_polygons.h (the polygons of 4 and the
// point location), overlay_edge_images.h (5). The result, Overlay_data, is in overlay_data.h.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_types.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_data.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// builds an Overlay_data from two compatible signpost triangulations
///
/// `corresponding_vertex[v]`: the vertex of B's intrinsic mesh corresponding to vertex v of A's;
/// `corresponding_halfedge[h]`: the halfedge of B corresponding to halfedge h of A (same
/// source and target), for every live halfedge.
template <class Layout>
class Overlay_builder
{
public:
  typedef Signpost_core<Layout> Tri;

  Overlay_builder(const Tri& a,
                  const Tri& b,
                  const std::vector<int>& corresponding_vertex,
                  const std::vector<int>& corresponding_halfedge)
    : m_sp{{&a, &b}}
    , m_vertex_b(corresponding_vertex)
    , m_halfedge_b(corresponding_halfedge) {}

  /// The order of an A-crossing and a B-crossing along one intrinsic edge when their arc-length
  /// parameters are within `window` of each other. The two parameters come from traces on
  /// different surfaces, so no common layout exists and no predicate can order them: they are
  /// compared as numbers. The package's rule is the default, `window` 0 and A first: only
  /// exact ties are ties, and they put A's crossing first. The other settings exist so that a
  /// test can show that the other answer to a (near-)tie gives a valid tiling as well.
  void set_tie_rule(double window, bool b_first) {
    m_tie_window = window;
    m_b_first_on_ties = b_first;
  }
  /// the number of (A-crossing, B-crossing) pairs met within the tie window by the last build
  int number_of_ties() const { return m_ties; }

  /// builds the overlay; on failure returns an error code and sets `message`. With
  /// `edge_images_only`, only the vertices (with the crossings inside intrinsic faces) and the
  /// edge images are built, the same as in the whole overlay: no polygons, no point location
  /// (the optimizer's preconditioner needs no more).
  Error_code build(Overlay_data& out, std::string& message, bool edge_images_only = false) {
    m_edge_images_only = edge_images_only;
    m_ties = 0;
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

  // an end candidate of a chord: an event on the border, or a corner on the input edge
  struct Item
  {
    int E;
    double t;
    int b;   // border position
    int dir; // +1 / -1 for an event (see Border_item), 0 for a corner
  };

  // ================================================================ edge images
  // a chord recorded for the edge images: its vertices are m_chord_vertices[side][begin, end)
  struct Stored_chord
  {
    int E;
    double t0;
    int begin, end;
  };
  struct Piece
  {
    int E;
    double t0;
    int begin, end; // range in m_chord_vertices, ordered by growing t
  };

  const Triangulation& input(int side) const { return m_sp[side]->input(); }

  bool fail(std::string& message, const std::string& what) {
    message = what;
    return false;
  }

  static int cyc(int x, int m) { return ((x % m) + m) % m; }

  // ================================================================ the stages
  // ---- 1. events on intrinsic edges (overlay_events.h)
  // traces every intrinsic edge on both sides and merges the events by arc length
  bool collect_events(std::string& message);
  // the intrinsic vertices as the first overlay vertices, and empty event lists
  void add_intrinsic_vertices();
  // traces intrinsic edge e on side s: its path (in A's canonical direction), the arc-length
  // fraction of every path point, its trace gaps and its events
  bool trace_edge(int e,
                  int s,
                  std::vector<Surface_point>& path,
                  std::vector<double>& cum,
                  std::vector<Event>& ev,
                  std::vector<double>& path_s,
                  std::string& message);
  // merges the events of both sides of intrinsic edge e by s and makes them overlay vertices
  void merge_events(int e,
                    const std::array<std::vector<Event>, 2>& ev,
                    const std::array<std::vector<Surface_point>, 2>& paths,
                    const std::array<std::vector<double>, 2>& path_s);
  // replaces the approximate end of a trace toward a face-point target `dst` by `dst` itself
  static void end_trace_at_face_point(const Triangulation& I,
                                      const Tri& S,
                                      std::vector<Surface_point>& path,
                                      const Surface_point& dst);
  // the point at arc-length fraction s of intrinsic edge e on side P, inside trace gap g
  // (between path points g and g+1; for an event of side P itself g is its own path index)
  Surface_point point_at(int P,
                         int e,
                         const std::vector<Surface_point>& path,
                         const std::vector<double>& ps,
                         int g,
                         double s) const;

  // ---- 2. chords in one face (overlay_chords.h)
  // chords of side P in the current face
  bool find_chords(int P, std::string& message);
  // the chord ends of side P: its events on the border of f, and the corners of f on the input
  // edges of these events, sorted by input edge and parameter
  void collect_chord_ends(int P);
  // pairs the only event of an input edge in [g0, g1) of the chord ends with a corner on the edge
  bool pair_single_event(int P, std::size_t g0, std::size_t g1);
  // pairs the chord ends of an input edge in [g0, g1) by their order along the edge
  bool pair_by_parameter(int P, std::size_t g0, std::size_t g1);
  bool inconsistent_chords(std::string& message);

  // ---- 3, 4. crossings and the planar graph of one face (overlay_face.h)
  bool build_face(int f, std::string& message);
  // the corners of f and the events on its sides, counterclockwise from the source of its first
  // halfedge
  void collect_border(int f);
  // x in the open ccw interval (from, to) of border positions
  bool inside(int x, int from, int to) const;
  // the pairs of chords of both sides whose ends interleave along the border
  void find_crossings();
  // the position of every crossing in f's layout on A and its overlay vertex
  void place_crossings();
  // the crossings of every chord (CSR), ordered along it by the nesting of the crossing chords
  void order_crossings_along_chords();
  std::vector<int>::iterator cross_begin(int c) {
    return m_cross_list.begin() + m_cross_offsets[c];
  }
  std::vector<int>::iterator cross_end(int c) {
    return m_cross_list.begin() + m_cross_offsets[c + 1];
  }
  // the chords with their vertices, for the edge images
  void record_chords();
  // the planar graph of f: darts of the border pieces and of the chord pieces
  void build_darts();
  // the counterclockwise order of the darts leaving each node, and every dart's position in it
  bool build_rotation_system(std::string& message);
  // the next dart along the face left of dart d
  int next_dart(int d) const;
  // the face walk: every polygon of f
  bool walk_polygons(int f, std::string& message);

  // ---- 4. polygons, point location (overlay_polygons.h)
  // the input face of side P containing the region left of dart d, or null if d does not tell
  int face_left_of(int d, int P) const;
  bool emit_polygon(int f, int m, std::string& message);
  bool build_point_location(std::string&);

  // ---- 5. edge images (overlay_edge_images.h)
  bool build_edge_images(std::string& message);

  // ================================================================ state
  std::array<const Tri*, 2> m_sp;
  bool m_edge_images_only = false;
  double m_tie_window = 0;        // see set_tie_rule()
  bool m_b_first_on_ties = false; // see set_tie_rule()
  int m_ties = 0;                 // pairs met within the tie window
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
  std::vector<Item> m_items;
  std::vector<int> m_edges_seen;

  // edge images
  std::array<std::vector<Stored_chord>, 2> m_stored_chords;
  std::array<std::vector<int>, 2> m_chord_vertices;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

// the stages of Overlay_builder, one header per step of the construction
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_chords.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_edge_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_events.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_face.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_polygons.h>

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_CORE_H
