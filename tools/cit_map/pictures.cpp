// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map rendering: the translation unit of the renderer (see pictures.h). The renderer's
// render_stb.h, which compiles the stb implementations, must be the first inclusion of the stb
// headers.

#ifdef CIT_HAVE_STB
#include "energy_plot.h"
#include "map_pictures.h"
#include "render_png.h"
#endif
#include "map_distortion.h"
#include "pictures.h"

namespace cit_map {

bool write_distortion_files(const std::filesystem::path& dir,
                            const Overlay_geometry& overlay,
                            std::string& error) {
  std::vector<double> density, share;
  cit_render::map_densities(overlay.positions, overlay.polygons, density, share);
  const cit_render::Log_scale scale = cit_render::distortion_scale(density, share);
  for(int s = 0; s < 2; ++s) {
    const std::string ply =
        (dir / (std::string("distortion_on_") + (s == 0 ? "A" : "B") + ".ply")).string();
    if(!cit_render::write_distortion_ply(ply, overlay.positions[s], overlay.polygons, density,
                                         scale, error))
      return false;
  }
  return true;
}

#ifdef CIT_HAVE_STB
namespace {

// the checkerboard of DIR/checker.png and of the pictures
cit_render::Texture checker_texture() {
  cit_render::Texture t;
  t.kind = cit_render::Texture::CHECKERBOARD;
  t.squares_per_unit = 16;
  return t;
}

} // namespace

bool write_checker_png(const std::string& file, std::string& error) {
  return cit_render::write_checkerboard_png(file, 512, checker_texture(), error);
}

// The texture of a side where it has texture coordinates (the image of --texture-a/-b, else a
// checkerboard); the pictures draw a solid checkerboard on a side without them.
bool write_map_pictures(const std::filesystem::path& dir,
                        const Overlay_geometry& overlay,
                        const std::array<Picture_texture, 2>& textures,
                        const std::vector<std::pair<Vec3, Vec3>>& marks,
                        double energy,
                        std::vector<std::pair<std::string, double>>& times,
                        std::string& error) {
  cit_render::Map_picture_input in;
  in.positions = overlay.positions;
  in.polygons = overlay.polygons;
  for(int s = 0; s < 2; ++s) {
    const Picture_texture& t = textures[s];
    if(!t.has_uv)
      continue;
    if(t.image.empty() || t.image == "checker") {
      in.textures[s] = checker_texture();
    } else {
      in.textures[s].kind = cit_render::Texture::IMAGE;
      in.textures[s].image_file = t.image;
    }
    in.uvs[s] = t.uvs;
  }
  in.marks = marks;
  in.energy = energy;
  cit_render::Map_picture_times t;
  const bool ok = cit_render::write_map_pictures(dir.string(), in, 600, error, &t);
  times = t.seconds;
  return ok;
}

bool write_energy_plot(const std::string& file,
                       const std::vector<Energy_point>& rows,
                       std::string& error) {
  std::vector<cit_render::Energy_row> plot_rows;
  for(const Energy_point& r : rows)
    plot_rows.push_back(cit_render::Energy_row{r.step, r.energy, r.step_size, r.first_order});
  cit_render::Picture plot;
  return !cit_render::plot_energy(plot_rows, 1200, 600, plot) ||
         cit_render::write_png(file, plot, error);
}
#endif

} // namespace cit_map
