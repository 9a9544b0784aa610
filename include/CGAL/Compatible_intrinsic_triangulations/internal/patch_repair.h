// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PATCH_REPAIR_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PATCH_REPAIR_H

// Repair of the vertex images inside the incompatible patches that a failed CIT construction
// leaves (issue 18, part 2): the images of the vertices inside a patch's region are replaced by
// those of a map that is bijective by construction, and the rest of the map is left untouched.
//
// Regions: each patch of side A, grown by a number of rings of faces, with the faces across its
// incompatible border edges and its holes added until one loop of compatible edges bounds it;
// overlapping regions are merged. Side B's region is bounded by the partners of that loop: the
// same cycle of vertices. Each region, a triangulated disk, is embedded in the unit disk by a
// Tutte embedding with mean-value weights (Floater 2003) from its intrinsic lengths and angles
// (uniform weights if those fail), the boundary cycle on the circle at the same parameters on
// both sides (the mean of the two sides' relative boundary lengths), anchors inside fixed at the
// same point. phi_A and phi_B are then bijections onto the disk (convex boundary, positive
// weights; every embedded face is checked with the layout kernel's orientation predicate), and
// psi = phi_B^-1 o phi_A is a bijection of the two regions that is the identity on their common
// boundary. The new image of every input vertex inside is its image under psi (A's vertices) or
// psi^-1 (B's vertices). A CIT is then built again from the repaired images
// (Compatible_intrinsic_triangulation_3::initialize_from_points()). This resolves shear that
// flips and merges cannot. A Tutte embedding alone would also crowd a protrusion of one surface
// into a spot of the disk again; each embedding is therefore relaxed by the flip-free
// minimization of its symmetric Dirichlet energy against the region's intrinsic triangles
// (internal/seamless_distortion.h), its boundary and anchors held, before psi is formed.

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/seamless_distortion.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// counters of one call of `Patch_repair::repair()`
struct Patch_repair_counts
{
  int patches = 0;  ///< incompatible patch pairs found
  int repaired = 0; ///< patch pairs whose interior images were replaced
  int images = 0;   ///< vertex images replaced
  // patch pairs left alone, by reason
  int not_grown = 0;    ///< no region: half of the surface, or not bounded by one loop
  int not_disks = 0;    ///< a side is not a disk, or has no vertex inside
  int not_matching = 0; ///< the vertex cycles or the vertices inside do not correspond
  int not_embedded = 0; ///< a Tutte embedding has a face that is not counterclockwise
  int not_located = 0;  ///< an embedded vertex is not inside the other side's embedding
};

template <class Layout>
class Patch_repair
{
  typedef Cit_core<Layout> Core;
  typedef typename Core::Patch Patch;
  typedef Signpost_core<Layout> Tri;

public:
  explicit Patch_repair(const Core& core)
    : c(core) {}

