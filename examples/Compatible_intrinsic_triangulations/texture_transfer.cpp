// SPDX-License-Identifier: GPL-3.0-or-later
//
// texture_transfer: shows B's texture on A through a compatible intrinsic triangulation.
// Usage: texture_transfer [--data-dir DIR] [--out OUT]
//   DIR  the reference layout: A-orig-refined.obj (or A-orig.obj), B-orig-refined.obj (or
//        B-orig.obj), AtoB.txt and BtoA.txt; default: a generated pair of tori (demo_pairs.h)
//   OUT  the output directory (default texture_transfer_output)
// Writes OUT/B_on_A.obj + B_on_A.mtl + checker.png (A's overlay with B's texture coordinates)
// and OUT/B_checker_on_A.png: left B with its checkerboard, right A with B's checkerboard.

#include "render_png.h" // first: it compiles the stb implementations

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/demo_pairs.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>
#include <CGAL/Compatible_intrinsic_triangulations/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Loc;
typedef Mesh::Vertex_index V;
typedef Mesh::Halfedge_index H;
typedef Mesh::Property_map<H, K::Point_2> UV_map;

// appends `mesh` with its per-corner texture coordinates to `r`, shifted by `offset`
void add_to_render(const Mesh& mesh, UV_map uv, double offset, cit_render::Render_mesh& r) {
  const int first = int(r.positions.size());
  for(V v : vertices(mesh))
    r.positions.push_back({{mesh.point(v).x() + offset, mesh.point(v).y(), mesh.point(v).z()}});
  for(Mesh::Face_index f : faces(mesh)) {
    r.polygons.emplace_back();
    r.uvs.emplace_back();
    for(H h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      r.polygons.back().push_back(first + int(target(h, mesh)));
      r.uvs.back().push_back({{uv[h].x(), uv[h].y()}});
    }
  }
}

int main(int argc, char** argv) {
  std::string data_dir;
  fs::path out = "texture_transfer_output";
  for(int i = 1; i < argc; i += 2) {
    const std::string arg = argv[i];
    if(i + 1 == argc || (arg != "--data-dir" && arg != "--out")) {
      std::cerr << "usage: " << argv[0] << " [--data-dir DIR] [--out OUT]\n";
      return EXIT_FAILURE;
    }
    if(arg == "--data-dir")
      data_dir = argv[i + 1];
    else
      out = argv[i + 1];
  }

  // ---- A and B with the images of their vertices on each other
  Mesh a, b;
  auto a_to_b = a.add_property_map<V, Loc>("v:image").first;
  auto b_to_a = b.add_property_map<V, Loc>("v:image").first;
  UV_map uv_b = b.add_property_map<H, K::Point_2>("h:uv").first;
  bool b_has_uv = false;
  if(data_dir.empty()) {
    CIT::make_demo_pair_genus1(a, b, a_to_b, b_to_a);
  } else {
    const fs::path d = data_dir;
    const std::string s = fs::exists(d / "A-orig-refined.obj") ? "-orig-refined.obj" : "-orig.obj";
    std::string error;
    if(!CGAL::IO::read_polygon_mesh((d / ("A" + s)).string(), a) ||
       !CIT::IO::read_OBJ_with_texture_coordinates((d / ("B" + s)).string(), b, uv_b, b_has_uv,
                                                   error) ||
       !CIT::IO::read_vertex_images((d / "AtoB.txt").string(), a, b, a_to_b).ok ||
       !CIT::IO::read_vertex_images((d / "BtoA.txt").string(), b, a, b_to_a).ok)
    {
      std::cerr << data_dir << ": cannot read the meshes or the vertex images " << error << '\n';
      return EXIT_FAILURE;
    }
  }

  // ---- the CIT and its overlay, with the location of every polygon corner on A and on B
  Cit cit(a, b);
  if(const CIT::Error_code ec = cit.initialize(a_to_b, b_to_a); ec != CIT::OK) {
    std::cerr << CIT::get_error_message(ec) << ": " << cit.message() << '\n';
    return EXIT_FAILURE;
  }
  Mesh overlay; // the common refinement, at its positions on A
  auto on_a = overlay.add_property_map<V, Loc>("v:on_a").first;
  auto on_b = overlay.add_property_map<V, Loc>("v:on_b").first;
  auto corner_a = overlay.add_property_map<H, Loc>("h:on_a").first;
  auto corner_b = overlay.add_property_map<H, Loc>("h:on_b").first;
  if(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b, corner_a, corner_b) != CIT::OK) {
    std::cerr << "overlay: " << cit.overlay_message() << '\n';
    return EXIT_FAILURE;
  }

  // ---- B's texture coordinates (a cylindrical atlas if it has none), carried onto A per
  // corner: a vertex of the overlay on a seam of B's atlas gets one value per polygon
  if(!b_has_uv && !CIT::compute_cylindrical_uv_atlas(b, uv_b)) {
    std::cerr << "no texture atlas for B\n";
    return EXIT_FAILURE;
  }
  UV_map uv = overlay.add_property_map<H, K::Point_2>("h:uv").first;
  for(H h : halfedges(overlay))
    if(!is_border(h, overlay))
      uv[h] = CIT::interpolate_corner(corner_b[h], b, uv_b);

  // ---- OBJ + MTL + texture image, and the picture
  std::error_code fs_error;
  fs::create_directories(out, fs_error);
  cit_render::Render_options options;
  options.texture.squares_per_unit = 16;
  std::string error;
  if(!cit_render::write_checkerboard_png((out / "checker.png").string(), 512, options.texture,
                                         error) ||
     !CIT::IO::write_MTL((out / "B_on_A.mtl").string(), "B_texture", "checker.png", error) ||
     !CIT::IO::write_OBJ_with_texture_coordinates((out / "B_on_A.obj").string(), overlay,
                                                  overlay.points(), uv, "B_on_A.mtl", "B_texture",
                                                  error))
  {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  // one picture, looking along -z: B on the left (shifted along -x), A on the right
  const CGAL::Bbox_3 box_a = CGAL::bbox_3(a.points().begin(), a.points().end());
  const CGAL::Bbox_3 box_b = CGAL::bbox_3(b.points().begin(), b.points().end());
  const double gap = 0.1 * (box_a.xmax() - box_a.xmin());
  cit_render::Render_mesh picture;
  add_to_render(b, uv_b, box_a.xmin() - box_b.xmax() - gap, picture);
  add_to_render(overlay, uv, 0., picture);
  options.width = 1200;
  options.height = 600;
  if(!cit_render::render_png((out / "B_checker_on_A.png").string(), picture, options, error)) {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "overlay: " << num_faces(overlay) << " polygons, " << num_vertices(overlay)
            << " vertices; wrote " << (out / "B_on_A.obj").string() << " and "
            << (out / "B_checker_on_A.png").string() << '\n';
  return EXIT_SUCCESS;
}
