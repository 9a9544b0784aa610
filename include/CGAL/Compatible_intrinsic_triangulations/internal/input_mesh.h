// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_INPUT_MESH_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_INPUT_MESH_H

// Reading a CGAL face graph once into an immutable, index-based Triangulation (lengths, corner
// angles, angle sums, polar signposts), with validation of the input.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// the geometry of an input mesh, independent of its CGAL type
struct Input_geometry
{
  Triangulation mesh;
  std::vector<std::array<double, 3>> positions; // per vertex
  double total_area = 0;
  double mean_edge_length = 0;

  std::array<double, 3> position(const Surface_point& p) const {
    std::array<double, 3> r{{0, 0, 0}};
    auto add = [&](int v, double w) {
      for(int k = 0; k < 3; ++k)
        r[k] += w * positions[v][k];
    };
    switch(p.kind) {
    case Surface_point::VERTEX:
      return positions[p.element];
    case Surface_point::EDGE:
      add(mesh.source(2 * p.element), 1.0 - p.t());
      add(mesh.target(2 * p.element), p.t());
      return r;
    case Surface_point::FACE: {
      const std::array<int, 3> c = mesh.face_vertices(p.element);
      for(int i = 0; i < 3; ++i)
        add(c[i], p.coordinates[i]);
      return r;
    }
    }
    return r;
  }
};

