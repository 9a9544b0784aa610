// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CORE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CORE_H

// CIT generation (paper Sec. 4, Appendix A) on two Signpost_core triangulations, independent of
// the CGAL mesh type.
//
// Vertex identity: every intrinsic vertex carries an id shared with its counterpart on the other
// model. A's input vertex a has id a, B's input vertex b has id nA + b, a merged pair (a, b) has
// id nA + nB + a * nB + b. (Unlike the reference, equal vertex counts are fine.)
// Correspondence is maintained incrementally: per model, a hash map id -> vertex and a hash map
// {id, id} -> edge, updated around every flip, collapse and split, so that "is this edge
// compatible" and "the partner of this edge" are O(1).
//
// This header holds the class: its state, the ids and correspondence maps, flips, state I/O and
// orientation, and the declarations of the stages. Each stage is defined in a header of its own,
// included at the end of this one (cit_insertion.h, cit_merge.h, cit_flip_to_compatible.h,
// cit_flat_polygons.h, cit_patches.h, cit_merge_patterns.h, cit_split_merged_vertices.h,
// cit_connectivity_flips.h, cit_incremental_moves.h, cit_energy.h).

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Initialization_statistics.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/id_hash_map.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

typedef Compatible_intrinsic_triangulations::Initialization_statistics Cit_statistics;

template <class Layout>
class Cit_core
{
public:
  typedef Signpost_core<Layout> Tri;
  typedef std::pair<Vertex_id, Vertex_id> Key;

  /// the two triangulations (owned by the public class, which re-points them after a copy)
  struct Tri_refs
  {
    std::array<Tri*, 2> p{{nullptr, nullptr}};
    Tri& operator[](int s) const { return *p[s]; }
  };
  Tri_refs tri;
  std::array<std::vector<Vertex_id>, 2> id;
  std::array<Id_map, 2> vertex_of;
  std::array<Id_pair_map, 2> edge_of;
  std::array<int, 2> n{{0, 0}};
  std::array<std::vector<char>, 2> anchor; // per input vertex of the model
  /// per input vertex: its counterpart on the other model was moved off its image by a merge
  /// (and split again)
  std::array<std::vector<char>, 2> moved;
  std::array<double, 2> area_scale{{1, 1}}; // 1 / sqrt(total area)
  Cit_statistics stats;
  double flip_eps = 1e-6;
  /// the merge patterns count a patch corner whose normalized angle is below pi by less than
  /// this as reflex (see is_reflex)
  double straight_angle_tolerance = 1e-9;
  double snap_threshold = 0.005;
  /// a relocated vertex's spokes must trace to a face-point endpoint within this fraction of
  /// their length (relocate_images)
  double relocation_trace_tolerance = 1e-9;
  bool valid = false;

  // ------------------------------------------------------------------ ids
  Vertex_id plain_id(int side, int i) const {
    return side == 0 ? Vertex_id(i) : Vertex_id(n[0]) + i;
  }
  Vertex_id merged_id(int a, int b) const {
    return Vertex_id(n[0]) + n[1] + Vertex_id(a) * n[1] + b;
  }
  bool is_merged_id(Vertex_id x) const { return x >= Vertex_id(n[0]) + n[1]; }
  /// the A input vertex and the B input vertex of a merged id
  std::pair<int, int> decode_merged(Vertex_id x) const {
    const Vertex_id r = x - n[0] - n[1];
    return {int(r / n[1]), int(r % n[1])};
  }
  bool is_merged(int side, int v) const { return is_merged_id(id[side][v]); }
  bool is_anchor(int side, int v) const {
    return v < n[side] && is_merged(side, v) && anchor[side][v];
  }
  /// original on its own model and not merged with a vertex of the other model
  bool is_plain_original(int side, int v) const { return v < n[side] && !is_merged(side, v); }

  Key key_of(Vertex_id a, Vertex_id b) const { return a < b ? Key(a, b) : Key(b, a); }
  Key edge_key(int side, int e) const {
    const Triangulation& T = tri[side].intrinsic();
    return key_of(id[side][T.source(2 * e)], id[side][T.target(2 * e)]);
  }
  const Triangulation& T(int side) const { return tri[side].intrinsic(); }

