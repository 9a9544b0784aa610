// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H

#include <CGAL/Compatible_intrinsic_triangulations/internal/seamless_distortion.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Orbifold_Tutte_parameterizer_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// holds the options of `compute_orbifold_initial_images()`.
struct Orbifold_initialization_options
{
  /// the orbifold of both embeddings: `Parallelogram` uses 4 cones, the others 3
  CGAL::Surface_mesh_parameterization::Orbifold_type orbifold_type =
      CGAL::Surface_mesh_parameterization::Parallelogram;
  /// the Laplacian weights: `Mean_value` (always positive) or `Cotangent`
  CGAL::Surface_mesh_parameterization::Weight_type weight_type =
      CGAL::Surface_mesh_parameterization::Mean_value;
  /// positions in the landmark lists of the landmarks used as cones, in seam order (the seam runs
  /// from the first cone through the others to the last). Empty: if there are exactly as many
  /// landmarks as cones, all of them in file order; otherwise they are chosen automatically.
  std::vector<std::size_t> cones;
  /// number of well-spread cone subsets tried by the automatic choice (the one with the lowest
  /// mean landmark error on the other landmarks is kept); at least 1
  std::size_t number_of_cone_trials = 6;
  /// the automatic choice first tries subsets whose landmarks are at least this far apart
  /// (relative to the bounding-box diagonal, on both meshes), preferring tips (landmarks far
  /// from the centroid)
  double min_cone_separation = 0.15;
  /// largest number of flipped (negatively oriented, not collapsed) embedding triangles accepted
  /// per mesh; more is an error (`ORBIFOLD_EMBEDDING_FOLDED`)
  std::size_t max_flipped_triangles = 0;
  /// an embedding triangle whose absolute area is below this fraction of the mean triangle area
  /// is counted as collapsed, not flipped (exact zero-area triangles always count). Collapsed
  /// triangles appear where a protrusion without a cone shrinks exponentially; they are reported,
  /// not rejected, and points are never located in them.
  double collapsed_relative_area = 1e-14;
  /// largest number of conductivity updates of an embedding with collapsed or much shrunk
  /// triangles (see `reweighting_target_area_ratio`): the Laplacian weight of each edge is
  /// scaled by the conductivities of its ends, lowered where the embedding shrinks the surface
  /// (see the manual); the weights stay positive, so that the embedding stays a bijective
  /// orbifold Tutte embedding. 0 disables the updates.
  std::size_t max_reweighting_iterations = 40;
  /// the updates stop once no triangle is collapsed and every face's share of the embedding's
  /// area is at least this fraction of its share of the surface's area
  double reweighting_target_area_ratio = 1e-6;
  /// used by `initialize_from_landmarks()` only: when no CIT can be built from the images, they
  /// are computed again with each of these values of `reweighting_target_area_ratio` in turn
  /// (0: the updates stop as soon as no triangle is collapsed). The conductivity updates lower
  /// the distortion of each embedding, but where a protrusion stays shrunk in one embedding and
  /// is enlarged in the other, the map between them can get too uneven for the CIT construction;
  /// fewer updates can then give a map from which it succeeds (SHREC 381 and 385). Not used with
  /// `minimize_distortion`, whose minimization starts from the Tutte embedding of the first
  /// target.
  std::vector<double> fallback_reweighting_target_area_ratios = {0.};
  /// start from the orbifold Tutte embeddings and lower their distortion: the symmetric
  /// Dirichlet energy of both embeddings is minimized by Newton steps that never flip or
  /// collapse a triangle, with the seams exact (the embeddings stay seamless and bijective), and,
  /// with `match_landmarks`, every non-cone landmark pair is pulled onto one point of the
  /// orbifold (see `distortion_area_weights` for the energy). Off (the default): the orbifold
  /// Tutte embeddings (with conductivity updates) are the result. Opt-in for now: it takes about
  /// a minute on pairs of 10k faces and has been measured on few pairs (see the user manual).
  bool minimize_distortion = false;
  /// with `minimize_distortion`: make every landmark map exactly onto its partner (not only the
  /// cones), so that all landmarks become vertex-to-vertex images (anchors of the CIT)
  bool match_landmarks = true;
  /// the energy of the distortion minimization. Empty: the symmetric Dirichlet energy. Otherwise
  /// a conformal energy, Hormann and Greiner's MIPS \f$\sigma_1/\sigma_2 + \sigma_2/\sigma_1\f$
  /// plus \f$w (\sigma_1\sigma_2 + 1/(\sigma_1\sigma_2))\f$ for the area distortion, minimized
  /// for each weight \f$w\f$ of the list in turn, each stage starting from the previous one.
  /// A CIT is built most easily from a map that preserves angles (the intrinsic Delaunay
  /// triangulations of corresponding points then agree), and a map that also preserves areas has
  /// a lower energy: `initialize_from_landmarks()` builds the CIT from each stage until one
  /// builds without the patch repair, and keeps the stage whose CIT has the lowest energy.
  /// Without a CIT to test, the images of the last stage are the result. No stage with
  /// \f$w = 0\f$ by default: MIPS alone lets a shrunk protrusion shrink further (it differs from
  /// \f$w = 10^{-6}\f$ only where areas are distorted by \f$10^3\f$ and more), and it was
  /// measured to be by far the slowest stage.
  std::vector<double> distortion_area_weights = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
  /// largest number of Newton iterations of the distortion minimization before the landmarks
  /// are pulled together (each penalty stage then has at most a fifth of it)
  std::size_t max_distortion_iterations = 300;
};

/// \ingroup PkgCITRef
/// lists the outcomes of `compute_orbifold_initial_images()`.
enum Orbifold_initialization_status {
  ORBIFOLD_OK = 0,            ///< success
  ORBIFOLD_INVALID_MESH,      ///< a mesh is not a closed, connected, genus-0 triangle mesh
  ORBIFOLD_INVALID_LANDMARKS, ///< out of range, duplicates, too few, counts differ
  ORBIFOLD_INVALID_CONES,     ///< the cone positions are wrong (count, range, duplicates)
  ORBIFOLD_NO_SEAM,           ///< no disjoint cut paths between the cones were found
  ORBIFOLD_EMBEDDING_FAILED,  ///< the linear solve of the orbifold Tutte embedding failed
  ORBIFOLD_EMBEDDING_FOLDED   ///< more than `max_flipped_triangles` flipped triangles
};

/// \ingroup PkgCITRef
/// reports the outcome of `compute_orbifold_initial_images()`. Errors are relative to the
/// bounding-box diagonal of the mesh the distance is measured on.
struct Orbifold_initialization_result
{
  /// `true` on success
  bool ok = false;
  /// the outcome
  Orbifold_initialization_status status = ORBIFOLD_OK;
  /// what went wrong on failure; on success empty, or why the distortion was not lowered (with
  /// `Orbifold_initialization_options::minimize_distortion`: the Tutte images are then kept)
  std::string message;
  /// the orbifold type used
  CGAL::Surface_mesh_parameterization::Orbifold_type orbifold_type =
      CGAL::Surface_mesh_parameterization::Parallelogram;
  /// positions in the landmark lists of the cones used, in seam order
  std::vector<std::size_t> cones;
  /// whether the cones were chosen automatically
  bool cones_chosen_automatically = false;
  /// number of cone subsets embedded (1 unless chosen automatically)
  std::size_t cone_trials = 0;
  /// the cone subsets whose embeddings succeeded, best first (`cones` is the first): if no CIT
  /// can be built from the images, the next subsets can be tried by passing them as
  /// `Orbifold_initialization_options::cones` (as `cit_map` does)
  std::vector<std::vector<std::size_t>> cone_subsets_by_preference;
  /// flipped (negatively oriented) embedding triangles of A and B
  std::array<std::size_t, 2> flipped_triangles = {{0, 0}};
  /// collapsed embedding triangles (zero area, or below `collapsed_relative_area`) of A and B
  std::array<std::size_t, 2> collapsed_triangles = {{0, 0}};
  /// smallest embedding triangle area relative to the mean, for A and B
  std::array<double, 2> min_area_ratio = {{0, 0}};
  /// collapsed embedding triangles of A and B before the conductivity updates (equal to
  /// `collapsed_triangles` when there were none)
  std::array<std::size_t, 2> collapsed_before_reweighting = {{0, 0}};
  /// conductivity updates kept for A and B (0 when the plain embedding already had no collapsed
  /// triangle and met `Orbifold_initialization_options::reweighting_target_area_ratio`)
  std::array<std::size_t, 2> reweighting_iterations = {{0, 0}};
  /// points of A (resp. B) not inside any triangle of the other tiling, located at the
  /// nearest triangle instead
  std::array<std::size_t, 2> unlocated_points = {{0, 0}};
  /// number of non-cone landmarks the error is measured on (per direction)
  std::size_t number_of_error_landmarks = 0;
  /// mean and largest distance between the image of a non-cone landmark and its partner, over
  /// both directions, relative to the bounding-box diagonal of the target mesh
  double landmark_error_mean = 0;
  /// see `landmark_error_mean`
  double landmark_error_max = 0;
  /// symmetric Dirichlet energy (area-weighted mean, at least 4) of the orbifold Tutte
  /// embeddings of A and B, each scaled to the area of the surface; infinite when an embedding
  /// has a collapsed triangle
  std::array<double, 2> tutte_energy = {{0, 0}};
  /// the same energy of the embeddings the images come from (equal to `tutte_energy` without
  /// `Orbifold_initialization_options::minimize_distortion`)
  std::array<double, 2> embedding_energy = {{0, 0}};
  /// Newton iterations of the distortion minimization (0 without it)
  std::size_t distortion_iterations = 0;
  /// landmarks (cones included) whose images are exactly their partners, in both directions
  std::size_t matched_landmarks = 0;
  /// stages of the distortion minimization run (see
  /// `Orbifold_initialization_options::distortion_area_weights`)
  std::size_t distortion_stages = 0;
  /// the stage whose images are the result (1 for the first; 0 without the minimization)
  std::size_t distortion_stage_kept = 0;
  /// the area weight of the stage kept (negative: the symmetric Dirichlet energy)
  double distortion_area_weight = -1;
  /// wall-clock time of the whole call, in seconds
  double seconds = 0;