  /// replaces, in `images` (per side, the images of its input vertices on the other input
  /// mesh), the images of the vertices inside the region of every incompatible patch of the
  /// core (grown by `rings` rings of faces); regions that are not disks, whose boundaries or
  /// vertices inside do not correspond or whose embeddings are not valid are left alone
  Patch_repair_counts repair(std::array<std::vector<Surface_point>, 2>& images, int rings) const {
    Patch_repair_counts counts;
    const std::vector<std::pair<Patch, Patch>> pairs = c.extract_patches(false);
    counts.patches = int(pairs.size());
    // the regions of A to repair, one per patch, merged where they overlap
    std::vector<std::vector<int>> regions;
    std::vector<int> owner(std::size_t(T(0).faces_capacity()), -1); // face -> region
    for(const auto& pp : pairs) {
      if(owner[std::size_t(pp.first.faces.front())] >= 0)
        continue; // inside the region of an earlier patch
      std::vector<int> faces = pp.first.faces;
      bool ok = closure(faces, rings);
      for(bool merged = ok; merged && ok;) {
        merged = false;
        std::vector<int> absorbed;
        for(int f : faces)
          if(owner[std::size_t(f)] >= 0)
            absorbed.push_back(owner[std::size_t(f)]);
        std::sort(absorbed.begin(), absorbed.end());
        absorbed.erase(std::unique(absorbed.begin(), absorbed.end()), absorbed.end());
        for(int r : absorbed) {
          for(int f : regions[std::size_t(r)]) {
            faces.push_back(f);
            owner[std::size_t(f)] = -1;
          }
          regions[std::size_t(r)].clear();
          merged = true;
        }
        if(merged) {
          std::sort(faces.begin(), faces.end());
          faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
          ok = closure(faces, 0);
        }
      }
      if(!ok) {
        ++counts.not_grown;
        continue;
      }
      for(int f : faces)
        owner[std::size_t(f)] = int(regions.size());
      regions.push_back(std::move(faces));
    }
    std::unordered_set<Vertex_id> done; // a vertex's image is replaced at most once per call
    for(const std::vector<int>& faces : regions) {
      if(faces.empty())
        continue; // merged into a later one
      Patch PA, PB;
      PA.side = 0;
      PA.faces = faces;
      c.analyse_patch(PA);
      const bool ok = PA.loops.size() == 1 && region_b(PA, PB);
      if(!ok) {
        ++counts.not_grown;
        continue;
      }
      const int n = repair_pair(PA, PB, images, done, counts);
      if(n > 0) {
        ++counts.repaired;
        counts.images += n;
      }
    }
    return counts;
  }

private:
  const Core& c;

  const Triangulation& T(int side) const { return c.T(side); }

  // ------------------------------------------------------------------ patch regions
  /// the region of A to repair around the faces `seed`: grown by `rings` rings of
  /// vertex-adjacent faces, the faces across every incompatible border edge added, and the holes
  /// (the parts of the complement that are not the largest, found by flooding at most half of
  /// the surface from each border loop) filled, until the region is bounded by compatible edges
  /// (replacing `faces`); false if it covers half of the surface
  bool closure(std::vector<int>& faces, int rings) const {
    const Triangulation& t = T(0);
    const std::size_t half = std::size_t(t.number_of_faces()) / 2;
    std::unordered_set<int> in(faces.begin(), faces.end());
    auto add = [&](int f) {
      if(in.insert(f).second)
        faces.push_back(f);
    };
    for(int r = 0; r < rings; ++r) {
      const std::vector<int> current = faces;
      for(int f : current)
        for(int h : t.face_halfedges(f)) {
          int g = h;
          do {
            add(t.face(g));
            g = t.ccw(g);
          } while(g != h);
        }
    }
    for(bool changed = true; changed;) {
      changed = false;
      if(faces.size() > half)
        return false;
      // incompatible border edges: the face across joins the region
      const std::vector<int> current = faces;
      for(int f : current)
        for(int h : t.face_halfedges(f))
          if(!in.count(t.face(h ^ 1)) && !c.is_compatible(0, h >> 1)) {
            add(t.face(h ^ 1));
            changed = true;
          }
      if(changed)
        continue;
      // holes: flood the complement from each border face, at most half of the surface
      std::unordered_set<int> seen;
      for(int f : current)
        for(int h : t.face_halfedges(f)) {
          const int g0 = t.face(h ^ 1);
          if(in.count(g0) || seen.count(g0))
            continue;
          std::vector<int> component{g0}, stack{g0};
          seen.insert(g0);
          bool outside = false;
          while(!stack.empty() && !outside) {
            const int g = stack.back();
            stack.pop_back();
            for(int k : t.face_halfedges(g)) {
              const int x = t.face(k ^ 1);
              if(in.count(x) || seen.count(x))
                continue;
              seen.insert(x);
              component.push_back(x);
              stack.push_back(x);
            }
            outside = component.size() > half;
          }
          if(!outside) {
            for(int x : component)
              add(x);
            changed = true;
          }
        }
    }
    return true;
  }