  // ------------------------------------------------------------------ correspondence maps
  void register_vertex(int side, int v) { vertex_of[side][id[side][v]] = v; }
  /// per edge: its partner on the other side (or null), kept current with the maps so that
  /// compatibility tests are an array access
  std::array<std::vector<int>, 2> partner;

  void register_edge(int side, int e) {
    const Key k = edge_key(side, e);
    edge_of[side][k] = e;
    if(int(partner[side].size()) <= e)
      partner[side].resize(T(side).edges_capacity(), null_index);
    auto it = edge_of[1 - side].find(k);
    const int other = it == edge_of[1 - side].end() ? null_index : it->second;
    partner[side][e] = other;
    if(other != null_index) {
      if(int(partner[1 - side].size()) <= other)
        partner[1 - side].resize(T(1 - side).edges_capacity(), null_index);
      partner[1 - side][other] = e;
    }
  }
  void unregister_edge(int side, int e) {
    auto it = edge_of[side].find(edge_key(side, e));
    if(it != edge_of[side].end() && it->second == e)
      edge_of[side].erase(it);
    if(e < int(partner[side].size()) && partner[side][e] != null_index) {
      partner[1 - side][partner[side][e]] = null_index;
      partner[side][e] = null_index;
    }
  }
  /// rebuilds the id and edge maps and the partners of both sides from scratch
  void rebuild_maps() {
    for(int side = 0; side < 2; ++side) {
      vertex_of[side].clear();
      vertex_of[side].reserve(std::size_t(T(side).number_of_vertices()));
      edge_of[side].clear();
      edge_of[side].reserve(std::size_t(T(side).number_of_edges()));
      partner[side].assign(T(side).edges_capacity(), null_index);
      const Triangulation& t = T(side);
      for(int v = 0; v < t.vertices_capacity(); ++v)
        if(t.vertex_alive(v))
          register_vertex(side, v);
      for(int e = 0; e < t.edges_capacity(); ++e)
        if(t.edge_alive(e))
          edge_of[side][edge_key(side, e)] = e;
    }
    for(int e = 0; e < T(0).edges_capacity(); ++e)
      if(T(0).edge_alive(e)) {
        auto it = edge_of[1].find(edge_key(0, e));
        if(it != edge_of[1].end()) {
          partner[0][e] = it->second;
          partner[1][it->second] = e;
        }
      }
  }
  /// the edge of `side` joining the vertices with ids a and b, or null
  int edge_between_ids(int side, Vertex_id a, Vertex_id b) const {
    auto it = edge_of[side].find(key_of(a, b));
    return it == edge_of[side].end() ? null_index : it->second;
  }
  int partner_edge(int side, int e) const {
    return e < int(partner[side].size()) ? partner[side][e] : null_index;
  }

  bool is_compatible(int side, int e) const { return partner_edge(side, e) != null_index; }
  /// the halfedge of the other model running between the corresponding vertices, or null
  int partner_halfedge(int side, int h) const {
    const int e = partner_edge(side, h >> 1);
    if(e == null_index)
      return null_index;
    const Vertex_id s = id[side][T(side).source(h)];
    return id[1 - side][T(1 - side).source(2 * e)] == s ? 2 * e : 2 * e + 1;
  }
  /// the partner halfedges of the three halfedges of face f of `side`, in the face's order;
  /// false if one of them has none
  bool partner_halfedges(int side, int f, std::array<int, 3>& g) const {
    const std::array<int, 3> h = T(side).face_halfedges(f);
    for(int i = 0; i < 3; ++i)
      if((g[i] = partner_halfedge(side, h[i])) == null_index)
        return false;
    return true;
  }
  /// whether the partners of face f's halfedges form a face of the other model, in the same order
  bool is_face_compatible(int side, int f) const {
    std::array<int, 3> g;
    if(!partner_halfedges(side, f, g))
      return false;
    const Triangulation& U = T(1 - side);
    return U.next(g[0]) == g[1] && U.next(g[1]) == g[2];
  }
  /// whether the id and edge maps describe the current triangulations exactly
  bool maps_consistent() const {
    for(int s = 0; s < 2; ++s) {
      const Triangulation& t = T(s);
      if(int(vertex_of[s].size()) != t.number_of_vertices() ||
         int(edge_of[s].size()) != t.number_of_edges())
        return false;
      for(int v = 0; v < t.vertices_capacity(); ++v)
        if(t.vertex_alive(v)) {
          auto it = vertex_of[s].find(id[s][v]);
          if(it == vertex_of[s].end() || it->second != v)
            return false;
        }
      for(int e = 0; e < t.edges_capacity(); ++e)
        if(t.edge_alive(e)) {
          auto it = edge_of[s].find(edge_key(s, e));
          if(it == edge_of[s].end() || it->second != e)
            return false;
          auto ot = edge_of[1 - s].find(edge_key(s, e));
          const int other = ot == edge_of[1 - s].end() ? null_index : ot->second;
          if(partner_edge(s, e) != other)
            return false;
        }
    }
    return true;
  }

