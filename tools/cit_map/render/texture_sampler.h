// SPDX-License-Identifier: GPL-3.0-or-later
//
// The images of the renderer (render_png.h), small vector helpers, and the texture lookup: a
// procedural checkerboard, a solid checkerboard or an image file read with stb_image.

#ifndef CIT_RENDER_TEXTURE_SAMPLER_H
#define CIT_RENDER_TEXTURE_SAMPLER_H

#include "render_stb.h"
#include "render_types.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace cit_render {
namespace detail {
struct Image
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
};

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline bool normalize(Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  if(!(n > 0.) || !std::isfinite(n))
    return false;
  for(double& x : a)
    x /= n;
  return true;
}

inline bool finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

class Texture_sampler
{
public:
  bool init(const Texture& t, std::string& error) {
    m_texture = t;
    if(t.kind == Texture::CHECKERBOARD &&
       !(t.squares_per_unit > 0. && std::isfinite(t.squares_per_unit)))
    {
      error = "invalid number of checkerboard squares per unit";
      return false;
    }
    if(t.kind == Texture::SOLID_CHECKERBOARD) {
      Vec3 axis = t.solid_axis;
      if(!(t.solid_cell > 0. && std::isfinite(t.solid_cell)) || !(t.solid_extent > 0.) ||
         !std::isfinite(t.solid_extent) || !finite(t.solid_origin) || !finite(axis) ||
         !normalize(axis))
      {
        error = "invalid solid checkerboard (cell, extent and axis must be positive and finite)";
        return false;
      }
      m_texture = t;
      m_texture.solid_axis = axis;
      return true;
    }
    if(t.kind != Texture::IMAGE)
      return true;
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(t.image_file.c_str(), &w, &h, &channels, 3);
    if(data == nullptr) {
      const char* reason = stbi_failure_reason();
      error = t.image_file + ": cannot read texture image" +
              (reason != nullptr ? std::string(" (") + reason + ")" : std::string());
      return false;
    }
    m_image.width = w;
    m_image.height = h;
    m_image.rgb.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    stbi_image_free(data);
    if(w <= 0 || h <= 0) {
      error = t.image_file + ": empty texture image";
      return false;
    }
    return true;
  }

  bool has_texture() const { return m_texture.kind != Texture::NONE; }
  bool is_solid() const { return m_texture.kind == Texture::SOLID_CHECKERBOARD; }

  // colour of the solid checkerboard at p, components in [0, 255]
  std::array<double, 3> sample_solid(const Vec3& p) const {
    const double cell = m_texture.solid_cell;
    const long long parity = static_cast<long long>(std::floor(p[0] / cell)) +
                             static_cast<long long>(std::floor(p[1] / cell)) +
                             static_cast<long long>(std::floor(p[2] / cell));
    Vec3 d{{p[0] - m_texture.solid_origin[0], p[1] - m_texture.solid_origin[1],
            p[2] - m_texture.solid_origin[2]}};
    const double t = dot(d, m_texture.solid_axis) / m_texture.solid_extent;
    std::array<double, 3> c = rainbow(t);
    if(parity % 2 != 0)
      for(double& x : c)
        x *= 0.45;
    return c;
  }

  // a light hue ramp over t in [0, 1] (clamped): red, yellow, green, cyan, blue, magenta
  static std::array<double, 3> rainbow(double t) {
    t = (std::min)(1., (std::max)(0., t));
    const double h = 5. * t; // hue sector, 0 (red) to 5 (magenta)
    const int i = (std::min)(4, static_cast<int>(std::floor(h)));
    const double f = h - i;
    const double hi = 1., lo = 0.35;
    const double up = lo + (hi - lo) * f, down = hi - (hi - lo) * f;
    std::array<double, 3> c;
    switch(i) {
    case 0:
      c = {hi, up, lo};
      break;
    case 1:
      c = {down, hi, lo};
      break;
    case 2:
      c = {lo, hi, up};
      break;
    case 3:
      c = {lo, down, hi};
      break;
    default:
      c = {up, lo, hi};
      break;
    }
    for(double& x : c)
      x *= 250.;
    return c;
  }

  // colour at (u, v), components in [0, 255]
  std::array<double, 3> sample(double u, double v) const {
    if(m_texture.kind == Texture::CHECKERBOARD) {
      const double n = m_texture.squares_per_unit;
      const long long i = static_cast<long long>(std::floor(u * n));
      const long long j = static_cast<long long>(std::floor(v * n));
      const Colour& c = ((i + j) % 2 == 0) ? m_texture.first_colour : m_texture.second_colour;
      return {double(c[0]), double(c[1]), double(c[2])};
    }
    const double fu = u - std::floor(u);
    const double fv = v - std::floor(v);
    const int w = m_image.width;
    const int h = m_image.height;
    const double x = fu * w - 0.5;
    const double y = (1. - fv) * h - 0.5; // image rows go down, v goes up
    if(!m_texture.bilinear)
      return texel(static_cast<int>(std::floor(x + 0.5)), static_cast<int>(std::floor(y + 0.5)));
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const double ax = x - x0;
    const double ay = y - y0;
    const std::array<double, 3> c00 = texel(x0, y0), c10 = texel(x0 + 1, y0),
                                c01 = texel(x0, y0 + 1), c11 = texel(x0 + 1, y0 + 1);
    std::array<double, 3> c;
    for(int k = 0; k < 3; ++k)
      c[k] =
          (1. - ay) * ((1. - ax) * c00[k] + ax * c10[k]) + ay * ((1. - ax) * c01[k] + ax * c11[k]);
    return c;
  }

private:
  std::array<double, 3> texel(int x, int y) const {
    const int w = m_image.width;
    const int h = m_image.height;
    x = ((x % w) + w) % w;
    y = ((y % h) + h) % h;
    const std::size_t i =
        (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) *
        3;
    return {double(m_image.rgb[i]), double(m_image.rgb[i + 1]), double(m_image.rgb[i + 2])};
  }

  Texture m_texture;
  Image m_image;
};

} // namespace detail
} // namespace cit_render

#endif // CIT_RENDER_TEXTURE_SAMPLER_H
