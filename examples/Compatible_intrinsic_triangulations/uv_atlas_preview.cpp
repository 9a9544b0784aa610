// SPDX-License-Identifier: GPL-3.0-or-later
//
// uv_atlas_preview: computes a cylindrical texture atlas of a mesh, writes the mesh with its
// per-corner texture coordinates as OBJ + MTL (with a checkerboard texture image) and a PNG
// rendering of two opposite views with the checkerboard.
// Usage: uv_atlas_preview [MESH [OUTPUT_DIR]]
//   MESH        a mesh file read by CGAL::IO::read_polygon_mesh() (OFF, OBJ, PLY, STL, ...);
//               absent or "-": a generated ellipsoid elongated along z
//   OUTPUT_DIR  where the files are written (created if needed); default: uv_atlas_preview_output
// Output files, NAME being the stem of MESH (or "ellipsoid"): NAME_uv.obj, NAME_uv.mtl,
// NAME_checker.png (the texture the MTL file refers to) and NAME_uv_views.png (the rendering).
// Exit code 0 on success, 1 on failure (with a message on stderr).

#include "render_png.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <cit_support/generators.h>
#include <cit_support/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> UV_map;

namespace {

// The mesh as the renderer wants it: vertices in the order of vertices(mesh), polygons with the
// corners target(h) from halfedge(f), and the texture coordinate of each corner.
cit_render::Render_mesh to_render_mesh(const Mesh& mesh, UV_map uv) {
  cit_render::Render_mesh r;
  std::unordered_map<Mesh::Vertex_index, int> index;
  for(Mesh::Vertex_index v : vertices(mesh)) {
    const K::Point_3& p = mesh.point(v);
    index.emplace(v, static_cast<int>(r.positions.size()));
    r.positions.push_back({{p.x(), p.y(), p.z()}});
  }
  for(Mesh::Face_index f : faces(mesh)) {
    std::vector<int> polygon;
    std::vector<std::array<double, 2>> corners;
    for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      polygon.push_back(index.at(target(h, mesh)));
      corners.push_back({{get(uv, h).x(), get(uv, h).y()}});
    }
    r.polygons.push_back(std::move(polygon));
    r.uvs.push_back(std::move(corners));
  }
  return r;
}

// number of vertices with at least two different texture coordinates
std::size_t number_of_seam_vertices(const Mesh& mesh, UV_map uv) {
  std::map<Mesh::Vertex_index, std::set<std::pair<double, double>>> values;
  for(Mesh::Halfedge_index h : halfedges(mesh))
    if(!is_border(h, mesh))
      values[target(h, mesh)].insert({get(uv, h).x(), get(uv, h).y()});
  std::size_t n = 0;
  for(const auto& entry : values)
    if(entry.second.size() > 1)
      ++n;
  return n;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

} // namespace

int main(int argc, char** argv) {
  if(argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << "usage: " << argv[0] << " [MESH [OUTPUT_DIR]]\n"
              << "  MESH: mesh file (absent or '-': a generated ellipsoid)\n"
              << "  OUTPUT_DIR: default uv_atlas_preview_output\n";
    return EXIT_SUCCESS;
  }
  if(argc > 3) {
    std::cerr << "usage: " << argv[0] << " [MESH [OUTPUT_DIR]]\n";
    return EXIT_FAILURE;
  }
  const std::string input = (argc > 1) ? argv[1] : "-";
  const fs::path out_dir = (argc > 2) ? fs::path(argv[2]) : fs::path("uv_atlas_preview_output");

  Mesh mesh;
  std::string name = "ellipsoid";
  if(input == "-") {
    CIT::make_ellipsoid(mesh, 4, 0.6, 0.6, 1.2);
  } else {
    if(!CGAL::IO::read_polygon_mesh(input, mesh)) {
      std::cerr << input << ": cannot read the mesh\n";
      return EXIT_FAILURE;
    }
    name = fs::path(input).stem().string();
  }
  if(num_faces(mesh) == 0) {
    std::cerr << input << ": the mesh has no face\n";
    return EXIT_FAILURE;
  }

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if(ec || !fs::is_directory(out_dir)) {
    std::cerr << out_dir.string() << ": cannot create the output directory\n";
    return EXIT_FAILURE;
  }
  const std::string obj_name = name + "_uv.obj";
  const std::string mtl_name = name + "_uv.mtl";
  const std::string texture_name = name + "_checker.png";
  const std::string render_name = name + "_uv_views.png";
  for(const std::string& file : {obj_name, mtl_name, texture_name, render_name})
    if(input != "-" && same_file(input, out_dir / file)) {
      std::cerr << (out_dir / file).string() << ": would overwrite the input mesh\n";
      return EXIT_FAILURE;
    }

  UV_map uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const CIT::Uv_atlas_result atlas = CIT::compute_cylindrical_uv_atlas(mesh, uv);
  if(!atlas) {
    std::cerr << input << ": no cylindrical atlas (degenerate or non-finite geometry)\n";
    return EXIT_FAILURE;
  }
  std::cout << "mesh: " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n"
            << "axis: (" << atlas.axis[0] << ", " << atlas.axis[1] << ", " << atlas.axis[2]
            << "), cut towards (" << atlas.reference[0] << ", " << atlas.reference[1] << ", "
            << atlas.reference[2] << ")\n"
            << "faces across the cut: " << atlas.number_of_cut_faces
            << ", corners on the axis: " << atlas.number_of_axis_corners
            << ", seam vertices: " << number_of_seam_vertices(mesh, uv) << '\n';

  std::string error;
  cit_render::Render_options options;
  options.texture.kind = cit_render::Texture::CHECKERBOARD;
  options.texture.squares_per_unit = 16;
  if(!cit_render::write_checkerboard_png((out_dir / texture_name).string(), 512, options.texture,
                                         error) ||
     !CIT::IO::write_MTL((out_dir / mtl_name).string(), "checker", texture_name, error) ||
     !CIT::IO::write_OBJ_with_texture_coordinates((out_dir / obj_name).string(), mesh,
                                                  mesh.points(), uv, mtl_name, "checker", error))
  {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }

  // left: looking along +reference (the side opposite the cut); right: along -reference (the
  // side of the cut, where the seam is)
  options.width = 640;
  options.height = 640;
  options.draw_outlines = true;
  options.outline_width = 0.5;
  cit_render::View front, back;
  front.up = back.up = atlas.axis;
  front.direction = atlas.reference;
  back.direction = {{-atlas.reference[0], -atlas.reference[1], -atlas.reference[2]}};
  if(!cit_render::render_png_views((out_dir / render_name).string(), to_render_mesh(mesh, uv),
                                   options, {front, back}, error))
  {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << (out_dir / obj_name).string() << ", " << mtl_name << ", " << texture_name
            << " and " << render_name << " (left: away from the cut, right: the seam side)\n";
  return EXIT_SUCCESS;
}
