// SPDX-License-Identifier: GPL-3.0-or-later
//
// render_png.h: a small software renderer for the examples (not part of the library). It draws
// a polygon mesh with an orthographic camera fitted to its bounding box, a z-buffer, flat
// Lambert shading from a headlight plus an ambient term, an optional texture (a procedural
// checkerboard or an image file) looked up with per-corner texture coordinates, optional
// polygon outlines and 2x2 supersampling, and writes the result as a PNG file.
//
// It uses stb_image_write.h (and stb_image.h to load texture images). Unless
// CIT_RENDER_PNG_EXTERNAL_STB is defined, this header compiles both stb implementations as
// static functions, once per translation unit (inside the include guard), so a program may
// include it from several source files without duplicate symbols. It must then be the first
// inclusion of the stb headers in its translation unit. Define CIT_RENDER_PNG_EXTERNAL_STB to
// use implementations compiled elsewhere (for instance by linking libstb).

#ifndef CIT_EXAMPLES_RENDER_PNG_H
#define CIT_EXAMPLES_RENDER_PNG_H

#ifndef CIT_RENDER_PNG_EXTERNAL_STB
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#endif

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#ifndef CIT_RENDER_PNG_EXTERNAL_STB
#undef STB_IMAGE_IMPLEMENTATION
#undef STB_IMAGE_WRITE_IMPLEMENTATION
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace cit_render {

using Vec3 = std::array<double, 3>;
using Colour = std::array<unsigned char, 3>;

/// A polygon mesh to draw: vertex positions, polygons as lists of vertex indices (at least 3,
/// any orientation) and optionally one texture coordinate per polygon corner (`uvs` is either
/// empty or has exactly the shape of `polygons`), one solid-texture point per polygon corner
/// (`solid`, the same shape; or one per vertex, `vertex_solid`; used by
/// `Texture::SOLID_CHECKERBOARD`) and one colour per polygon
/// (`polygon_colours`, empty or one per polygon; used when there is no texture).
struct Render_mesh
{
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> polygons;
  std::vector<std::vector<std::array<double, 2>>> uvs;
  std::vector<std::vector<Vec3>> solid;
  std::vector<Vec3> vertex_solid; ///< one solid-texture point per vertex, used if `solid` is empty
  std::vector<Colour> polygon_colours;
};

/// A dot drawn on top of the surface where `position` is visible (not hidden by the surface),
/// filled with `colour` and outlined in black.
struct Mark
{
  Vec3 position{{0., 0., 0.}};
  Colour colour{{0, 0, 0}};
};

/// The texture drawn with the texture coordinates. Texture coordinates are wrapped (only their
/// fractional parts matter); (0, 0) is the bottom-left corner of an image.
struct Texture
{
  enum Kind {
    NONE,         ///< no texture: the surface colour
    CHECKERBOARD, ///< `squares_per_unit` squares per unit of u and of v, two colours
    IMAGE,        ///< the RGB(A) image `image_file` (PNG, JPEG, BMP or TGA; alpha is ignored)
    /// a checkerboard of cubes of side `solid_cell` in the space of the mesh's `solid` points
    /// (no atlas, hence no seam and no distortion of its own), its light squares coloured by
    /// a rainbow along `solid_axis` (from `solid_origin`, over `solid_extent`) and its dark
    /// squares a darker shade of the same colour
    SOLID_CHECKERBOARD
  };
  Kind kind = CHECKERBOARD;
  double squares_per_unit = 8.;
  Colour first_colour{{235, 235, 235}};
  Colour second_colour{{200, 70, 50}};
  std::string image_file;
  bool bilinear = true; ///< bilinear image lookup, nearest texel otherwise
  double solid_cell = 0.1;
  Vec3 solid_origin{{0., 0., 0.}};
  Vec3 solid_axis{{1., 0., 0.}};
  double solid_extent = 1.;
};

/// An orthographic view: the camera looks along `direction`; `up` (projected on the image
/// plane) points to the top of the image.
struct View
{
  Vec3 direction{{0., 0., -1.}};
  Vec3 up{{0., 1., 0.}};
};

struct Render_options
{
  int width = 800; ///< image size in pixels (of one view)
  int height = 800;
  View view;
  Colour background{{255, 255, 255}};
  Colour surface_colour{{210, 210, 210}}; ///< without texture coordinates or texture
  Texture texture;
  bool draw_outlines = false; ///< draws the polygon edges (not the fan diagonals)
  Colour outline_colour{{35, 35, 35}};
  double outline_width = 1.; ///< in output pixels
  bool supersample = true;   ///< 2x2 samples per pixel
  double ambient = 0.25;     ///< shade = ambient + (1 - ambient) |cos(normal, view)|
  double margin = 0.04;      ///< empty border around the fitted bounding box, fraction of size
  std::vector<Mark> marks;   ///< dots drawn where visible
  double mark_radius = 6.;   ///< in output pixels
};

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

inline bool check_mesh(const Render_mesh& mesh, std::string& error) {
  if(mesh.polygons.empty()) {
    error = "nothing to render: the mesh has no polygon";
    return false;
  }
  for(std::size_t i = 0; i < mesh.positions.size(); ++i)
    if(!finite(mesh.positions[i])) {
      error = "vertex " + std::to_string(i) + " has a non-finite coordinate";
      return false;
    }
  const bool with_uv = !mesh.uvs.empty();
  if(with_uv && mesh.uvs.size() != mesh.polygons.size()) {
    error = "the texture coordinates do not have the shape of the polygons";
    return false;
  }
  if(!mesh.solid.empty() && mesh.solid.size() != mesh.polygons.size()) {
    error = "the solid texture points do not have the shape of the polygons";
    return false;
  }
  if(!mesh.vertex_solid.empty() && mesh.vertex_solid.size() != mesh.positions.size()) {
    error = "there is not one solid texture point per vertex";
    return false;
  }
  for(const Vec3& q : mesh.vertex_solid)
    if(!finite(q)) {
      error = "a vertex has a non-finite solid texture point";
      return false;
    }
  if(!mesh.polygon_colours.empty() && mesh.polygon_colours.size() != mesh.polygons.size()) {
    error = "there is not one colour per polygon";
    return false;
  }
  for(std::size_t i = 0; i < mesh.polygons.size(); ++i) {
    const std::vector<int>& p = mesh.polygons[i];
    if(!mesh.solid.empty()) {
      if(mesh.solid[i].size() != p.size()) {
        error = "the solid texture points do not have the shape of the polygons";
        return false;
      }
      for(const Vec3& q : mesh.solid[i])
        if(!finite(q)) {
          error = "polygon " + std::to_string(i) + " has a non-finite solid texture point";
          return false;
        }
    }
    if(p.size() < 3) {
      error = "polygon " + std::to_string(i) + " has fewer than 3 corners";
      return false;
    }
    for(int v : p)
      if(v < 0 || static_cast<std::size_t>(v) >= mesh.positions.size()) {
        error =
            "polygon " + std::to_string(i) + " has an invalid vertex index " + std::to_string(v);
        return false;
      }
    if(with_uv) {
      if(mesh.uvs[i].size() != p.size()) {
        error = "the texture coordinates do not have the shape of the polygons";
        return false;
      }
      for(const auto& t : mesh.uvs[i])
        if(!std::isfinite(t[0]) || !std::isfinite(t[1])) {
          error = "polygon " + std::to_string(i) + " has a non-finite texture coordinate";
          return false;
        }
    }
  }
  return true;
}

inline bool check_options(const Render_options& opt, std::string& error) {
  if(opt.width < 1 || opt.height < 1 || opt.width > 16384 || opt.height > 16384) {
    error = "invalid image size (1 to 16384 pixels per side)";
    return false;
  }
  if(!(opt.ambient >= 0. && opt.ambient <= 1.)) {
    error = "invalid ambient term (range [0, 1])";
    return false;
  }
  if(!(opt.margin >= 0. && opt.margin < 0.5)) {
    error = "invalid margin (range [0, 0.5))";
    return false;
  }
  if(!(opt.outline_width >= 0. && std::isfinite(opt.outline_width))) {
    error = "invalid outline width";
    return false;
  }
  if(!(opt.mark_radius >= 0. && opt.mark_radius <= 1000.)) {
    error = "invalid mark radius (range [0, 1000] pixels)";
    return false;
  }
  for(const Mark& m : opt.marks)
    if(!finite(m.position)) {
      error = "a mark has a non-finite position";
      return false;
    }
  return true;
}

// The camera of one view: the orthonormal frame of the view and the fit of the projected
// bounding box of the used vertices into the supersampled image (W x H pixels, ss x ss samples
// per output pixel).
struct Camera
{
  Vec3 forward, right, up;
  int ss, W, H;
  double scale, cx, cy;

  // pixel coordinates (x, y) and depth of `p`
  Vec3 project(const Vec3& p) const {
    return Vec3{{0.5 * W + (dot(p, right) - cx) * scale, 0.5 * H - (dot(p, up) - cy) * scale,
                 dot(p, forward)}};
  }
};

inline bool fit_camera(const Render_mesh& mesh,
                       const Render_options& opt,
                       const View& view,
                       Camera& cam,
                       std::string& error) {
  Vec3 forward = view.direction;
  Vec3 up = view.up;
  if(!finite(forward) || !finite(up) || !normalize(forward)) {
    error = "invalid view direction";
    return false;
  }
  Vec3 right = cross(forward, up);
  if(!normalize(right)) {
    error = "the up vector is parallel to the view direction";
    return false;
  }
  up = cross(right, forward);
  cam.forward = forward;
  cam.right = right;
  cam.up = up;

  cam.ss = opt.supersample ? 2 : 1;
  cam.W = opt.width * cam.ss;
  cam.H = opt.height * cam.ss;

  // fit the projected bounding box of the used vertices
  Vec3 lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()}};
  Vec3 hi{{-lo[0], -lo[1], -lo[2]}};
  for(const auto& p : mesh.polygons)
    for(int v : p)
      for(int k = 0; k < 3; ++k) {
        lo[k] = (std::min)(lo[k], mesh.positions[static_cast<std::size_t>(v)][k]);
        hi[k] = (std::max)(hi[k], mesh.positions[static_cast<std::size_t>(v)][k]);
      }
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for(int corner = 0; corner < 8; ++corner) {
    const Vec3 c{
        {(corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : lo[2]}};
    xmin = (std::min)(xmin, dot(c, right));
    xmax = (std::max)(xmax, dot(c, right));
    ymin = (std::min)(ymin, dot(c, up));
    ymax = (std::max)(ymax, dot(c, up));
  }
  const double usable = 1. - 2. * opt.margin;
  const double sx = (xmax > xmin) ? usable * cam.W / (xmax - xmin) : 1.;
  const double sy = (ymax > ymin) ? usable * cam.H / (ymax - ymin) : 1.;
  cam.scale = (std::min)(sx, sy);
  cam.cx = 0.5 * (xmin + xmax);
  cam.cy = 0.5 * (ymin + ymax);
  return true;
}