  /// returns `ok`
  explicit operator bool() const { return ok; }
};

/// \ingroup PkgCITRef
/// what the caller of `compute_orbifold_initial_images()` says about a set of images offered to
/// it (each stage of the distortion minimization, or the Tutte images).
struct Orbifold_stage_assessment
{
  /// the images can be used (for example: a CIT builds from them)
  bool usable = false;
  /// among usable images, lower is better (for example: the energy of the CIT built from them);
  /// of equal costs the earlier stage is kept
  double cost = 0;
  /// offer no later stage: the minimization stops here
  bool stop = false;
};

/// \ingroup PkgCITRef
/// returns the name of `t` (`"square"`, `"diamond"`, `"triangle"`, `"parallelogram"`).
inline const char* orbifold_type_name(CGAL::Surface_mesh_parameterization::Orbifold_type t) {
  switch(t) {
  case CGAL::Surface_mesh_parameterization::Square:
    return "square";
  case CGAL::Surface_mesh_parameterization::Diamond:
    return "diamond";
  case CGAL::Surface_mesh_parameterization::Triangle:
    return "triangle";
  case CGAL::Surface_mesh_parameterization::Parallelogram:
    return "parallelogram";
  }
  return "unknown";
}

/// \ingroup PkgCITRef
/// returns the number of cones of `t`: 4 for `Parallelogram`, 3 otherwise.
inline std::size_t number_of_orbifold_cones(CGAL::Surface_mesh_parameterization::Orbifold_type t) {
  return t == CGAL::Surface_mesh_parameterization::Parallelogram ? 4 : 3;
}

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Orbifold {

typedef CGAL::Exact_predicates_inexact_constructions_kernel EK;
typedef EK::Point_2 P2;
typedef EK::Point_3 P3;
typedef CGAL::Surface_mesh<P3> Smesh;
typedef boost::graph_traits<Smesh>::vertex_descriptor Sv;
typedef boost::graph_traits<Smesh>::halfedge_descriptor Sh;
typedef boost::graph_traits<Smesh>::edge_descriptor Se;
typedef boost::graph_traits<Smesh>::face_descriptor Sf;

// A mesh copied into a Surface_mesh, vertex i = i-th of vertices(tm), face j = j-th of faces(tm),
// face corners in Face_location order (source(halfedge(f)), target, target(next)).
struct Plain_mesh
{
  Smesh sm;
  std::vector<std::array<int, 3>> corners;
  double diagonal = 1;
};

template <class TriangleMesh, class VPM>
std::string copy_mesh(const TriangleMesh& tm, VPM vpm, Plain_mesh& out) {
  typedef boost::graph_traits<TriangleMesh> GT;
  std::unordered_map<typename GT::vertex_descriptor, int> index;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    const P3 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    for(int i = 0; i < 3; ++i) {
      lo[i] = (std::min)(lo[i], q[i]);
      hi[i] = (std::max)(hi[i], q[i]);
    }
    index.emplace(v, int(index.size()));
    out.sm.add_vertex(q);
  }
  double d = 0;
  for(int i = 0; i < 3; ++i)
    d += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  out.diagonal = d > 0 ? std::sqrt(d) : 1.;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
      return "a face is not a triangle";
    const std::array<int, 3> c = {index[source(h, tm)], index[target(h, tm)],
                                  index[target(next(h, tm), tm)]};
    out.corners.push_back(c);
    if(out.sm.add_face(Sv(c[0]), Sv(c[1]), Sv(c[2])) == Smesh::null_face())
      return "the mesh is not an oriented 2-manifold";
  }
  if(num_faces(out.sm) == 0)
    return "the mesh has no face";
  for(auto h : halfedges(out.sm))
    if(is_border(h, out.sm))
      return "the mesh is not closed (it has boundary edges)";
  for(auto v : vertices(out.sm))
    if(halfedge(v, out.sm) == Smesh::null_halfedge())
      return "the mesh has an isolated vertex";
  // connectivity
  std::vector<char> seen(num_vertices(out.sm), 0);
  std::vector<Sv> stack(1, Sv(0));
  seen[0] = 1;
  std::size_t reached = 1;
  while(!stack.empty()) {
    const Sv v = stack.back();
    stack.pop_back();
    for(Sv w : vertices_around_target(halfedge(v, out.sm), out.sm))
      if(!seen[std::size_t(w)]) {
        seen[std::size_t(w)] = 1;
        ++reached;
        stack.push_back(w);
      }
  }
  if(reached != num_vertices(out.sm))
    return "the mesh is not connected";
  const long long euler = (long long)(num_vertices(out.sm)) - (long long)(num_edges(out.sm)) +
                          (long long)(num_faces(out.sm));
  if(euler != 2)
    return "the mesh is not of genus 0 (Euler characteristic " + std::to_string(euler) +
           ", expected 2)";
  return std::string();
}

