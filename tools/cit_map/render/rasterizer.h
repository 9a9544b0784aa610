// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rasterizer of the renderer (render_png.h): an orthographic camera fitted to the mesh, a
// z-buffered frame, shaded and textured triangles, polygon outlines, marks, and the 2x2
// downsampling of the supersampled frame.

#ifndef CIT_RENDER_RASTERIZER_H
#define CIT_RENDER_RASTERIZER_H

#include "render_checks.h"
#include "render_types.h"
#include "texture_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace cit_render {
namespace detail {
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

} // namespace detail
} // namespace cit_render

#endif // CIT_RENDER_RASTERIZER_H
