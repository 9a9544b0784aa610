// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map rendering: the distortion files, the pictures of the map, the checker texture and the
// energy plot, drawn by the headers of render/ (stb and Eigen, no CGAL) in a translation unit of
// their own (pictures.cpp). This interface has plain arrays only.
#ifndef CIT_MAP_PICTURES_H
#define CIT_MAP_PICTURES_H

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cit_map {

using Vec3 = std::array<double, 3>;

// The overlay as the pictures see it: its vertices at their positions on A (0) and on B (1),
// and its polygons (vertex indices, the same on both sides).
struct Overlay_geometry
{
  std::array<std::vector<Vec3>, 2> positions;
  std::vector<std::vector<int>> polygons;
};

// Writes DIR/distortion_on_A.ply and DIR/distortion_on_B.ply: the overlay polygons coloured by
// the distortion of the map (render/map_distortion.h).
bool write_distortion_files(const std::filesystem::path& dir,
                            const Overlay_geometry& overlay,
                            std::string& error);

// One row of energy.csv.
struct Energy_point
{
  int step = 0;
  double energy = 0, step_size = 0;
  bool first_order = false;
};

#ifdef CIT_HAVE_STB
// The texture of one side in the pictures: its texture coordinates at every polygon corner of
// the overlay (carried to the other side by the map), if it has any, and its image ("" or
// "checker": the checkerboard of checker.png).
struct Picture_texture
{
  bool has_uv = false;
  std::string image;
  std::vector<std::vector<std::array<double, 2>>> uvs;
};

// Writes the checkerboard of the texture 'checker' to the PNG file `file`.
bool write_checker_png(const std::string& file, std::string& error);

// Writes the pictures of --render into `dir` (render/map_pictures.h): `marks` pairs the
// positions on A and on B of the landmarks or anchors; `times` gets the seconds per picture.
bool write_map_pictures(const std::filesystem::path& dir,
                        const Overlay_geometry& overlay,
                        const std::array<Picture_texture, 2>& textures,
                        const std::vector<std::pair<Vec3, Vec3>>& marks,
                        double energy,
                        std::vector<std::pair<std::string, double>>& times,
                        std::string& error);

// Writes the plot of the energy per step to the PNG file `file` (render/energy_plot.h), if the
// rows can be plotted; returns false only if the file cannot be written.
bool write_energy_plot(const std::string& file,
                       const std::vector<Energy_point>& rows,
                       std::string& error);
#endif

} // namespace cit_map

#endif // CIT_MAP_PICTURES_H