// The supersampled image being drawn: depth and colour per sample.
struct Frame
{
  std::vector<double> depth;
  std::vector<float> colour;
};

// What a polygon is drawn with: the first applicable of a solid texture per vertex or per
// corner, texture coordinates, polygon colours, the surface colour.
struct Fill
{
  bool vertex_solid, solid, textured, coloured;

  Fill(const Render_mesh& mesh, const Texture_sampler& sampler)
    : vertex_solid(sampler.is_solid() && mesh.solid.empty() && !mesh.vertex_solid.empty())
    , solid(sampler.is_solid() && !mesh.solid.empty())
    , textured(!solid && sampler.has_texture() && !sampler.is_solid() && !mesh.uvs.empty())
    , coloured(!mesh.polygon_colours.empty()) {}
};

// the unshaded colour of polygon `pi` at the barycentric weights `w` of its fan triangle
// `corner` (positions in the polygon)
inline std::array<double, 3> surface_colour(const Render_mesh& mesh,
                                            const Render_options& opt,
                                            const Texture_sampler& sampler,
                                            const Fill& fill,
                                            std::size_t pi,
                                            const std::size_t corner[3],
                                            const double w[3]) {
  const std::vector<int>& poly = mesh.polygons[pi];
  std::array<double, 3> rgb;
  if(fill.vertex_solid) {
    const Vec3 &t0 = mesh.vertex_solid[std::size_t(poly[corner[0]])],
               &t1 = mesh.vertex_solid[std::size_t(poly[corner[1]])],
               &t2 = mesh.vertex_solid[std::size_t(poly[corner[2]])];
    Vec3 q;
    for(int j = 0; j < 3; ++j)
      q[j] = w[0] * t0[j] + w[1] * t1[j] + w[2] * t2[j];
    rgb = sampler.sample_solid(q);
  } else if(fill.solid) {
    const auto& t = mesh.solid[pi];
    Vec3 q;
    for(int j = 0; j < 3; ++j)
      q[j] = w[0] * t[corner[0]][j] + w[1] * t[corner[1]][j] + w[2] * t[corner[2]][j];
    rgb = sampler.sample_solid(q);
  } else if(fill.textured) {
    const auto& t = mesh.uvs[pi];
    const double u = w[0] * t[corner[0]][0] + w[1] * t[corner[1]][0] + w[2] * t[corner[2]][0];
    const double v = w[0] * t[corner[0]][1] + w[1] * t[corner[1]][1] + w[2] * t[corner[2]][1];
    rgb = sampler.sample(u, v);
  } else {
    const Colour& base = fill.coloured ? mesh.polygon_colours[pi] : opt.surface_colour;
    for(int j = 0; j < 3; ++j)
      rgb[j] = base[static_cast<std::size_t>(j)];
  }
  return rgb;
}

