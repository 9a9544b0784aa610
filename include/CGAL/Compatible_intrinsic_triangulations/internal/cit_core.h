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

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/Initialization_statistics.h>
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

typedef std::int64_t Vertex_id;

// MurmurHash3's 64-bit finalizer: ids are small consecutive integers, which a weak combination
// clusters into long probe runs and bucket chains
inline std::uint64_t mix_id_bits(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

struct Id_pair_hash
{
  std::size_t operator()(const std::pair<Vertex_id, Vertex_id>& p) const {
    return std::size_t(
        mix_id_bits(std::uint64_t(p.first) * 0x9E3779B97F4A7C15ull + std::uint64_t(p.second)));
  }
};

struct Id_hash
{
  std::size_t operator()(Vertex_id x) const { return std::size_t(mix_id_bits(std::uint64_t(x))); }
};

// A hash map from vertex ids or ordered vertex-id pairs (ids >= 0) to indices, with open
// addressing: linear probing, backward-shift deletion (no tombstones), a power-of-two capacity
// and a load of at most 1/2. The id and edge maps are queried and updated at every flip of a CIT
// build, where the node allocations and pointer chasing of std::unordered_map took an eighth of
// the build time. It has the part of the std::unordered_map interface the maps use (find, end,
// operator[], erase, size, clear, reserve): find returns a pointer to the entry and end() is
// null; entries move on insertion and erasure. There is no iteration.
template <class Key, class Hash>
class Id_hash_map
{
public:
  typedef Key key_type;
  typedef std::pair<Key, int> value_type;
  typedef value_type* iterator;
  typedef const value_type* const_iterator;

  std::size_t size() const { return m_count; }
  std::size_t count(const key_type& k) const { return find(k) == nullptr ? 0 : 1; }
  void clear() {
    for(value_type& x : m_slots)
      x.first = empty_key();
    m_count = 0;
  }
  /// makes room for `n` entries without growing
  void reserve(std::size_t n) {
    if(2 * n > m_slots.size())
      grow(2 * n);
  }
  iterator end() { return nullptr; }
  const_iterator end() const { return nullptr; }
  iterator find(const key_type& k) { return m_count == 0 ? nullptr : lookup(k); }
  const_iterator find(const key_type& k) const {
    return m_count == 0 ? nullptr : const_cast<Id_hash_map*>(this)->lookup(k);
  }
  int& at(const key_type& k) {
    iterator it = find(k);
    CGAL_assertion(it != nullptr);
    return it->second;
  }
  int& operator[](const key_type& k) {
    CGAL_precondition(!(k == empty_key()));
    if(2 * (m_count + 1) > m_slots.size())
      grow(2 * (m_count + 1));
    std::size_t i = home(k);
    while(!(m_slots[i].first == empty_key())) {
      if(m_slots[i].first == k)
        return m_slots[i].second;
      i = (i + 1) & m_mask;
    }
    m_slots[i] = value_type(k, 0);
    ++m_count;
    return m_slots[i].second;
  }
  void erase(iterator it) {
    std::size_t i = std::size_t(it - m_slots.data());
    for(std::size_t j = (i + 1) & m_mask; !(m_slots[j].first == empty_key()); j = (j + 1) & m_mask)
    {
      // the entry at j may fill the hole at i unless its home is in the cyclic range (i, j]
      const std::size_t h = home(m_slots[j].first);
      const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
      if(!stays) {
        m_slots[i] = m_slots[j];
        i = j;
      }
    }
    m_slots[i].first = empty_key();
    --m_count;
  }
  /// erases the entry of `k` if there is one; returns the number erased
  std::size_t erase(const key_type& k) {
    iterator it = find(k);
    if(it == nullptr)
      return 0;
    erase(it);
    return 1;
  }

private:
  static Key empty_key() { return empty_key(static_cast<Key*>(nullptr)); }
  static Vertex_id empty_key(Vertex_id*) { return -1; }
  static std::pair<Vertex_id, Vertex_id> empty_key(std::pair<Vertex_id, Vertex_id>*) {
    return {-1, -1};
  }
  std::size_t home(const key_type& k) const { return Hash()(k) & m_mask; }
  iterator lookup(const key_type& k) {
    for(std::size_t i = home(k);; i = (i + 1) & m_mask) {
      if(m_slots[i].first == k)
        return &m_slots[i];
      if(m_slots[i].first == empty_key())
        return nullptr;
    }
  }
  // at least `slots` slots (and at least twice as many as now)
  void grow(std::size_t slots) {
    std::size_t size = std::max<std::size_t>(64, 2 * m_slots.size());
    while(size < slots)
      size *= 2;
    std::vector<value_type> old(size, value_type(empty_key(), 0));
    old.swap(m_slots);
    m_mask = m_slots.size() - 1;
    m_count = 0;
    for(const value_type& x : old)
      if(!(x.first == empty_key()))
        (*this)[x.first] = x.second;
  }
  std::vector<value_type> m_slots;
  std::size_t m_count = 0, m_mask = 0;
};

typedef Id_hash_map<std::pair<Vertex_id, Vertex_id>, Id_pair_hash> Id_pair_map;
typedef Id_hash_map<Vertex_id, Id_hash> Id_map;

typedef Compatible_intrinsic_triangulations::Initialization_statistics Cit_statistics;

template <class LayoutKernel>
class Cit_core
{
public:
  typedef Signpost_core<LayoutKernel> Tri;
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
  bool is_face_compatible(int side, int f) const {
    const std::array<int, 3> h = T(side).face_halfedges(f);
    std::array<int, 3> g;
    for(int i = 0; i < 3; ++i)
      if((g[i] = partner_halfedge(side, h[i])) == null_index)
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
  void unregister_star(int side, int v) {
    const Triangulation& t = T(side);
    const int h0 = t.vertex_halfedge[v];
    int h = h0;
    do {
      unregister_edge(side, h >> 1);
      h = t.ccw(h);
    } while(h != h0);
  }
  void register_star(int side, int v) {
    const Triangulation& t = T(side);
    const int h0 = t.vertex_halfedge[v];
    int h = h0;
    do {
      register_edge(side, h >> 1);
      h = t.ccw(h);
    } while(h != h0);
  }
  /// degree guards of a collapse of edge e in `side`
  bool collapse_degrees_ok(int side, int h) const {
    const Triangulation& t = T(side);
    const int u = t.source(h), w = t.target(h);
    if(t.degree(u) + t.degree(w) - 4 < 3)
      return false;
    const int k = t.target(t.next(h)), l = t.target(t.next(h ^ 1));
    return t.degree_at_least(k, 4) && t.degree_at_least(l, 4) && k != l;
  }
  /// link condition: u and w share exactly the two opposite vertices as neighbours
  bool link_condition(int side, int h) const {
    const Triangulation& t = T(side);
    const int u = t.source(h), w = t.target(h);
    std::vector<int> nu;
    int g = t.vertex_halfedge[u], g0 = g;
    do {
      nu.push_back(t.target(g));
      g = t.ccw(g);
    } while(g != g0);
    int shared = 0;
    g = g0 = t.vertex_halfedge[w];
    do {
      if(std::find(nu.begin(), nu.end(), t.target(g)) != nu.end())
        ++shared;
      g = t.ccw(g);
    } while(g != g0);
    return shared == 2;
  }
  /// collapses A halfedge hA (original a -> inserted copy of b) and B halfedge hB (original b ->
  /// inserted copy of a) together; gives the kept vertices the merged id
  bool merge_pair(int hA, int hB) {
    const std::array<int, 2> h{{hA, hB}};
    for(int s = 0; s < 2; ++s) {
      if(!collapse_degrees_ok(s, h[s]) || !link_condition(s, h[s]))
        return false;
      if(tri[s].collapse(h[s], true) != OK)
        return false;
    }
    const int a = T(0).source(hA), b = T(1).source(hB);
    const Vertex_id m = merged_id(a, b);
    moved[0][a] = moved[1][b] = 1;
    for(int s = 0; s < 2; ++s) {
      const int u = T(s).source(h[s]), w = T(s).target(h[s]);
      unregister_star(s, u);
      unregister_star(s, w);
      vertex_of[s].erase(id[s][u]);
      vertex_of[s].erase(id[s][w]);
      const Error_code ec = tri[s].collapse(h[s], false);
      CGAL_assertion(ec == OK);
      CGAL_USE(ec);
      id[s][u] = m;
      id[s][w] = -1;
      register_vertex(s, u);
      register_star(s, u);
    }
    return true;
  }

  // ================================================================ stages
  /// inserts the images of `from`'s vertices into the other model; touches only that model's
  /// data (so that both directions may run at once), counting the insertions in `insertions`
  Error_code insert_images(int from,
                           const std::vector<Surface_point>& images,
                           std::string& message,
                           int& insertions) {
    const int to = 1 - from;
    insertions = 0;
    {
      // two vertices with exactly the same image cannot both be inserted
      std::vector<int> order(n[from]);
      for(int i = 0; i < n[from]; ++i)
        order[i] = i;
      auto rank = [&](const Surface_point& p) {
        return std::make_tuple(int(p.kind), p.element, p.coordinates[0], p.coordinates[1],
                               p.coordinates[2]);
      };
      std::sort(order.begin(), order.end(),
                [&](int x, int y) { return rank(images[x]) < rank(images[y]); });
      for(int k = 1; k < n[from]; ++k)
        if(images[order[k]] == images[order[k - 1]]) {
          message = std::string("vertices ") + std::to_string(order[k - 1]) + " and " +
                    std::to_string(order[k]) + " of " + (from == 0 ? "A" : "B") +
                    " have the same image";
          return ERROR_INCONSISTENT_VERTEX_IMAGES;
        }
    }
    for(int i = 0; i < n[from]; ++i) {
      const int v = tri[to].insert_input_point(images[i]);
      if(v == null_index) {
        message = std::string("the image of vertex ") + std::to_string(i) + " of " +
                  (from == 0 ? "A" : "B") +
                  " is, in double precision, at a vertex of the intrinsic triangulation (an "
                  "input vertex or another image): inserting it would make a degenerate "
                  "triangle";
        return ERROR_DEGENERATE_INSERTION;
      }
      if(int(id[to].size()) <= v)
        id[to].resize(v + 1, -1);
      if(v < n[to]) {
        if(is_merged_id(id[to][v])) {
          message = "two vertices have the same image (an input vertex of the other model)";
          return ERROR_INCONSISTENT_VERTEX_IMAGES;
        }
        id[to][v] = from == 0 ? merged_id(i, v) : merged_id(v, i);
      } else {
        if(id[to][v] != -1) {
          message = "two vertices have the same image point";
          return ERROR_INCONSISTENT_VERTEX_IMAGES;
        }
        id[to][v] = plain_id(from, i);
        ++insertions;
      }
    }
    return OK;
  }

  /// restricted intrinsic Delaunay flipping of one model (touches only its data); the flips
  int delaunay(int side) {
    return tri[side].flip_to_delaunay([&](int e) { return flippable(side, e); });
  }

  /// collapses compatible (original, inserted) edges whose inserted end lies within the snap
  /// threshold of the original vertex on its input mesh
  int merge_nearby_vertex_pairs() {
    int merges = 0;
    for(bool again = true; again;) {
      again = false;
      for(int e = 0; e < T(0).edges_capacity(); ++e) {
        if(!T(0).edge_alive(e))
          continue;
        const int eB = partner_edge(0, e);
        if(eB == null_index)
          continue;
        int hA = 2 * e;
        int u = T(0).source(hA), w = T(0).target(hA);
        if(is_merged(0, u) || is_merged(0, w))
          continue;
        const bool u_orig = u < n[0], w_orig = w < n[0];
        if(u_orig == w_orig)
          continue;
        if(!u_orig) {
          hA ^= 1;
          std::swap(u, w);
        }
        // A: a = u original, b' = w inserted (copy of B's vertex b); B: b original, a' inserted
        const int hB0 = partner_halfedge(0, hA); // B: a' -> b
        const int hB = hB0 ^ 1;                  // B: b -> a'
        const int b = T(1).source(hB), a_copy = T(1).target(hB);
        if(b >= n[1] || a_copy < n[1])
          continue;
        const std::pair<bool, bool> closeA = near_vertex(0, w, u),
                                    closeB = near_vertex(1, a_copy, b);
        if(!(closeA.first || closeB.first) || !closeA.second || !closeB.second)
          continue;
        if(merge_pair(hA, hB)) {
          ++merges;
          ++stats.nearby_merges;
          again = true;
        }
      }
    }
    return merges;
  }

  /// (largest coordinate >= 1 - snap, the corner of the largest coordinate is input vertex
  /// `orig`) for the location of inserted vertex v of `side`
  std::pair<bool, bool> near_vertex(int side, int v, int orig) const {
    const Surface_point& p = tri[side].location(v);
    const Triangulation& I = tri[side].input();
    int f;
    if(p.is_face())
      f = p.element;
    else if(p.is_edge())
      f = I.face(2 * p.element);
    else
      return {false, false};
    std::array<double, 3> b;
    Tri::in_face(I, p, f, b);
    const int k = int(std::max_element(b.begin(), b.end()) - b.begin());
    const std::array<int, 3> c = I.face_vertices(f);
    return {b[k] >= 1 - snap_threshold, c[k] == orig};
  }

  // ------------------------------------------------------------------ FlipToCompatible
  int simple_flip() {
    int flips = 0;
    for(int s = 0; s < 2; ++s)
      for(int e = 0; e < T(s).edges_capacity(); ++e) {
        if(!T(s).edge_alive(e) || is_compatible(s, e))
          continue;
        const Key o = opposite_key(s, e);
        if(edge_between_ids(1 - s, o.first, o.second) != null_index && flip_if_flippable(s, e))
          ++flips;
      }
    stats.simple_flips += flips;
    return flips;
  }

  int simple_co_flip() {
    Id_pair_map by_opposite;
    by_opposite.reserve(std::size_t(T(1).number_of_edges()));
    for(int e = 0; e < T(1).edges_capacity(); ++e)
      if(T(1).edge_alive(e) && !is_compatible(1, e))
        by_opposite[opposite_key(1, e)] = e;
    int flips = 0;
    for(int e = 0; e < T(0).edges_capacity(); ++e) {
      if(!T(0).edge_alive(e) || is_compatible(0, e))
        continue;
      auto it = by_opposite.find(opposite_key(0, e));
      if(it == by_opposite.end())
        continue;
      const int eB = it->second;
      if(!T(1).edge_alive(eB) || is_compatible(1, eB) || opposite_key(1, eB) != it->first)
        continue;
      if(flippable(0, e) && flippable(1, eB)) {
        do_flip(0, e);
        do_flip(1, eB);
        by_opposite.erase(it);
        flips += 2;
      }
    }
    stats.simple_co_flips += flips;
    return flips;
  }

  /// the edge of `side` whose flip would join the vertices with ids (a, b), or null
  int edge_flipping_to(int side, Vertex_id a, Vertex_id b) const {
    auto ia = vertex_of[side].find(a), ib = vertex_of[side].find(b);
    if(ia == vertex_of[side].end() || ib == vertex_of[side].end())
      return null_index;
    const Triangulation& t = T(side);
    const int va = ia->second, vb = ib->second;
    const int h0 = t.vertex_halfedge[va];
    int h = h0;
    do {
      const int opp = t.next(h); // edge opposite va in face(h)
      if(t.target(t.next(opp ^ 1)) == vb)
        return opp >> 1;
      h = t.ccw(h);
    } while(h != h0);
    return null_index;
  }

  int flip_compatible() {
    int flips = 0;
    for(int e = 0; e < T(0).edges_capacity(); ++e) {
      if(!T(0).edge_alive(e))
        continue;
      const int eB = partner_edge(0, e);
      if(eB == null_index)
        continue;
      const Key oA = opposite_key(0, e), oB = opposite_key(1, eB);
      if(oA == oB)
        continue; // a plain pair flip keeps them compatible: left to other stages
      // in s, an incompatible edge joins c, or an incompatible flippable edge flips to c
      auto test = [&](int s, const Key& c) {
        const int j = edge_between_ids(s, c.first, c.second);
        if(j != null_index)
          return !is_compatible(s, j);
        const int g = edge_flipping_to(s, c.first, c.second);
        return g != null_index && !is_compatible(s, g) && flippable(s, g);
      };
      if(test(0, oB) && test(1, oA) && flippable(0, e) && flippable(1, eB)) {
        do_flip(0, e);
        do_flip(1, eB);
        flips += 2;
      }
    }
    stats.flip_compatible += flips;
    return flips;
  }

  /// compatible B edges by the ids of their two opposite vertices
  Id_pair_map compatible_edges_by_opposite(int side) const {
    Id_pair_map m;
    m.reserve(std::size_t(T(side).number_of_edges()));
    for(int e = 0; e < T(side).edges_capacity(); ++e)
      if(T(side).edge_alive(e) && is_compatible(side, e))
        m[opposite_key(side, e)] = e;
    return m;
  }

  /// DoubleFlipCompatible: two compatible pairs (e0, e1) whose flips in A and in B produce
  /// three new compatible pairs
  int double_flip_compatible() {
    int flips = 0;
    Id_pair_map b_by_opposite = compatible_edges_by_opposite(1);
    for(int e0 = 0; e0 < T(0).edges_capacity(); ++e0) {
      if(!T(0).edge_alive(e0))
        continue;
      const int b0 = partner_edge(0, e0);
      if(b0 == null_index)
        continue;
      // e1's partner b1 must have the opposite vertices of e0
      const Key oA0 = opposite_key(0, e0);
      auto it = b_by_opposite.find(oA0);
      if(it == b_by_opposite.end())
        continue;
      const int b1 = it->second;
      if(!T(1).edge_alive(b1) || b1 == b0 || opposite_key(1, b1) != oA0)
        continue;
      const int e1 = partner_edge(1, b1);
      if(e1 == null_index || e1 == e0)
        continue;
      const Key oB0 = opposite_key(1, b0), oA1 = opposite_key(0, e1);
      if(edge_between_ids(0, oB0.first, oB0.second) == null_index ||
         edge_between_ids(1, oA1.first, oA1.second) == null_index)
        continue;
      if(!flippable(0, e0) || !flippable(1, b0) || !flippable(0, e1) || !flippable(1, b1))
        continue;
      // flip A e0, A e1, B e0', B e1'; undo on the way if one becomes infeasible
      std::vector<std::pair<int, int>> done;
      bool ok = true;
      for(auto se : {std::make_pair(0, e0), std::make_pair(0, e1), std::make_pair(1, b0),
                     std::make_pair(1, b1)})
      {
        if(!flip_if_flippable(se.first, se.second)) {
          ok = false;
          break;
        }
        done.push_back(se);
      }
      if(!ok) {
        for(auto r = done.rbegin(); r != done.rend(); ++r)
          do_flip(r->first, r->second); // flipping back restores the connectivity
        continue;
      }
      flips += 4;
      b_by_opposite = compatible_edges_by_opposite(1);
    }
    stats.double_flips += flips;
    return flips;
  }

  /// FlipToCompatible: runs the subroutines until none flips anything; returns the flips made
  int flip_to_compatible() {
    const auto t0 = std::chrono::steady_clock::now();
    int total = 0;
    for(int round = 0; round < 10000; ++round) {
      ++stats.ftc_rounds;
      int f = simple_flip();
      if(f == 0)
        f = simple_co_flip();
      if(f == 0)
        f = flip_compatible();
      if(f == 0)
        f = flip_flat_polygons();
      if(f == 0)
        f = double_flip_compatible();
      if(f == 0)
        break;
      total += f;
    }
    stats.seconds_ftc += seconds_since(t0);
    return total;
  }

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
  std::vector<Flat_polygon> flat_polygons(int side) const {
    std::vector<Flat_polygon> out;
    const Triangulation& t = T(side);
    // the compatibility of the faces the patches reach (they are few and small), not of all
    std::vector<signed char> known(t.faces_capacity(), -1);
    auto compatible = [&](int f) {
      if(known[f] < 0)
        known[f] = t.face_alive(f) && is_face_compatible(side, f);
      return known[f] != 0;
    };
    std::vector<char> taken(t.faces_capacity(), 0);
    for(int e = 0; e < t.edges_capacity(); ++e) {
      if(!t.edge_alive(e) || is_compatible(side, e) || taken[t.face(2 * e)])
        continue;
      Patch P = grow_patch(side, t.face(2 * e), false, compatible, taken);
      if(!P.interior_vertices.empty() || P.loops.size() != 1 || P.interior_edges.empty() ||
         P.loops[0].size() != P.boundary_vertices.size() ||
         P.boundary_vertices.size() != P.vertices.size())
        continue;
      Flat_polygon F;
      F.interior_edges = P.interior_edges;
      for(int h : P.loops[0])
        F.boundary.push_back(t.source(h));
      // layout: the first interior edge on the x axis, then unfold across interior edges
      std::unordered_map<int, char> inside, placed;
      for(int f : P.faces)
        inside[f] = 1;
      const int h0 = 2 * F.interior_edges[0];
      F.pos[t.source(h0)] = Vec2(0, 0);
      F.pos[t.target(h0)] = Vec2(t.length(h0), 0);
      std::vector<int> stack{h0, h0 ^ 1};
      bool ok = true;
      while(!stack.empty() && ok) {
        const int h = stack.back(); // a halfedge whose ends are placed, its face to place
        stack.pop_back();
        const int f = t.face(h);
        if(!inside.count(f) || placed.count(f))
          continue;
        placed[f] = 1;
        const Vec2 a = F.pos[t.source(h)], b = F.pos[t.target(h)];
        const Vec2 c = third_corner(t.length(h), t.length(t.next(h)), t.length(t.prev(h)));
        const Vec2 u = (1 / t.length(h)) * (b - a);
        const Vec2 w = a + Vec2(u.x * c.x - u.y * c.y, u.y * c.x + u.x * c.y);
        const int x = t.target(t.next(h));
        if(!F.pos.count(x))
          F.pos[x] = w;
        for(int g : {t.next(h), t.prev(h)})
          stack.push_back(g ^ 1);
      }
      if(placed.size() != P.faces.size())
        continue;
      // ids, rotated so that the smallest comes first
      const std::size_t m = F.boundary.size();
      std::size_t first = 0;
      for(std::size_t i = 1; i < m; ++i)
        if(id[side][F.boundary[i]] < id[side][F.boundary[first]])
          first = i;
      std::rotate(F.boundary.begin(), F.boundary.begin() + first, F.boundary.end());
      for(int v : F.boundary)
        F.ids.push_back(id[side][v]);
      out.push_back(std::move(F));
    }
    return out;
  }

  /// whether boundary vertex k sees every boundary edge strictly counterclockwise (exact
  /// orientation predicates, and an angular margin as a quality bound)
  bool sees_whole_polygon(const Flat_polygon& F, std::size_t k) const {
    const std::size_t m = F.boundary.size();
    const Vec2 c = F.pos.at(F.boundary[k]);
    for(std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      if(i == k || j == k)
        continue;
      const Vec2 p = F.pos.at(F.boundary[i]), q = F.pos.at(F.boundary[j]);
      if(!Tri::left_turn(c, p, q))
        return false;
      const Vec2 a = p - c, b = q - c;
      if(cross(a, b) / (a.norm() * b.norm()) <= 1e-5)
        return false;
    }
    return true;
  }

  /// flips the interior edges of a polygon until they all end at vertex c; false if stuck
  bool fan_to(int side, const std::vector<int>& interior_edges, int c) {
    const Triangulation& t = T(side);
    for(;;) {
      bool all_good = true, flipped = false;
      for(int e : interior_edges) {
        if(t.source(2 * e) == c || t.target(2 * e) == c)
          continue;
        all_good = false;
        const int k = t.target(t.next(2 * e)), l = t.target(t.next(2 * e + 1));
        if((k == c || l == c) && flip_if_flippable(side, e))
          flipped = true;
      }
      if(all_good)
        return true;
      if(!flipped)
        return false;
    }
  }

  /// FlipFlatPolygon: a non-compatible disk whose boundary agrees on both models is
  /// re-triangulated in both as a fan from a boundary vertex that sees the whole polygon in
  /// both flat layouts
  int flip_flat_polygons() {
    const std::vector<Flat_polygon> PA = flat_polygons(0);
    if(PA.empty())
      return 0;
    const std::vector<Flat_polygon> PB = flat_polygons(1);
    std::map<std::vector<Vertex_id>, const Flat_polygon*> by_ids;
    for(const Flat_polygon& F : PB)
      by_ids[F.ids] = &F;
    const long before = flip_counter;
    for(const Flat_polygon& A : PA) {
      auto it = by_ids.find(A.ids);
      if(it == by_ids.end())
        continue;
      const Flat_polygon& B = *it->second;
      if(A.interior_edges.size() != B.interior_edges.size())
        continue;
      for(std::size_t k = 0; k < A.boundary.size(); ++k) {
        if(!sees_whole_polygon(A, k) || !sees_whole_polygon(B, k))
          continue;
        if(fan_to(0, A.interior_edges, A.boundary[k]) && fan_to(1, B.interior_edges, B.boundary[k]))
          break;
      }
    }
    const int flips = int(flip_counter - before);
    stats.flat_polygon_flips += flips;
    return flips;
  }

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
  bool is_alive(const Patch& P) const {
    const Triangulation& t = T(P.side);
    for(int f : P.faces)
      if(!t.face_alive(f))
        return false;
    for(int v : P.vertices) // the interior and boundary vertices
      if(!t.vertex_alive(v))
        return false;
    for(const std::vector<int>* v : {&P.interior_edges, &P.boundary_edges}) // loops: boundary
      for(int e : *v)
        if(!t.edge_alive(e))
          return false;
    return true;
  }

  std::vector<char> face_compatibility(int side) const {
    const Triangulation& t = T(side);
    std::vector<char> c(t.faces_capacity(), 0);
    for(int f = 0; f < t.faces_capacity(); ++f)
      c[f] = t.face_alive(f) && is_face_compatible(side, f);
    return c;
  }

  /// grows a patch of non-compatible faces from `seed` (across edges, or around vertices)
  template <class Compatible>
  Patch grow_patch(int side,
                   int seed,
                   bool vertex_adjacency,
                   const Compatible& compatible,
                   std::vector<char>& taken) const {
    const Triangulation& t = T(side);
    Patch P;
    P.side = side;
    std::vector<int> stack{seed};
    taken[seed] = 1;
    while(!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      P.faces.push_back(f);
      for(int h : t.face_halfedges(f)) {
        auto visit = [&](int g) {
          if(!compatible(g) && !taken[g]) {
            taken[g] = 1;
            stack.push_back(g);
          }
        };
        if(vertex_adjacency) {
          int g = h, g0 = h;
          do {
            visit(t.face(g));
            g = t.ccw(g);
          } while(g != g0);
        } else {
          visit(t.face(h ^ 1));
        }
      }
    }
    analyse_patch(P);
    return P;
  }

  void analyse_patch(Patch& P) const {
    const Triangulation& t = T(P.side);
    std::unordered_map<int, char> inside;
    for(int f : P.faces)
      inside[f] = 1;
    auto in = [&](int f) { return inside.count(f) > 0; };
    std::vector<int> boundary_halfedges;
    for(int f : P.faces)
      for(int h : t.face_halfedges(f)) {
        if(in(t.face(h ^ 1))) {
          P.interior_edges.push_back(h >> 1);
        } else {
          P.boundary_edges.push_back(h >> 1);
          boundary_halfedges.push_back(h);
        }
        const int v = t.source(h);
        P.normalized_angle[v] += t.corner_angle(h);
      }
    std::sort(P.interior_edges.begin(), P.interior_edges.end());
    P.interior_edges.erase(std::unique(P.interior_edges.begin(), P.interior_edges.end()),
                           P.interior_edges.end());
    std::sort(P.boundary_edges.begin(), P.boundary_edges.end());
    P.boundary_edges.erase(std::unique(P.boundary_edges.begin(), P.boundary_edges.end()),
                           P.boundary_edges.end());
    for(auto& kv : P.normalized_angle) {
      const int v = kv.first;
      P.vertices.push_back(v);
      kv.second *= two_pi / t.angle_sum(v);
      bool all = true;
      int g = t.vertex_halfedge[v], g0 = g;
      do {
        all = all && in(t.face(g));
        g = t.ccw(g);
      } while(g != g0);
      (all ? P.interior_vertices : P.boundary_vertices).push_back(v);
    }
    std::sort(P.vertices.begin(), P.vertices.end());
    // boundary loops
    std::unordered_map<int, char> used;
    for(int h0 : boundary_halfedges) {
      if(used.count(h0))
        continue;
      std::vector<int> loop;
      int h = h0;
      for(std::size_t guard = 0; guard <= boundary_halfedges.size(); ++guard) {
        used[h] = 1;
        loop.push_back(h);
        int g = t.next(h);
        while(in(t.face(g ^ 1)))
          g = t.next(g ^ 1);
        h = g;
        if(h == h0)
          break;
      }
      P.loops.push_back(loop);
    }
  }

  static bool sizes_consistent(const Patch& a, const Patch& b) {
    if(a.loops.size() != b.loops.size())
      return false;
    for(std::size_t i = 0; i < a.loops.size(); ++i)
      if(a.loops[i].size() != b.loops[i].size())
        return false;
    return a.faces.size() == b.faces.size() && a.vertices.size() == b.vertices.size() &&
           a.interior_edges.size() == b.interior_edges.size() &&
           a.boundary_edges.size() == b.boundary_edges.size() &&
           a.interior_vertices.size() == b.interior_vertices.size();
  }

  /// pairs of patches of non-compatible faces, each pair grown from the two faces next to one
  /// compatible edge
  std::vector<std::pair<Patch, Patch>> extract_patches(bool vertex_adjacency) const {
    std::vector<std::pair<Patch, Patch>> pairs;
    const std::vector<char> cA = face_compatibility(0), cB = face_compatibility(1);
    std::vector<char> takenA(cA.size(), 0), takenB(cB.size(), 0);
    const Triangulation& t = T(0);
    for(int e = 0; e < t.edges_capacity(); ++e) {
      if(!t.edge_alive(e))
        continue;
      const int f0 = t.face(2 * e), f1 = t.face(2 * e + 1);
      if(cA[f0] == cA[f1] || partner_edge(0, e) == null_index)
        continue;
      const int hA = cA[f0] ? 2 * e + 1 : 2 * e; // the halfedge in the non-compatible face
      const int hB = partner_halfedge(0, hA);
      const int fB = T(1).face(hB);
      if(cB[fB] || takenA[t.face(hA)] || takenB[fB])
        continue;
      Patch PA = grow_patch(
          0, t.face(hA), vertex_adjacency, [&](int f) { return cA[f] != 0; }, takenA);
      Patch PB = grow_patch(
          1, fB, vertex_adjacency, [&](int f) { return cB[f] != 0; }, takenB);
      pairs.emplace_back(std::move(PA), std::move(PB));
    }
    return pairs;
  }

  // ------------------------------------------------------------------ ExploreVariations
  int explore_variations() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<char> tried(T(0).edges_capacity(), 0);
    int total = 0;
    for(bool progress = true; progress;) {
      progress = false;
      for(auto& pp : extract_patches(false)) {
        for(int e : pp.first.interior_edges) {
          if(e >= int(tried.size()))
            tried.resize(e + 1, 0);
          if(tried[e] || !T(0).edge_alive(e))
            continue;
          const int eB = partner_edge(0, e);
          if(eB == null_index || !flippable(0, e) || !flippable(1, eB))
            continue;
          const Key oA = opposite_key(0, e), oB = opposite_key(1, eB);
          if(oA != oB && (edge_between_ids(0, oB.first, oB.second) == null_index ||
                          edge_between_ids(1, oA.first, oA.second) == null_index))
            continue;
          do_flip(0, e);
          do_flip(1, eB);
          tried[e] = 1;
          ++stats.exploration_flips;
          ++total;
          if(flip_to_compatible() > 0) {
            progress = true;
            break;
          }
        }
        if(progress)
          break;
      }
    }
    stats.seconds_explore += seconds_since(t0);
    return total;
  }

  // ------------------------------------------------------------------ merge patterns
  /// collapses the first feasible halfedge of the group (an A edge between an A-original and
  /// an inserted vertex, compatible, with the same feasibility in B)
  bool collapse_group(const std::vector<int>& group) {
    for(int h : group) {
      if(!T(0).edge_alive(h >> 1) || partner_edge(0, h >> 1) == null_index)
        continue;
      const int u = T(0).source(h), w = T(0).target(h);
      if(is_merged(0, u) || is_merged(0, w))
        continue;
      const bool uo = u < n[0], wo = w < n[0];
      if(uo == wo)
        continue;
      const int hA = uo ? h : h ^ 1;
      const int hB = partner_halfedge(0, hA) ^ 1; // B: original b -> inserted copy of a
      if(T(1).source(hB) >= n[1] || T(1).target(hB) < n[1])
        continue;
      if(merge_pair(hA, hB))
        return true;
    }
    return false;
  }

  bool is_face_reversed(int side, int f) const {
    const std::array<int, 3> h = T(side).face_halfedges(f);
    std::array<int, 3> g;
    for(int i = 0; i < 3; ++i)
      if((g[i] = partner_halfedge(side, h[i])) == null_index)
        return false;
    const Triangulation& U = T(1 - side);
    // the twins chain in reverse order
    return U.next(g[0] ^ 1) == (g[2] ^ 1) && U.next(g[2] ^ 1) == (g[1] ^ 1);
  }

  int vertex_with_id_like(int from_side, int v, int to_side) const {
    auto it = vertex_of[to_side].find(id[from_side][v]);
    return it == vertex_of[to_side].end() ? null_index : it->second;
  }

  /// the A halfedge from u to v, or null
  int halfedge_between(int side, int u, int v) const {
    const Triangulation& t = T(side);
    int h = t.vertex_halfedge[u], h0 = h;
    do {
      if(t.target(h) == v)
        return h;
      h = t.ccw(h);
    } while(h != h0);
    return null_index;
  }

  /// the groups of candidate halfedges of the first matching pattern (paper Appendix A)
  std::vector<std::vector<int>>
  match_patterns(Patch& PA, Patch& PB, bool vertex_adjacency, int& pattern) {
    pattern = -1;
    std::vector<std::vector<int>> groups;
    if(!sizes_consistent(PA, PB))
      return groups;
    if(!vertex_adjacency && PA.boundary_edges.size() != PA.boundary_vertices.size())
      return groups;
    std::vector<Vertex_id> iA, iB;
    for(int v : PA.interior_vertices)
      iA.push_back(id[0][v]);
    for(int v : PB.interior_vertices)
      iB.push_back(id[1][v]);
    std::sort(iA.begin(), iA.end());
    std::sort(iB.begin(), iB.end());
    if(iA != iB)
      return groups;
    const Triangulation& A = T(0);
    if(vertex_adjacency) {
      // hourglass: 4 faces, 3 interior edges, 6 boundary edges, 1 interior vertex, 5 boundary
      if(PA.faces.size() == 4 && PA.interior_edges.size() == 3 && PA.boundary_edges.size() == 6 &&
         PA.interior_vertices.size() == 1 && PA.boundary_vertices.size() == 5)
      {
        const int c = PA.interior_vertices[0];
        for(int v : PA.boundary_vertices) {
          int count = 0;
          int g = A.vertex_halfedge[v], g0 = g;
          do {
            if(std::find(PA.boundary_edges.begin(), PA.boundary_edges.end(), g >> 1) !=
               PA.boundary_edges.end())
              ++count;
            g = A.ccw(g);
          } while(g != g0);
          if(count == 4) {
            const int h = halfedge_between(0, c, v);
            if(h != null_index) {
              groups.push_back({h});
              pattern = 3;
            }
            break;
          }
        }
      }
      return groups;
    }
    // pattern 1: no interior vertex, one reflex boundary vertex on each side
    if(PA.interior_vertices.empty()) {
      int a = null_index, b = null_index, na = 0, nb = 0;
      for(int v : PA.boundary_vertices)
        if(is_reflex(PA, v)) {
          a = v;
          ++na;
        }
      for(int v : PB.boundary_vertices)
        if(is_reflex(PB, v)) {
          b = v;
          ++nb;
        }
      if(na == 1 && nb == 1) {
        const int bA = vertex_with_id_like(1, b, 0);
        const int h = bA == null_index ? null_index : halfedge_between(0, a, bA);
        if(h != null_index && std::find(PA.boundary_edges.begin(), PA.boundary_edges.end(),
                                        h >> 1) != PA.boundary_edges.end())
        {
          groups.push_back({h});
          pattern = 0;
          return groups;
        }
      }
    }
    // pattern 2: one interior vertex and one reversed face touching it with two halfedges
    if(PA.interior_vertices.size() == 1) {
      const int v = PA.interior_vertices[0];
      int reversed = null_index, count = 0;
      for(int f : PA.faces)
        if(is_face_reversed(0, f)) {
          reversed = f;
          ++count;
        }
      if(count == 1) {
        std::vector<int> touching;
        for(int h : A.face_halfedges(reversed))
          if(A.source(h) == v)
            touching.push_back(h);
          else if(A.target(h) == v)
            touching.push_back(h ^ 1);
        if(touching.size() == 2) {
          auto rel = [&](int h) {
            const int g0 = partner_halfedge(0, touching[0]), g1 = partner_halfedge(0, touching[1]);
            const int g = partner_halfedge(0, h);
            if(g0 == null_index || g1 == null_index || g == null_index)
              return std::numeric_limits<double>::infinity();
            return A.length(h) / (A.length(touching[0]) + A.length(touching[1])) +
                   T(1).length(g) / (T(1).length(g0) + T(1).length(g1));
          };
          if(rel(touching[1]) < rel(touching[0]))
            std::swap(touching[0], touching[1]);
          groups.push_back(touching);
          pattern = 1;
          return groups;
        }
      }
    }
    // pattern 3: edges between two reversed faces
    if(PA.interior_vertices.size() % 2 == 0) {
      for(int e : std::vector<int>(PA.interior_edges)) {
        if(!A.edge_alive(e) || !is_compatible(0, e))
          continue;
        if(!is_face_reversed(0, A.face(2 * e)) || !is_face_reversed(0, A.face(2 * e + 1)))
          continue;
        const int u = A.source(2 * e), w = A.target(2 * e);
        const int uB = vertex_with_id_like(0, u, 1), wB = vertex_with_id_like(0, w, 1);
        if(PA.is_interior_vertex(u) && PA.is_interior_vertex(w) && PB.is_interior_vertex(uB) &&
           PB.is_interior_vertex(wB))
        {
          groups.push_back({2 * e});
          continue;
        }
        const int eB = partner_edge(0, e);
        if(!flippable(0, e) || !flippable(1, eB) || opposite_key(0, e) != opposite_key(1, eB))
          continue;
        const int k = A.target(A.next(2 * e)), l = A.target(A.next(2 * e + 1));
        const int kB = vertex_with_id_like(0, k, 1), lB = vertex_with_id_like(0, l, 1);
        if(!(PA.is_interior_vertex(k) && PA.is_interior_vertex(l) && PB.is_interior_vertex(kB) &&
             PB.is_interior_vertex(lB)))
          continue;
        do_flip(0, e);
        do_flip(1, eB);
        groups.push_back({2 * e});
      }
      if(!groups.empty()) {
        pattern = 2;
        return groups;
      }
    }
    // pattern 4 of the paper: no interior vertex, one interior edge pairing reflex ends
    if(PA.interior_vertices.empty()) {
      int found = null_index, qualifying = 0;
      for(int e : std::vector<int>(PA.interior_edges)) {
        if(!A.edge_alive(e))
          continue;
        const int u = A.source(2 * e), w = A.target(2 * e);
        const int uB = vertex_with_id_like(0, u, 1), wB = vertex_with_id_like(0, w, 1);
        if(uB == null_index || wB == null_index)
          continue;
        if(!(is_reflex(PA, u) && is_reflex(PA, w) && is_reflex(PB, uB) && is_reflex(PB, wB)))
          continue;
        if(partner_edge(0, e) == null_index) {
          // flip the B edge whose opposite vertices are u and w
          bool flipped = false;
          for(int eB : PB.interior_edges)
            if(T(1).edge_alive(eB) && !is_compatible(1, eB) &&
               opposite_key(1, eB) == key_of(id[0][u], id[0][w]) && flippable(1, eB))
            {
              do_flip(1, eB);
              flipped = true;
              break;
            }
          if(!flipped)
            continue;
        }
        found = 2 * e;
        ++qualifying;
      }
      if(qualifying == 1) {
        groups.push_back({found});
        pattern = 4;
      }
    }
    return groups;
  }

  /// merges inconsistent vertex pairs of the patches; returns the number of merges
  int merge_inconsistent_vertex_pairs(bool vertex_adjacency) {
    const auto t0 = std::chrono::steady_clock::now();
    int merges = 0;
    for(auto& pp : extract_patches(vertex_adjacency)) {
      // a collapse for an earlier patch may have removed elements of this one (patches can
      // share vertices): its description is stale, so it waits for the next round
      if(!is_alive(pp.first) || !is_alive(pp.second))
        continue;
      int pattern = -1;
      const std::vector<std::vector<int>> groups =
          match_patterns(pp.first, pp.second, vertex_adjacency, pattern);
      for(const std::vector<int>& g : groups)
        if(collapse_group(g)) {
          ++merges;
          ++stats.merge_patterns[pattern];
        }
    }
    stats.seconds_merge_patterns += seconds_since(t0);
    return merges;
  }

  // ------------------------------------------------------------------ convexification
  /// moves inserted reflex vertices of single-loop patch boundaries toward the midpoint of
  /// their two boundary neighbours (paper Sec. 4.6.3); returns the number of moves
  int convexify_concave_patches() {
    const auto t0 = std::chrono::steady_clock::now();
    int moves = 0;
    for(auto& pp : extract_patches(false)) {
      if(!sizes_consistent(pp.first, pp.second))
        continue;
      for(Patch* P : {&pp.first, &pp.second}) {
        if(P->loops.size() != 1)
          continue;
        const int s = P->side;
        const Triangulation& t = T(s);
        const std::vector<int>& loop = P->loops[0];
        for(std::size_t i = 0; i < loop.size(); ++i) {
          const int h_in = loop[i], h_out = loop[(i + 1) % loop.size()];
          const int v1 = t.target(h_in);
          if(t.source(h_out) != v1 || v1 < n[s] || is_merged(s, v1))
            continue;
          if(P->normalized_angle[v1] < pi)
            continue;
          auto vec = [&](int h) {
            const double a = t.signpost[h] * two_pi / t.angle_sum(t.source(h));
            return Vec2::polar(t.length(h), a);
          };
          const Vec2 p0 = vec(h_in ^ 1), p2 = vec(h_out);
          const Vec2 d = p2 - p0;
          const Vec2 target = 0.5 * (p0 + p2) + 0.001 * Vec2(d.y, -d.x);
          const Trace_result r =
              tri[s].trace_on_intrinsic(Surface_point::vertex(v1), target.arg(), target.norm());
          if(tri[s].relocate(v1, r.end, false) == OK) {
            // v1 stands for an input vertex of the other model, now off its image
            const Vertex_id x = id[s][v1];
            moved[1 - s][s == 1 ? int(x) : int(x - n[0])] = 1;
            ++moves;
            ++stats.relocations;
          }
        }
      }
    }
    stats.seconds_convexify += seconds_since(t0);
    return moves;
  }

  /// sizes of the remaining patches (faces per patch) of side A
  std::vector<int> remaining_patch_sizes() const {
    std::vector<int> sizes;
    for(auto& pp : extract_patches(false))
      sizes.push_back(int(pp.first.faces.size()));
    return sizes;
  }

  // ------------------------------------------------------------------ splitting merged vertices
  double min_height_at(int side, int v) const {
    const Triangulation& t = T(side);
    double m = std::numeric_limits<double>::infinity();
    const int h0 = t.vertex_halfedge[v];
    int h = h0;
    do {
      const double opp = t.length(t.next(h));
      m = std::min(m, 2 * t.face_area(t.face(h)) / opp);
      h = t.ccw(h);
    } while(h != h0);
    return m;
  }
  double rescaled_angle(int side, int h) const {
    const Triangulation& t = T(side);
    return t.signpost[h] * two_pi / t.angle_sum(t.source(h));
  }

  /// splits every merged vertex that is not an anchor; false if a split is infeasible
  bool split_merged_vertices() {
    std::vector<int> merged;
    for(int v = 0; v < T(0).vertices_capacity(); ++v)
      if(T(0).vertex_alive(v) && is_merged(0, v) && !is_anchor(0, v))
        merged.push_back(v);
    for(int vA : merged) {
      const Vertex_id m = id[0][vA];
      const std::pair<int, int> ab = decode_merged(m);
      const Vertex_id uA = plain_id(0, ab.first), uB = plain_id(1, ab.second);
      moved[0][ab.first] = moved[1][ab.second] = 1;
      const int vB = vertex_of[1].at(m);
      // the pair of edges most opposite in both models
      std::vector<int> out;
      int h = T(0).vertex_halfedge[vA], h0 = h;
      do {
        out.push_back(h);
        h = T(0).ccw(h);
      } while(h != h0);
      double best = std::numeric_limits<double>::infinity();
      int b0 = -1, b1 = -1;
      for(std::size_t i = 0; i < out.size(); ++i)
        for(std::size_t j = i + 1; j < out.size(); ++j) {
          const int gi = partner_halfedge(0, out[i]), gj = partner_halfedge(0, out[j]);
          if(gi == null_index || gj == null_index)
            return false;
          auto sep = [](double x, double y) {
            const double d = standardize_angle(x - y, two_pi);
            return std::min(d, two_pi - d);
          };
          const double cost = (pi - sep(rescaled_angle(0, out[i]), rescaled_angle(0, out[j]))) +
                              (pi - sep(rescaled_angle(1, gi), rescaled_angle(1, gj)));
          if(cost < best) {
            best = cost;
            b0 = out[i];
            b1 = out[j];
          }
        }
      if(b0 < 0)
        return false;
      const std::array<int, 2> hv0{{b0, partner_halfedge(0, b0)}};
      const std::array<int, 2> hv1{{b1, partner_halfedge(0, b1)}};
      const std::array<int, 2> vv{{vA, vB}};
      for(int s = 0; s < 2; ++s) {
        double t0 = rescaled_angle(s, hv0[s]), t1 = rescaled_angle(s, hv1[s]);
        if(t0 > t1)
          t1 += two_pi;
        double dir = 0.55 * t0 + 0.45 * t1;
        if(s == 1)
          dir += pi;
        dir = standardize_angle(dir, two_pi);
        const double len = 0.1 * min_height_at(s, vv[s]);
        const double unscaled = dir * T(s).angle_sum(vv[s]) / two_pi;
        unregister_star(s, vv[s]);
        vertex_of[s].erase(m);
        Error_code ec = OK;
        const int hn = tri[s].split_vertex(hv0[s], hv1[s], unscaled, len, &ec);
        if(hn == null_index) {
          register_star(s, vv[s]);
          vertex_of[s][m] = vv[s];
          return false;
        }
        const int nv = T(s).target(hn);
        if(int(id[s].size()) <= nv)
          id[s].resize(nv + 1, -1);
        id[s][vv[s]] = s == 0 ? uA : uB; // the old vertex keeps its model's own id
        id[s][nv] = s == 0 ? uB : uA;    // the new one is the other model's vertex
        register_vertex(s, vv[s]);
        register_vertex(s, nv);
        register_star(s, vv[s]);
        register_star(s, nv);
      }
      ++stats.splits;
    }
    return true;
  }

  // ------------------------------------------------------------------ min-angle flips
  // The smallest corner of a triangle is opposite its shortest side and is at most 60
  // degrees, where the cosine decreases: comparing smallest angles is comparing the cosines of
  // the corners opposite the shortest sides (reversed), one division instead of three arc
  // cosines per triangle.
  static double min_angle_cosine(double a, double b, double c) {
    if(b < a)
      std::swap(a, b);
    if(c < a)
      std::swap(a, c);
    const double denominator = 2 * b * c;
    return denominator > 0 ? (b * b + c * c - a * a) / denominator : 1.;
  }
  static double min_angle_cosine_of(const Triangulation& t, int f) {
    const std::array<int, 3> h = t.face_halfedges(f);
    return min_angle_cosine(t.length(h[0]), t.length(h[1]), t.length(h[2]));
  }
  /// length of the other diagonal of the diamond of e: the edge a flip of e would create
  double flipped_diagonal(int side, int e) const {
    Vec2 i, j, k, l;
    tri[side].diamond_layout(e, i, j, k, l);
    return std::sqrt(dot(k - l, k - l));
  }
  /// cosine of the smallest corner angle of the two triangles of the diamond of e after a flip
  double min_angle_cosine_after_flip(int side, int e) const {
    const Triangulation& t = T(side);
    const double diagonal = flipped_diagonal(side, e);
    const int h = 2 * e, g = 2 * e + 1;
    return std::max(min_angle_cosine(diagonal, t.length(t.prev(g)), t.length(t.next(h))),
                    min_angle_cosine(diagonal, t.length(t.prev(h)), t.length(t.next(g))));
  }
  /// flips pairs of corresponding edges, from a queue that starts with every edge of side 0:
  /// edge e and its partner eB, both with two distinct faces (for the diamond layouts), are
  /// flipped when `improves(e, eB)` and both are flippable (tested last: most edges do not
  /// improve); the four outer edges of a flipped diamond are queued again. Returns the flips.
  template <class Improves>
  long flip_pairs_while(const Improves& improves) {
    const Triangulation& t = T(0);
    const int ne = t.edges_capacity();
    std::vector<char> queued(ne, 1);
    std::deque<int> q;
    for(int e = 0; e < ne; ++e)
      if(t.edge_alive(e))
        q.push_back(e);
      else
        queued[e] = 0;
    long flips = 0;
    while(!q.empty()) {
      const int e = q.front();
      q.pop_front();
      queued[e] = 0;
      const int eB = partner_edge(0, e);
      if(eB == null_index || t.face(2 * e) == t.face(2 * e + 1) ||
         T(1).face(2 * eB) == T(1).face(2 * eB + 1))
        continue;
      if(!improves(e, eB) || !flippable(0, e) || !flippable(1, eB))
        continue;
      do_flip(0, e);
      do_flip(1, eB);
      ++flips;
      for(int g : {t.next(2 * e), t.prev(2 * e), t.next(2 * e + 1), t.prev(2 * e + 1)})
        if(!queued[g >> 1]) {
          queued[g >> 1] = 1;
          q.push_back(g >> 1);
        }
    }
    return flips;
  }
  /// flips pairs while the smallest angle of their four triangles grows (its cosine shrinks)
  void flip_to_maximize_min_angle() {
    stats.min_angle_flips += flip_pairs_while([&](int e, int eB) {
      const double before = std::max({min_angle_cosine_of(T(0), T(0).face(2 * e)),
                                      min_angle_cosine_of(T(0), T(0).face(2 * e + 1)),
                                      min_angle_cosine_of(T(1), T(1).face(2 * eB)),
                                      min_angle_cosine_of(T(1), T(1).face(2 * eB + 1))});
      // max(a0, a1) < before fails when a0 >= before already: side 1 is then not laid out
      const double a0 = min_angle_cosine_after_flip(0, e);
      if(a0 >= before)
        return false;
      return std::max(a0, min_angle_cosine_after_flip(1, eB)) < before;
    });
  }

  /// flips pairs while a flip lowers the symmetric Dirichlet energy of the two faces of the
  /// diamond by more than a relative `margin`; each flip lowers the total energy, so the pass
  /// ends
  void flip_to_lower_energy(double margin) {
    const Triangulation& A = T(0);
    const Triangulation& B = T(1);
    stats.energy_flips += flip_pairs_while([&](int e, int eB) {
      const int h = 2 * e, g = h ^ 1;
      const int hB = partner_halfedge(0, h), gB = hB ^ 1;
      const double before = face_energy(A, h, B, hB) + face_energy(A, g, B, gB);
      const double dA = flipped_diagonal(0, e), dB = flipped_diagonal(1, eB);
      // the faces after the flip, corners in corresponding order: (l, j, k) and (k, i, l)
      const double after = lengths_energy(dA, A.length(A.prev(g)), A.length(A.next(h)), dB,
                                          B.length(B.prev(gB)), B.length(B.next(hB))) +
                           lengths_energy(dA, A.length(A.prev(h)), A.length(A.next(g)), dB,
                                          B.length(B.prev(hB)), B.length(B.next(gB)));
      return after < before * (1 - margin);
    });
  }

  // ------------------------------------------------------------------ incremental moves
  /// moves the images of the input vertices inside the current compatible triangulation
  /// instead of building a new one: every inserted vertex whose image in `images` differs from
  /// its location is relocated within its star (the connectivity is kept, every triangle of
  /// the star must stay positively oriented), then corresponding edges are flipped while that
  /// raises the smallest angle. Vertices that cannot move yet (their image outside the star
  /// while a neighbour still has to move) are retried after the others. Returns false if a
  /// merged vertex would move or an image stays outside its vertex's star; the object is then
  /// partly moved and must be discarded. With `held` not null, the vertices that cannot reach
  /// their images stay where they are instead (a partial move; they are listed in `*held` as
  /// (side of the image, input vertex)).
  /// `relocations` receives the vertices moved.
  bool relocate_images(const std::array<std::vector<Surface_point>, 2>& images,
                       int& relocations,
                       std::vector<std::pair<int, int>>* held = nullptr) {
    relocations = 0;
    if(held)
      held->clear();
    std::vector<std::pair<int, int>> pending; // (side of the image, input vertex)
    for(int from = 0; from < 2; ++from) {
      const int to = 1 - from;
      for(int i = 0; i < n[from]; ++i) {
        const Surface_point& target = images[from][i];
        auto it = vertex_of[to].find(plain_id(from, i));
        if(it == vertex_of[to].end()) {
          // merged with a vertex of the other model (original vertex i of `from` has the
          // merged id): it sits on that input vertex and stays
          auto m = vertex_of[to].find(id[from][i]);
          if(m == vertex_of[to].end() || !(tri[to].location(m->second) == target))
            return false;
          continue;
        }
        if(!(tri[to].location(it->second) == target))
          pending.push_back({from, i});
      }
    }
    while(!pending.empty()) {
      std::vector<std::pair<int, int>> later;
      for(const auto& fi : pending) {
        const int from = fi.first, to = 1 - from;
        const int v = vertex_of[to].at(plain_id(from, fi.second));
        const Surface_point& target = images[from][fi.second];
        if(target.is_vertex()) { // an image on an input vertex would merge two vertices: it
          later.push_back(fi);   // never moves (held, or the move fails)
          continue;
        }
        bool done = false;
        // an image just outside the star: the pair flip of the link edge it lies beyond
        // takes the face it is in into the star (at most a few times per vertex)
        for(int attempt = 0; attempt < 4 && !done; ++attempt) {
          const Surface_point p = tri[to].equivalent_point_on_intrinsic(target);
          if(relocate_checked(to, v, p, target))
            done = true;
          else if(!open_star_towards(to, v, p))
            break;
        }
        if(done) {
          moved[from][fi.second] = 0; // at its image again
          ++relocations;
        } else
          later.push_back(fi);
      }
      if(later.size() == pending.size()) {
        if(!held)
          return false;
        *held = std::move(later);
        break;
      }
      pending.swap(later);
    }
    flip_to_maximize_min_angle();
    return true;
  }

  /// relocates inserted vertex v of `side` to intrinsic point p, located exactly at input
  /// point `target`, if the star stays positively oriented and every spoke still traces over
  /// the input mesh to its endpoint (as the overlay needs); otherwise leaves everything as it
  /// was and returns false
  bool relocate_checked(int side, int v, const Surface_point& p, const Surface_point& target) {
    Tri& S = tri[side];
    const Triangulation& t = T(side);
    // the state relocate() changes: spoke lengths, the signposts at both ends of every
    // spoke, v's location
    struct Saved
    {
      int h;
      double length, out, in;
    };
    std::vector<Saved> saved;
    const int h0 = t.vertex_halfedge[v];
    int h = h0;
    do {
      saved.push_back({h, t.length(h), t.signpost[h], t.signpost[h ^ 1]});
      h = t.ccw(h);
    } while(h != h0);
    const Surface_point old_location = S.location(v);
    if(S.relocate(v, p, false, &target) != OK)
      return false; // refused before anything changed
    bool traced = true;
    std::vector<Surface_point> path;
    for(const Saved& x : saved) {
      for(int g : {x.h, x.h ^ 1}) {
        const double err = S.trace_halfedge(g, path, true);
        const Surface_point& dst = S.location(t.target(g));
        if(dst.is_face() ? !(err <= relocation_trace_tolerance * t.length(g))
                         : path.size() < 2 || path.back() != dst)
        {
          traced = false;
          break;
        }
      }
      if(!traced)
        break;
    }
    if(traced)
      return true;
    S.restore_star(v, old_location, [&](auto&& set) {
      for(const Saved& x : saved)
        set(x.h, x.length, x.out, x.in);
    });
    return false;
  }

  /// flips, on both sides, the link edge of vertex v of `side` beyond which the intrinsic
  /// point p lies, so that the face containing p joins the star of v; false if p is not in a
  /// face next to the star or the pair is not flippable
  bool open_star_towards(int side, int v, const Surface_point& p) {
    const Triangulation& t = T(side);
    const Surface_point q = Tri::reduce(t, p);
    if(q.is_vertex())
      return false;
    const int f0 = q.is_face() ? q.element : t.face(2 * q.element);
    const int f1 = q.is_face() ? q.element : t.face(2 * q.element + 1);
    const int h0 = t.vertex_halfedge[v];
    int h = h0;
    do {
      const int link = t.next(h); // opposite v in face(h)
      const int far = t.face(link ^ 1);
      if(far == f0 || far == f1) {
        const int e = link >> 1, g = partner_edge(side, e);
        if(g == null_index || !flippable(side, e) || !flippable(1 - side, g))
          return false;
        do_flip(side, e);
        do_flip(1 - side, g);
        return true;
      }
      h = t.ccw(h);
    } while(h != h0);
    return false;
  }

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
  double energy() const {
    double E = 0;
    const Triangulation& A = T(0);
    const Triangulation& B = T(1);
    for(int f = 0; f < A.faces_capacity(); ++f) {
      if(!A.face_alive(f))
        continue;
      const int h = A.face_halfedge[f];
      const int g = partner_halfedge(0, h);
      E += face_energy(A, h, B, g);
    }
    return E;
  }
  /// energy of the face pair starting at corresponding halfedges h (A) and g (B)
  double face_energy(const Triangulation& A, int h, const Triangulation& B, int g) const {
    return lengths_energy(A.length(h), A.length(A.next(h)), A.length(A.prev(h)), B.length(g),
                          B.length(B.next(g)), B.length(B.prev(g)));
  }
  /// energy of the face pair with consecutive side lengths (a0, a1, a2) on A, (b0, b1, b2) on B
  /// (before the scaling to area 1)
  double lengths_energy(double a0, double a1, double a2, double b0, double b1, double b2) const {
    const double sa = area_scale[0], sb = area_scale[1];
    a0 *= sa;
    a1 *= sa;
    a2 *= sa;
    b0 *= sb;
    b1 *= sb;
    b2 *= sb;
    const Vec2 pa = third_corner(a0, a1, a2), pb = third_corner(b0, b1, b2);
    // D = [c1 - c0, c2 - c0] with c0 = 0, c1 = (l0, 0)
    const double areaA = 0.5 * a0 * pa.y, areaB = 0.5 * b0 * pb.y;
    // J = DB DA^-1, DA = [[a0, pa.x], [0, pa.y]]
    const double inv00 = 1 / a0, inv01 = -pa.x / (a0 * pa.y), inv11 = 1 / pa.y;
    const double j00 = b0 * inv00, j01 = b0 * inv01 + pb.x * inv11, j10 = 0, j11 = pb.y * inv11;
    const double J2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
    const double detJ = j00 * j11 - j01 * j10;
    const double Jinv2 = J2 / (detJ * detJ); // ||J^-1||^2 = ||J||^2 / det^2 in 2D
    return areaB * J2 + areaA * Jinv2;
  }

  double minimum_angle() const { return std::min(tri[0].minimum_angle(), tri[1].minimum_angle()); }

  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CORE_H
