// SPDX-License-Identifier: GPL-3.0-or-later
//
// map_pictures.h: the pictures of a map between two surfaces that cit_map --render writes (not
// part of the library), from the overlay polygons at their positions on A and on B:
//   map_A.png, map_AonB.png   A with a pattern, and B with that pattern carried by the map
//   map_B.png, map_BonA.png   the same from B to A
//   distortion_A.png, distortion_B.png
//                             the symmetric Dirichlet density of the map per overlay polygon,
//                             on A and on B, with a colour bar and its scale
// each 2 views side by side (front and back: A along its principal axis of least variance, B
// from the same side through the best rotation between them), the landmarks (or anchors) as
// dots of matching colours on both surfaces.
//
// The pattern of a side is its texture when it has texture coordinates, else a solid
// checkerboard in its own 3D coordinates: cubes of a 24th of its bounding-box diagonal,
// coloured by a rainbow along its principal axis of largest variance. A solid pattern needs no
// atlas (no seam, no distortion of its own, any genus), and carrying it is exact: the map is
// affine on every overlay polygon, so a polygon drawn on B with the positions on A of its
// corners interpolated shows exactly where each point of B comes from.

#ifndef CIT_EXAMPLES_MAP_PICTURES_H
#define CIT_EXAMPLES_MAP_PICTURES_H

#include "map_distortion.h"
#include "picture_annotations.h"
#include "render_png.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace cit_render {

/// The overlay of a map and what to draw on it.
struct Map_picture_input
{
  /// the overlay vertices at their positions on A (0) and on B (1)
  std::array<std::vector<Vec3>, 2> positions;
  /// the overlay polygons (vertex indices, the same on both sides)
  std::vector<std::vector<int>> polygons;
  /// per side s, optionally, the texture coordinates of s's own texture at every polygon corner
  /// (carried across from s to the other side by the map), and the texture to draw with them
  std::array<std::vector<std::vector<std::array<double, 2>>>, 2> uvs;
  std::array<Texture, 2> textures;
  /// landmark or anchor pairs: the position on A and on B
  std::vector<std::pair<Vec3, Vec3>> marks;
  /// the map's energy, written on the distortion pictures (NaN: not written)
  double energy = std::numeric_limits<double>::quiet_NaN();
};

namespace detail {

// the centroid of `points` and the eigenvectors of their covariance, by increasing eigenvalue
// (columns); the coordinate axes if the points do not determine them
inline void
principal_axes(const std::vector<Vec3>& points, Eigen::Vector3d& mean, Eigen::Matrix3d& axes) {
  mean = Eigen::Vector3d::Zero();
  for(const Vec3& p : points)
    mean += Eigen::Vector3d(p[0], p[1], p[2]);
  mean /= double((std::max)(std::size_t(1), points.size()));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const Vec3& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    cov += d * d.transpose();
  }
  axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  if(!axes.allFinite() || !(std::abs(axes.determinant()) > 0.5))
    axes = Eigen::Matrix3d::Identity();
}

} // namespace detail

/// Two opposite views of a point set along its principal axis of least variance (front and
/// back), with the principal axis of middle variance up and oriented so that the longer tail of
/// the points along it points down (legs below a body); the largest one runs across the image,
/// oriented the same way by its longer tail.
inline std::array<View, 2> principal_views(const std::vector<Vec3>& points) {
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;
  detail::principal_axes(points, mean, axes);
  Eigen::Vector3d right = axes.col(2), up = axes.col(1);
  double third_up = 0., third_right = 0.;
  for(const Vec3& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    third_up += std::pow(d.dot(up), 3);
    third_right += std::pow(d.dot(right), 3);
  }
  if(third_up > 0.)
    up = -up;
  if(third_right < 0.)
    right = -right;
  const Eigen::Vector3d forward = up.cross(right); // so that right = forward x up
  std::array<View, 2> views;
  for(int k = 0; k < 3; ++k) {
    views[0].direction[std::size_t(k)] = forward[k];
    views[1].direction[std::size_t(k)] = -forward[k];
    views[0].up[std::size_t(k)] = views[1].up[std::size_t(k)] = up[k];
  }
  return views;
}