// Draws the fan triangle (0, k, k + 1) of polygon `pi` (flat shade `shade`) into `frame`.
inline void draw_triangle(const Render_mesh& mesh,
                          const Render_options& opt,
                          const Texture_sampler& sampler,
                          const Fill& fill,
                          const Camera& cam,
                          const std::vector<Vec3>& screen,
                          std::size_t pi,
                          std::size_t k,
                          double shade,
                          Frame& frame) {
  const std::vector<int>& poly = mesh.polygons[pi];
  const std::size_t m = poly.size();
  const int W = cam.W, H = cam.H;
  const double half_outline = 0.5 * opt.outline_width * cam.ss;
  const std::size_t corner[3] = {0, k, k + 1};
  const Vec3& a = screen[static_cast<std::size_t>(poly[0])];
  const Vec3& b = screen[static_cast<std::size_t>(poly[k])];
  const Vec3& c = screen[static_cast<std::size_t>(poly[k + 1])];
  const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  if(!(std::abs(area) > 1e-12))
    return;
  const double inverse_area = 1. / area;
  // which triangle edges are polygon edges: opposite a (b-c), opposite b (c-a), opposite c
  const bool real_edge[3] = {true, k + 2 == m, k == 1};
  double edge_length[3] = {0., 0., 0.}; // for the outlines only
  if(opt.draw_outlines) {
    edge_length[0] = std::hypot(c[0] - b[0], c[1] - b[1]);
    edge_length[1] = std::hypot(a[0] - c[0], a[1] - c[1]);
    edge_length[2] = std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  const int x0 = (std::max)(0, static_cast<int>(std::floor((std::min)({a[0], b[0], c[0]}))));
  const int x1 = (std::min)(W - 1, static_cast<int>(std::ceil((std::max)({a[0], b[0], c[0]}))));
  const int y0 = (std::max)(0, static_cast<int>(std::floor((std::min)({a[1], b[1], c[1]}))));
  const int y1 = (std::min)(H - 1, static_cast<int>(std::ceil((std::max)({a[1], b[1], c[1]}))));
  for(int y = y0; y <= y1; ++y)
    for(int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double py = y + 0.5;
      const double e[3] = {(c[0] - b[0]) * (py - b[1]) - (c[1] - b[1]) * (px - b[0]),
                           (a[0] - c[0]) * (py - c[1]) - (a[1] - c[1]) * (px - c[0]),
                           (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])};
      const double w[3] = {e[0] * inverse_area, e[1] * inverse_area, e[2] * inverse_area};
      const double tolerance = -1e-9;
      if(w[0] < tolerance || w[1] < tolerance || w[2] < tolerance)
        continue;
      const double z = w[0] * a[2] + w[1] * b[2] + w[2] * c[2];
      const std::size_t index =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x);
      if(!(z < frame.depth[index]))
        continue;
      frame.depth[index] = z;

      bool on_outline = false;
      if(opt.draw_outlines)
        for(int j = 0; j < 3; ++j)
          if(real_edge[j] && edge_length[j] > 0. && std::abs(e[j]) / edge_length[j] < half_outline)
            on_outline = true;
      std::array<double, 3> rgb;
      if(on_outline) {
        for(int j = 0; j < 3; ++j)
          rgb[j] = opt.outline_colour[static_cast<std::size_t>(j)];
      } else {
        rgb = surface_colour(mesh, opt, sampler, fill, pi, corner, w);
        for(double& ch : rgb)
          ch *= shade;
      }
      for(int j = 0; j < 3; ++j)
        frame.colour[3 * index + static_cast<std::size_t>(j)] = float(rgb[j]);
    }
}

