// SPDX-License-Identifier: GPL-3.0-or-later
// Must NOT compile: a traits class without Collinear_3 (test_traits_missing_member.cmake checks
// that the compiler refuses it with the package's message naming the member).
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

struct Traits_without_collinear_3
{
  typedef K::FT FT;
  typedef K::Point_3 Point_3;
  typedef K::Compute_x_3 Compute_x_3;
  typedef K::Compute_y_3 Compute_y_3;
  typedef K::Compute_z_3 Compute_z_3;
  typedef K::Construct_barycenter_3 Construct_barycenter_3;
  typedef K::Point_2 Point_2;
  typedef K::Orientation_2 Orientation_2;
  Compute_x_3 compute_x_3_object() const { return {}; }
  Compute_y_3 compute_y_3_object() const { return {}; }
  Compute_z_3 compute_z_3_object() const { return {}; }
  Construct_barycenter_3 construct_barycenter_3_object() const { return {}; }
  Orientation_2 orientation_2_object() const { return {}; }
};

int main() {
  CGAL::Surface_mesh<K::Point_3> m;
  CGAL::Compatible_intrinsic_triangulations::Signpost_intrinsic_triangulation_3<
      CGAL::Surface_mesh<K::Point_3>, Traits_without_collinear_3>
      t;
  return t.initialize(m) == CGAL::Compatible_intrinsic_triangulations::OK ? 0 : 1;
}
