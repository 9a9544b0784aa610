// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed package: an intrinsic Delaunay triangulation of an icosahedron with a point
// inserted in a face; prints the number of vertices and whether the triangulation is valid.
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Compatible_intrinsic_triangulations::Signpost_intrinsic_triangulation_3<Mesh> Tri;

int main() {
  Mesh mesh;
  CGAL::make_icosahedron(mesh, K::Point_3(0, 0, 0), 1.);
  Tri tri(mesh);
  tri.insert_vertex_in_face(0, {{0.2, 0.3, 0.5}});
  tri.flip_to_delaunay();
  const bool valid = tri.is_valid();
  std::cout << "vertices " << tri.number_of_vertices() << ", valid " << valid << "\n";
  return valid && tri.number_of_vertices() == 13 ? 0 : 1;
}
