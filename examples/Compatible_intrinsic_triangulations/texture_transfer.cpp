// SPDX-License-Identifier: GPL-3.0-or-later
//
// texture_transfer: shows B's texture on A through a compatible intrinsic triangulation.
// Usage: texture_transfer [--data-dir DIR] [--out OUT]
//   DIR  the reference layout: A-orig-refined.obj (or A-orig.obj), B-orig-refined.obj (or
//        B-orig.obj), AtoB.txt and BtoA.txt; default: a generated pair of tori (demo_pairs.h)
//   OUT  the output directory (default texture_transfer_output)
// Writes OUT/B_on_A.obj + B_on_A.mtl + checker.png (A's overlay with B's texture coordinates)
// and OUT/B_checker_on_A.png: left B with its checkerboard, right A with B's checkerboard.

#include "texture_on_overlay.h" // first: it compiles the stb implementations (render_png.h)

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/demo_pairs.h>
#include <cit_support/uv_atlas.h>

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
  // ---- B's texture coordinates (a cylindrical atlas if it has none), carried onto A per
  // corner through the overlay: OBJ + MTL + texture image, and the picture
  if(!b_has_uv && !CIT::compute_cylindrical_uv_atlas(b, uv_b)) {
    std::cerr << "no texture atlas for B\n";
    return EXIT_FAILURE;
  }
  std::string error;
  std::size_t polygons = 0, overlay_vertices = 0;
  if(!cit_examples::write_texture_on_overlay(cit, a, b, uv_b, out, error, polygons,
                                             overlay_vertices)) {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "overlay: " << polygons << " polygons, " << overlay_vertices << " vertices; wrote "
            << (out / "B_on_A.obj").string() << " and " << (out / "B_checker_on_A.png").string()
            << '\n';
  return EXIT_SUCCESS;
}
