// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_DATA_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_DATA_H

// The overlay mesh as index data (paper Sec. 5): its vertices with their locations on both input
// meshes, its polygons with their input faces, the point location per input face and the edge
// images (Overlay_data, built by Overlay_builder in internal/overlay_core.h), and the tests of
// surface points against input edges and faces that the construction and its readers share.

#include <CGAL/Compatible_intrinsic_triangulations/Surface_point.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <array>
#include <optional>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// barycentric weight below which a face point counts as lying on the opposite edge when the
/// overlay is assembled (a CIT vertex within rounding of an input edge)
constexpr double overlay_near_edge_weight = 1e-9;

// the parameter of point p on input edge E: exact for its end vertices and its edge points,
// and the projection for a face point of a face of E within overlay_near_edge_weight of E
inline std::optional<double>
parameter_near_input_edge(const Triangulation& I, const Surface_point& p, int E) {
  if(!p.is_face())
    return parameter_on_edge(I, p, E);
  for(int h : {2 * E, 2 * E + 1}) {
    if(I.face(h) != p.element)
      continue;
    const int i = I.index_in_face(h);
    if(p.coordinates[(i + 2) % 3] > overlay_near_edge_weight)
      return std::nullopt;
    const double w_src = p.coordinates[i], w_dst = p.coordinates[(i + 1) % 3];
    const double t = w_dst / (w_src + w_dst);
    return (h & 1) ? 1 - t : t;
  }
  return std::nullopt;
}

// barycentric coordinates of p in input face F: exact when p lies in F, else the projection
// on their common edge of a face point within overlay_near_edge_weight of it
inline bool
express_in_face(const Triangulation& I, const Surface_point& p, int F, std::array<double, 3>& b) {
  if(point_in_face(I, p, F, b))
    return true;
  if(!p.is_face())
    return false;
  for(int h : I.face_halfedges(F)) {
    if(I.face(h ^ 1) != p.element)
      continue;
    const std::optional<double> t = parameter_near_input_edge(I, p, h >> 1);
    if(!t)
      continue;
    return point_in_face(I, Surface_point::edge(h >> 1, *t), F, b);
  }
  return false;
}

/// the input face containing both points p and q of input mesh I, or null
inline int
common_input_face(const Triangulation& I, const Surface_point& p, const Surface_point& q) {
  std::array<double, 3> b;
  auto test = [&](int f) { return point_in_face(I, q, f, b); };
  switch(p.kind) {
  case Surface_point::FACE:
    return test(p.element) ? p.element : null_index;
  case Surface_point::EDGE:
    for(int h : {2 * p.element, 2 * p.element + 1})
      if(test(I.face(h)))
        return I.face(h);
    return null_index;
  case Surface_point::VERTEX: {
    const int h0 = I.vertex_halfedge[p.element];
    int h = h0;
    do {
      if(test(I.face(h)))
        return I.face(h);
      h = I.ccw(h);
    } while(h != h0);
    return null_index;
  }
  }
  return null_index;
}

/// the result of the overlay construction
struct Overlay_data
{
  /// kinds of overlay vertices
  enum Vertex_kind : unsigned char {
    INTRINSIC_VERTEX = 0, ///< a vertex of the CIT (an input vertex of A or B, or an anchor)
    A_EDGE_CROSSING = 1,  ///< an input edge of A crossing an intrinsic edge
    B_EDGE_CROSSING = 2,  ///< an input edge of B crossing an intrinsic edge
    AB_CROSSING = 3       ///< an input edge of A crossing one of B inside an intrinsic face
  };

  // ---------------------------------------------------------------- vertices
  /// per overlay vertex: its location on A's input mesh and on B's (reduced surface points)
  std::vector<std::array<Surface_point, 2>> location;
  std::vector<unsigned char> kind;
  /// per overlay vertex of kind INTRINSIC_VERTEX: the vertex of A's intrinsic mesh, else -1
  std::vector<int> intrinsic_vertex;

  // ---------------------------------------------------------------- polygons (CSR)
  std::vector<int> polygon_offsets{0};
  std::vector<int> corner_vertex; ///< per corner: its overlay vertex
  /// per polygon: its input face on A and on B
  std::vector<std::array<int, 2>> polygon_input_face;
  /// per polygon: its face of A's intrinsic mesh
  std::vector<int> polygon_intrinsic_face;
  /// regions of no area bounded by two segments between the same two overlay vertices (an input
  /// edge along an intrinsic edge, within rounding): not polygons, their sides glued
  int skipped_digons = 0;

  // ---------------------------------------------------------------- point location
  /// per side and input face of that side: the polygons lying in it (CSR)
  std::array<std::vector<int>, 2> face_polygon_offsets, face_polygons;

  // ---------------------------------------------------------------- edge images
  /// per side and input edge of that side: the overlay vertices along it, from its source to
  /// its target (CSR)
  std::array<std::vector<int>, 2> edge_image_offsets, edge_image_vertices;

  /// seconds spent tracing and merging events, assembling the faces, building the point
  /// location and the edge images
  std::array<double, 4> stage_seconds{{0, 0, 0, 0}};

  /// the two input meshes (owned by the triangulations the overlay was built from)
  std::array<const Triangulation*, 2> input{{nullptr, nullptr}};

  /// barycentric coordinates of corner k of polygon p in the polygon's input face of `side`
  std::array<double, 3> corner_barycentric(int side, int p, int k) const {
    std::array<double, 3> b{{0, 0, 0}};
    express_in_face(*input[side], location[corner_vertex[k]][side], polygon_input_face[p][side], b);
    return b;
  }

  int number_of_vertices() const { return int(location.size()); }
  int number_of_polygons() const { return int(polygon_offsets.size()) - 1; }
  int polygon_begin(int p) const { return polygon_offsets[p]; }
  int polygon_end(int p) const { return polygon_offsets[p + 1]; }
  int polygon_size(int p) const { return polygon_offsets[p + 1] - polygon_offsets[p]; }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_DATA_H