  /// whether some edge or some face of A has no partner with the same orientation
  bool needs_repair() const {
    if(count_incompatible_edges() > 0)
      return true;
    for(int f = 0; f < T(0).faces_capacity(); ++f)
      if(T(0).face_alive(f) && !is_face_compatible(0, f))
        return true;
    return false;
  }
  int count_incompatible_edges() const {
    int c = 0;
    for(int e = 0; e < T(0).edges_capacity(); ++e)
      if(T(0).edge_alive(e) && !is_compatible(0, e))
        ++c;
    return c;
  }
  Vertex_id opposite_id(int side, int h) const { return id[side][T(side).target(T(side).next(h))]; }
  Key opposite_key(int side, int e) const {
    return key_of(opposite_id(side, 2 * e), opposite_id(side, 2 * e + 1));
  }

  // ------------------------------------------------------------------ flips
  bool adjacent(int side, int u, int v) const {
    // the two stars walked together: the walk ends within the smaller one
    const Triangulation& t = T(side);
    const int hu0 = t.vertex_halfedge[u], hv0 = t.vertex_halfedge[v];
    int hu = hu0, hv = hv0;
    for(;;) {
      if(t.target(hu) == v || t.target(hv) == u)
        return true;
      hu = t.ccw(hu);
      hv = t.ccw(hv);
      if(hu == hu0 || hv == hv0)
        return false;
    }
  }
  /// the CIT flippability rule: geometric test, endpoint degrees >= 4, no duplicate edge
  bool flippable(int side, int e) const {
    const Triangulation& t = T(side);
    const int h = 2 * e;
    const int k = t.target(t.next(h)), l = t.target(t.next(h ^ 1));
    if(k == l || t.source(h) == t.target(h))
      return false;
    if(!t.degree_at_least(t.source(h), 4) || !t.degree_at_least(t.target(h), 4))
      return false;
    if(adjacent(side, k, l))
      return false;
    return tri[side].is_flippable(e, flip_eps);
  }
  long flip_counter = 0; // every flip made through do_flip()
  void do_flip(int side, int e) {
    ++flip_counter;
    unregister_edge(side, e);
    tri[side].flip(e);
    register_edge(side, e);
  }
  bool flip_if_flippable(int side, int e) {
    if(!flippable(side, e))
      return false;
    do_flip(side, e);
    return true;
  }

  // ------------------------------------------------------------------ collapse / split with maps
  void unregister_star(int side, int v);
  void register_star(int side, int v);
  /// degree guards of a collapse of edge e in `side`
  bool collapse_degrees_ok(int side, int h) const;
  /// link condition: u and w share exactly the two opposite vertices as neighbours
  bool link_condition(int side, int h) const;
  /// collapses A halfedge hA (original a -> inserted copy of b) and B halfedge hB (original b ->
  /// inserted copy of a) together; gives the kept vertices the merged id
  bool merge_pair(int hA, int hB);

  // ================================================================ stages
  /// inserts the images of `from`'s vertices into the other model; touches only that model's
  /// data (so that both directions may run at once), counting the insertions in `insertions`.
  /// With `separate`, an image that cannot be inserted (it coincides with another image or a
  /// merged vertex in double precision) is moved toward the centroid of its input face until it
  /// can; `images` then holds the moved image, and `separated` counts them
  Error_code insert_images(int from,
                           std::vector<Surface_point>& images,
                           bool separate,
                           std::string& message,
                           int& insertions,
                           int& separated);
  /// the fractions of an input face by which an image is moved toward its centroid when it
  /// cannot be inserted: `separation_tries` tries, from the first fraction, each
  /// `separation_growth` times the one before (1e-9 to about 0.134)
  static constexpr double separation_first_step = 1e-9;
  static constexpr double separation_growth = 8;
  static constexpr int separation_tries = 10;