// Shortest vertex path from s to t (Dijkstra on edge lengths), avoiding `blocked` vertices
// (s and t excepted). Empty if there is none.
inline std::vector<int>
shortest_path(const Smesh& sm, int s, int t, const std::vector<char>& blocked) {
  const std::size_t n = num_vertices(sm);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> pred(n, -1);
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[std::size_t(s)] = 0;
  queue.push(Item(0., s));
  while(!queue.empty()) {
    const Item it = queue.top();
    queue.pop();
    const int v = it.second;
    if(it.first > dist[std::size_t(v)])
      continue;
    if(v == t)
      break;
    for(Sh h : halfedges_around_source(Sv(v), sm)) {
      const int w = int(std::size_t(target(h, sm)));
      if(w != t && blocked[std::size_t(w)])
        continue;
      const double d =
          it.first + std::sqrt(CGAL::squared_distance(sm.point(Sv(v)), sm.point(Sv(w))));
      if(d < dist[std::size_t(w)]) {
        dist[std::size_t(w)] = d;
        pred[std::size_t(w)] = v;
        queue.push(Item(d, w));
      }
    }
  }
  std::vector<int> path;
  if(pred[std::size_t(t)] < 0)
    return path;
  for(int v = t; v != -1; v = pred[std::size_t(v)])
    path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

// The orbifold Tutte embedding of one mesh: corner uvs per face, the tiles of the orbifold
// tiling around the base disk, and a grid over the base disk for point location.
struct Embedding
{
  const Plain_mesh* mesh = nullptr;
  std::vector<std::array<std::array<double, 2>, 3>> uv; // per face, per corner
  std::vector<double> area;                             // signed uv area per face
  std::vector<char> usable;                             // positive, non-collapsed
  std::vector<int> cones;                               // mesh vertices of the cones
  std::vector<Motion> tiles;                            // identity first
  // the cut: per face corner (aligned with the mesh's corners) its seam-mesh vertex (copy), per
  // copy its uv and mesh vertex, and the cut paths between consecutive cones (mesh vertices)
  std::vector<std::array<int, 3>> corner_copy;
  std::vector<std::array<double, 2>> copy_uv;
  std::vector<int> copy_vertex;
  std::vector<std::vector<int>> paths;
  std::size_t flipped = 0, collapsed = 0;
  std::size_t collapsed_before_reweighting = 0, reweighting_iterations = 0;
  double min_area_ratio = 0;
  // grid
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<int>> grid;

  std::array<double, 2> point(int f, const std::array<double, 3>& w) const {
    return {{w[0] * uv[std::size_t(f)][0][0] + w[1] * uv[std::size_t(f)][1][0] +
                 w[2] * uv[std::size_t(f)][2][0],
             w[0] * uv[std::size_t(f)][0][1] + w[1] * uv[std::size_t(f)][1][1] +
                 w[2] * uv[std::size_t(f)][2][1]}};
  }

  // the signed uv area of face f, zero when its corners are exactly collinear
  double signed_area(std::size_t f) const {
    const auto& t = uv[f];
    if(CGAL::orientation(P2(t[0][0], t[0][1]), P2(t[1][0], t[1][1]), P2(t[2][0], t[2][1])) ==
       CGAL::COLLINEAR)
      return 0.;
    return 0.5 *
           ((t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]));
  }

  // the flipped, collapsed and usable faces and the smallest area ratio, from `area`: a face
  // whose area is below `collapsed_relative_area` of the mean is collapsed (a flipped one too:
  // rounding), a face of positive area usable
  void classify_faces(double collapsed_relative_area) {
    double total_area = 0;
    for(double a : area)
      total_area += std::abs(a);
    const double mean_area = total_area / double(area.size());
    usable.assign(area.size(), 0);
    flipped = collapsed = 0;
    min_area_ratio = std::numeric_limits<double>::infinity();
    for(std::size_t f = 0; f < area.size(); ++f) {
      const double ratio = std::abs(area[f]) / mean_area;
      min_area_ratio = (std::min)(min_area_ratio, ratio);
      if(ratio < collapsed_relative_area)
        ++collapsed;
      else if(area[f] < 0)
        ++flipped;
      usable[f] = area[f] > 0;
    }
  }

  void build_grid() {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for(const auto& t : uv)
      for(const auto& p : t)
        for(int i = 0; i < 2; ++i) {
          lo[i] = (std::min)(lo[i], p[std::size_t(i)]);
          hi[i] = (std::max)(hi[i], p[std::size_t(i)]);
        }
    const int side = (std::max)(1, int(std::sqrt(double(uv.size())) / 2));
    cell = (std::max)(hi[0] - lo[0], hi[1] - lo[1]) / side * (1 + 1e-9) + 1e-300;
    x0 = lo[0];
    y0 = lo[1];
    nx = (std::max)(1, int((hi[0] - lo[0]) / cell) + 1);
    ny = (std::max)(1, int((hi[1] - lo[1]) / cell) + 1);
    grid.assign(std::size_t(nx) * std::size_t(ny), std::vector<int>());
    for(std::size_t f = 0; f < uv.size(); ++f) {
      if(!usable[f])
        continue;
      double a[2] = {1e300, 1e300}, b[2] = {-1e300, -1e300};
      for(const auto& p : uv[f])
        for(int i = 0; i < 2; ++i) {
          a[i] = (std::min)(a[i], p[std::size_t(i)]);
          b[i] = (std::max)(b[i], p[std::size_t(i)]);
        }
      const int i0 = cell_x(a[0]), i1 = cell_x(b[0]), j0 = cell_y(a[1]), j1 = cell_y(b[1]);
      for(int i = i0; i <= i1; ++i)
        for(int j = j0; j <= j1; ++j)
          grid[std::size_t(j) * std::size_t(nx) + std::size_t(i)].push_back(int(f));
    }
  }
  int cell_x(double x) const { return (std::min)(nx - 1, (std::max)(0, int((x - x0) / cell))); }
  int cell_y(double y) const { return (std::min)(ny - 1, (std::max)(0, int((y - y0) / cell))); }

  static void barycentric(const std::array<std::array<double, 2>, 3>& t,
                          double x,
                          double y,
                          std::array<double, 3>& w) {
    auto orient = [](const std::array<double, 2>& a, const std::array<double, 2>& b, double px,
                     double py) {
      return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
    };
    const double total = orient(t[0], t[1], t[2][0], t[2][1]);
    w[0] = orient(t[1], t[2], x, y) / total;
    w[1] = orient(t[2], t[0], x, y) / total;
    w[2] = orient(t[0], t[1], x, y) / total;
  }

  // Locates (x, y) in the base disk: the usable triangle whose smallest barycentric coordinate is
  // largest; returns false if that coordinate is below -tolerance (or no triangle is near).
  bool locate_base(double x, double y, int& face, std::array<double, 3>& w, double& best) const {
    best = -std::numeric_limits<double>::infinity();
    face = -1;
    const double margin = 1e-9 * cell;
    if(x < x0 - margin || y < y0 - margin || x > x0 + nx * cell + margin ||
       y > y0 + ny * cell + margin)
      return false;
    std::array<double, 3> b;
    for(int f : grid[std::size_t(cell_y(y)) * std::size_t(nx) + std::size_t(cell_x(x))]) {
      barycentric(uv[std::size_t(f)], x, y, b);
      const double m = (std::min)({b[0], b[1], b[2]});
      if(m > best) {
        best = m;
        face = f;
        w = b;
      }
    }
    return face >= 0 && best >= -1e-9;
  }

  // Locates a point of the plane in the tiling: in the base disk or one of its copies.
  bool locate(double x, double y, int& face, std::array<double, 3>& w) const {
    int best_face = -1;
    std::array<double, 3> best_w = {{1, 0, 0}};
    double best_value = -std::numeric_limits<double>::infinity();
    for(const Motion& g : tiles) {
      const auto q = g.inverse(x, y);
      int f = -1;
      std::array<double, 3> b = {{1, 0, 0}};
      double value = 0;
      const bool inside = locate_base(q[0], q[1], f, b, value);
      if(f >= 0 && value > best_value) {
        best_value = value;
        best_face = f;
        best_w = b;
      }
      if(inside)
        break;
    }
    if(best_face >= 0 && best_value >= -1e-9) {
      face = best_face;
      w = best_w;
      return true;
    }
    // nearest usable triangle over all tiles (rare)
    double best_d = std::numeric_limits<double>::infinity();
    for(const Motion& g : tiles) {
      const auto q = g.inverse(x, y);
      for(std::size_t f = 0; f < uv.size(); ++f) {
        if(!usable[f])
          continue;
        std::array<double, 3> b;
        barycentric(uv[f], q[0], q[1], b);
        for(double& v : b)
          v = (std::max)(0., v);
        const double s = b[0] + b[1] + b[2];
        for(double& v : b)
          v /= s;
        std::array<double, 2> p = point(int(f), b);
        const double d = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
        if(d < best_d) {
          best_d = d;
          face = int(f);
          w = b;
        }
      }
    }
    return false;
  }
};

// Per seam-mesh vertex conductivities for the next orbifold solve of this thread (null: none).
// CGAL's parameterizer builds its system internally and default-constructs its solver traits,
// so that the conductivities reach the solver through this pointer (set by Conductivity_scope).
inline thread_local const std::vector<double>* orbifold_conductivity = nullptr;

struct Conductivity_scope
{
  explicit Conductivity_scope(const std::vector<double>* c) { orbifold_conductivity = c; }
  ~Conductivity_scope() { orbifold_conductivity = nullptr; }
  Conductivity_scope(const Conductivity_scope&) = delete;
  Conductivity_scope& operator=(const Conductivity_scope&) = delete;
};

// The solver of CGAL's orbifold system (L A'; A 0) that first scales the Laplacian block L:
// the weight of edge ij (rows 2i, 2i+1; columns 2j, 2j+1) is multiplied by sqrt(c_i c_j) and
// the diagonal is set to minus the sum of its row's new weights. The constraint blocks are
// unchanged, so that the cones and the seam rotations are those of CGAL.
class Reweighted_orbifold_solver
  : public CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
      Base;

public:
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    const std::vector<double>* c = orbifold_conductivity;
    if(c == nullptr)
      return Base::linear_solver(A, B, X, D);
    typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
    Eigen_matrix M = A.eigen_object();
    const Eigen::Index laplacian = Eigen::Index(2 * c->size());
    std::vector<double> row_sum(std::size_t(laplacian), 0.);
    for(Eigen::Index col = 0; col < (std::min)(laplacian, M.outerSize()); ++col)
      for(Eigen_matrix::InnerIterator it(M, col); it; ++it) {
        const Eigen::Index row = it.row();
        if(row >= laplacian || row == col)
          continue;
        it.valueRef() *= std::sqrt((*c)[std::size_t(row / 2)] * (*c)[std::size_t(col / 2)]);
        row_sum[std::size_t(row)] += it.value();
      }
    for(Eigen::Index i = 0; i < laplacian; ++i)
      M.coeffRef(i, i) = -row_sum[std::size_t(i)];
    // every Laplacian row (with its constraint columns and right-hand side) divided by its
    // diagonal: the same solution, and rows of small conductivity keep their accuracy
    Vector scaled_B = B;
    std::vector<double> row_scale(std::size_t(M.rows()), 1.);
    for(Eigen::Index i = 0; i < laplacian; ++i)
      if(row_sum[std::size_t(i)] != 0)
        row_scale[std::size_t(i)] = 1. / std::abs(row_sum[std::size_t(i)]);
    for(Eigen::Index col = 0; col < M.outerSize(); ++col)
      for(Eigen_matrix::InnerIterator it(M, col); it; ++it)
        it.valueRef() *= row_scale[std::size_t(it.row())];
    for(Eigen::Index i = 0; i < laplacian; ++i)
      scaled_B[i] *= row_scale[std::size_t(i)];
    return Base::linear_solver(Matrix(M), scaled_B, X, D);
  }
};

// Cut paths from each cone to the next (seam order), each avoiding the earlier paths and the
// other cones, as mesh edges (vertex pairs). Returns an empty string or an error message.
inline std::string cut_paths(const Smesh& sm,
                             const std::vector<int>& cones,
                             std::vector<std::pair<int, int>>& seam,
                             std::vector<std::vector<int>>& paths) {
  std::vector<char> blocked(num_vertices(sm), 0);
  for(int c : cones)
    blocked[std::size_t(c)] = 1;
  seam.clear();
  paths.clear();
  for(std::size_t i = 0; i + 1 < cones.size(); ++i) {
    const std::vector<int> path = shortest_path(sm, cones[i], cones[i + 1], blocked);
    if(path.empty())
      return "no cut path from cone " + std::to_string(cones[i]) + " to cone " +
             std::to_string(cones[i + 1]) + " avoids the earlier paths and the other cones";
    for(std::size_t k = 0; k + 1 < path.size(); ++k) {
      seam.emplace_back(path[k], path[k + 1]);
      blocked[std::size_t(path[k])] = 1;
    }
    paths.push_back(path);
  }
  return std::string();
}

// What one solve of the orbifold system gives beyond the corner uvs: per cone the total angle of
// its corners and its distinct uv positions (the seam opens it into copies), and the smallest
// ratio over the faces of a face's share of the embedding's area to its share of the surface's.
struct Embedding_readout
{
  std::vector<double> cone_angle;
  std::vector<std::vector<std::array<double, 2>>> cone_positions;
  double min_distortion = 0;
};

// The relative areas of the faces of `m` (their sum is 1).
inline std::vector<double> relative_face_areas(const Plain_mesh& m) {
  const std::size_t nf = m.corners.size();
  std::vector<double> area(nf, 0.);
  double total = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& c = m.corners[f];
    area[f] = std::sqrt(
        CGAL::squared_area(m.sm.point(Sv(c[0])), m.sm.point(Sv(c[1])), m.sm.point(Sv(c[2]))));
    total += area[f];
  }
  for(double& a : area)
    a /= total;
  return area;
}