  /// the region of B bounded by the partners of the border of `PA` (on the same side of them):
  /// a flood of B's faces that does not cross those edges; false if it covers half of B
  bool region_b(const Patch& PA, Patch& out) const {
    const Triangulation& t = T(1);
    const std::size_t half = std::size_t(t.number_of_faces()) / 2;
    std::unordered_set<int> border;
    std::vector<int> stack;
    for(int h : PA.loops[0]) {
      const int g = c.partner_halfedge(0, h);
      if(g == null_index)
        return false;
      border.insert(g >> 1);
      stack.push_back(t.face(g));
    }
    std::unordered_set<int> in(stack.begin(), stack.end());
    std::vector<int> faces(in.begin(), in.end());
    std::sort(faces.begin(), faces.end());
    stack = faces;
    while(!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for(int h : t.face_halfedges(f)) {
        const int g = t.face(h ^ 1);
        if(border.count(h >> 1) || in.count(g))
          continue;
        in.insert(g);
        faces.push_back(g);
        stack.push_back(g);
        if(faces.size() > half)
          return false;
      }
    }
    out = Patch();
    out.side = 1;
    out.faces = faces;
    c.analyse_patch(out);
    return out.loops.size() == 1;
  }

  bool is_disk(const Patch& P) const {
    if(P.loops.size() != 1)
      return false;
    const long V = long(P.vertices.size()),
               E = long(P.interior_edges.size() + P.boundary_edges.size()),
               F = long(P.faces.size());
    return V - E + F == 1 && long(P.loops[0].size()) + long(P.interior_vertices.size()) == V;
  }

  // ------------------------------------------------------------------ one patch pair
  /// the input vertex of `side` that the vertex with id x stands for (itself, or its part of a
  /// merged pair), or -1 if it is an input vertex of the other side only
  int input_index(int side, Vertex_id x) const {
    if(c.is_merged_id(x))
      return side == 0 ? c.decode_merged(x).first : c.decode_merged(x).second;
    const Vertex_id nA = c.n[0];
    if(side == 0)
      return x < nA ? int(x) : -1;
    return x >= nA ? int(x - nA) : -1;
  }

