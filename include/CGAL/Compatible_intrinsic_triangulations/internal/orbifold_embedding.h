// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_EMBEDDING_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_EMBEDDING_H

// The orbifold embedding of one mesh (paper Sec. 7.1): the corner uvs of its faces in the cut
// disk, their classification (flipped, collapsed, usable), the tiles of the orbifold tiling
// around the disk, and the point location in the tiling (a grid over the disk).

#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/seamless_distortion.h>

#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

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

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_EMBEDDING_H