// Reads a solved embedding: the corner uvs of every face in `Face_location` order (uv_of gives
// the uv of corner j of the face's halfedges prev, h, next), the signed uv areas, the flipped,
// collapsed and usable faces into `e`, the cone angles and positions and the smallest area ratio
// into `r`.
template <class Corner_uv>
void read_embedding(const Plain_mesh& m,
                    const Corner_uv& uv_of,
                    const std::vector<double>& surface_share,
                    const Orbifold_initialization_options& options,
                    Embedding& e,
                    Embedding_readout& r) {
  const std::vector<int>& cones = e.cones;
  const std::size_t nf = m.corners.size();
  e.uv.assign(nf, {});
  e.area.assign(nf, 0.);
  e.usable.assign(nf, 0);
  e.flipped = e.collapsed = 0;
  r.cone_angle.assign(cones.size(), 0.);
  r.cone_positions.assign(cones.size(), {});
  double total_area = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    for(int j = 0; j < 3; ++j) {
      int tv = -1;
      const P2 p = uv_of(f, j, tv);
      for(int k = 0; k < 3; ++k)
        if(m.corners[f][std::size_t(k)] == tv)
          e.uv[f][std::size_t(k)] = {{p.x(), p.y()}};
    }
    const auto& t = e.uv[f];
    e.area[f] = e.signed_area(f);
    total_area += std::abs(e.area[f]);
    for(int k = 0; k < 3; ++k)
      for(std::size_t i = 0; i < cones.size(); ++i)
        if(m.corners[f][std::size_t(k)] == cones[i]) {
          const auto& p = t[std::size_t(k)];
          const auto& q = t[std::size_t((k + 1) % 3)];
          const auto& s = t[std::size_t((k + 2) % 3)];
          const double ux = q[0] - p[0], uy = q[1] - p[1], vx = s[0] - p[0], vy = s[1] - p[1];
          r.cone_angle[i] += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
          bool known = false;
          for(const auto& c : r.cone_positions[i])
            known = known || (std::abs(c[0] - p[0]) < 1e-12 && std::abs(c[1] - p[1]) < 1e-12);
          if(!known)
            r.cone_positions[i].push_back(p);
        }
  }
  e.classify_faces(options.collapsed_relative_area);
  // distortion: a face's share of the embedding's area over its share of the surface's
  r.min_distortion = std::numeric_limits<double>::infinity();
  for(std::size_t f = 0; f < nf; ++f)
    if(surface_share[f] > 0)
      r.min_distortion = (std::min)(
          r.min_distortion, e.area[f] > 0 ? (e.area[f] / total_area) / surface_share[f] : 0.);
}

// Lowers the conductivity where the embedding shrinks the surface: a harmonic map shrinks a
// protrusion without a cone exponentially along it, and a conductivity decreasing along the
// protrusion slows that decay. Each vertex's conductivity is multiplied by its area ratio
// (embedding over surface, both relative to their totals; geometric mean over its faces) below
// 1e-2, at most by 1e-16 per update (and kept above 1e-150). The solver divides each row by its
// diagonal, so that the rows of small conductivity are solved as accurately.
inline void update_conductivities(const Plain_mesh& m,
                                  const Embedding& e,
                                  const std::vector<double>& surface_share,
                                  std::vector<double>& conductivity) {
  double total_area = 0;
  for(double a : e.area)
    total_area += std::abs(a);
  std::vector<double> log_ratio(conductivity.size(), 0.);
  std::vector<int> count(conductivity.size(), 0);
  for(std::size_t f = 0; f < m.corners.size(); ++f) {
    const double r =
        surface_share[f] > 0 && e.area[f] > 0 ? (e.area[f] / total_area) / surface_share[f] : 1e-30;
    for(int v : m.corners[f]) {
      log_ratio[std::size_t(v)] += std::log(r);
      ++count[std::size_t(v)];
    }
  }
  for(std::size_t v = 0; v < conductivity.size(); ++v)
    if(count[v] > 0) {
      const double r = std::exp(log_ratio[v] / count[v]) / 1e-2;
      conductivity[v] = (std::max)(1e-150, conductivity[v] * (std::max)(1e-16, (std::min)(1., r)));
    }
}

// The tiles of the orbifold tiling around the base disk: the disk, its copies rotated about the
// cone positions (by the cone's order), and their copies (depth 2).
inline void build_tiles(const Embedding_readout& r, Embedding& e) {
  const double two_pi = 2 * 3.14159265358979323846;
  std::vector<Motion> generators;
  for(std::size_t i = 0; i < r.cone_angle.size(); ++i) {
    const int order = int(std::lround(two_pi / r.cone_angle[i]));
    if(order < 2)
      continue;
    for(const auto& p : r.cone_positions[i])
      for(int k = 1; k < order; ++k)
        generators.push_back(Motion::rotation_about(p[0], p[1], k * two_pi / order));
  }
  e.tiles.assign(1, Motion());
  std::size_t begin = 0;
  for(int depth = 0; depth < 2; ++depth) {
    const std::size_t end = e.tiles.size();
    for(std::size_t i = begin; i < end; ++i)
      for(const Motion& g0 : generators) {
        const Motion g = e.tiles[i].compose(g0);
        bool known = false;
        for(const Motion& t : e.tiles)
          known = known || t.same(g);
        if(!known)
          e.tiles.push_back(g);
      }
    begin = end;
  }
}

// Computes the orbifold Tutte embedding of `m` with cones `cones` (mesh vertices, seam order):
// the mesh is cut along paths between consecutive cones, CGAL's orbifold Tutte parameterizer
// solves the seam mesh, and while the embedding has collapsed triangles or shrinks a face too
// much the conductivities are updated and it is solved again (the best embedding is kept).
// Returns an empty string or an error message; `status` gets the error kind.
inline std::string embed(const Plain_mesh& m,
                         const std::vector<int>& cones,
                         const Orbifold_initialization_options& options,
                         Embedding& e,
                         Orbifold_initialization_status& status) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  const Smesh& sm = m.sm;
  e = Embedding();
  e.mesh = &m;
  e.cones = cones;
  std::vector<std::pair<int, int>> seam;
  {
    const std::string error = cut_paths(sm, cones, seam, e.paths);
    if(!error.empty()) {
      status = ORBIFOLD_NO_SEAM;
      return error;
    }
  }

  typedef Smesh::Property_map<Se, bool> Seam_edge_pmap;
  typedef Smesh::Property_map<Sv, bool> Seam_vertex_pmap;
  typedef CGAL::Seam_mesh<Smesh, Seam_edge_pmap, Seam_vertex_pmap> Seam;
  typedef boost::graph_traits<Seam>::vertex_descriptor vertex_descriptor;
  typedef boost::graph_traits<Seam>::halfedge_descriptor halfedge_descriptor;
  Smesh& msm = const_cast<Smesh&>(sm); // only scratch property maps are added (and removed)
  Seam_edge_pmap seam_edges = msm.add_property_map<Se, bool>("e:cit_orbifold_seam", false).first;
  Seam_vertex_pmap seam_vertices =
      msm.add_property_map<Sv, bool>("v:cit_orbifold_seam", false).first;
  struct Cleanup
  {
    Smesh& m;
    Seam_edge_pmap& e;
    Seam_vertex_pmap& v;
    ~Cleanup() {
      m.remove_property_map(e);
      m.remove_property_map(v);
    }
  } cleanup{msm, seam_edges, seam_vertices};
  Seam mesh(sm, seam_edges, seam_vertices);
  for(const auto& s : seam)
    if(!mesh.add_seam(Sv(s.first), Sv(s.second))) {
      status = ORBIFOLD_NO_SEAM;
      return "cannot add the seam edge (" + std::to_string(s.first) + ", " +
             std::to_string(s.second) + ")";
    }

  std::map<vertex_descriptor, int> indices;
  for(vertex_descriptor vd : vertices(mesh))
    indices.emplace(vd, int(indices.size()));
  boost::associative_property_map<std::map<vertex_descriptor, int>> vimap(indices);
  auto mesh_vertex = [&](vertex_descriptor vd) { return int(std::size_t(target(vd.hd.tmhd, sm))); };

  std::map<vertex_descriptor, SMP::Cone_type> cmap;
  for(vertex_descriptor vd : vertices(mesh))
    for(std::size_t i = 0; i < cones.size(); ++i)
      if(mesh_vertex(vd) == cones[i])
        cmap.emplace(vd, i == 0                  ? SMP::First_unique_cone
                         : i + 1 == cones.size() ? SMP::Second_unique_cone
                                                 : SMP::Duplicated_cone);
  if(cmap.size() != 2 * cones.size() - 2) {
    status = ORBIFOLD_NO_SEAM;
    return "the seam does not open the cones as expected (" + std::to_string(cmap.size()) +
           " cone copies for " + std::to_string(cones.size()) + " cones)";
  }

  std::map<vertex_descriptor, P2> uv_store;
  boost::associative_property_map<std::map<vertex_descriptor, P2>> uvmap(uv_store);
  SMP::Orbifold_Tutte_parameterizer_3<Seam, Reweighted_orbifold_solver> parameterizer(
      options.orbifold_type, options.weight_type);
  halfedge_descriptor bhd;
  for(halfedge_descriptor h : halfedges(mesh))
    if(is_border(h, mesh)) {
      bhd = h;
      break;
    }
  // corner j of face f: the targets of the halfedges prev, h, next of the seam-mesh face
  auto corner_uv = [&](std::size_t f, int j, int& vertex) {
    const halfedge_descriptor h0 = halfedge(Sf(static_cast<Smesh::size_type>(f)), mesh);
    const halfedge_descriptor hs[3] = {prev(h0, mesh), h0, next(h0, mesh)};
    const vertex_descriptor vd = target(hs[j], mesh);
    vertex = mesh_vertex(vd);
    return uv_store.at(vd);
  };
  const std::vector<double> surface_share = relative_face_areas(m);
  // conductivity per mesh vertex, and per seam-mesh vertex index for the solver
  std::vector<double> conductivity(num_vertices(sm), 1.), conductivity_index(indices.size(), 1.);
  Embedding_readout readout;
  std::vector<double> best_conductivity;
  double best_score = 0;
  std::size_t best_iteration = 0;
  bool final_pass = false;
  for(std::size_t iteration = 0;; ++iteration) {
    for(const auto& vi : indices)
      conductivity_index[std::size_t(vi.second)] = conductivity[std::size_t(mesh_vertex(vi.first))];
    SMP::Error_code ec;
    {
      Conductivity_scope scope(iteration == 0 ? nullptr : &conductivity_index);
      ec = parameterizer.parameterize(mesh, bhd, cmap, uvmap, vimap);
    }
    if(ec != SMP::OK && (iteration == 0 || final_pass)) {
      status = ORBIFOLD_EMBEDDING_FAILED;
      return std::string("the orbifold Tutte embedding failed: ") + SMP::get_error_message(ec);
    }
    if(ec != SMP::OK) { // an update went too far: back to the best embedding
      conductivity = best_conductivity;
      e.reweighting_iterations = best_iteration;
      final_pass = true;
      continue;
    }
    read_embedding(m, corner_uv, surface_share, options, e, readout);
    if(iteration == 0)
      e.collapsed_before_reweighting = e.collapsed;
    if(final_pass)
      break;
    // The embedding is updated while it has collapsed triangles or a face whose share of the
    // embedding is below `reweighting_target_area_ratio` times its share of the surface; the best
    // one (collapse-free, then the largest smallest ratio) is kept. (A flipped triangle during
    // the updates is a collapsed one that rounding turned over: it is treated as collapsed.)
    const bool clean = e.collapsed == 0 && e.flipped <= options.max_flipped_triangles;
    const double score = clean ? readout.min_distortion : -double(e.collapsed + e.flipped);
    if(iteration == 0 || score > best_score) {
      best_score = score;
      best_conductivity = conductivity;
      best_iteration = iteration;
    }
    const bool done = clean && readout.min_distortion >= options.reweighting_target_area_ratio;
    if(done || iteration >= options.max_reweighting_iterations || iteration >= best_iteration + 2) {
      if(best_iteration == iteration)
        break;
      conductivity = best_conductivity; // the last updates made it worse
      e.reweighting_iterations = best_iteration;
      final_pass = true;
      continue;
    }
    update_conductivities(m, e, surface_share, conductivity);
    ++e.reweighting_iterations;
  }
  if(e.flipped > options.max_flipped_triangles) {
    status = ORBIFOLD_EMBEDDING_FOLDED;
    return "the embedding folds: " + std::to_string(e.flipped) + " flipped triangles (at most " +
           std::to_string(options.max_flipped_triangles) + " accepted)";
  }
  // the cut, for the distortion minimization: copies of the corners
  e.copy_uv.assign(indices.size(), {{0, 0}});
  e.copy_vertex.assign(indices.size(), -1);
  for(const auto& vi : indices) {
    const P2& p = uv_store.at(vi.first);
    e.copy_uv[std::size_t(vi.second)] = {{p.x(), p.y()}};
    e.copy_vertex[std::size_t(vi.second)] = mesh_vertex(vi.first);
  }
  e.corner_copy.assign(m.corners.size(), {{-1, -1, -1}});
  for(std::size_t f = 0; f < m.corners.size(); ++f) {
    const halfedge_descriptor h0 = halfedge(Sf(static_cast<Smesh::size_type>(f)), mesh);
    const halfedge_descriptor hs[3] = {prev(h0, mesh), h0, next(h0, mesh)};
    for(int j = 0; j < 3; ++j) {
      const vertex_descriptor vd = target(hs[j], mesh);
      for(int k = 0; k < 3; ++k)
        if(m.corners[f][std::size_t(k)] == mesh_vertex(vd))
          e.corner_copy[f][std::size_t(k)] = indices.at(vd);
    }
  }
  build_tiles(readout, e);
  e.build_grid();
  status = ORBIFOLD_OK;
  return std::string();
}

