// SPDX-License-Identifier: GPL-3.0-or-later
//
// The inputs of the renderer (render_png.h): the mesh to draw, marks, textures, views and the
// rendering options.

#ifndef CIT_RENDER_RENDER_TYPES_H
#define CIT_RENDER_RENDER_TYPES_H

#include <array>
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

} // namespace cit_render

#endif // CIT_RENDER_RENDER_TYPES_H
