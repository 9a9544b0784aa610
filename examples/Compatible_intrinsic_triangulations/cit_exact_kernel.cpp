// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_exact_kernel: the whole pipeline on meshes with exact coordinates
// (CGAL::Exact_predicates_exact_constructions_kernel): a CIT, a few optimization steps, and the
// overlay mesh with its vertex positions on B constructed exactly on B's faces.
// Usage: cit_exact_kernel [A B AtoB BtoA]
//   default: the genus-0 pair of data/
// Writes overlay_on_B.off into the current directory.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/extract_overlay_mesh.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> Mesh;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Mesh::Vertex_index V;
// Face_location<Mesh, EK::FT>: the barycentric weights of surface points are exact numbers
typedef Cit::Face_location Location;

int main(int argc, char** argv) {
  const std::string file_a = argc > 1 ? argv[1] : CGAL::data_file_path("A.off");
  const std::string file_b = argc > 2 ? argv[2] : CGAL::data_file_path("B.obj");
  const std::string file_ab = argc > 3 ? argv[3] : CGAL::data_file_path("AtoB.txt");
  const std::string file_ba = argc > 4 ? argv[4] : CGAL::data_file_path("BtoA.txt");

  Mesh a, b;
  auto a_to_b = a.add_property_map<V, Location>("v:image").first;
  auto b_to_a = b.add_property_map<V, Location>("v:image").first;
  if(!CGAL::IO::read_polygon_mesh(file_a, a) || !CGAL::IO::read_polygon_mesh(file_b, b) ||
     !CIT::IO::read_vertex_images(file_ab, a, b, a_to_b) ||
     !CIT::IO::read_vertex_images(file_ba, b, a, b_to_a))
  {
    std::cerr << "cannot read the inputs (build_cit tells why)\n";
    return EXIT_FAILURE;
  }

  // The intrinsic geometry (lengths, angles, energies) is computed in double whatever the
  // kernel: the exact coordinates are rounded once, when the meshes are read. The combinatorial
  // decisions on 2D layouts use exact predicates on those doubles, as with EPICK.
  Cit cit(a, b);
  if(const CIT::Error_code ec = cit.initialize(a_to_b, b_to_a); ec != CIT::OK) {
    std::cerr << "no CIT: " << CIT::get_error_message(ec) << ": " << cit.message() << '\n';
    return EXIT_FAILURE;
  }
  const double initial_energy = cit.energy();
  CIT::Optimization_settings settings;
  settings.max_steps = 3;
  const CIT::Optimization_report report = CIT::optimize(cit, settings);
  if(!report.ok() || !(cit.energy() <= initial_energy)) {
    std::cerr << "optimization failed: " << report.description() << '\n';
    return EXIT_FAILURE;
  }

  // The overlay: every vertex gets its location on A and on B, with exact weights. Its positions
  // on B are constructed from those locations with B's exact kernel; the overlay is then B's
  // surface cut along the images of A's edges, and its area is B's.
  Mesh overlay;
  auto on_a = overlay.add_property_map<V, Location>("v:on_a").first;
  auto on_b = overlay.add_property_map<V, Location>("v:on_b").first;
  if(CIT::extract_overlay_mesh(cit, overlay, on_a, on_b) != CIT::OK) {
    std::cerr << "no overlay: " << cit.overlay_message() << '\n';
    return EXIT_FAILURE;
  }
  Mesh overlay_on_b = overlay;
  CIT::compute_overlay_positions(overlay, on_b, b, overlay_on_b.points());
  // the polygons are convex: their fan triangulations measure their areas
  PMP::triangulate_faces(overlay_on_b);
  const double area_b = CGAL::to_double(PMP::area(b));
  const double area_overlay = CGAL::to_double(PMP::area(overlay_on_b));
  std::cout << "energy " << initial_energy << " -> " << cit.energy() << "; overlay of "
            << num_faces(overlay) << " polygons, area on B " << area_overlay << " (B: " << area_b
            << ")\n";
  if(!(std::abs(area_overlay - area_b) <= 1e-9 * area_b)) {
    std::cerr << "the overlay does not cover B\n";
    return EXIT_FAILURE;
  }
  if(!CGAL::IO::write_polygon_mesh("overlay_on_B.off", overlay_on_b,
                                   CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "cannot write overlay_on_B.off\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote overlay_on_B.off\n";
  return EXIT_SUCCESS;
}