// The variables and corners of the distortion minimization of embedding `e` of `m`: one variable
// per vertex that is not a cone, numbered from `first` (`variable_of`, -1 for cones), started at
// the uv of its copy (`start`, indexed by variable - first). The two sides of each cut path are
// related by one motion, from the copies left of the path (walked from cone to cone) to those on
// its right: it is fitted to the embedding, with its angle rounded to a multiple of pi/6 (every
// rotation of a Euclidean orbifold is one). A corner at a right copy is that motion of the
// vertex's variable; a cone corner is a constant. The reference triangles are the faces scaled
// so that the surface has the embedding's area. Returns an empty string or what went wrong.
inline std::string make_seamless_mesh(const Plain_mesh& m,
                                      const Embedding& e,
                                      int first,
                                      Seamless_mesh& out,
                                      std::vector<int>& variable_of,
                                      std::vector<std::array<double, 2>>& start) {
  const std::size_t nv = num_vertices(m.sm), nf = m.corners.size();
  if(e.corner_copy.size() != nf)
    return "the embedding has no cut";
  std::vector<char> is_cone(nv, 0);
  for(int c : e.cones)
    is_cone[std::size_t(c)] = 1;
  variable_of.assign(nv, -1);
  int count = 0;
  for(std::size_t v = 0; v < nv; ++v)
    if(!is_cone[v])
      variable_of[v] = first + count++;
  // seam motions: copy -> index of its path's motion, for right copies
  std::vector<int> right_of(e.copy_uv.size(), -1);
  std::vector<Motion> motions;
  double domain_area = 0;
  for(double a : e.area)
    domain_area += std::abs(a);
  const double L = std::sqrt(domain_area);
  auto corner_index = [&](std::size_t f, int v) {
    for(int k = 0; k < 3; ++k)
      if(m.corners[f][std::size_t(k)] == v)
        return k;
    return 0;
  };
  for(const std::vector<int>& path : e.paths) {
    std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>> pairs;
    std::vector<int> rights;
    for(std::size_t k = 0; k < path.size(); ++k) {
      const int u = path[k];
      const bool forward = k + 1 < path.size();
      const int w0 = forward ? u : path[k - 1], w1 = forward ? path[k + 1] : u;
      const auto hb = CGAL::halfedge(Sv(w0), Sv(w1), m.sm);
      if(!hb.second)
        return "a cut path is not made of mesh edges";
      const std::size_t fl = std::size_t(face(hb.first, m.sm)),
                        fr = std::size_t(face(opposite(hb.first, m.sm), m.sm));
      const int left = e.corner_copy[fl][std::size_t(corner_index(fl, u))];
      const int right = e.corner_copy[fr][std::size_t(corner_index(fr, u))];
      pairs.emplace_back(e.copy_uv[std::size_t(left)], e.copy_uv[std::size_t(right)]);
      if(k > 0 && k + 1 < path.size()) {
        if(left == right)
          return "an inner vertex of a cut path has a single copy";
        rights.push_back(right);
      }
    }
    // Procrustes fit q = R p + t, the angle rounded
    double pc[2] = {0, 0}, qc[2] = {0, 0};
    for(const auto& pq : pairs)
      for(int i = 0; i < 2; ++i) {
        pc[i] += pq.first[std::size_t(i)] / double(pairs.size());
        qc[i] += pq.second[std::size_t(i)] / double(pairs.size());
      }
    double dot = 0, cross = 0;
    for(const auto& pq : pairs) {
      const double px = pq.first[0] - pc[0], py = pq.first[1] - pc[1];
      const double qx = pq.second[0] - qc[0], qy = pq.second[1] - qc[1];
      dot += px * qx + py * qy;
      cross += px * qy - py * qx;
    }
    const double step = CGAL_PI / 6;
    const long turns = std::lround(std::atan2(cross, dot) / step);
    Motion g;
    switch(((turns % 12) + 12) % 12) { // exact values where they exist
    case 0:
      g.c = 1, g.s = 0;
      break;
    case 3:
      g.c = 0, g.s = 1;
      break;
    case 6:
      g.c = -1, g.s = 0;
      break;
    case 9:
      g.c = 0, g.s = -1;
      break;
    default:
      g.c = std::cos(double(turns) * step), g.s = std::sin(double(turns) * step);
    }
    g.tx = qc[0] - (g.c * pc[0] - g.s * pc[1]);
    g.ty = qc[1] - (g.s * pc[0] + g.c * pc[1]);
    for(const auto& pq : pairs) {
      const auto q = g.apply(pq.first[0], pq.first[1]);
      if(std::hypot(q[0] - pq.second[0], q[1] - pq.second[1]) > 1e-6 * L)
        return "the two sides of a cut path are not related by a rotation";
    }
    for(int r : rights)
      right_of[std::size_t(r)] = int(motions.size());
    motions.push_back(g);
  }
  // corners, starts
  start.assign(std::size_t(count), {{0, 0}});
  out.corners.assign(nf, {});
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) {
      const int v = m.corners[f][std::size_t(k)], copy = e.corner_copy[f][std::size_t(k)];
      Seam_corner& c = out.corners[f][std::size_t(k)];
      if(copy < 0)
        return "a face corner has no copy";
      if(is_cone[std::size_t(v)]) {
        c.variable = -1;
        c.motion.tx = e.copy_uv[std::size_t(copy)][0];
        c.motion.ty = e.copy_uv[std::size_t(copy)][1];
        continue;
      }
      c.variable = variable_of[std::size_t(v)];
      if(right_of[std::size_t(copy)] >= 0)
        c.motion = motions[std::size_t(right_of[std::size_t(copy)])];
      else
        start[std::size_t(c.variable - first)] = e.copy_uv[std::size_t(copy)];
    }
  // reference triangles
  const std::vector<double> share = relative_face_areas(m);
  double surface_area = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& c = m.corners[f];
    surface_area += std::sqrt(
        CGAL::squared_area(m.sm.point(Sv(c[0])), m.sm.point(Sv(c[1])), m.sm.point(Sv(c[2]))));
  }
  const double scale = std::sqrt(domain_area / surface_area);
  out.inverse_reference.assign(nf, {});
  out.weight = share;
  out.length_scale = L;
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& c = m.corners[f];
    const P3 &p0 = m.sm.point(Sv(c[0])), &p1 = m.sm.point(Sv(c[1])), &p2 = m.sm.point(Sv(c[2]));
    const EK::Vector_3 e1 = (p1 - p0) * scale, e2 = (p2 - p0) * scale;
    const double l1 = std::sqrt(e1.squared_length());
    const double along = (e1 * e2) / l1;
    const double height = std::sqrt(CGAL::cross_product(e1, e2).squared_length()) / l1;
    if(!(l1 > 0) || !(height > 0) || !std::isfinite(along))
      return "face " + std::to_string(f) + " is degenerate";
    // inverse of [[l1, along], [0, height]]
    out.inverse_reference[f] = {{1 / l1, -along / (l1 * height), 0, 1 / height}};
  }
  return std::string();
}

