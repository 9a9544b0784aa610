// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that instantiates the package with the exact-constructions kernel.
#include <CGAL/Compatible_intrinsic_triangulations/Signpost_intrinsic_triangulation_3.h>
#include <cit_support/generators.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
typedef CIT::Signpost_intrinsic_triangulation_3<Exact_mesh> Exact_signpost;

// every member compiles with the exact kernel
template class CGAL::Compatible_intrinsic_triangulations::Signpost_intrinsic_triangulation_3<
    Exact_mesh>;

TEST_CASE("signpost layer on an EPECK surface mesh", "[kernels]") {
  Exact_mesh m;
  CIT::make_torus(m, 1.0, 0.4, 20, 10, 1.0);
  Exact_signpost t(m);
  REQUIRE(t.error_code() == CIT::OK);
  const double area = t.total_area();
  t.flip_to_delaunay();
  REQUIRE(t.is_valid());
  REQUIRE(t.total_area() == Approx(area).epsilon(1e-10));
  const Exact_signpost::Face_location loc = t.face_location(0);
  REQUIRE(loc.second[0] + loc.second[1] + loc.second[2] == EK::FT(1));
}
