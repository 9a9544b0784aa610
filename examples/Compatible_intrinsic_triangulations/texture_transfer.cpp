// SPDX-License-Identifier: GPL-3.0-or-later
//
// texture_transfer: extracts the overlay mesh of a compatible intrinsic triangulation (the
// common refinement of A and B) and carries B's texture coordinates onto A through it.
// Usage: texture_transfer [A B.obj AtoB BtoA [TEXTURE]]   (B.obj with texture coordinates)
//   default: the genus-0 pair of data/ and data/checker.png
// Writes B_on_A.obj (the overlay at its positions on A, with B's texture coordinates per corner),
// B_on_A.mtl and a copy of TEXTURE: an OBJ viewer shows A with B's texture.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Loc;
typedef Mesh::Vertex_index V;
typedef Mesh::Halfedge_index H;

int main(int argc, char** argv) {
  const std::string file_a = argc > 1 ? argv[1] : CGAL::data_file_path("A.off");
  const std::string file_b = argc > 2 ? argv[2] : CGAL::data_file_path("B.obj");
  const std::string file_ab = argc > 3 ? argv[3] : CGAL::data_file_path("AtoB.txt");
  const std::string file_ba = argc > 4 ? argv[4] : CGAL::data_file_path("BtoA.txt");
  const std::filesystem::path texture = argc > 5 ? argv[5] : CGAL::data_file_path("checker.png");

  // B with its texture coordinates: one per corner (halfedge h: target(h) in face(h)), so that
  // a vertex on a seam of the atlas has one value per side
  Mesh a, b;
  auto uv_b = b.add_property_map<H, K::Point_2>("h:uv").first;
  const CIT::IO::OBJ_read_result read_b =
      CIT::IO::read_OBJ_with_texture_coordinates(file_b, b, uv_b);
  if(!CGAL::IO::read_polygon_mesh(file_a, a) || !read_b || !read_b.has_texture_coordinates) {
    std::cerr << "cannot read A, or B with texture coordinates " << read_b.message << '\n';
    return EXIT_FAILURE;
  }
  auto a_to_b = a.add_property_map<V, Loc>("v:image").first;
  auto b_to_a = b.add_property_map<V, Loc>("v:image").first;
  Cit cit(a, b);
  if(!CIT::IO::read_vertex_images(file_ab, a, b, a_to_b) ||
     !CIT::IO::read_vertex_images(file_ba, b, a, b_to_a) ||
     cit.initialize(a_to_b, b_to_a) != CIT::OK)
  {
    std::cerr << "no CIT from these images (build_cit tells why)\n";
    return EXIT_FAILURE;
  }

  // The overlay: its polygons are where one intrinsic triangle, one face of A and one face of B
  // overlap. Each vertex gets its location on A and on B, each polygon corner its location in
  // the face of A and in the face of B that contain the polygon.
  Mesh overlay; // at its positions on A
  auto on_a = overlay.add_property_map<V, Loc>("v:on_a").first;
  auto on_b = overlay.add_property_map<V, Loc>("v:on_b").first;
  auto corner_a = overlay.add_property_map<H, Loc>("h:on_a").first;
  auto corner_b = overlay.add_property_map<H, Loc>("h:on_b").first;
  if(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b, corner_a, corner_b) != CIT::OK) {
    std::cerr << "no overlay: " << cit.overlay_message() << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "overlay: " << num_vertices(overlay) << " vertices, " << num_faces(overlay)
            << " polygons\n";
  // a closed mesh of the genus of A and B: the same Euler characteristic V - E + F
  const auto euler = [](const Mesh& m) {
    return long(m.num_vertices() + m.num_faces()) - long(m.num_edges());
  };
  if(!CGAL::is_closed(overlay) || euler(overlay) != euler(a)) {
    std::cerr << "the overlay is not a closed mesh of the genus of A\n";
    return EXIT_FAILURE;
  }

  // B's texture coordinates at every corner, interpolated in the face of B holding the polygon:
  // the seams of B's atlas stay seams on A
  auto uv = overlay.add_property_map<H, K::Point_2>("h:uv").first;
  for(H h : halfedges(overlay)) // no border halfedge: the overlay is closed
    uv[h] = CIT::interpolate_corner(corner_b[h], b, uv_b);

  // OBJ + MTL + the texture image next to them
  const std::string texture_name = texture.filename().string();
  std::error_code copy_error;
  std::filesystem::copy_file(texture, texture_name,
                             std::filesystem::copy_options::overwrite_existing, copy_error);
  CIT::Outcome written = CIT::IO::write_MTL("B_on_A.mtl", "B_texture", texture_name);
  if(written)
    written = CIT::IO::write_OBJ_with_texture_coordinates("B_on_A.obj", overlay, overlay.points(),
                                                          uv, "B_on_A.mtl", "B_texture");
  if(copy_error || !written) {
    std::cerr << "cannot write the outputs " << copy_error.message() << ' ' << written.message
              << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "wrote B_on_A.obj, B_on_A.mtl and " << texture_name << '\n';
  return EXIT_SUCCESS;
}