  int repair_pair(const Patch& PA,
                  const Patch& PB,
                  std::array<std::vector<Surface_point>, 2>& images,
                  std::unordered_set<Vertex_id>& done,
                  Patch_repair_counts& counts) const {
    auto reject = [](int& reason) {
      ++reason;
      return 0;
    };
    if(!is_disk(PA) || !is_disk(PB) || PA.interior_vertices.empty())
      return reject(counts.not_disks);
    // the boundary cycles, as ids, must be the same up to rotation
    std::vector<int> loopA = PA.loops[0], loopB = PB.loops[0];
    if(loopA.size() != loopB.size())
      return reject(counts.not_matching);
    const std::size_t m = loopA.size();
    auto loop_id = [&](int side, int h) { return c.id[side][T(side).source(h)]; };
    std::size_t shift = m;
    for(std::size_t k = 0; k < m; ++k)
      if(loop_id(1, loopB[k]) == loop_id(0, loopA[0])) {
        shift = k;
        break;
      }
    if(shift == m)
      return reject(counts.not_matching);
    std::rotate(loopB.begin(), loopB.begin() + long(shift), loopB.end());
    for(std::size_t k = 0; k < m; ++k)
      if(loop_id(0, loopA[k]) != loop_id(1, loopB[k]))
        return reject(counts.not_matching);
    // the vertices inside. None may be repaired already. A vertex inside on one side only must
    // have an image that can move into the other side's patch: an input vertex of that first
    // side (alone, or merged with one of the other side). An anchor must be inside on both.
    const Patch* P[2] = {&PA, &PB};
    std::unordered_set<Vertex_id> inside[2], anchors;
    for(int s = 0; s < 2; ++s)
      for(int v : P[s]->interior_vertices) {
        const Vertex_id x = c.id[s][v];
        if(done.count(x))
          return reject(counts.not_matching);
        inside[s].insert(x);
        if(c.is_anchor(s, v))
          anchors.insert(x);
      }
    for(int s = 0; s < 2; ++s)
      for(Vertex_id x : inside[s])
        if(!inside[1 - s].count(x) && (input_index(s, x) < 0 || anchors.count(x)))
          return reject(counts.not_matching);
    // the boundary parameters: the mean of both sides' relative lengths
    std::vector<double> param(m + 1, 0.0);
    {
      double sum[2] = {0, 0};
      for(std::size_t k = 0; k < m; ++k) {
        sum[0] += T(0).length(loopA[k]);
        sum[1] += T(1).length(loopB[k]);
      }
      if(!(sum[0] > 0) || !(sum[1] > 0))
        return reject(counts.not_embedded);
      for(std::size_t k = 0; k < m; ++k)
        param[k + 1] =
            param[k] + 0.5 * (T(0).length(loopA[k]) / sum[0] + T(1).length(loopB[k]) / sum[1]);
    }
    std::unordered_map<int, Vec2> pos[2];
    if(!embed_both(PA, PB, loopA, loopB, param, anchors, pos[0], pos[1]))
      return reject(counts.not_embedded);
    // the new images: A's vertices through psi, B's through psi^-1 (anchors stay)
    std::vector<std::pair<int, Surface_point>> moved[2]; // per side: (input vertex, image)
    for(int s = 0; s < 2; ++s)
      for(int v : P[s]->interior_vertices) {
        const Vertex_id x = c.id[s][v];
        const int i = input_index(s, x);
        if(i < 0 || anchors.count(x))
          continue;
        Surface_point p;
        if(!locate(*P[1 - s], pos[1 - s], pos[s].at(v), p))
          return reject(counts.not_located);
        moved[s].emplace_back(i, p);
      }
    for(int s = 0; s < 2; ++s) {
      for(const auto& ip : moved[s])
        images[s][ip.first] = ip.second;
      done.insert(inside[s].begin(), inside[s].end());
    }
    return int(moved[0].size() + moved[1].size());
  }