  /// restricted intrinsic Delaunay flipping of one model (touches only its data); the flips
  int delaunay(int side) {
    return tri[side].flip_to_delaunay([&](int e) { return flippable(side, e); });
  }

  /// collapses compatible (original, inserted) edges whose inserted end lies within the snap
  /// threshold of the original vertex on its input mesh
  int merge_nearby_vertex_pairs();

  /// (largest coordinate >= 1 - snap, the corner of the largest coordinate is input vertex
  /// `orig`) for the location of inserted vertex v of `side`
  std::pair<bool, bool> near_vertex(int side, int v, int orig) const;

  // ------------------------------------------------------------------ FlipToCompatible
  int simple_flip();

  int simple_co_flip();

  /// the edge of `side` whose flip would join the vertices with ids (a, b), or null
  int edge_flipping_to(int side, Vertex_id a, Vertex_id b) const;

  int flip_compatible();

  /// compatible B edges by the ids of their two opposite vertices
  Id_pair_map compatible_edges_by_opposite(int side) const;

  /// DoubleFlipCompatible: two compatible pairs (e0, e1) whose flips in A and in B produce
  /// three new compatible pairs
  int double_flip_compatible();

  /// FlipToCompatible: runs the subroutines until none flips anything; returns the flips made
  int flip_to_compatible();

  // ------------------------------------------------------------------ other-metric flips
  /// whether incompatible edge e of `side` is locally Delaunay in the other model's chordal
  /// metric (true as well when a triangle of its quadrilateral is degenerate there); `cache`
  /// and `cached` hold the vertices' positions on the other model, filled on demand
  bool is_delaunay_in_other_metric(int side,
                                   int e,
                                   std::vector<std::array<double, 3>>& cache,
                                   std::vector<char>& cached) const;
  /// Lawson's flips of the incompatible edges of `side` toward the Delaunay triangulation in
  /// the other model's metric, flipping only where `side`'s own geometry allows; returns the
  /// flips made (cit_metric_flips.h)
  int flip_toward_other_metric(int side);

  /// flattened non-compatible polygon (a disk of non-compatible faces without interior vertex)
  struct Flat_polygon
  {
    std::vector<int> boundary;         // vertices in CCW order, starting at the smallest id
    std::vector<Vertex_id> ids;        // their ids
    std::vector<int> interior_edges;   // edges with both faces in the polygon
    std::unordered_map<int, Vec2> pos; // flat layout of every vertex
  };

  /// the flat polygons of `side`: components of non-compatible faces that contain an
  /// incompatible edge, have no interior vertex and one simple boundary loop
  std::vector<Flat_polygon> flat_polygons(int side) const;

  /// the smallest sine of the angle at which a fan apex of FlipFlatPolygon may see a boundary
  /// edge: the fan triangle (apex, edge) must be counterclockwise by the exact orientation
  /// predicate (validity) and have this sine at the apex (quality: the layout's doubles carry
  /// rounding errors of their own, so a nearly straight corner would give a sliver whose
  /// orientation the intrinsic lengths do not support)
  static constexpr double fan_apex_min_sine = 1e-5;

  /// whether boundary vertex k sees every boundary edge strictly counterclockwise (exact
  /// orientation predicates, and the margin `fan_apex_min_sine` as a quality bound)
  bool sees_whole_polygon(const Flat_polygon& F, std::size_t k) const;

  /// flips the interior edges of a polygon until they all end at vertex c; false if stuck. The
  /// flipped edges are appended to `flipped`, in order (flipping them again in reverse order
  /// restores the polygon's triangulation)
  bool fan_to(int side, const std::vector<int>& interior_edges, int c, std::vector<int>& flipped);

  /// FlipFlatPolygon: a non-compatible disk whose boundary agrees on both models is
  /// re-triangulated in both as a fan from a boundary vertex that sees the whole polygon in
  /// both flat layouts
  int flip_flat_polygons();