// Draws every polygon of `mesh` (flat Lambert shading) into `frame`.
inline void draw_polygons(const Render_mesh& mesh,
                          const Render_options& opt,
                          const Texture_sampler& sampler,
                          const Camera& cam,
                          const std::vector<Vec3>& screen,
                          Frame& frame) {
  const Fill fill(mesh, sampler);
  for(std::size_t pi = 0; pi < mesh.polygons.size(); ++pi) {
    const std::vector<int>& poly = mesh.polygons[pi];
    const std::size_t m = poly.size();
    // Newell normal
    Vec3 normal{{0., 0., 0.}};
    for(std::size_t k = 0; k < m; ++k) {
      const Vec3& a = mesh.positions[static_cast<std::size_t>(poly[k])];
      const Vec3& b = mesh.positions[static_cast<std::size_t>(poly[(k + 1) % m])];
      normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
      normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
      normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const double lambert = normalize(normal) ? std::abs(dot(normal, cam.forward)) : 0.;
    const double shade = opt.ambient + (1. - opt.ambient) * lambert;
    for(std::size_t k = 1; k + 1 < m; ++k)
      draw_triangle(mesh, opt, sampler, fill, cam, screen, pi, k, shade, frame);
  }
}

// Draws the marks: discs where the surface does not hide them (depth within a small fraction of
// the scene's depth range of the surface in front).
inline void draw_marks(const Render_options& opt,
                       const Camera& cam,
                       const std::vector<Vec3>& screen,
                       Frame& frame) {
  const int W = cam.W, H = cam.H, ss = cam.ss;
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for(const Vec3& s : screen) {
    zmin = (std::min)(zmin, s[2]);
    zmax = (std::max)(zmax, s[2]);
  }
  const double tolerance = 0.02 * (zmax - zmin) + 1e-12;
  const double r = opt.mark_radius * ss, ring = (std::max)(1., 0.3 * opt.mark_radius) * ss;
  for(const Mark& mark : opt.marks) {
    const Vec3 q = cam.project(mark.position);
    const double mx = q[0], my = q[1], mz = q[2];
    const int ix = static_cast<int>(std::floor(mx)), iy = static_cast<int>(std::floor(my));
    if(ix < 0 || iy < 0 || ix >= W || iy >= H)
      continue;
    double front = std::numeric_limits<double>::infinity();
    for(int dy = -ss; dy <= ss; ++dy) // the nearest surface around the mark
      for(int dx = -ss; dx <= ss; ++dx) {
        const int x = ix + dx, y = iy + dy;
        if(x >= 0 && y >= 0 && x < W && y < H)
          front = (std::min)(front,
                             frame.depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(W) +
                                         static_cast<std::size_t>(x)]);
      }
    if(mz > front + tolerance)
      continue; // hidden
    const int reach = static_cast<int>(std::ceil(r));
    for(int y = (std::max)(0, iy - reach); y <= (std::min)(H - 1, iy + reach); ++y)
      for(int x = (std::max)(0, ix - reach); x <= (std::min)(W - 1, ix + reach); ++x) {
        const double d = std::hypot(x + 0.5 - mx, y + 0.5 - my);
        if(d > r)
          continue;
        const std::size_t index =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x);
        for(int j = 0; j < 3; ++j)
          frame.colour[3 * index + static_cast<std::size_t>(j)] =
              d > r - ring ? 20.f : float(mark.colour[static_cast<std::size_t>(j)]);
      }
  }
}