  /// both embeddings, with each anchor inside at the same position on both: free Tutte
  /// embeddings relaxed together (relax_both()); if that fails, Tutte embeddings alone, one side
  /// embedded freely (mean-value weights, else uniform ones), the other with its anchors fixed
  /// where the first put them, A first, else B first
  bool embed_both(const Patch& PA,
                  const Patch& PB,
                  const std::vector<int>& loopA,
                  const std::vector<int>& loopB,
                  const std::vector<double>& param,
                  const std::unordered_set<Vertex_id>& anchors,
                  std::unordered_map<int, Vec2>& posA,
                  std::unordered_map<int, Vec2>& posB) const {
    const Patch* P[2] = {&PA, &PB};
    const std::vector<int>* loop[2] = {&loopA, &loopB};
    std::unordered_map<int, Vec2>* pos[2] = {&posA, &posB};
    // both free (mean-value weights, else uniform ones), then relaxed together with the anchors
    // pulled onto each other
    {
      bool free_ok = true;
      for(int s = 0; s < 2 && free_ok; ++s) {
        free_ok = false;
        for(bool uniform : {false, true}) {
          pos[s]->clear();
          if(embed(*P[s], *loop[s], param, uniform, {}, *pos[s])) {
            free_ok = true;
            break;
          }
        }
      }
      if(free_ok && relax_both(P, anchors, pos))
        return true;
    }
    // otherwise Tutte embeddings alone: the anchors of one side held where the other put them
    for(int first = 0; first < 2; ++first) {
      const int second = 1 - first;
      auto embed_side = [&](int s, const std::unordered_map<int, Vec2>& fixed) {
        for(bool uniform : {false, true}) {
          pos[s]->clear();
          if(embed(*P[s], *loop[s], param, uniform, fixed, *pos[s]))
            return true;
        }
        return false;
      };
      if(!embed_side(first, {}))
        return false; // the free embedding fails either way
      std::unordered_map<int, Vec2> fixed;
      for(Vertex_id x : anchors)
        fixed[c.vertex_of[second].find(x)->second] =
            pos[first]->at(c.vertex_of[first].find(x)->second);
      if(embed_side(second, fixed))
        return true;
      if(anchors.empty())
        return false; // the same free embedding would fail again
    }
    // both free, then both with their anchors at the midpoints of the two free positions
    std::unordered_map<int, Vec2> free[2];
    for(int s = 0; s < 2; ++s) {
      if(!embed(*P[s], *loop[s], param, false, {}, free[s]))
        return false;
    }
    std::unordered_map<int, Vec2> fixed[2];
    for(Vertex_id x : anchors) {
      const int v[2] = {c.vertex_of[0].find(x)->second, c.vertex_of[1].find(x)->second};
      const Vec2 mid = 0.5 * (free[0].at(v[0]) + free[1].at(v[1]));
      for(int s = 0; s < 2; ++s)
        fixed[s][v[s]] = mid;
    }
    for(int s = 0; s < 2; ++s) {
      pos[s]->clear();
      if(!embed(*P[s], *loop[s], param, false, fixed[s], *pos[s]))
        return false;
    }
    return true;
  }

  /// Tutte embedding of the patch with mean-value weights (or uniform ones), the boundary loop
  /// on the unit circle at `param` and the vertices of `fixed` where it says; false unless
  /// every face is embedded counterclockwise
  bool embed(const Patch& P,
             const std::vector<int>& loop,
             const std::vector<double>& param,
             bool uniform,
             const std::unordered_map<int, Vec2>& fixed,
             std::unordered_map<int, Vec2>& pos) const {
    const Triangulation& t = T(P.side);
    for(std::size_t k = 0; k < loop.size(); ++k)
      pos[t.source(loop[k])] = Vec2::polar(1.0, two_pi * param[k]);
    for(const auto& vp : fixed)
      pos[vp.first] = vp.second;
    std::unordered_map<int, int> index;
    for(int v : P.interior_vertices)
      if(!fixed.count(v))
        index.emplace(v, int(index.size()));
    const int m = int(index.size());
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd bx = Eigen::VectorXd::Zero(m), by = Eigen::VectorXd::Zero(m);
    for(const auto& vi : index) {
      const int v = vi.first, i = vi.second;
      double diagonal = 0;
      int h = t.vertex_halfedge[v], h0 = h;
      do {
        const int j = t.target(h);
        // mean-value weight: tan of the half angles at v on both sides of the edge, over its
        // length (positive for every triangle that is not degenerate)
        const double w = uniform ? 1.0
                                 : (std::tan(0.5 * t.corner_angle(h)) +
                                    std::tan(0.5 * t.corner_angle(t.next(h ^ 1)))) /
                                       t.length(h);
        if(!std::isfinite(w) || !(w > 0))
          return false;
        diagonal += w;
        const auto it = index.find(j);
        if(it != index.end()) {
          triplets.emplace_back(i, it->second, -w);
        } else {
          const Vec2& q = pos.at(j);
          bx[i] += w * q.x;
          by[i] += w * q.y;
        }
        h = t.ccw(h);
      } while(h != h0);
      triplets.emplace_back(i, i, diagonal);
    }
    if(m > 0) {
      Eigen::SparseMatrix<double> L(m, m);
      L.setFromTriplets(triplets.begin(), triplets.end());
      Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
      solver.compute(L);
      if(solver.info() != Eigen::Success)
        return false;
      const Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
      if(solver.info() != Eigen::Success)
        return false;
      for(const auto& vi : index) {
        if(!std::isfinite(x[vi.second]) || !std::isfinite(y[vi.second]))
          return false;
        pos[vi.first] = Vec2(x[vi.second], y[vi.second]);
      }
    }
    for(int f : P.faces) {
      const std::array<int, 3> w = t.face_vertices(f);
      if(!c.tri[P.side].left_turn(pos.at(w[0]), pos.at(w[1]), pos.at(w[2])))
        return false;
    }
    return true;
  }