  // ------------------------------------------------------------------ incompatible patches
  struct Patch
  {
    int side = 0;
    std::vector<int> faces;
    std::vector<int> vertices, interior_vertices, boundary_vertices;
    std::vector<int> interior_edges, boundary_edges;
    std::vector<std::vector<int>> loops; // boundary halfedges with the patch on their left
    std::unordered_map<int, double> normalized_angle; // corner angles inside x 2 pi / angle sum
    bool contains_face(int f) const {
      return std::find(faces.begin(), faces.end(), f) != faces.end();
    }
    bool is_interior_vertex(int v) const {
      return std::find(interior_vertices.begin(), interior_vertices.end(), v) !=
             interior_vertices.end();
    }
    bool is_interior_edge(int e) const {
      return std::find(interior_edges.begin(), interior_edges.end(), e) != interior_edges.end();
    }
  };

  /// whether v is reflex in the patch P for the merge patterns: its normalized angle is at least
  /// pi, or below pi by less than `straight_angle_tolerance`. Such a corner is straight up to
  /// rounding (typically an image inserted on an input edge, with the patch boundary along that
  /// edge): the diagonal that does not start at it would make a degenerate triangle, so it is
  /// treated as reflex. (The reference requires at least pi, and leaves such patches.)
  bool is_reflex(const Patch& P, int v) const {
    const auto it = P.normalized_angle.find(v);
    return it != P.normalized_angle.end() && it->second >= pi - straight_angle_tolerance;
  }

  /// whether every element of the patch is still alive
  bool is_alive(const Patch& P) const;

  std::vector<char> face_compatibility(int side) const;

  /// grows a patch of non-compatible faces from `seed` (across edges, or around vertices)
  template <class Compatible>
  Patch grow_patch(int side,
                   int seed,
                   bool vertex_adjacency,
                   const Compatible& compatible,
                   std::vector<char>& taken) const;

  void analyse_patch(Patch& P) const;

  static bool sizes_consistent(const Patch& a, const Patch& b);

  /// pairs of patches of non-compatible faces, each pair grown from the two faces next to one
  /// compatible edge
  std::vector<std::pair<Patch, Patch>> extract_patches(bool vertex_adjacency) const;

  // ------------------------------------------------------------------ ExploreVariations
  int explore_variations();

  // ------------------------------------------------------------------ merge patterns
  /// collapses the first feasible halfedge of the group (an A edge between an A-original and
  /// an inserted vertex, compatible, with the same feasibility in B)
  bool collapse_group(const std::vector<int>& group);

  /// whether the partners of face f's halfedges bound a face of the other model whose
  /// orientation is reversed (their twins chain in reverse order)
  bool is_face_reversed(int side, int f) const;

  int vertex_with_id_like(int from_side, int v, int to_side) const {
    auto it = vertex_of[to_side].find(id[from_side][v]);
    return it == vertex_of[to_side].end() ? null_index : it->second;
  }

  /// the A halfedge from u to v, or null
  int halfedge_between(int side, int u, int v) const;

  // the merge patterns of match_patterns(), each true if it matched (groups then filled)
  bool match_hourglass(const Patch& PA, std::vector<std::vector<int>>& groups) const;
  bool
  match_reflex_pair(const Patch& PA, const Patch& PB, std::vector<std::vector<int>>& groups) const;
  bool match_reversed_face(const Patch& PA, std::vector<std::vector<int>>& groups) const;
  bool
  match_reversed_pairs(const Patch& PA, const Patch& PB, std::vector<std::vector<int>>& groups);
  bool match_reflex_edge(const Patch& PA, const Patch& PB, std::vector<std::vector<int>>& groups);
  /// the groups of candidate halfedges of the first matching pattern (paper Appendix A)
  std::vector<std::vector<int>>
  match_patterns(Patch& PA, Patch& PB, bool vertex_adjacency, int& pattern);

  /// merges inconsistent vertex pairs of the patches; returns the number of merges
  int merge_inconsistent_vertex_pairs(bool vertex_adjacency);

  // ------------------------------------------------------------------ convexification
  /// moves inserted reflex vertices of single-loop patch boundaries toward the midpoint of
  /// their two boundary neighbours (paper Sec. 4.6.3); returns the number of moves
  int convexify_concave_patches();

  /// sizes of the remaining patches (faces per patch) of side A
  std::vector<int> remaining_patch_sizes() const;