// Averages the ss x ss samples of each output pixel into `out`.
inline void
downsample(const Render_options& opt, const Camera& cam, const Frame& frame, Image& out) {
  const int ss = cam.ss, W = cam.W;
  out.width = opt.width;
  out.height = opt.height;
  out.rgb.assign(static_cast<std::size_t>(opt.width) * static_cast<std::size_t>(opt.height) * 3, 0);
  for(int y = 0; y < opt.height; ++y)
    for(int x = 0; x < opt.width; ++x)
      for(int k = 0; k < 3; ++k) {
        double sum = 0.;
        for(int dy = 0; dy < ss; ++dy)
          for(int dx = 0; dx < ss; ++dx)
            sum += frame.colour[3 * (static_cast<std::size_t>(y * ss + dy) *
                                         static_cast<std::size_t>(W) +
                                     static_cast<std::size_t>(x * ss + dx)) +
                                static_cast<std::size_t>(k)];
        const double value = sum / (ss * ss);
        out.rgb[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(opt.width) +
                     static_cast<std::size_t>(x)) +
                static_cast<std::size_t>(k)] =
            static_cast<unsigned char>((std::min)(255., (std::max)(0., std::round(value))));
      }
}

// Renders one view into `out` (opt.width x opt.height pixels). The mesh and the options must
// have been checked.
inline bool render_view(const Render_mesh& mesh,
                        const Render_options& opt,
                        const View& view,
                        const Texture_sampler& sampler,
                        Image& out,
                        std::string& error) {
  Camera cam;
  if(!fit_camera(mesh, opt, view, cam, error))
    return false;
  std::vector<Vec3> screen(mesh.positions.size());
  for(std::size_t i = 0; i < mesh.positions.size(); ++i)
    screen[i] = cam.project(mesh.positions[i]);

  const std::size_t n_pixels = static_cast<std::size_t>(cam.W) * static_cast<std::size_t>(cam.H);
  Frame frame;
  frame.depth.assign(n_pixels, std::numeric_limits<double>::infinity());
  frame.colour.resize(3 * n_pixels);
  for(std::size_t i = 0; i < n_pixels; ++i)
    for(int k = 0; k < 3; ++k)
      frame.colour[3 * i + static_cast<std::size_t>(k)] =
          float(opt.background[static_cast<std::size_t>(k)]);
  draw_polygons(mesh, opt, sampler, cam, screen, frame);
  if(!opt.marks.empty())
    draw_marks(opt, cam, screen, frame);
  downsample(opt, cam, frame, out);
  return true;
}