  /// lowers the symmetric Dirichlet energy of both embeddings at once, each measured against
  /// its patch's intrinsic triangles scaled to the embedding's area, with the boundary loops
  /// held and every anchor inside pulled onto its partner's position and then made exact (the
  /// flip-free Newton minimization with landmark links of the orbifold embeddings,
  /// internal/seamless_distortion.h: every iterate has positive areas). A Tutte embedding
  /// crowds the inside of a protrusion into a spot; the relaxed one spreads it as far as the
  /// boundary allows, so that psi moves the images of the other side less unevenly. Returns
  /// false, leaving `pos` unchanged, unless every anchor was made exact and every face of both
  /// results is counterclockwise by the layout kernel's predicate.
  bool relax_both(const Patch* P[2],
                  const std::unordered_set<Vertex_id>& anchors,
                  std::unordered_map<int, Vec2>* pos[2]) const {
    namespace O = Orbifold;
    O::Seamless_mesh mesh[2];
    std::unordered_map<int, int> index[2]; // interior vertex -> variable
    std::size_t variables = 0;
    for(int s = 0; s < 2; ++s) {
      const Triangulation& t = T(s);
      for(int v : P[s]->interior_vertices)
        index[s].emplace(v, int(variables++));
      double intrinsic_area = 0, embedded_area = 0;
      for(int f : P[s]->faces) {
        const std::array<int, 3> w = t.face_vertices(f);
        intrinsic_area += t.face_area(f);
        embedded_area +=
            0.5 * cross(pos[s]->at(w[1]) - pos[s]->at(w[0]), pos[s]->at(w[2]) - pos[s]->at(w[0]));
      }
      if(!(intrinsic_area > 0) || !(embedded_area > 0))
        return false;
      const double scale = std::sqrt(embedded_area / intrinsic_area);
      mesh[s].length_scale = std::sqrt(embedded_area);
      for(int f : P[s]->faces) {
        const std::array<int, 3> w = t.face_vertices(f);
        std::array<O::Seam_corner, 3> corners;
        for(std::size_t k = 0; k < 3; ++k) {
          const auto it = index[s].find(w[k]);
          if(it != index[s].end()) {
            corners[k].variable = it->second;
          } else { // a boundary vertex, held
            corners[k].motion.tx = pos[s]->at(w[k]).x;
            corners[k].motion.ty = pos[s]->at(w[k]).y;
          }
        }
        const std::array<Vec2, 3> r = t.face_layout(f); // corners in face_vertices() order
        const double l1 = r[1].x * scale, along = r[2].x * scale, height = r[2].y * scale;
        if(!(l1 > 0) || !(height > 0) || !std::isfinite(along))
          return false;
        mesh[s].corners.push_back(corners);
        mesh[s].inverse_reference.push_back({{1 / l1, -along / (l1 * height), 0, 1 / height}});
        mesh[s].weight.push_back(t.face_area(f) / intrinsic_area);
      }
    }
    if(variables == 0)
      return true;
    std::vector<O::Landmark_link> links;
    for(Vertex_id x : anchors) {
      O::Landmark_link l;
      l.a = index[0].at(c.vertex_of[0].find(x)->second);
      l.b = index[1].at(c.vertex_of[1].find(x)->second);
      l.length_scale = std::sqrt(mesh[0].length_scale * mesh[1].length_scale);
      links.push_back(l);
    }
    Eigen::VectorXd x(2 * variables);
    for(int s = 0; s < 2; ++s)
      for(const auto& vi : index[s]) {
        x[2 * vi.second] = pos[s]->at(vi.first).x;
        x[2 * vi.second + 1] = pos[s]->at(vi.first).y;
      }
    O::Seamless_distortion_minimizer minimizer({&mesh[0], &mesh[1]}, links, variables);
    O::Distortion_options options;
    options.max_iterations = relaxation_iterations;
    const O::Distortion_report report = minimizer.minimize(x, options);
    if(!report.ok || report.links_snapped != links.size())
      return false;
    std::unordered_map<int, Vec2> relaxed[2] = {*pos[0], *pos[1]};
    for(int s = 0; s < 2; ++s) {
      for(const auto& vi : index[s])
        relaxed[s][vi.first] = Vec2(x[2 * vi.second], x[2 * vi.second + 1]);
      for(int f : P[s]->faces) {
        const std::array<int, 3> w = T(s).face_vertices(f);
        if(!c.tri[s].left_turn(relaxed[s].at(w[0]), relaxed[s].at(w[1]), relaxed[s].at(w[2])))
          return false;
      }
    }
    for(int s = 0; s < 2; ++s)
      pos[s]->swap(relaxed[s]);
    return true;
  }