  // ------------------------------------------------------------------ splitting merged vertices
  double min_height_at(int side, int v) const;
  double rescaled_angle(int side, int h) const {
    const Triangulation& t = T(side);
    return t.signpost[h] * two_pi / t.angle_sum(t.source(h));
  }

  /// splits every merged vertex that is not an anchor; false if a split is infeasible
  bool split_merged_vertices();

  // ------------------------------------------------------------------ min-angle flips
  // The smallest corner of a triangle is opposite its shortest side and is at most 60
  // degrees, where the cosine decreases: comparing smallest angles is comparing the cosines of
  // the corners opposite the shortest sides (reversed), one division instead of three arc
  // cosines per triangle.
  static double min_angle_cosine(double a, double b, double c);
  static double min_angle_cosine_of(const Triangulation& t, int f) {
    const std::array<int, 3> h = t.face_halfedges(f);
    return min_angle_cosine(t.length(h[0]), t.length(h[1]), t.length(h[2]));
  }
  /// length of the other diagonal of the diamond of e: the edge a flip of e would create
  double flipped_diagonal(int side, int e) const;
  /// cosine of the smallest corner angle of the two triangles of the diamond of e after a flip
  double min_angle_cosine_after_flip(int side, int e) const;
  /// flips pairs of corresponding edges, from a queue that starts with every edge of side 0:
  /// edge e and its partner eB, both with two distinct faces (for the diamond layouts), are
  /// flipped when `improves(e, eB)` and both are flippable (tested last: most edges do not
  /// improve); the four outer edges of a flipped diamond are queued again. Returns the flips.
  template <class Improves>
  long flip_pairs_while(const Improves& improves);
  /// flips pairs while the smallest angle of their four triangles grows (its cosine shrinks)
  void flip_to_maximize_min_angle();

  /// flips pairs while a flip lowers the symmetric Dirichlet energy of the two faces of the
  /// diamond by more than a relative `margin`; each flip lowers the total energy, so the pass
  /// ends
  void flip_to_lower_energy(double margin);

  // ------------------------------------------------------------------ incremental moves
  /// moves the images of the input vertices inside the current compatible triangulation
  /// instead of building a new one: every inserted vertex whose image in `images` differs from
  /// its location is relocated within its star (the connectivity is kept, every triangle of
  /// the star must stay positively oriented; the caller flips afterwards). Vertices that cannot
  /// move yet (their image outside the star
  /// while a neighbour still has to move) are retried after the others. Returns false if a
  /// merged vertex would move or an image stays outside its vertex's star; the object is then
  /// partly moved and must be discarded. With `held` not null, the vertices that cannot reach
  /// their images stay where they are instead (a partial move; they are listed in `*held` as
  /// (side of the image, input vertex)).
  /// `relocations` receives the vertices moved.
  bool relocate_images(const std::array<std::vector<Surface_point>, 2>& images,
                       int& relocations,
                       std::vector<std::pair<int, int>>* held = nullptr);

  /// relocates inserted vertex v of `side` to intrinsic point p, located exactly at input
  /// point `target`, if the star stays positively oriented and every spoke still traces over
  /// the input mesh to its endpoint (as the overlay needs); otherwise leaves everything as it
  /// was and returns false
  bool relocate_checked(int side, int v, const Surface_point& p, const Surface_point& target);

  /// flips, on both sides, the link edge of vertex v of `side` beyond which the intrinsic
  /// point p lies, so that the face containing p joins the star of v; false if p is not in a
  /// face next to the star or the pair is not flippable
  bool open_star_towards(int side, int v, const Surface_point& p);