/// The rotation R that best aligns corresponding points, b_i - mean(b) ~ R (a_i - mean(a)), in
/// the least-squares sense (Kabsch's algorithm); the identity if they do not determine one.
inline Eigen::Matrix3d best_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t n = (std::min)(a.size(), b.size());
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < n; ++i) {
    ma += Eigen::Vector3d(a[i][0], a[i][1], a[i][2]);
    mb += Eigen::Vector3d(b[i][0], b[i][1], b[i][2]);
  }
  if(n == 0)
    return Eigen::Matrix3d::Identity();
  ma /= double(n);
  mb /= double(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < n; ++i)
    h += (Eigen::Vector3d(a[i][0], a[i][1], a[i][2]) - ma) *
         (Eigen::Vector3d(b[i][0], b[i][1], b[i][2]) - mb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1. : 1.;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  return r.allFinite() ? r : Eigen::Matrix3d::Identity();
}

/// `views` turned by the rotation `r`
inline std::array<View, 2> rotated_views(const std::array<View, 2>& views,
                                         const Eigen::Matrix3d& r) {
  std::array<View, 2> out;
  for(std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d d =
        r * Eigen::Vector3d(views[i].direction[0], views[i].direction[1], views[i].direction[2]);
    const Eigen::Vector3d u = r * Eigen::Vector3d(views[i].up[0], views[i].up[1], views[i].up[2]);
    for(int k = 0; k < 3; ++k) {
      out[i].direction[std::size_t(k)] = d[k];
      out[i].up[std::size_t(k)] = u[k];
    }
  }
  return out;
}

