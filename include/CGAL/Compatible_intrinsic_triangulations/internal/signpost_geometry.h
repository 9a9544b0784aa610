// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_GEOMETRY_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_GEOMETRY_H

// Geometry of the signpost layer: the frames of the input faces and edges in which signpost
// angles are measured, conversions between them, points of the input and intrinsic meshes
// (reduction to vertices and edges, barycentric coordinates, adjacency), and layout queries.
// Member functions of Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
double Signpost_core<Layout>::input_halfedge_angle(int h) const {
  const Triangulation& I = input();
  const int f = I.face(h);
  return layout_halfedge_angle(I.face_layout(f), I.index_in_face(h));
}

template <class Layout>
int Signpost_core<Layout>::shared_input_edge(int f, int g) const {
  for(int h : input().face_halfedges(f))
    if(input().face(h ^ 1) == g)
      return h >> 1;
  return null_index;
}

template <class Layout>
bool Signpost_core<Layout>::convert_direction(const Surface_point& from,
                                              const Surface_point& to,
                                              double& a) const {
  if(from.kind == Surface_point::VERTEX || to.kind == Surface_point::VERTEX)
    return false;
  const Triangulation& I = input();
  // go to a face frame first
  int f_from;
  double a_face;
  std::array<int, 2> cand_from;
  int ncand = 0;
  if(from.is_face()) {
    cand_from[ncand++] = from.element;
  } else {
    cand_from[ncand++] = I.face(2 * from.element);
    cand_from[ncand++] = I.face(2 * from.element + 1);
  }
  std::array<int, 2> cand_to;
  int mcand = 0;
  if(to.is_face()) {
    cand_to[mcand++] = to.element;
  } else {
    cand_to[mcand++] = I.face(2 * to.element);
    cand_to[mcand++] = I.face(2 * to.element + 1);
  }
  // prefer a common face, then two faces across an edge
  for(int pass = 0; pass < 2; ++pass)
    for(int i = 0; i < ncand; ++i)
      for(int j = 0; j < mcand; ++j) {
        const int f = cand_from[i], g = cand_to[j];
        int across = null_index;
        if(pass == 0 ? f != g : (f == g || (across = shared_input_edge(f, g)) == null_index))
          continue;
        f_from = f;
        a_face = from.is_face() ? a : edge_to_face_angle(from.element, f_from, a);
        if(pass == 1)
          a_face = edge_to_face_angle(across, g, face_to_edge_angle(f, across, a_face));
        a = to.is_face() ? standardize_angle(a_face, two_pi)
                         : face_to_edge_angle(g, to.element, a_face);
        return true;
      }
  return false;
}

template <class Layout>
Surface_point Signpost_core<Layout>::reduce(const Triangulation& T, const Surface_point& p) {
  if(p.is_edge()) {
    if(p.t() == 0)
      return Surface_point::vertex(T.source(2 * p.element));
    if(p.t() == 1)
      return Surface_point::vertex(T.target(2 * p.element));
    return p;
  }
  if(p.is_face()) {
    const std::array<int, 3> h = T.face_halfedges(p.element);
    for(int i = 0; i < 3; ++i)
      if(p.coordinates[i] == 1)
        return Surface_point::vertex(T.source(h[i]));
    for(int i : {2, 0, 1}) {
      if(p.coordinates[i] != 0)
        continue;
      // the edge opposite corner i is halfedge (i+1): from corner i+1 to corner i+2
      const int he = h[(i + 1) % 3];
      const double w_src = p.coordinates[(i + 1) % 3], w_dst = p.coordinates[(i + 2) % 3];
      const double t = w_dst / (w_src + w_dst);
      return Surface_point::edge(he >> 1, (he & 1) ? 1.0 - t : t);
    }
  }
  return p;
}

template <class Layout>
bool Signpost_core<Layout>::adjacent(const Surface_point& p, const Surface_point& q) const {
  if(p.is_vertex() && q.is_vertex() && p.element == q.element)
    return false;
  const Triangulation& I = input();
  std::array<double, 3> b;
  auto test = [&](int f) { return in_face(I, q, f, b); };
  switch(p.kind) {
  case Surface_point::FACE:
    return test(p.element);
  case Surface_point::EDGE:
    return test(I.face(2 * p.element)) || test(I.face(2 * p.element + 1));
  case Surface_point::VERTEX: {
    const int h0 = I.vertex_halfedge[p.element];
    int h = h0;
    do {
      if(test(I.face(h)))
        return true;
      h = I.ccw(h);
    } while(h != h0);
    return false;
  }
  }
  return false;
}

template <class Layout>
double Signpost_core<Layout>::total_area() const {
  double a = 0;
  for(int f = 0; f < m_tri.faces_capacity(); ++f)
    if(m_tri.face_alive(f))
      a += m_tri.face_area(f);
  return a;
}

template <class Layout>
double Signpost_core<Layout>::minimum_angle() const {
  double m = pi;
  for(int h = 0; h < m_tri.halfedges_capacity(); ++h)
    if(m_tri.next_halfedge[h] != null_index)
      m = std::min(m, m_tri.corner_angle(h));
  return m;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_GEOMETRY_H