  // ------------------------------------------------------------------ state I/O
  /// writes a built CIT (both triangulations, the vertex ids, anchors and moved flags) so that
  /// `read_state()` restores it exactly: the checkpoints of CITs whose images were moved
  /// inside them (relocate_images), which a build from the images need not reproduce
  void write_state(std::ostream& os) const {
    for(int s = 0; s < 2; ++s)
      tri[s].write_state(os);
    for(int s = 0; s < 2; ++s) {
      Tri::write_block(os, id[s]);
      Tri::write_block(os, anchor[s]);
      Tri::write_block(os, moved[s]);
    }
  }
  /// reads what `write_state()` wrote for the same meshes, after `n`, the tolerances and
  /// `area_scale` are set; false if the data are truncated or inconsistent (then the object
  /// must not be used)
  bool read_state(std::istream& is) {
    valid = false;
    for(int s = 0; s < 2; ++s)
      if(!tri[s].read_state(is))
        return false;
    for(int s = 0; s < 2; ++s) {
      if(!Tri::read_block(is, id[s]) || !Tri::read_block(is, anchor[s]) ||
         !Tri::read_block(is, moved[s]))
        return false;
      if(int(id[s].size()) != T(s).vertices_capacity() || int(anchor[s].size()) != n[s] ||
         int(moved[s].size()) != n[s])
        return false;
      const Vertex_id top = merged_id(n[0] - 1, n[1] - 1);
      for(int v = 0; v < T(s).vertices_capacity(); ++v)
        if(T(s).vertex_alive(v) && (id[s][v] < 0 || id[s][v] > top))
          return false;
    }
    rebuild_maps();
    // every vertex, edge and face with its partner
    if(T(0).number_of_vertices() != T(1).number_of_vertices() ||
       T(0).number_of_edges() != T(1).number_of_edges())
      return false;
    for(int v = 0; v < T(0).vertices_capacity(); ++v)
      if(T(0).vertex_alive(v) && !vertex_of[1].count(id[0][v]))
        return false;
    for(int e = 0; e < T(0).edges_capacity(); ++e)
      if(T(0).edge_alive(e) && partner_edge(0, e) == null_index)
        return false;
    for(int f = 0; f < T(0).faces_capacity(); ++f)
      if(T(0).face_alive(f) && !is_face_compatible(0, f))
        return false;
    valid = true;
    return true;
  }

  // ------------------------------------------------------------------ orientation
  /// orients corresponding intrinsic edges alike: along A's input edge if the edge runs along
  /// one, else along B's, else from the smaller id to the larger
  void normalize_orientations() {
    for(int e = 0; e < T(0).edges_capacity(); ++e) {
      if(!T(0).edge_alive(e))
        continue;
      const int eB = partner_edge(0, e);
      CGAL_assertion(eB != null_index);
      // desired source id of the canonical halfedge
      Vertex_id want;
      const std::optional<Input_edge_segment> sa = tri[0].partially_original_segment(e);
      const std::optional<Input_edge_segment> sb = tri[1].partially_original_segment(eB);
      if(sa)
        want = id[0][sa->t_target > sa->t_source ? T(0).source(2 * e) : T(0).target(2 * e)];
      else if(sb)
        want = id[1][sb->t_target > sb->t_source ? T(1).source(2 * eB) : T(1).target(2 * eB)];
      else
        want = std::min(id[0][T(0).source(2 * e)], id[0][T(0).target(2 * e)]);
      if(id[0][T(0).source(2 * e)] != want) {
        tri[0].switch_halfedge_sides(e);
        ++stats.orientation_switches;
      }
      if(id[1][T(1).source(2 * eB)] != want) {
        tri[1].switch_halfedge_sides(eB);
        ++stats.orientation_switches;
      }
    }
  }

  // ------------------------------------------------------------------ energy
  /// symmetric Dirichlet energy of the piecewise-linear map, both surfaces scaled to area 1
  double energy() const;
  /// energy of the face pair starting at corresponding halfedges h (A) and g (B)
  double face_energy(const Triangulation& A, int h, const Triangulation& B, int g) const {
    return lengths_energy(A.length(h), A.length(A.next(h)), A.length(A.prev(h)), B.length(g),
                          B.length(B.next(g)), B.length(B.prev(g)));
  }
  /// energy of the face pair with consecutive side lengths (a0, a1, a2) on A, (b0, b1, b2) on B
  /// (before the scaling to area 1)
  double lengths_energy(double a0, double a1, double a2, double b0, double b1, double b2) const;

  double minimum_angle() const { return std::min(tri[0].minimum_angle(), tri[1].minimum_angle()); }

  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

// the member functions of Cit_core, one header per stage of the construction
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_connectivity_flips.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_energy.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_flat_polygons.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_flip_to_compatible.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_incremental_moves.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_insertion.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_merge.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_merge_patterns.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_metric_flips.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_patches.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_split_merged_vertices.h>

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CORE_H