// Writes the corner uvs of the variables `x` into `e` (areas, usable, flipped and collapsed
// faces, smallest area ratio, point-location grid); the tiles are unchanged (the cones are).
inline void apply_variables(const Seamless_mesh& sm,
                            const Eigen::VectorXd& x,
                            const Orbifold_initialization_options& options,
                            Embedding& e) {
  for(std::size_t f = 0; f < sm.corners.size(); ++f) {
    for(int k = 0; k < 3; ++k) {
      const Seam_corner& c = sm.corners[f][std::size_t(k)];
      e.uv[f][std::size_t(k)] = c.variable < 0
                                    ? std::array<double, 2>{{c.motion.tx, c.motion.ty}}
                                    : c.motion.apply(x[2 * c.variable], x[2 * c.variable + 1]);
    }
    e.area[f] = e.signed_area(f);
  }
  e.classify_faces(options.collapsed_relative_area);
  e.build_grid();
}

// Locates every vertex of `from` in the tiling of `to`: face index of `to` and weights. Cone
// vertices, and the vertices of `exact` (pairs of a vertex of `from` and one of `to`: the matched
// landmarks), are mapped exactly onto their partners. Returns the number of points located at
// the nearest triangle only.
inline std::size_t map_vertices(const Embedding& from,
                                const Embedding& to,
                                const std::vector<std::pair<int, int>>& exact,
                                std::vector<std::pair<int, std::array<double, 3>>>& images) {
  const std::size_t nv = num_vertices(from.mesh->sm);
  images.assign(nv, std::make_pair(-1, std::array<double, 3>{{1, 0, 0}}));
  // one uv per vertex of `from`: any corner (copies on the seam are equivalent in the orbifold)
  std::vector<std::array<double, 2>> uv(nv);
  std::vector<char> done(nv, 0);
  for(std::size_t f = 0; f < from.uv.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const int v = from.mesh->corners[f][std::size_t(k)];
      if(!done[std::size_t(v)]) {
        done[std::size_t(v)] = 1;
        uv[std::size_t(v)] = from.uv[f][std::size_t(k)];
      }
    }
  // cones and matched landmarks: a face of `to` around the partner
  std::vector<int> cone_of(nv, -1);
  for(std::size_t i = 0; i < from.cones.size(); ++i)
    cone_of[std::size_t(from.cones[i])] = to.cones[i];
  for(const auto& p : exact)
    cone_of[std::size_t(p.first)] = p.second;
  std::vector<std::pair<int, int>> corner_of(num_vertices(to.mesh->sm), std::make_pair(-1, 0));
  for(std::size_t f = 0; f < to.mesh->corners.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(corner_of[std::size_t(to.mesh->corners[f][std::size_t(k)])].first < 0)
        corner_of[std::size_t(to.mesh->corners[f][std::size_t(k)])] = std::make_pair(int(f), k);
  std::size_t unlocated = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    if(cone_of[v] >= 0) {
      const auto c = corner_of[std::size_t(cone_of[v])];
      std::array<double, 3> w = {{0, 0, 0}};
      w[std::size_t(c.second)] = 1;
      images[v] = std::make_pair(c.first, w);
      continue;
    }
    int f = -1;
    std::array<double, 3> w = {{1, 0, 0}};
    if(!to.locate(uv[v][0], uv[v][1], f, w))
      ++unlocated;
    for(double& x : w)
      x = (std::min)(1., (std::max)(0., x));
    const double s = w[0] + w[1] + w[2];
    for(double& x : w)
      x /= s;
    images[v] = std::make_pair(f, w);
  }
  return unlocated;
}

inline P3 point_on(const Plain_mesh& m, int f, const std::array<double, 3>& w) {
  double x[3] = {0, 0, 0};
  for(int k = 0; k < 3; ++k) {
    const P3& p = m.sm.point(Sv(m.corners[std::size_t(f)][std::size_t(k)]));
    for(int i = 0; i < 3; ++i)
      x[i] += w[std::size_t(k)] * p[i];
  }
  return P3(x[0], x[1], x[2]);
}

// Both directions of one cone choice.
struct Trial
{
  std::vector<std::size_t> cones; // positions in the landmark lists
  Embedding emb[2];
  std::vector<std::pair<int, std::array<double, 3>>> images[2];
  std::size_t unlocated[2] = {0, 0};
  std::size_t error_count = 0;
  double error_mean = 0, error_max = 0;
};

// Lowers the distortion of both embeddings of `t` and pulls its non-cone landmark pairs onto each
// other (see `Orbifold_initialization_options::minimize_distortion`), then maps the vertices
// again, the cones and the matched landmarks exactly. Both embeddings are optimized together:
// their energies summed, each landmark link pulling both ends, so that each embedding takes half
// of every correction. `tutte_energy` receives the energies of the given embeddings (also without
// the minimization), `final_energy` those of the result. Returns an empty string, or why the
// embeddings were left as they were.
inline std::string minimize_distortion(const Plain_mesh (&pm)[2],
                                       const std::vector<std::size_t>* const (&lm)[2],
                                       const Orbifold_initialization_options& options,
                                       Trial& t,
                                       std::array<double, 2>& tutte_energy,
                                       std::array<double, 2>& final_energy,
                                       std::size_t& iterations,
                                       std::size_t& matched,
                                       double& area_weight,
                                       const std::function<bool()>& stage_done) {
  Seamless_mesh sm[2];
  std::vector<int> variable_of[2];
  std::vector<std::array<double, 2>> start[2];
  int first = 0;
  for(int s = 0; s < 2; ++s) {
    const std::string error =
        make_seamless_mesh(pm[s], t.emb[s], first, sm[s], variable_of[s], start[s]);
    if(!error.empty())
      return std::string("mesh ") + (s == 0 ? "A" : "B") + ": " + error;
    first += int(start[s].size());
  }
  Eigen::VectorXd x(2 * first);
  for(int s = 0, offset = 0; s < 2; offset += int(start[s].size()), ++s)
    for(std::size_t i = 0; i < start[s].size(); ++i) {
      x[2 * (offset + int(i))] = start[s][i][0];
      x[2 * (offset + int(i)) + 1] = start[s][i][1];
    }
  // links: landmark i of B onto the copy of it nearest to landmark i of A
  std::vector<Landmark_link> links;
  std::vector<std::pair<int, int>> pairs;
  if(options.minimize_distortion && options.match_landmarks)
    for(std::size_t i = 0; i < lm[0]->size(); ++i) {
      const int va = variable_of[0][(*lm[0])[i]], vb = variable_of[1][(*lm[1])[i]];
      if(va < 0 || vb < 0)
        continue; // a cone
      Landmark_link l;
      l.a = va;
      l.b = vb;
      l.length_scale = std::sqrt(sm[0].length_scale * sm[1].length_scale);
      double best = std::numeric_limits<double>::infinity();
      for(const Motion& g : t.emb[1].tiles) {
        const auto q = g.apply(x[2 * vb], x[2 * vb + 1]);
        const double d = std::hypot(q[0] - x[2 * va], q[1] - x[2 * va + 1]);
        if(d < best) {
          best = d;
          l.motion = g;
        }
      }
      links.push_back(l);
      pairs.emplace_back(int((*lm[0])[i]), int((*lm[1])[i]));
    }
  for(int s = 0; s < 2; ++s)
    tutte_energy[std::size_t(s)] = Seamless_distortion_minimizer::energy(sm[s], x, -1.);
  final_energy = tutte_energy;
  if(!options.minimize_distortion)
    return std::string();
  if(!std::isfinite(tutte_energy[0]) || !std::isfinite(tutte_energy[1]))
    return "an orbifold Tutte embedding has a collapsed triangle";
  Seamless_distortion_minimizer minimizer({&sm[0], &sm[1]}, links, std::size_t(first));
  Distortion_options o;
  o.max_iterations = options.max_distortion_iterations;
  o.max_stage_iterations = (std::max)(std::size_t(10), options.max_distortion_iterations / 5);
  // one stage per area weight (warm-started), or one symmetric Dirichlet stage
  std::vector<double> weights = options.distortion_area_weights;
  if(weights.empty())
    weights.push_back(-1.);
  for(double w : weights) {
    o.area_weight = w;
    const Distortion_report report = minimizer.minimize(x, o);
    iterations += report.iterations;
    if(!report.ok)
      return "the distortion minimization failed";
    if(report.final_penalty > 0) // the links are matched: later stages keep them so
      o.initial_penalty = report.final_penalty;
    area_weight = w;
    for(int s = 0; s < 2; ++s) {
      apply_variables(sm[s], x, options, t.emb[s]);
      final_energy[std::size_t(s)] = minimizer.mesh_energy(std::size_t(s), x, -1.);
    }
    // the links made exact map vertex to vertex
    std::vector<std::pair<int, int>> exact[2];
    for(std::size_t i = 0; i < links.size(); ++i)
      if(minimizer.link_residual(links[i], x) <= 1e-12) {
        exact[0].push_back(pairs[i]);
        exact[1].emplace_back(pairs[i].second, pairs[i].first);
      }
    matched = t.emb[0].cones.size() + exact[0].size();
    for(int s = 0; s < 2; ++s)
      t.unlocated[s] = map_vertices(t.emb[s], t.emb[1 - s], exact[s], t.images[s]);
    if(stage_done && stage_done())
      break;
  }
  return std::string();
}

