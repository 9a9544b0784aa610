// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_EXTRACT_OVERLAY_MESH_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_EXTRACT_OVERLAY_MESH_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/interpolate.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

namespace internal {

// a property map that ignores what is written to it
struct Ignored_property_map
{
};
template <class Key, class Value>
void put(const Ignored_property_map&, const Key&, const Value&) {}

template <class TriangleMesh,
          class Traits,
          class PolygonMesh,
          class VertexLocationMapA,
          class VertexLocationMapB,
          class CornerLocationMapA,
          class CornerLocationMapB,
          class NamedParameters>
Error_code
extract_overlay_mesh_impl(const Compatible_intrinsic_triangulation_3<TriangleMesh, Traits>& cit,
                          PolygonMesh& overlay,
                          VertexLocationMapA vertex_on_a,
                          VertexLocationMapB vertex_on_b,
                          CornerLocationMapA corner_on_a,
                          CornerLocationMapB corner_on_b,
                          const NamedParameters& np) {
  typedef Compatible_intrinsic_triangulation_3<TriangleMesh, Traits> Cit;
  typedef typename Cit::Face_location Face_location;
  typedef typename Cit::Traits::FT FT;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  const Error_code status = cit.overlay_status();
  if(status != OK)
    return status;
  const Overlay_data& d = cit.overlay().data;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, overlay));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;

  CGAL_precondition(vertices(overlay).empty());
  const int nv = d.number_of_vertices();
  std::vector<vertex_descriptor> vd(nv, GT::null_vertex());
  std::vector<char> used(nv, 0);
  for(int c : d.corner_vertex)
    used[c] = 1;
  const auto& A = cit.triangulation(0);
  const auto& B = cit.triangulation(1);
  for(int w = 0; w < nv; ++w) {
    if(!used[w])
      continue;
    vd[w] = add_vertex(overlay);
    const std::array<double, 3> p = A.position(d.location[w][0]);
    put(vpm, vd[w], Point(p[0], p[1], p[2]));
    put(vertex_on_a, vd[w], A.to_face_location(d.location[w][0]));
    put(vertex_on_b, vd[w], B.to_face_location(d.location[w][1]));
  }
  std::vector<vertex_descriptor> corners;
  for(int poly = 0; poly < d.number_of_polygons(); ++poly) {
    corners.clear();
    for(int k = d.polygon_begin(poly); k < d.polygon_end(poly); ++k)
      corners.push_back(vd[d.corner_vertex[k]]);
    const face_descriptor f = Euler::add_face(corners, overlay);
    if(f == GT::null_face())
      return ERROR_OVERLAY_FAILED;
    // halfedge(f) is the one whose target is the first corner: find it
    halfedge_descriptor h = halfedge(f, overlay);
    while(target(h, overlay) != corners[0])
      h = next(h, overlay);
    for(int k = d.polygon_begin(poly); k < d.polygon_end(poly); ++k) {
      for(int s = 0; s < 2; ++s) {
        const std::array<double, 3> b = d.corner_barycentric(s, poly, k);
        const Face_location loc(cit.triangulation(s).input_face(d.polygon_input_face[poly][s]),
                                {{FT(b[0]), FT(b[1]), FT(b[2])}});
        if(s == 0)
          put(corner_on_a, h, loc);
        else
          put(corner_on_b, h, loc);
      }
      h = next(h, overlay);
    }
  }
  return OK;
}

} // namespace internal

/// \ingroup PkgCITRef
/// writes the overlay of a compatible intrinsic triangulation into `overlay`: the common
/// refinement of A and B under the map of `cit` (paper Sec. 5), whose faces are the convex
/// polygons where one intrinsic triangle, one face of A and one face of B overlap.
///
/// The overlay is a closed polygon mesh of the genus of A and B. Its vertices are the vertices
/// of the CIT, the crossings of input edges with intrinsic edges and the crossings of A's input
/// edges with B's. Each vertex gets its location on A in `vertex_on_a` and on B in
/// `vertex_on_b`, and its position on A in the point map; `compute_overlay_positions()` gives
/// the positions on B. Faces are added
/// polygon after polygon, each counterclockwise, so two calls give the same vertex and face
/// order.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`)
/// \tparam VertexLocationMapA a writable property map from vertices of `PolygonMesh` to
///         `Cit::Face_location` (faces of A)
/// \tparam VertexLocationMapB the same for B
/// \param cit a CIT for which `is_compatible()` holds
/// \param overlay the output; cleared first
/// \param vertex_on_a receives the location of each overlay vertex on A
/// \param vertex_on_b receives the location of each overlay vertex on B
/// \param np optional named parameters: `vertex_point_map` (the point map of `overlay`,
///        default `get(CGAL::vertex_point, overlay)`)
/// \return `OK`, `ERROR_NOT_COMPATIBLE` or `ERROR_OVERLAY_FAILED` (see `cit.overlay_message()`)
template <class TriangleMesh,
          class Traits,
          class PolygonMesh,
          class VertexLocationMapA,
          class VertexLocationMapB,
          class NamedParameters = parameters::Default_named_parameters>