inline bool write_png_file(const std::string& file, const Image& image, std::string& error) {
  if(stbi_write_png(file.c_str(), image.width, image.height, 3, image.rgb.data(),
                    image.width * 3) == 0)
  {
    error = file + ": cannot write PNG file";
    return false;
  }
  return true;
}

} // namespace detail

/// An RGB image, rows from the top, 3 bytes per pixel.
using Picture = detail::Image;

/// Writes `picture` to the PNG file `file`; returns false with a message in `error` if the file
/// cannot be written.
inline bool write_png(const std::string& file, const Picture& picture, std::string& error) {
  return detail::write_png_file(file, picture, error);
}

/// Renders several views of `mesh` side by side into `combined`, from left to right, each
/// `opt.width` x `opt.height` pixels with its own camera fit (`opt.view` is not used). Returns
/// false with a message in `error` if the mesh or the options are invalid or the texture image
/// cannot be read.
inline bool render_views(const Render_mesh& mesh,
                         const Render_options& opt,
                         const std::vector<View>& views,
                         Picture& combined,
                         std::string& error) {
  error.clear();
  if(views.empty()) {
    error = "no view to render";
    return false;
  }
  if(!detail::check_mesh(mesh, error) || !detail::check_options(opt, error))
    return false;
  if(static_cast<long long>(opt.width) * static_cast<long long>(views.size()) > 65536) {
    error = "the combined image is too wide";
    return false;
  }
  detail::Texture_sampler sampler;
  if(!sampler.init(opt.texture, error))
    return false;
  combined.width = opt.width * static_cast<int>(views.size());
  combined.height = opt.height;
  combined.rgb.resize(static_cast<std::size_t>(combined.width) *
                      static_cast<std::size_t>(combined.height) * 3);
  for(std::size_t i = 0; i < views.size(); ++i) {
    detail::Image one;
    if(!detail::render_view(mesh, opt, views[i], sampler, one, error))
      return false;
    for(int y = 0; y < opt.height; ++y)
      std::copy_n(one.rgb.begin() + static_cast<std::ptrdiff_t>(y) * opt.width * 3,
                  static_cast<std::size_t>(opt.width) * 3,
                  combined.rgb.begin() + (static_cast<std::ptrdiff_t>(y) * combined.width +
                                          static_cast<std::ptrdiff_t>(i) * opt.width) *
                                             3);
  }
  return true;
}