  /// Newton iterations of the relaxation's first stage, before the anchors' links are pulled
  /// (each costs a sparse factorization of the two patches' size); the energy of a disk with
  /// its boundary held levels off within a few tens of them
  static constexpr std::size_t relaxation_iterations = 50;

  /// the point of the patch P's side whose embedding position is q: the face of P that
  /// contains q (the largest smallest barycentric coordinate) and q's coordinates in it, on
  /// the input mesh
  bool locate(const Patch& P,
              const std::unordered_map<int, Vec2>& pos,
              const Vec2& q,
              Surface_point& out) const {
    // the first face of the patch that contains q by the orientation predicate (boundary
    // included); for a point in none of them (outside the layout by rounding), the face whose
    // smallest barycentric coordinate of q is largest
    const Triangulation& t = T(P.side);
    const auto& layout = c.tri[P.side].layout();
    int best = null_index;
    double best_min = -std::numeric_limits<double>::infinity();
    std::array<double, 3> best_b{{0, 0, 0}};
    for(int f : P.faces) {
      const std::array<int, 3> w = t.face_vertices(f);
      const Vec2 a = pos.at(w[0]), b = pos.at(w[1]), d = pos.at(w[2]);
      if(!layout.left_turn(a, b, d))
        continue;
      const bool contains = layout.orientation(a, b, q) != CGAL::RIGHT_TURN &&
                            layout.orientation(b, d, q) != CGAL::RIGHT_TURN &&
                            layout.orientation(d, a, q) != CGAL::RIGHT_TURN;
      const double area = cross(b - a, d - a);
      const std::array<double, 3> l{
          {cross(b - q, d - q) / area, cross(d - q, a - q) / area, cross(a - q, b - q) / area}};
      const double lo = std::min({l[0], l[1], l[2]});
      if(contains || lo > best_min) {
        best_min = lo;
        best = f;
        best_b = l;
      }
      if(contains)
        break;
    }
    if(best == null_index)
      return false;
    double sum = 0;
    for(double& l : best_b) {
      l = std::max(l, 0.0);
      sum += l;
    }
    if(!(sum > 0))
      return false;
    for(double& l : best_b)
      l /= sum;
    // a point at a vertex of the patch would share that vertex's image
    if(std::max({best_b[0], best_b[1], best_b[2]}) >= 1)
      return false;
    out = c.tri[P.side].equivalent_point_on_input(
        Surface_point::face(best, best_b[0], best_b[1], best_b[2]));
    return true;
  }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PATCH_REPAIR_H
