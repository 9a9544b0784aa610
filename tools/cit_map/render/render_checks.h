// SPDX-License-Identifier: GPL-3.0-or-later
//
// The checks of the renderer's inputs (render_png.h): a mesh with valid polygons and texture
// data, and options in range; each returns false with a message.

#ifndef CIT_RENDER_RENDER_CHECKS_H
#define CIT_RENDER_RENDER_CHECKS_H

#include "render_types.h"
#include "texture_sampler.h"

#include <cmath>
#include <string>

namespace cit_render {
namespace detail {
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

} // namespace detail
} // namespace cit_render

#endif // CIT_RENDER_RENDER_CHECKS_H