/// Renders several views of `mesh` side by side (`render_views()`) and writes them to the PNG
/// file `file`. Returns false with a message in `error` if the mesh or the options are invalid,
/// the texture image cannot be read or the file cannot be written.
inline bool render_png_views(const std::string& file,
                             const Render_mesh& mesh,
                             const Render_options& opt,
                             const std::vector<View>& views,
                             std::string& error) {
  Picture combined;
  return render_views(mesh, opt, views, combined, error) && write_png(file, combined, error);
}

/// Renders `mesh` seen along `opt.view` and writes the image to the PNG file `file`. Returns
/// false with a message in `error` if the mesh or the options are invalid, the texture image
/// cannot be read or the file cannot be written.
inline bool render_png(const std::string& file,
                       const Render_mesh& mesh,
                       const Render_options& opt,
                       std::string& error) {
  return render_png_views(file, mesh, opt, std::vector<View>(1, opt.view), error);
}

/// Writes the checkerboard `texture` (kind `CHECKERBOARD`) as a `size` x `size` PNG image
/// covering one unit of texture coordinates, so that an OBJ viewer shows what `render_png()`
/// draws. For squares with sharp edges, choose `size` a multiple of `squares_per_unit`.
inline bool write_checkerboard_png(const std::string& file,
                                   int size,
                                   const Texture& texture,
                                   std::string& error) {
  error.clear();
  if(texture.kind != Texture::CHECKERBOARD) {
    error = "the texture is not a checkerboard";
    return false;
  }
  if(size < 1 || size > 16384) {
    error = "invalid image size (1 to 16384 pixels per side)";
    return false;
  }
  detail::Texture_sampler sampler;
  if(!sampler.init(texture, error))
    return false;
  detail::Image image;
  image.width = image.height = size;
  image.rgb.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3);
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x) {
      const auto c = sampler.sample((x + 0.5) / size, 1. - (y + 0.5) / size);
      for(int k = 0; k < 3; ++k)
        image.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                   static_cast<std::size_t>(x)) *
                      3 +
                  static_cast<std::size_t>(k)] = static_cast<unsigned char>(c[k]);
    }
  return detail::write_png_file(file, image, error);
}

} // namespace cit_render

#endif // CIT_EXAMPLES_RENDER_PNG_H