namespace detail {

// the solid checkerboard of a point set: cubes of a 24th of the bounding-box diagonal, the
// rainbow along the principal axis of largest variance
inline Texture solid_checkerboard(const std::vector<Vec3>& points) {
  Texture t;
  t.kind = Texture::SOLID_CHECKERBOARD;
  Vec3 lo{{HUGE_VAL, HUGE_VAL, HUGE_VAL}}, hi{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for(const Vec3& p : points)
    for(std::size_t k = 0; k < 3; ++k) {
      lo[k] = (std::min)(lo[k], p[k]);
      hi[k] = (std::max)(hi[k], p[k]);
    }
  const Vec3 extent{{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}};
  const double diagonal = std::sqrt(dot(extent, extent));
  t.solid_cell = diagonal > 0. ? diagonal / 24. : 1.;
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;
  principal_axes(points, mean, axes);
  const Eigen::Vector3d axis = axes.col(2);
  double a = HUGE_VAL, b = -HUGE_VAL;
  for(const Vec3& p : points) {
    const double x = axis.dot(Eigen::Vector3d(p[0], p[1], p[2]));
    a = (std::min)(a, x);
    b = (std::max)(b, x);
  }
  for(int k = 0; k < 3; ++k) {
    t.solid_axis[std::size_t(k)] = axis[k];
    t.solid_origin[std::size_t(k)] = a * axis[k];
  }
  t.solid_extent = b > a ? b - a : 1.;
  return t;
}

inline void caption(Picture& p, const std::string& text) {
  const int scale = 2;
  fill_rectangle(p, 0, 0, text_width(text, scale) + 16, text_height(scale) + 12,
                 Colour{{255, 255, 255}});
  draw_text(p, 8, 6, text, scale, Colour{{20, 20, 20}});
}

} // namespace detail

/// Seconds per picture, written by `write_map_pictures()`.
struct Map_picture_times
{
  std::vector<std::pair<std::string, double>> seconds; ///< file name, seconds
};

/// Writes the six pictures described at the top of this header into `directory` (names
/// without directory, views of `view_size` x `view_size` pixels, two per picture). Returns false
/// with a message in `error` if a picture cannot be rendered or written.
inline bool write_map_pictures(const std::string& directory,
                               const Map_picture_input& in,
                               int view_size,
                               std::string& error,
                               Map_picture_times* times = nullptr) {
  const char* side_name[2] = {"A", "B"};
  // A's views from its shape; B's are A's turned by the rotation that best aligns the two
  // surfaces through the map (the overlay vertices are corresponding points), so that the
  // pictures of A and B show the same parts from the same side
  const std::array<View, 2> views_a = principal_views(in.positions[0]);
  const std::array<std::array<View, 2>, 2> views{
      {views_a, rotated_views(views_a, best_rotation(in.positions[0], in.positions[1]))}};
  std::vector<double> density, share;
  map_densities(in.positions, in.polygons, density, share);
  // marks: golden-angle hues, the same colour on both sides
  std::array<std::vector<Mark>, 2> marks;
  for(std::size_t i = 0; i < in.marks.size(); ++i) {
    // golden-ratio steps through the hues, every other one darker, so that neighbours differ
    std::array<double, 3> c = detail::Texture_sampler::rainbow(std::fmod(0.618034 * double(i), 1.));
    if(i % 2 == 1)
      for(double& x : c)
        x *= 0.6;
    Colour colour{{static_cast<unsigned char>(c[0]), static_cast<unsigned char>(c[1]),
                   static_cast<unsigned char>(c[2])}};
    marks[0].push_back(Mark{in.marks[i].first, colour});
    marks[1].push_back(Mark{in.marks[i].second, colour});
  }
  auto finish = [&](const std::string& name, Picture& picture, const std::string& text,
                    std::chrono::steady_clock::time_point start) {
    detail::caption(picture, text);
    const std::string file = directory + "/" + name;
    if(!write_png(file, picture, error)) {
      error = file + ": " + error;
      return false;
    }
    if(times)
      times->seconds.emplace_back(
          name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return true;
  };
  // one mesh for all pictures: the polygons once, the positions, patterns and colours swapped
  Render_mesh mesh;
  mesh.polygons = in.polygons;
  // the two views of side d with the options `opt` (size, texture, shading), the marks added
  auto render_side = [&](int d, Render_options opt, Picture& picture) {
    mesh.positions = in.positions[std::size_t(d)];
    opt.marks = marks[std::size_t(d)];
    opt.mark_radius = (std::max)(3., view_size / 100.);
    const std::array<View, 2>& v = views[std::size_t(d)];
    return render_views(mesh, opt, {v[0], v[1]}, picture, error);
  };
  // the patterns: source side s drawn on side d
  for(int s = 0; s < 2; ++s) {
    const bool textured = !in.uvs[std::size_t(s)].empty();
    const Texture pattern = textured ? in.textures[std::size_t(s)]
                                     : detail::solid_checkerboard(in.positions[std::size_t(s)]);
    mesh.uvs.clear();
    mesh.vertex_solid.clear();
    if(textured)
      mesh.uvs = in.uvs[std::size_t(s)];
    else // every overlay vertex is a point of both surfaces: its position on s is its colour
      mesh.vertex_solid = in.positions[std::size_t(s)];
    for(int d : {s, 1 - s}) {
      const auto start = std::chrono::steady_clock::now();
      Render_options opt;
      opt.width = opt.height = view_size;
      opt.texture = pattern;
      Picture picture;
      if(!render_side(d, opt, picture))
        return false;
      const std::string name =
          d == s ? std::string("map_") + side_name[s] + ".png"
                 : std::string("map_") + side_name[s] + "on" + side_name[d] + ".png";
      const std::string text = d == s ? std::string(side_name[s]) +
                                            (textured ? ": its texture" : ": a solid checkerboard")
                                      : std::string(side_name[d]) + ": the pattern of " +
                                            side_name[s] + " carried by the map";
      if(!finish(name, picture, text, start))
        return false;
    }
  }
  const Log_scale scale = distortion_scale(density, share);
  mesh.uvs.clear();
  mesh.vertex_solid.clear();
  mesh.polygon_colours.resize(in.polygons.size());
  for(std::size_t i = 0; i < in.polygons.size(); ++i)
    mesh.polygon_colours[i] =
        std::isfinite(density[i]) ? heat_colour(scale(density[i])) : Colour{{255, 0, 255}};
  for(int d = 0; d < 2; ++d) {
    const auto start = std::chrono::steady_clock::now();
    Render_options opt;
    const int strip = view_size * 4 / 15; // the colour bar's column, right of the views
    opt.width = view_size - strip / 2;
    opt.height = view_size;
    opt.texture.kind = Texture::NONE;
    opt.ambient = 0.55;
    Picture views_only;
    if(!render_side(d, opt, views_only))
      return false;
    Picture picture = widened(views_only, 2 * view_size - views_only.width, opt.background);
    draw_colour_bar(picture, picture.width - 4, picture.height / 6, picture.height / 2, scale,
                    "symmetric\nDirichlet\ndensity");
    std::string text = std::string(side_name[d]) + ": distortion of the map";
    if(std::isfinite(in.energy))
      text += ", energy " + short_number(in.energy, 6);
    if(!finish(std::string("distortion_") + side_name[d] + ".png", picture, text, start))
      return false;
  }
  return true;
}

} // namespace cit_render

#endif // CIT_EXAMPLES_MAP_PICTURES_H
