// SPDX-License-Identifier: GPL-3.0-or-later
//
// map_distortion.h: the distortion of a map per overlay polygon, as cit_map shows it (not part
// of the library): the symmetric Dirichlet density of the affine map on every polygon, a
// logarithmic scale from 4 (an isometry) to the 98th percentile by area, a sequential colour map,
// and the coloured overlay as a PLY file that MeshLab, Blender and ParaView read. Needs no
// image library (render_png.h draws the pictures).

#ifndef CIT_EXAMPLES_MAP_DISTORTION_H
#define CIT_EXAMPLES_MAP_DISTORTION_H

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cit_render {

using Vec3 = std::array<double, 3>;
using Colour = std::array<unsigned char, 3>;

namespace detail {
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return Vec3{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
} // namespace detail

/// A sequential colour map over t in [0, 1] (clamped), dark blue through teal and yellow to dark
/// red: light enough everywhere for Lambert shading to stay readable, monotone in lightness up
/// to the yellow.
inline Colour heat_colour(double t) {
  static const double stops[][3] = {{40, 60, 150},  {40, 130, 190}, {60, 185, 165}, {170, 215, 90},
                                    {250, 210, 60}, {240, 130, 45}, {200, 40, 40},  {120, 10, 30}};
  const int n = int(sizeof(stops) / sizeof(stops[0]));
  if(!(t > 0.))
    t = 0.;
  t = (std::min)(1., t) * (n - 1);
  const int i = (std::min)(n - 2, static_cast<int>(std::floor(t)));
  const double f = t - i;
  Colour c;
  for(int k = 0; k < 3; ++k)
    c[std::size_t(k)] =
        static_cast<unsigned char>(std::lround((1. - f) * stops[i][k] + f * stops[i + 1][k]));
  return c;
}

/// A logarithmic scale of the symmetric Dirichlet density: t = log(value / low) / log(high /
/// low), so that `low` (4, an isometry) is the bottom of the map and `high` the top.
struct Log_scale
{
  double low = 4.;
  double high = 40.;
  double operator()(double value) const {
    if(!(value > low))
      return 0.;
    return std::log(value / low) / std::log(high / low);
  }
};

/// formats a value with at most `digits` significant digits (printf's %g: no trailing zeros, an
/// exponent only where the digits do not reach the decimal point or the value is below 1e-4)
inline std::string short_number(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", (std::max)(1, digits), value);
  return buffer;
}

/// The symmetric Dirichlet density of the map on every polygon (the energy per unit area of the
/// affine map between the polygon on A and on B, both surfaces scaled to area 1; 4 for an
/// isometry), and each polygon's share of the surfaces' area (the mean of its areas on A and on
/// B, scaled), so that the sum of density times share is the map's energy. Polygons that are
/// degenerate on a side get density infinity.
inline void map_densities(const std::array<std::vector<Vec3>, 2>& positions,
                          const std::vector<std::vector<int>>& polygons,
                          std::vector<double>& density,
                          std::vector<double>& share) {
  const std::size_t n = polygons.size();
  density.assign(n, std::numeric_limits<double>::infinity());
  share.assign(n, 0.);
  auto sub = [](const Vec3& a, const Vec3& b) {
    return Vec3{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  };
  auto area3 = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n3 = detail::cross3(sub(b, a), sub(c, a));
    return 0.5 * std::sqrt(detail::dot3(n3, n3));
  };
  // per polygon, in one pass: its areas on both sides and its fan triangle of largest area on A
  // (the map is affine on the polygon, so any triangle of it gives the Jacobian); the totals
  // scale both surfaces to area 1
  std::vector<std::array<double, 2>> area(n, {{0., 0.}});
  std::vector<std::size_t> best(n, 1);
  std::array<double, 2> total{{0., 0.}};
  for(std::size_t i = 0; i < n; ++i) {
    const auto& poly = polygons[i];
    double best_area = -1.;
    for(std::size_t k = 1; k + 1 < poly.size(); ++k)
      for(int s = 0; s < 2; ++s) {
        const double a =
            area3(positions[s][std::size_t(poly[0])], positions[s][std::size_t(poly[k])],
                  positions[s][std::size_t(poly[k + 1])]);
        area[i][std::size_t(s)] += a;
        if(s == 0 && a > best_area) {
          best_area = a;
          best[i] = k;
        }
      }
    total[0] += area[i][0];
    total[1] += area[i][1];
  }
  if(!(total[0] > 0.) || !(total[1] > 0.))
    return;
  // a triangle's 2D layout: edge vectors (l0, 0) and (x, y)
  auto layout = [&](const Vec3& a, const Vec3& b, const Vec3& c, double scale, Eigen::Matrix2d& m) {
    const Vec3 e1 = sub(b, a), e2 = sub(c, a);
    const double l = std::sqrt(detail::dot3(e1, e1));
    if(!(l > 0.))
      return false;
    const double x = detail::dot3(e1, e2) / l;
    const Vec3 cr = detail::cross3(e1, e2);
    const double y = std::sqrt(detail::dot3(cr, cr)) / l;
    m << l * scale, x * scale, 0., y * scale;
    return y > 0.;
  };
  for(std::size_t i = 0; i < n; ++i) {
    const auto& poly = polygons[i];
    share[i] = 0.5 * (area[i][0] / total[0] + area[i][1] / total[1]);
    Eigen::Matrix2d p, q;
    const std::size_t c[3] = {std::size_t(poly[0]), std::size_t(poly[best[i]]),
                              std::size_t(poly[best[i] + 1])};
    if(!layout(positions[0][c[0]], positions[0][c[1]], positions[0][c[2]], 1. / std::sqrt(total[0]),
               p) ||
       !layout(positions[1][c[0]], positions[1][c[1]], positions[1][c[2]], 1. / std::sqrt(total[1]),
               q))
      continue;
    const Eigen::Matrix2d j = q * p.inverse();
    const double det = j.determinant();
    if(!(det > 0.))
      continue;
    const double area_a = 0.5 * p.determinant(), area_b = 0.5 * q.determinant();
    const double f2 = j.squaredNorm();
    density[i] = (area_b * f2 + area_a * f2 / (det * det)) / (0.5 * (area_a + area_b));
  }
}

/// The scale of the distortion pictures and files: from 4 to the smallest density above which
/// lies 2 % of the surfaces' area (at least 4.4), rounded to 2 significant digits.
inline Log_scale distortion_scale(const std::vector<double>& density,
                                  const std::vector<double>& share) {
  std::vector<std::pair<double, double>> by_value;
  for(std::size_t i = 0; i < density.size(); ++i)
    by_value.emplace_back(density[i], share[i]);
  std::sort(by_value.begin(), by_value.end());
  double sum = 0., total = 0.;
  for(const auto& x : by_value)
    total += x.second;
  Log_scale scale;
  scale.high = 4.4;
  for(const auto& x : by_value) {
    sum += x.second;
    if(sum >= 0.98 * total) {
      if(std::isfinite(x.first))
        scale.high = (std::max)(scale.high, x.first);
      break;
    }
  }
  scale.high = std::stod(short_number(scale.high, 2));
  return scale;
}

/// Writes the overlay polygons at `positions` (one side's) as an ASCII PLY file: every polygon
/// with its own copies of its corners, so that per-vertex colours are per-polygon colours
/// (Blender reads vertex colours only), each vertex and face coloured by `heat_colour()` of
/// `scale` (uchar red, green, blue: MeshLab, Blender, ParaView) and each face with the density
/// itself (float distortion: a scalar array in ParaView, face quality in MeshLab via
/// "quality"). Degenerate polygons (density infinity) are magenta with distortion -1. Returns
/// false with a message in `error` if the file cannot be written.
inline bool write_distortion_ply(const std::string& file,
                                 const std::vector<Vec3>& positions,
                                 const std::vector<std::vector<int>>& polygons,
                                 const std::vector<double>& density,
                                 const Log_scale& scale,
                                 std::string& error) {
  std::size_t corners = 0;
  for(const auto& p : polygons)
    corners += p.size();
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(17);
  os << "ply\nformat ascii 1.0\ncomment overlay polygons coloured by the symmetric Dirichlet "
        "density of the map (cit_map); colour scale logarithmic from "
     << scale.low << " to " << scale.high << "\nelement vertex " << corners
     << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
        "property uchar green\nproperty uchar blue\nelement face "
     << polygons.size()
     << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nproperty float distortion\nproperty float quality\nend_header\n";
  std::vector<Colour> colour(polygons.size());
  for(std::size_t i = 0; i < polygons.size(); ++i)
    colour[i] = std::isfinite(density[i]) ? heat_colour(scale(density[i])) : Colour{{255, 0, 255}};
  for(std::size_t i = 0; i < polygons.size(); ++i)
    for(int v : polygons[i]) {
      const Vec3& p = positions[std::size_t(v)];
      os << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << int(colour[i][0]) << ' '
         << int(colour[i][1]) << ' ' << int(colour[i][2]) << '\n';
    }
  os.precision(9);
  std::size_t next = 0;
  for(std::size_t i = 0; i < polygons.size(); ++i) {
    if(polygons[i].size() > 255) {
      error = file + ": a polygon has more than 255 corners";
      return false;
    }
    os << polygons[i].size();
    for(std::size_t k = 0; k < polygons[i].size(); ++k)
      os << ' ' << next++;
    const double d = std::isfinite(density[i]) ? density[i] : -1.;
    os << ' ' << int(colour[i][0]) << ' ' << int(colour[i][1]) << ' ' << int(colour[i][2]) << ' '
       << d << ' ' << d << '\n';
  }
  std::ofstream out(file, std::ios::binary);
  out << os.str();
  out.close();
  if(!out) {
    error = file + ": cannot write file";
    return false;
  }
  return true;
}

} // namespace cit_render

#endif // CIT_EXAMPLES_MAP_DISTORTION_H
