// SPDX-License-Identifier: GPL-3.0-or-later
//
// texture_on_overlay.h: the texture-transfer outputs shared by the examples texture_transfer and
// landmarks_to_map (not part of the library). Given a CIT and texture coordinates on B, it
// extracts the overlay mesh, carries B's coordinates onto it per polygon corner (a vertex on a
// seam of B's atlas gets one value per polygon), and writes OUT/B_on_A.obj + B_on_A.mtl +
// checker.png and the picture OUT/B_checker_on_A.png (left B with its checkerboard, right A with
// B's checkerboard, looking along -z).
//
// Include it first: it includes render_png.h, which compiles the stb implementations.

#ifndef CIT_EXAMPLES_TEXTURE_ON_OVERLAY_H
#define CIT_EXAMPLES_TEXTURE_ON_OVERLAY_H

#include "render_png.h"

#include <CGAL/Bbox_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>

#include <filesystem>
#include <string>

namespace cit_examples {

// appends `mesh` with its per-corner texture coordinates to `r`, shifted by `offset` along x
template <class Mesh, class UVMap>
void add_to_render(const Mesh& mesh, UVMap uv, double offset, cit_render::Render_mesh& r) {
  const int first = int(r.positions.size());
  for(auto v : vertices(mesh))
    r.positions.push_back({{mesh.point(v).x() + offset, mesh.point(v).y(), mesh.point(v).z()}});
  for(auto f : faces(mesh)) {
    r.polygons.emplace_back();
    r.uvs.emplace_back();
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      r.polygons.back().push_back(first + int(target(h, mesh)));
      r.uvs.back().push_back({{uv[h].x(), uv[h].y()}});
    }
  }
}

// the overlay of `cit` (a CIT of a and b) textured with B's coordinates `uv_b`, written to `out`
// (created if needed) as described above; false with `error` set on failure. `overlay_faces`
// and `overlay_vertices` get the size of the overlay mesh.
template <class Cit, class Mesh, class UVMap>
bool write_texture_on_overlay(const Cit& cit,
                              const Mesh& a,
                              const Mesh& b,
                              UVMap uv_b,
                              const std::filesystem::path& out,
                              std::string& error,
                              std::size_t& overlay_faces,
                              std::size_t& overlay_vertices) {
  typedef typename Mesh::Vertex_index V;
  typedef typename Mesh::Halfedge_index H;
  typedef typename Cit::Face_location Loc;
  typedef typename boost::property_traits<UVMap>::value_type Point_2;
  Mesh overlay; // the common refinement, at its positions on A
  auto on_a = overlay.template add_property_map<V, Loc>("v:on_a").first;
  auto on_b = overlay.template add_property_map<V, Loc>("v:on_b").first;
  auto corner_a = overlay.template add_property_map<H, Loc>("h:on_a").first;
  auto corner_b = overlay.template add_property_map<H, Loc>("h:on_b").first;
  if(CGAL::Compatible_intrinsic_triangulations::extract_overlay_mesh(cit, overlay, on_a, on_b,
                                                                     corner_a, corner_b) !=
     CGAL::Compatible_intrinsic_triangulations::OK)
  {
    error = "overlay: " + cit.overlay_message();
    return false;
  }
  overlay_faces = num_faces(overlay);
  overlay_vertices = num_vertices(overlay);
  auto uv = overlay.template add_property_map<H, Point_2>("h:uv").first;
  for(H h : halfedges(overlay))
    if(!is_border(h, overlay))
      uv[h] = CGAL::Compatible_intrinsic_triangulations::interpolate_corner(corner_b[h], b, uv_b);

  // OBJ + MTL + texture image
  namespace IO = CGAL::Compatible_intrinsic_triangulations::IO;
  std::error_code fs_error;
  std::filesystem::create_directories(out, fs_error);
  cit_render::Render_options options;
  options.texture.squares_per_unit = 16;
  if(!cit_render::write_checkerboard_png((out / "checker.png").string(), 512, options.texture,
                                         error) ||
     !IO::write_MTL((out / "B_on_A.mtl").string(), "B_texture", "checker.png", error) ||
     !IO::write_OBJ_with_texture_coordinates((out / "B_on_A.obj").string(), overlay,
                                             overlay.points(), uv, "B_on_A.mtl", "B_texture",
                                             error))
    return false;

  // one picture, looking along -z: B on the left (shifted along -x), A on the right
  const CGAL::Bbox_3 box_a = CGAL::bbox_3(a.points().begin(), a.points().end());
  const CGAL::Bbox_3 box_b = CGAL::bbox_3(b.points().begin(), b.points().end());
  const double gap = 0.1 * (box_a.xmax() - box_a.xmin());
  cit_render::Render_mesh picture;
  add_to_render(b, uv_b, box_a.xmin() - box_b.xmax() - gap, picture);
  add_to_render(overlay, uv, 0., picture);
  options.width = 1200;
  options.height = 600;
  return cit_render::render_png((out / "B_checker_on_A.png").string(), picture, options, error);
}

} // namespace cit_examples

#endif // CIT_EXAMPLES_TEXTURE_ON_OVERLAY_H