// The mean and largest distance between the images of the non-cone landmarks and their partners,
// both directions, relative to the target's diagonal.
inline void landmark_errors(const Plain_mesh (&pm)[2],
                            const std::vector<std::size_t>* const (&lm)[2],
                            Trial& t) {
  double sum = 0;
  t.error_count = 0;
  t.error_max = 0;
  for(std::size_t i = 0; i < lm[0]->size(); ++i) {
    if(std::find(t.cones.begin(), t.cones.end(), i) != t.cones.end())
      continue;
    ++t.error_count;
    for(int s = 0; s < 2; ++s) {
      const auto& img = t.images[s][(*lm[s])[i]];
      const P3 p = point_on(pm[1 - s], img.first, img.second);
      const double d =
          std::sqrt(CGAL::squared_distance(p, pm[1 - s].sm.point(Sv((*lm[1 - s])[i])))) /
          pm[1 - s].diagonal;
      sum += d;
      t.error_max = (std::max)(t.error_max, d);
    }
  }
  t.error_mean = t.error_count > 0 ? sum / double(2 * t.error_count) : 0.;
}

} // namespace Orbifold
} // namespace internal
#endif // DOXYGEN_RUNNING

/// \ingroup PkgCITRef
/// computes initial vertex images of two closed genus-0 triangle meshes from matching landmark
/// lists, with orbifold Tutte embeddings (Aigerman and Lipman 2015, CGAL's
/// `Orbifold_Tutte_parameterizer_3`).
///
/// Both meshes are cut along disjoint shortest paths through the cone landmarks (in seam order;
/// each path avoids the earlier paths and the other cones) and embedded into the same orbifold.
/// Every vertex of A is then located in B's embedding, in B's cut disk or in one of its copies
/// rotated about the cones (the two disks are different fundamental domains of the same tiling),
/// and vice versa. The two maps are therefore consistent by construction, and the cone landmarks
/// map exactly onto each other (vertex-to-vertex images, anchors for the CIT).
///
/// When more landmarks are given than the orbifold has cones and `options.cones` is empty, the
/// cones are chosen among the landmarks: the `number_of_cone_trials` subsets whose smallest
/// pairwise distance is largest (on both meshes), each ordered along its shortest open path, are
/// embedded, and the one with the lowest mean error on the other landmarks is kept.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam ImageMapA a writable property map from the vertices of A to
///   `std::pair<face_descriptor, std::array<FT, 3>>` (PMP's `Face_location`) on B
/// \tparam ImageMapB the same from B to A
///
/// \param a, b the meshes (closed, connected, genus 0, triangles)
/// \param landmarks_a, landmarks_b vertex indices (0-based, in `vertices()` order); entry `i` of
///   both lists correspond
/// \param a_to_b, b_to_a receive the images; unchanged on failure
/// \param options orbifold type, weights, cones, tolerances
/// \param vpm_a, vpm_b the vertex point maps
/// \param assess if not empty, called each time images are written into the maps (after each
///   stage of the distortion minimization, see
///   `Orbifold_initialization_options::distortion_area_weights`, or once for the Tutte images).
///   The result is the usable stage of lowest cost (`initialize_from_landmarks()` builds the CIT
///   from each stage and uses its energy as the cost); without a usable stage, the last one. The
///   minimization stops at a stage assessed with `stop`. If the stage kept is not the last one
///   offered, its images are written into the maps again and offered once more, so that a
///   caller's state built from the offered images (the CIT) is that of the result
///
/// \returns the outcome, the cones used and the quality figures
template <class TriangleMesh, class ImageMapA, class ImageMapB, class VPMA, class VPMB>
Orbifold_initialization_result
compute_orbifold_initial_images(const TriangleMesh& a,
                                const TriangleMesh& b,
                                const std::vector<std::size_t>& landmarks_a,
                                const std::vector<std::size_t>& landmarks_b,
                                ImageMapA a_to_b,
                                ImageMapB b_to_a,
                                const Orbifold_initialization_options& options,
                                VPMA vpm_a,
                                VPMB vpm_b,
                                const std::function<Orbifold_stage_assessment()>& assess = {}) {
  namespace O = internal::Orbifold;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<ImageMapA>::value_type Face_location;
  typedef typename Face_location::second_type::value_type FT;
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Orbifold_initialization_result r;
  r.orbifold_type = options.orbifold_type;
  auto fail = [&](Orbifold_initialization_status s, const std::string& message) {
    r.ok = false;
    r.status = s;
    r.message = message;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };

  O::Plain_mesh pm[2];
  {
    std::string error = O::copy_mesh(a, vpm_a, pm[0]);
    if(!error.empty())
      return fail(ORBIFOLD_INVALID_MESH, "mesh A: " + error);
    error = O::copy_mesh(b, vpm_b, pm[1]);
    if(!error.empty())
      return fail(ORBIFOLD_INVALID_MESH, "mesh B: " + error);
  }

  // landmarks
  const std::vector<std::size_t>* const lm[2] = {&landmarks_a, &landmarks_b};
  if(landmarks_a.size() != landmarks_b.size())
    return fail(ORBIFOLD_INVALID_LANDMARKS,
                "the landmark lists differ in length (A: " + std::to_string(landmarks_a.size()) +
                    ", B: " + std::to_string(landmarks_b.size()) + ")");
  const std::size_t k = number_of_orbifold_cones(options.orbifold_type);
  const std::size_t n = landmarks_a.size();
  if(n < 3 || n < k)
    return fail(ORBIFOLD_INVALID_LANDMARKS,
                "too few landmarks: " + std::to_string(n) + " (the " +
                    orbifold_type_name(options.orbifold_type) + " orbifold needs at least " +
                    std::to_string((std::max)(std::size_t(3), k)) + ")");
  for(int s = 0; s < 2; ++s) {
    const char* side = s == 0 ? "A" : "B";
    std::unordered_map<std::size_t, std::size_t> seen;
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t v = (*lm[s])[i];
      if(v >= num_vertices(pm[s].sm))
        return fail(ORBIFOLD_INVALID_LANDMARKS,
                    std::string("landmark ") + std::to_string(i) + " of " + side + ": vertex " +
                        std::to_string(v) + " is out of range (" +
                        std::to_string(num_vertices(pm[s].sm)) + " vertices)");
      const auto ins = seen.emplace(v, i);
      if(!ins.second)
        return fail(ORBIFOLD_INVALID_LANDMARKS, std::string("landmarks ") +
                                                    std::to_string(ins.first->second) + " and " +
                                                    std::to_string(i) + " of " + side +
                                                    " are the same vertex " + std::to_string(v));
    }
  }

  // candidate cone lists
  auto distance = [&](int s, std::size_t i, std::size_t j) {
    const O::P3& p = pm[s].sm.point(O::Sv((*lm[s])[i]));
    const O::P3& q = pm[s].sm.point(O::Sv((*lm[s])[j]));
    return std::sqrt(CGAL::squared_distance(p, q)) / pm[s].diagonal;
  };
  std::vector<std::vector<std::size_t>> candidates;
  if(!options.cones.empty()) {
    if(options.cones.size() != k)
      return fail(ORBIFOLD_INVALID_CONES, std::string("the ") +
                                              orbifold_type_name(options.orbifold_type) +
                                              " orbifold needs " + std::to_string(k) + " cones, " +
                                              std::to_string(options.cones.size()) + " given");
    for(std::size_t i = 0; i < k; ++i) {
      if(options.cones[i] >= n)
        return fail(ORBIFOLD_INVALID_CONES, "cone " + std::to_string(options.cones[i]) +
                                                " is not a landmark position (" +
                                                std::to_string(n) + " landmarks)");
      for(std::size_t j = 0; j < i; ++j)
        if(options.cones[i] == options.cones[j])
          return fail(ORBIFOLD_INVALID_CONES,
                      "cone " + std::to_string(options.cones[i]) + " is given twice");
    }
    candidates.push_back(options.cones);
  } else if(n == k) {
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t(0));
    candidates.push_back(all);
  } else {
    r.cones_chosen_automatically = true;
    // score every k-subset: well separated (smallest pairwise distance at least
    // `min_cone_separation` on both meshes) subsets of tips (landmarks far from the centroid)
    // first, by decreasing sum of the tip distances; then the others by separation
    std::vector<double> tip(n, 0.);
    for(int s = 0; s < 2; ++s) {
      double c[3] = {0, 0, 0};
      for(auto v : vertices(pm[s].sm))
        for(int i = 0; i < 3; ++i)
          c[i] += pm[s].sm.point(v)[i] / double(num_vertices(pm[s].sm));
      for(std::size_t i = 0; i < n; ++i)
        tip[i] += std::sqrt(CGAL::squared_distance(pm[s].sm.point(O::Sv((*lm[s])[i])),
                                                   O::P3(c[0], c[1], c[2]))) /
                  pm[s].diagonal;
    }
    std::vector<std::pair<double, std::vector<std::size_t>>> scored;
    std::vector<std::size_t> idx(k);
    std::function<void(std::size_t, std::size_t)> rec = [&](std::size_t depth, std::size_t from) {
      if(depth == k) {
        double score = std::numeric_limits<double>::infinity();
        for(std::size_t i = 0; i < k; ++i)
          for(std::size_t j = 0; j < i; ++j)
            score = (std::min)(
                score, (std::min)(distance(0, idx[i], idx[j]), distance(1, idx[i], idx[j])));
        double tips = 0;
        for(std::size_t i : idx)
          tips += tip[i];
        scored.emplace_back(score >= options.min_cone_separation ? 10 + tips : score, idx);
        return;
      }
      for(std::size_t i = from; i < n; ++i) {
        idx[depth] = i;
        rec(depth + 1, i + 1);
      }
    };
    rec(0, 0);
    std::stable_sort(scored.begin(), scored.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    const std::size_t trials =
        (std::min)(scored.size(), (std::max)(std::size_t(1), options.number_of_cone_trials));
    for(std::size_t t = 0; t < trials; ++t) {
      // seam order: the shortest open path through the cones
      std::vector<std::size_t> perm = scored[t].second, best = perm;
      double best_length = std::numeric_limits<double>::infinity();
      std::sort(perm.begin(), perm.end());
      do {
        double length = 0;
        for(std::size_t i = 0; i + 1 < k; ++i)
          length += distance(0, perm[i], perm[i + 1]) + distance(1, perm[i], perm[i + 1]);
        if(length < best_length - 1e-12) {
          best_length = length;
          best = perm;
        }
      } while(std::next_permutation(perm.begin(), perm.end()));
      candidates.push_back(best);
    }
  }

  // embed each candidate, keep the lowest mean landmark error
  std::vector<std::tuple<int, double, std::vector<std::size_t>>> ranking;
  O::Trial best;
  bool have_best = false;
  std::string last_error;
  Orbifold_initialization_status last_status = ORBIFOLD_OK;
  for(const auto& cand : candidates) {
    O::Trial trial;
    trial.cones = cand;
    bool failed = false;
    for(int s = 0; s < 2 && !failed; ++s) {
      std::vector<int> cones;
      for(std::size_t i : cand)
        cones.push_back(int((*lm[s])[i]));
      Orbifold_initialization_status st;
      const std::string error = O::embed(pm[s], cones, options, trial.emb[s], st);
      if(!error.empty()) {
        last_error = std::string("mesh ") + (s == 0 ? "A" : "B") + ": " + error;
        last_status = st;
        failed = true;
      }
    }
    ++r.cone_trials;
    if(failed) {
      if(!r.cones_chosen_automatically)
        return fail(last_status, last_error);
      continue;
    }
    for(int s = 0; s < 2; ++s)
      trial.unlocated[s] = O::map_vertices(trial.emb[s], trial.emb[1 - s], {}, trial.images[s]);
    O::landmark_errors(pm, lm, trial);
    // an embedding without collapsed triangles is preferred, then the lower error
    const bool collapsed = trial.emb[0].collapsed + trial.emb[1].collapsed > 0;
    ranking.push_back({collapsed ? 1 : 0, trial.error_mean, cand});
    const bool best_collapsed = have_best && best.emb[0].collapsed + best.emb[1].collapsed > 0;
    if(!have_best || (best_collapsed && !collapsed) ||
       (collapsed == best_collapsed && trial.error_mean < best.error_mean))
    {
      best = std::move(trial);
      have_best = true;
    }
  }
  if(!have_best)
    return fail(last_status, "no cone choice gave a valid embedding; last: " + last_error);
  std::stable_sort(ranking.begin(), ranking.end(), [](const auto& x, const auto& y) {
    return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) < std::get<0>(y)
                                            : std::get<1>(x) < std::get<1>(y);
  });
  for(const auto& t : ranking)
    r.cone_subsets_by_preference.push_back(std::get<2>(t));

  // the images of `best` into the maps, its figures into r
  std::vector<face_descriptor> fd[2];
  for(face_descriptor f : faces(a))
    fd[0].push_back(f);
  for(face_descriptor f : faces(b))
    fd[1].push_back(f);
  auto publish = [&]() {
    O::landmark_errors(pm, lm, best);
    std::size_t i = 0;
    for(auto v : vertices(a)) {
      const auto& img = best.images[0][i++];
      put(a_to_b, v,
          Face_location(fd[1][std::size_t(img.first)],
                        {{FT(img.second[0]), FT(img.second[1]), FT(img.second[2])}}));
    }
    i = 0;
    for(auto v : vertices(b)) {
      const auto& img = best.images[1][i++];
      put(b_to_a, v,
          Face_location(fd[0][std::size_t(img.first)],
                        {{FT(img.second[0]), FT(img.second[1]), FT(img.second[2])}}));
    }
    r.cones = best.cones;
    for(int s = 0; s < 2; ++s) {
      r.flipped_triangles[std::size_t(s)] = best.emb[s].flipped;
      r.collapsed_triangles[std::size_t(s)] = best.emb[s].collapsed;
      r.min_area_ratio[std::size_t(s)] = best.emb[s].min_area_ratio;
      r.collapsed_before_reweighting[std::size_t(s)] = best.emb[s].collapsed_before_reweighting;
      r.reweighting_iterations[std::size_t(s)] = best.emb[s].reweighting_iterations;
      r.unlocated_points[std::size_t(s)] = best.unlocated[s];
    }
    r.number_of_error_landmarks = best.error_count;
    r.landmark_error_mean = best.error_mean;
    r.landmark_error_max = best.error_max;
    r.ok = true;
    r.status = ORBIFOLD_OK;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  };

  // lower the distortion, match the landmarks; each stage's images are published and offered
  for(int s = 0; s < 2; ++s)
    r.tutte_energy[std::size_t(s)] = r.embedding_energy[std::size_t(s)] =
        std::numeric_limits<double>::infinity();
  r.matched_landmarks = best.cones.size();
  // the usable stage of lowest cost: its images and figures
  bool have_kept = false;
  double kept_cost = 0;
  Orbifold_initialization_result kept;
  std::vector<std::pair<int, std::array<double, 3>>> kept_images[2];
  auto offer = [&]() {
    publish();
    const Orbifold_stage_assessment verdict = assess ? assess() : Orbifold_stage_assessment();
    if(verdict.usable && (!have_kept || verdict.cost < kept_cost)) {
      have_kept = true;
      kept_cost = verdict.cost;
      kept = r;
      for(int s = 0; s < 2; ++s)
        kept_images[s] = best.images[s];
    }
    return verdict.stop;
  };
  const std::string error = O::minimize_distortion(
      pm, lm, options, best, r.tutte_energy, r.embedding_energy, r.distortion_iterations,
      r.matched_landmarks, r.distortion_area_weight, [&]() {
        r.distortion_stage_kept = ++r.distortion_stages;
        return offer();
      });
  if(!error.empty() && options.minimize_distortion)
    r.message = "the distortion was not lowered: " + error;
  if(r.distortion_stages == 0) // the Tutte images
    offer();
  else if(have_kept && kept.distortion_stage_kept != r.distortion_stages) { // not the last
    const std::size_t stages = r.distortion_stages, iterations = r.distortion_iterations;
    const std::string message = r.message;
    for(int s = 0; s < 2; ++s)
      best.images[s] = std::move(kept_images[s]);
    publish(); // the images into the maps; the figures are those of the stage kept:
    r = kept;
    r.distortion_stages = stages;
    r.distortion_iterations = iterations;
    r.message = message;
    if(assess)
      assess();
  }
  r.ok = true;
  r.status = ORBIFOLD_OK;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

