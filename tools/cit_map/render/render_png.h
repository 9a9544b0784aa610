// SPDX-License-Identifier: GPL-3.0-or-later
//
// render_png.h: a small software renderer for the examples (not part of the library). It draws
// a polygon mesh with an orthographic camera fitted to its bounding box, a z-buffer, flat
// Lambert shading from a headlight plus an ambient term, an optional texture (a procedural
// checkerboard or an image file) looked up with per-corner texture coordinates, optional
// polygon outlines and 2x2 supersampling, and writes the result as a PNG file.
//
// It uses stb_image_write.h (and stb_image.h to load texture images), compiled as described in
// render_stb.h. The parts: the inputs (render_types.h), the texture lookup (texture_sampler.h),
// the input checks (render_checks.h) and the rasterizer (rasterizer.h); this header writes the
// PNG files.

#ifndef CIT_EXAMPLES_RENDER_PNG_H
#define CIT_EXAMPLES_RENDER_PNG_H

#include "rasterizer.h"
#include "render_checks.h"
#include "render_stb.h"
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
