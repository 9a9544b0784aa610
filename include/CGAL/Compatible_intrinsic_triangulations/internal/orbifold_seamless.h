// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_SEAMLESS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_SEAMLESS_H

// The seamless mesh of an orbifold embedding (paper Sec. 7.1; internal/seamless_distortion.h
// minimizes its distortion): one variable per non-cone vertex, the two sides of every cut path
// related by one rigid motion fitted to the embedding, the cones constant, and the reference
// triangles; and the embedding read back from the variables.

#include <CGAL/Compatible_intrinsic_triangulations/Orbifold_initialization_options.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_embedding.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/seamless_distortion.h>

#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// The copy pairs along one cut path: per path vertex the uvs of its copies left and right of the
// path (walked from cone to cone) into `pairs`, the right copies of its inner vertices into
// `rights`. Returns an empty string or what went wrong.
inline std::string
path_copy_pairs(const Plain_mesh& m,
                const Embedding& e,
                const std::vector<int>& path,
                std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>>& pairs,
                std::vector<int>& rights) {
  auto corner_index = [&](std::size_t f, int v) {
    for(int k = 0; k < 3; ++k)
      if(m.corners[f][std::size_t(k)] == v)
        return k;
    return 0;
  };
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
  return std::string();
}

// The motion q = R p + t that best maps the left copies of a cut path onto its right copies
// (Procrustes fit), its angle rounded to a multiple of pi/6.
inline Motion
fit_seam_motion(const std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>>& pairs) {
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
  return g;
}

// The seam motions of the cut paths of `e`: per path its motion (`motions`), and per right copy
// of an inner path vertex the index of its path's motion (`right_of`); L is the square root of the
// embedding's area. Returns an empty string or what went wrong.
inline std::string seam_motions(const Plain_mesh& m,
                                const Embedding& e,
                                double L,
                                std::vector<int>& right_of,
                                std::vector<Motion>& motions) {
  for(const std::vector<int>& path : e.paths) {
    std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>> pairs;
    std::vector<int> rights;
    {
      const std::string error = path_copy_pairs(m, e, path, pairs, rights);
      if(!error.empty())
        return error;
    }
    const Motion g = fit_seam_motion(pairs);
    for(const auto& pq : pairs) {
      const auto q = g.apply(pq.first[0], pq.first[1]);
      if(std::hypot(q[0] - pq.second[0], q[1] - pq.second[1]) > 1e-6 * L)
        return "the two sides of a cut path are not related by a rotation";
    }
    for(int r : rights)
      right_of[std::size_t(r)] = int(motions.size());
    motions.push_back(g);
  }
  return std::string();
}

// The corners of the seamless mesh (a variable and a motion, or a constant for a cone) and the
// start of every variable (the uv of the vertex's own copy). Returns an empty string or what
// went wrong.
inline std::string seamless_corners(const Plain_mesh& m,
                                    const Embedding& e,
                                    int first,
                                    int count,
                                    const std::vector<char>& is_cone,
                                    const std::vector<int>& variable_of,
                                    const std::vector<int>& right_of,
                                    const std::vector<Motion>& motions,
                                    Seamless_mesh& out,
                                    std::vector<std::array<double, 2>>& start) {
  const std::size_t nf = m.corners.size();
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
  return std::string();
}

// The reference triangles of the seamless mesh: the faces of `m`, scaled so that the surface has
// the embedding's area `domain_area`, as the inverses of their 2x2 frames, with the faces' area
// shares as weights. Returns an empty string or the degenerate face.
inline std::string
reference_triangles(const Plain_mesh& m, double domain_area, double L, Seamless_mesh& out) {
  const std::size_t nf = m.corners.size();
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
  {
    const std::string error = seam_motions(m, e, L, right_of, motions);
    if(!error.empty())
      return error;
  }
  {
    const std::string error =
        seamless_corners(m, e, first, count, is_cone, variable_of, right_of, motions, out, start);
    if(!error.empty())
      return error;
  }
  return reference_triangles(m, domain_area, L, out);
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

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_SEAMLESS_H