/// \ingroup PkgCITRef
/// calls `compute_orbifold_initial_images()` with the internal vertex point maps of `a` and `b`.
template <class TriangleMesh, class ImageMapA, class ImageMapB>
Orbifold_initialization_result compute_orbifold_initial_images(
    const TriangleMesh& a,
    const TriangleMesh& b,
    const std::vector<std::size_t>& landmarks_a,
    const std::vector<std::size_t>& landmarks_b,
    ImageMapA a_to_b,
    ImageMapB b_to_a,
    const Orbifold_initialization_options& options = Orbifold_initialization_options()) {
  return compute_orbifold_initial_images(a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, options,
                                         get(CGAL::vertex_point, a), get(CGAL::vertex_point, b));
}

/// \ingroup PkgCITRef
/// calls `compute_orbifold_initial_images()` with a test that accepts or refuses each stage's
/// images: the first stage for which `accept` returns `true` is the result (the minimization
/// stops there), else the last stage.
template <class TriangleMesh, class ImageMapA, class ImageMapB, class VPMA, class VPMB>
Orbifold_initialization_result
compute_orbifold_initial_images(const TriangleMesh& a,
                                const TriangleMesh& b,
                                const std::vector<std::size_t>& landmarks_a,
                                const std::vector<std::size_t>& landmarks_b,
                                ImageMapA a_to_b,
                                ImageMapB b_to_a,
                                const Orbifold_initialization_options& options,
                                VPMA vpm_a,
                                VPMB vpm_b,
                                const std::function<bool()>& accept) {
  return compute_orbifold_initial_images(a, b, landmarks_a, landmarks_b, a_to_b, b_to_a, options,
                                         vpm_a, vpm_b,
                                         std::function<Orbifold_stage_assessment()>([&accept]() {
                                           Orbifold_stage_assessment verdict;
                                           verdict.usable = verdict.stop = accept && accept();
                                           return verdict;
                                         }));
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ORBIFOLD_INITIALIZATION_H