/// the input mesh as seen by the signpost layer; shared (read-only) by all copies
template <class TriangleMesh>
struct Input_mesh : public Input_geometry
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;
  typedef
      typename CGAL::GetInitializedHalfedgeIndexMap<TriangleMesh>::const_type Halfedge_index_map;

  const TriangleMesh* tm = nullptr;
  std::vector<vertex_descriptor> vertex_descriptors;     // by index
  std::vector<face_descriptor> face_descriptors;         // by index
  std::vector<halfedge_descriptor> halfedge_descriptors; // by internal halfedge index
  std::vector<int> halfedge_index;                       // CGAL halfedge index -> internal index
  Vertex_index_map vimap;
  Face_index_map fimap;
  Halfedge_index_map himap;

  // compact indices: position in the iteration order of vertices(tm) / faces(tm), which also
  // skips the removed elements of a Surface_mesh that was not garbage-collected
  std::vector<int> vertex_index;
  std::vector<int> face_index;
  int index(vertex_descriptor v) const { return vertex_index[get(vimap, v)]; }
  int index(face_descriptor f) const { return face_index[get(fimap, f)]; }
  int index(halfedge_descriptor h) const { return halfedge_index[get(himap, h)]; }
  // the compact index of `f`, or `null_index` if `f` is the null face or not a face of the mesh
  // (a descriptor of another mesh, or of a removed face)
  int checked_index(face_descriptor f) const {
    if(f == boost::graph_traits<TriangleMesh>::null_face())
      return null_index;
    return checked_index(face_index, get(fimap, f));
  }

  // the compact index stored at `raw` in `table`, or `null_index` if `raw` is not listed
  template <class Raw>
  static int checked_index(const std::vector<int>& table, Raw raw) {
    const std::size_t i = std::size_t(raw);
    return i < table.size() ? table[i] : null_index;
  }

  /// reads `tm` with the point map `vpm`, taking coordinates and the collinearity predicate
  /// from `traits` (a model of CompatibleIntrinsicTriangulationTraits_3); returns the first
  /// problem found, if any
  template <class VertexPointMap, class Traits>
  Error_code read(const TriangleMesh& g, VertexPointMap vpm, const Traits& traits) {
    tm = &g;
    vimap = CGAL::get_initialized_vertex_index_map(g);
    fimap = CGAL::get_initialized_face_index_map(g);
    himap = CGAL::get_initialized_halfedge_index_map(g);
    int nv = 0, nf = 0, nh = 0;
    std::size_t max_v = 0, max_f = 0, max_h = 0;
    for(vertex_descriptor v : vertices(g))
      max_v = (std::max)(max_v, std::size_t(get(vimap, v)) + 1);
    for(face_descriptor f : faces(g))
      max_f = (std::max)(max_f, std::size_t(get(fimap, f)) + 1);
    for(halfedge_descriptor h : halfedges(g))
      max_h = (std::max)(max_h, std::size_t(get(himap, h)) + 1);
    vertex_index.assign(max_v, null_index);
    face_index.assign(max_f, null_index);
    for(vertex_descriptor v : vertices(g))
      vertex_index[get(vimap, v)] = nv++;
    for(face_descriptor f : faces(g))
      face_index[get(fimap, f)] = nf++;
    for(halfedge_descriptor h : halfedges(g)) {
      (void)h;
      ++nh;
    }
    if(nf == 0)
      return ERROR_EMPTY_MESH;
    for(halfedge_descriptor h : halfedges(g))
      if(is_border(h, g))
        return ERROR_NOT_CLOSED;
    for(face_descriptor f : faces(g))
      if(next(next(next(halfedge(f, g), g), g), g) != halfedge(f, g))
        return ERROR_NOT_TRIANGLE_MESH;

    vertex_descriptors.assign(nv, vertex_descriptor());
    face_descriptors.assign(nf, face_descriptor());
    positions.assign(nv, {{0, 0, 0}});
    const typename Traits::Compute_x_3 coord_x = traits.compute_x_3_object();
    const typename Traits::Compute_y_3 coord_y = traits.compute_y_3_object();
    const typename Traits::Compute_z_3 coord_z = traits.compute_z_3_object();
    for(vertex_descriptor v : vertices(g)) {
      const int i = index(v);
      vertex_descriptors[i] = v;
      const auto& p = get(vpm, v);
      positions[i] = {
          {CGAL::to_double(coord_x(p)), CGAL::to_double(coord_y(p)), CGAL::to_double(coord_z(p))}};
      for(double c : positions[i])
        if(!std::isfinite(c))
          return ERROR_NON_FINITE_POINT;
    }

    // internal halfedge numbering: edge n owns 2n (= halfedge(e)) and 2n+1
    halfedge_index.assign(max_h, null_index);
    halfedge_descriptors.assign(nh, halfedge_descriptor());
    int n = 0;
    for(auto e : edges(g)) {
      const halfedge_descriptor h = halfedge(e, g);
      halfedge_index[get(himap, h)] = 2 * n;
      halfedge_index[get(himap, opposite(h, g))] = 2 * n + 1;
      halfedge_descriptors[2 * n] = h;
      halfedge_descriptors[2 * n + 1] = opposite(h, g);
      ++n;
    }
    Triangulation& T = mesh;
    T.next_halfedge.assign(nh, null_index);
    T.target_vertex.assign(nh, null_index);
    T.incident_face.assign(nh, null_index);
    T.signpost.assign(nh, 0);
    T.edge_length.assign(n, 0);
    T.vertex_halfedge.assign(nv, null_index);
    T.face_halfedge.assign(nf, null_index);
    T.vertex_angle_sum.assign(nv, 0);
    // every element a halfedge names must be one the mesh lists (a Surface_mesh edited with
    // low-level calls such as remove_face() can leave halfedges naming removed elements)
    for(int h = 0; h < nh; ++h) {
      const halfedge_descriptor hd = halfedge_descriptors[h];
      T.next_halfedge[h] = checked_index(halfedge_index, get(himap, next(hd, g)));
      T.target_vertex[h] = checked_index(vertex_index, get(vimap, target(hd, g)));
      T.incident_face[h] = checked_index(face_index, get(fimap, face(hd, g)));
      if(T.next_halfedge[h] == null_index || T.target_vertex[h] == null_index ||
         T.incident_face[h] == null_index)
        return ERROR_INVALID_COMBINATORICS;
    }
    // every halfedge on a 3-cycle of its own face, so that the walks around vertices terminate
    for(int h = 0; h < nh; ++h) {
      const int n1 = T.next_halfedge[h], n2 = T.next_halfedge[n1];
      if(T.next_halfedge[n2] != h || T.incident_face[n1] != T.incident_face[h] ||
         T.incident_face[n2] != T.incident_face[h])
        return ERROR_INVALID_COMBINATORICS;
    }
    for(face_descriptor f : faces(g)) {
      const int fi = index(f);
      face_descriptors[fi] = f;
      T.face_halfedge[fi] = checked_index(halfedge_index, get(himap, halfedge(f, g)));
      if(T.face_halfedge[fi] == null_index || T.incident_face[T.face_halfedge[fi]] != fi)
        return ERROR_INVALID_COMBINATORICS;
    }
    for(int e = 0; e < n; ++e) {
      const std::array<double, 3>& a = positions[T.source(2 * e)];
      const std::array<double, 3>& b = positions[T.target(2 * e)];
      T.edge_length[e] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                   (a[2] - b[2]) * (a[2] - b[2]));
      mean_edge_length += T.edge_length[e];
    }
    mean_edge_length /= std::max(1, n);

    // duplicate vertices: the two ends of an edge at one position (a zero-length edge)
    for(int e = 0; e < n; ++e)
      if(positions[T.source(2 * e)] == positions[T.target(2 * e)])
        return ERROR_DUPLICATE_VERTEX;

    // degenerate faces: the traits' collinearity test on the input points (exact with an
    // exact-predicates kernel)
    const typename Traits::Collinear_3 collinear = traits.collinear_3_object();
    for(face_descriptor f : faces(g)) {
      const halfedge_descriptor h = halfedge(f, g);
      if(collinear(get(vpm, source(h, g)), get(vpm, target(h, g)), get(vpm, target(next(h, g), g))))
        return ERROR_DEGENERATE_FACE;
    }

    // faces whose corners are not collinear but whose double lengths violate the strict
    // triangle inequality (nearly flat faces, e.g. where the surface touches itself): every
    // intrinsic operation relies on it
    for(int f = 0; f < nf; ++f) {
      const std::array<int, 3> h = T.face_halfedges(f);
      const double a = T.length(h[0]), b = T.length(h[1]), c = T.length(h[2]);
      if(!(a < b + c && b < a + c && c < a + b) || !(area_from_lengths(a, b, c) > 0))
        return ERROR_DEGENERATE_EDGE_LENGTHS;
    }

    // vertices: an outgoing reference halfedge (the opposite of CGAL's incoming halfedge(v)),
    // manifoldness (one umbrella covers every outgoing halfedge), polar signposts
    std::vector<int> outgoing_count(nv, 0);
    for(int h = 0; h < nh; ++h)
      ++outgoing_count[T.source(h)];
    for(vertex_descriptor vd : vertices(g)) {
      const int v = index(vd);
      if(outgoing_count[v] == 0)
        return ERROR_ISOLATED_VERTEX;
      const int h0 = checked_index(halfedge_index, get(himap, opposite(halfedge(vd, g), g)));
      if(h0 == null_index || T.source(h0) != v)
        return ERROR_INVALID_COMBINATORICS;
      T.vertex_halfedge[v] = h0;
      if(T.degree(v) != outgoing_count[v])
        return ERROR_NON_MANIFOLD;
      double sum = 0;
      int h = h0;
      do {
        T.signpost[h] = sum;
        sum += T.corner_angle(h);
        h = T.ccw(h);
      } while(h != h0);
      T.vertex_angle_sum[v] = sum;
    }
    // one connected component: a search over the faces across the edges
    {
      std::vector<char> reached(nf, 0);
      std::vector<int> stack(1, 0);
      reached[0] = 1;
      int count = 1;
      while(!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for(int h : T.face_halfedges(f)) {
          const int g = T.face(h ^ 1);
          if(!reached[g]) {
            reached[g] = 1;
            ++count;
            stack.push_back(g);
          }
        }
      }
      if(count != nf)
        return ERROR_DISCONNECTED_MESH;
    }
    total_area = 0;
    for(int f = 0; f < nf; ++f)
      total_area += T.face_area(f);
    return OK;
  }
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_INPUT_MESH_H
