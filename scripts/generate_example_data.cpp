// SPDX-License-Identifier: GPL-3.0-or-later
//
// generate_example_data: writes the default inputs of the examples
// (examples/Compatible_intrinsic_triangulations/data/, described in its README.md). Not built by
// default: cmake --build build --target generate_example_data, then
//   ./build/bin/generate_example_data examples/Compatible_intrinsic_triangulations/data
// The output does not depend on the machine or the build type: the meshes and images come from
// the analytic generators of the package, every number is written with 17 significant digits.

#include "render_png.h" // first: it compiles the stb implementations (write_checkerboard_png)

#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <cit_support/demo_pairs.h>
#include <cit_support/generators.h>
#include <cit_support/uv_atlas.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index V;
typedef std::pair<Mesh::Face_index, std::array<K::FT, 3>> Face_location;
typedef std::array<double, 3> Direction;

// the genus-0 pair: about this many faces per mesh (A: 980, B: about 1000)
constexpr std::size_t pair_faces = 1000;
// the sliver-rich sphere of signpost_delaunay: 160 vertices per ring (3 rings), seed 1
constexpr std::size_t sliver_ring_vertices = 160;
constexpr unsigned int sliver_seed = 1;
// the checkerboard texture: 16 x 16 squares over the unit square of texture coordinates
constexpr int checker_pixels = 256;
constexpr double checker_squares = 16;

// the 0-based index of the vertex whose parameter (unit direction) is closest to `d`
std::size_t closest_vertex(const std::vector<Direction>& parameters, const Direction& d) {
  std::size_t best = 0;
  double best_dot = -2;
  for(std::size_t i = 0; i < parameters.size(); ++i) {
    const double dot = parameters[i][0] * d[0] + parameters[i][1] * d[1] + parameters[i][2] * d[2];
    if(dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  return best;
}

bool write_off(const std::filesystem::path& file, const Mesh& mesh) {
  return CGAL::IO::write_polygon_mesh(file.string(), mesh, CGAL::parameters::stream_precision(17));
}

int main(int argc, char** argv) {
  if(argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIRECTORY\n";
    return EXIT_FAILURE;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);

  // ---- the genus-0 pair (demo_pairs.h): A an ellipsoid on a geodesic icosphere, B a bumpy
  // ellipsoid on a cube sphere, with the exact images of the analytic map (same direction)
  Mesh a, b;
  auto a_to_b = a.add_property_map<V, Face_location>("v:image").first;
  auto b_to_a = b.add_property_map<V, Face_location>("v:image").first;
  CIT::Demo_pair_options options;
  options.target_faces = pair_faces;
  const CIT::Demo_pair_result<3> pair = CIT::make_demo_pair_genus0(a, b, a_to_b, b_to_a, options);
  std::cout << pair.description << '\n';

  // B carries a spherical texture atlas, written as an OBJ file with texture coordinates
  auto uv = b.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  CIT::Outcome written;
  if(!write_off(out / "A.off", a) || !CIT::compute_spherical_uv_atlas(b, uv) ||
     !(written = CIT::IO::write_OBJ_with_texture_coordinates((out / "B.obj").string(), b,
                                                             b.points(), uv, "", "")) ||
     !CIT::IO::write_vertex_images((out / "AtoB.txt").string(), a, b, a_to_b) ||
     !CIT::IO::write_vertex_images((out / "BtoA.txt").string(), b, a, b_to_a))
  {
    std::cerr << "cannot write the pair " << written.message << '\n';
    return EXIT_FAILURE;
  }

  // landmarks: the vertices of A and of B whose parameters are closest to the six axis
  // directions; the analytic map sends each landmark of A near its partner on B
  const std::vector<Direction> axes = {{{1, 0, 0}},  {{-1, 0, 0}}, {{0, 1, 0}},
                                       {{0, -1, 0}}, {{0, 0, 1}},  {{0, 0, -1}}};
  std::ofstream landmarks_a(out / "A_landmarks.txt"), landmarks_b(out / "B_landmarks.txt");
  for(const Direction& d : axes) {
    landmarks_a << closest_vertex(pair.parameters_a, d) << '\n';
    landmarks_b << closest_vertex(pair.parameters_b, d) << '\n';
  }
  if(!landmarks_a || !landmarks_b) {
    std::cerr << "cannot write the landmarks\n";
    return EXIT_FAILURE;
  }

  // ---- the sliver-rich sphere of signpost_delaunay (generators.h)
  Mesh sliver;
  CIT::make_sliver_mesh(sliver, sliver_ring_vertices, sliver_seed);
  if(!write_off(out / "sliver_sphere.off", sliver)) {
    std::cerr << "cannot write the sliver sphere\n";
    return EXIT_FAILURE;
  }

  // ---- the checkerboard texture of texture_transfer (the renderer of tools/cit_map)
  cit_render::Texture checker;
  checker.squares_per_unit = checker_squares;
  if(!cit_render::write_checkerboard_png((out / "checker.png").string(), checker_pixels, checker,
                                         error))
  {
    std::cerr << error << '\n';
    return EXIT_FAILURE;
  }
  std::cout << "wrote the example data to " << out.string() << '\n';
  return EXIT_SUCCESS;
}
