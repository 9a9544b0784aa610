// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MESH_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MESH_H

// The meshes of the orbifold initialization (paper Sec. 7.1): each input mesh copied
// into a Surface_mesh of doubles, checked to be a closed, connected, genus-0 triangle mesh, with
// the geometry the other stages read from it (relative face areas, points of faces).

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/input_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

typedef CGAL::Exact_predicates_inexact_constructions_kernel EK;
typedef EK::Point_2 P2;
typedef EK::Point_3 P3;
typedef CGAL::Surface_mesh<P3> Smesh;
typedef boost::graph_traits<Smesh>::vertex_descriptor Sv;
typedef boost::graph_traits<Smesh>::halfedge_descriptor Sh;
typedef boost::graph_traits<Smesh>::edge_descriptor Se;
typedef boost::graph_traits<Smesh>::face_descriptor Sf;

// A mesh copied into a Surface_mesh, vertex i = i-th of vertices(tm), face j = j-th of faces(tm),
// face corners in Face_location order (source(halfedge(f)), target, target(next)).
struct Plain_mesh
{
  Smesh sm;
  std::vector<std::array<int, 3>> corners;
  double diagonal = 1;
};

// Copies `tm` into `out` after the input checks of the CIT (Input_mesh::read(): a closed,
// connected, manifold triangle mesh with finite points and no degenerate face) and the genus-0
// check of the orbifold embeddings, with the coordinates and the predicate of `traits`.
template <class TriangleMesh, class VPM, class Traits>
Outcome copy_mesh(const TriangleMesh& tm, VPM vpm, const Traits& traits, Plain_mesh& out) {
  Input_mesh<TriangleMesh> in;
  const Error_code checked = in.read(tm, vpm, traits);
  if(checked != OK)
    return Outcome(checked, get_error_message(checked));
  const Triangulation& T = in.mesh;
  const long long euler = (long long)(T.number_of_vertices()) - (long long)(T.number_of_edges()) +
                          (long long)(T.number_of_faces());
  if(euler != 2)
    return Outcome(ERROR_NOT_GENUS_ZERO, "the mesh is not of genus 0 (Euler characteristic " +
                                             std::to_string(euler) + ", expected 2)");
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const std::array<double, 3>& q : in.positions) {
    for(int i = 0; i < 3; ++i) {
      lo[i] = (std::min)(lo[i], q[i]);
      hi[i] = (std::max)(hi[i], q[i]);
    }
    out.sm.add_vertex(P3(q[0], q[1], q[2]));
  }
  double d = 0;
  for(int i = 0; i < 3; ++i)
    d += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  out.diagonal = d > 0 ? std::sqrt(d) : 1.;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::array<int, 3> c = {in.index(source(h, tm)), in.index(target(h, tm)),
                                  in.index(target(next(h, tm), tm))};
    out.corners.push_back(c);
    out.sm.add_face(Sv(c[0]), Sv(c[1]), Sv(c[2])); // cannot fail on a checked mesh
  }
  return Outcome();
}

// The relative areas of the faces of `m` (their sum is 1).
inline std::vector<double> relative_face_areas(const Plain_mesh& m) {
  const std::size_t nf = m.corners.size();
  std::vector<double> area(nf, 0.);
  double total = 0;
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& c = m.corners[f];
    area[f] = std::sqrt(
        CGAL::squared_area(m.sm.point(Sv(c[0])), m.sm.point(Sv(c[1])), m.sm.point(Sv(c[2]))));
    total += area[f];
  }
  for(double& a : area)
    a /= total;
  return area;
}

// The point of face f of `m` with barycentric weights w.
inline P3 point_on(const Plain_mesh& m, int f, const std::array<double, 3>& w) {
  double x[3] = {0, 0, 0};
  for(int k = 0; k < 3; ++k) {
    const P3& p = m.sm.point(Sv(m.corners[std::size_t(f)][std::size_t(k)]));
    for(int i = 0; i < 3; ++i)
      x[i] += w[std::size_t(k)] * p[i];
  }
  return P3(x[0], x[1], x[2]);
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_MESH_H