Error_code
extract_overlay_mesh(const Compatible_intrinsic_triangulation_3<TriangleMesh, Traits>& cit,
                     PolygonMesh& overlay,
                     VertexLocationMapA vertex_on_a,
                     VertexLocationMapB vertex_on_b,
                     const NamedParameters& np = parameters::default_values()) {
  return internal::extract_overlay_mesh_impl(cit, overlay, vertex_on_a, vertex_on_b,
                                             internal::Ignored_property_map(),
                                             internal::Ignored_property_map(), np);
}

/// \ingroup PkgCITRef
/// writes the overlay as the other overload does, and in addition the location of every
/// polygon corner: for each halfedge `h` of `overlay`, `corner_on_a` receives the location of
/// `target(h)` expressed in the face of A that contains `face(h)` (likewise for B). A vertex on
/// an input edge of A has one location per incident face of A, so per-corner attributes of A
/// such as texture coordinates with seams transfer exactly (see `interpolate_corner()`).
///
/// \tparam CornerLocationMapA a writable property map from halfedges of `PolygonMesh` to
///         `Cit::Face_location` (faces of A)
/// \tparam CornerLocationMapB the same for B
template <class TriangleMesh,
          class Traits,
          class PolygonMesh,
          class VertexLocationMapA,
          class VertexLocationMapB,
          class CornerLocationMapA,
          class CornerLocationMapB,
          class NamedParameters = parameters::Default_named_parameters>
Error_code
extract_overlay_mesh(const Compatible_intrinsic_triangulation_3<TriangleMesh, Traits>& cit,
                     PolygonMesh& overlay,
                     VertexLocationMapA vertex_on_a,
                     VertexLocationMapB vertex_on_b,
                     CornerLocationMapA corner_on_a,
                     CornerLocationMapB corner_on_b,
                     const NamedParameters& np = parameters::default_values()) {
  return internal::extract_overlay_mesh_impl(cit, overlay, vertex_on_a, vertex_on_b, corner_on_a,
                                             corner_on_b, np);
}

/// \ingroup PkgCITRef
/// writes into `positions` the 3D point of every vertex of `overlay` on the input mesh `tm`
/// (A or B), from its location there (`vertex_on_a` or `vertex_on_b` of
/// `extract_overlay_mesh()`): the barycentric combination of the corners of its face, by the
/// traits' `Construct_barycenter_3` (exact with an exact-constructions kernel). With the
/// locations on B this gives the overlay's positions on B; those on A are the point map
/// written by `extract_overlay_mesh()`.
///
/// \tparam VertexLocationMap a readable property map from vertices of `overlay` to
///         `Face_location`s of `tm`
/// \tparam VertexPointMap a writable property map from vertices of `overlay` to the traits'
///         `Point_3`
/// \param overlay the overlay mesh written by `extract_overlay_mesh()`
/// \param vertex_locations the location of every vertex of `overlay` on `tm`
/// \param tm the input mesh (A or B) of those locations
/// \param positions receives the point of every vertex of `overlay` on `tm`
/// \param np optional named parameters of `tm`: `vertex_point_map` (the points of `tm`,
///        default `get(CGAL::vertex_point, tm)`; pass the map `cit` was constructed with) and
///        `geom_traits` (a model of `CompatibleIntrinsicTriangulationTraits_3`, default the
///        default traits on the kernel of the points)
template <class PolygonMesh,
          class VertexLocationMap,
          class TriangleMesh,
          class VertexPointMap,
          class NamedParameters = parameters::Default_named_parameters>
void compute_overlay_positions(const PolygonMesh& overlay,
                               VertexLocationMap vertex_locations,
                               const TriangleMesh& tm,
                               VertexPointMap positions,
                               const NamedParameters& np = parameters::default_values()) {
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto tm_points = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                          get_const_property_map(CGAL::vertex_point, tm));
  typedef typename boost::property_traits<decltype(tm_points)>::value_type Point;
  typedef internal::Traits_from_parameters<NamedParameters, Point> Get_traits;
  const typename Get_traits::type traits = Get_traits::get(np);
  const auto barycenter = traits.construct_barycenter_3_object();
  for(auto v : vertices(overlay)) {
    const auto& loc = get(vertex_locations, v);
    const auto h = halfedge(loc.first, tm);
    put(positions, v,
        barycenter(get(tm_points, source(h, tm)), loc.second[0], get(tm_points, target(h, tm)),
                   loc.second[1], get(tm_points, target(next(h, tm), tm)), loc.second[2]));
  }
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_EXTRACT_OVERLAY_MESH_H
