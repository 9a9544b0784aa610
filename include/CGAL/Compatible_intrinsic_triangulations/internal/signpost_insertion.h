// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_INSERTION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_INSERTION_H

// Vertex insertion into an intrinsic face or edge, or at a point of the input mesh, the removal
// of inserted vertices, and the bookkeeping of new vertices (their signposts and location resolved
// by tracing from a neighbour, the lists of vertices on each input edge). Member functions of
// Signpost_core (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
int Signpost_core<Layout>::insert_in_face(int f,
                                          const std::array<double, 3>& b,
                                          const Surface_point* target) {
  const std::array<Vec2, 3> c = m_tri.face_layout(f);
  const Vec2 q = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
  const std::array<int, 3> h = m_tri.face_halfedges(f);
  const std::array<int, 3> corner = m_tri.face_vertices(f);
  std::array<double, 3> spoke;
  for(int k = 0; k < 3; ++k)
    spoke[k] = (q - c[k]).norm();
  for(int k = 0; k < 3; ++k) // the triangle on h[k]: corners k, k + 1 and the new vertex
    if(!strict_triangle(m_tri.length(h[k]), spoke[(k + 1) % 3], spoke[k]))
      return null_index;
  const int v = new_vertex();
  std::array<int, 3> out, in; // out[k] = v -> corner k
  for(int k = 0; k < 3; ++k) {
    const int e = m_tri.new_edge();
    out[k] = 2 * e;
    in[k] = 2 * e + 1;
    m_tri.target_vertex[out[k]] = corner[k];
    m_tri.target_vertex[in[k]] = v;
    m_tri.edge_length[e] = spoke[k];
  }
  const int f1 = m_tri.new_face(), f2 = m_tri.new_face();
  m_tri.make_face(f, h[0], in[1], out[0]);
  m_tri.make_face(f1, h[1], in[2], out[1]);
  m_tri.make_face(f2, h[2], in[0], out[2]);
  m_tri.vertex_halfedge[v] = out[0];
  m_tri.vertex_angle_sum[v] = two_pi;
  for(int k = 0; k < 3; ++k)
    m_tri.update_signpost_from_cw(in[k]);
  resolve_vertex(v, target);
  return v;
}

template <class Layout>
int Signpost_core<Layout>::insert_on_edge(int e, double s, const Surface_point* target) {
  const int h = 2 * e, t = 2 * e + 1;
  const int h1 = m_tri.next(h), h2 = m_tri.next(h1); // j->k, k->i
  const int t1 = m_tri.next(t), t2 = m_tri.next(t1); // i->l, l->j
  const int i = m_tri.source(h), j = m_tri.target(h);
  const int k = m_tri.target(h1), l = m_tri.target(t1);
  const int fa = m_tri.face(h), fc = m_tri.face(t);
  const std::optional<Input_edge_segment> seg = partially_original_segment(e);
  Vec2 pi_, pj, pk, pl;
  diamond_layout(e, pi_, pj, pk, pl);
  const Vec2 q = (1 - s) * pi_ + s * pj;
  const double len = m_tri.edge_length[e];
  const double phi_ji = m_tri.signpost[t];
  {
    const double to_i = s * len, to_j = (1 - s) * len, to_k = (q - pk).norm(),
                 to_l = (q - pl).norm();
    if(!strict_triangle(to_i, to_k, m_tri.length(h2)) ||
       !strict_triangle(to_j, m_tri.length(h1), to_k) ||
       !strict_triangle(to_j, to_l, m_tri.length(t2)) ||
       !strict_triangle(to_i, m_tri.length(t1), to_l))
      return null_index;
  }

  const int m = new_vertex();
  const int e2 = m_tri.new_edge(); // m -> j (canonical)
  const int e3 = m_tri.new_edge(); // m -> k
  const int e4 = m_tri.new_edge(); // m -> l
  const int fb = m_tri.new_face(), fd = m_tri.new_face();
  // edge e becomes i -> m: h = i->m, t = m->i
  m_tri.target_vertex[h] = m;
  m_tri.target_vertex[t] = i;
  m_tri.target_vertex[2 * e2] = j;
  m_tri.target_vertex[2 * e2 + 1] = m;
  m_tri.target_vertex[2 * e3] = k;
  m_tri.target_vertex[2 * e3 + 1] = m;
  m_tri.target_vertex[2 * e4] = l;
  m_tri.target_vertex[2 * e4 + 1] = m;
  m_tri.edge_length[e] = s * len;
  m_tri.edge_length[e2] = (1 - s) * len;
  m_tri.edge_length[e3] = (q - pk).norm();
  m_tri.edge_length[e4] = (q - pl).norm();
  // faces: (i, m, k), (m, j, k), (j, m, l), (m, i, l)
  m_tri.make_face(fa, h, 2 * e3, h2);
  m_tri.make_face(fb, 2 * e2, h1, 2 * e3 + 1);
  m_tri.make_face(fc, 2 * e2 + 1, 2 * e4, t2);
  m_tri.make_face(fd, t, t1, 2 * e4 + 1);
  if(m_tri.vertex_halfedge[j] == t)
    m_tri.vertex_halfedge[j] = 2 * e2 + 1;
  m_tri.vertex_halfedge[m] = 2 * e2;
  m_tri.vertex_angle_sum[m] = two_pi;
  m_tri.signpost[2 * e2 + 1] = phi_ji;       // j -> m keeps the direction of j -> i
  m_tri.update_signpost_from_cw(2 * e3 + 1); // k -> m
  m_tri.update_signpost_from_cw(2 * e4 + 1); // l -> m
  if(seg) {
    // along an input edge: exact location, no tracing
    const double tE = (1 - s) * seg->t_source + s * seg->t_target;
    if(target && target->is_edge() && target->element == seg->input_edge)
      set_location(m, *target); // the requested point, exactly
    else
      set_location(m, reduce(input(), Surface_point::edge(seg->input_edge, tE)));
    const bool aligned = seg->t_target > seg->t_source;
    m_tri.signpost[2 * e2] = aligned ? 0.0 : pi; // m -> j
    m_tri.accumulate_signposts_ccw(2 * e2);
    if(m_location[m].is_vertex()) // s hit an input vertex exactly: not expected
      CGAL_assertion(false);
  } else {
    resolve_vertex(m, target);
  }
  return m;
}

template <class Layout>
int Signpost_core<Layout>::insert_input_point(const Surface_point& p_in) {
  const Surface_point p = reduce(input(), p_in);
  if(p.is_vertex())
    return p.element;
  const Surface_point q = reduce(m_tri, equivalent_point_on_intrinsic(p));
  if(q.is_vertex())
    return q.element;
  if(q.is_edge())
    return insert_on_edge(q.element, q.t(), &p);
  const int v = insert_in_face(q.element, q.coordinates, &p);
  if(v != null_index)
    return v;
  // the point is, in double precision, on an edge of its intrinsic face (or the face is so
  // thin that a split would be degenerate): on the edge opposite its smallest coordinate
  const std::array<double, 3>& b = q.coordinates;
  const int k = int(std::min_element(b.begin(), b.end()) - b.begin());
  const int hk = m_tri.face_halfedges(q.element)[(k + 1) % 3]; // corner k+1 -> corner k+2
  const double to_target = b[(k + 2) % 3] / (b[(k + 1) % 3] + b[(k + 2) % 3]);
  const double s = hk % 2 == 0 ? to_target : 1 - to_target;
  if(!(s > 0 && s < 1))
    return null_index;
  return insert_on_edge(hk >> 1, s, &p);
}

template <class Layout>
Error_code Signpost_core<Layout>::remove_vertex(int v) {
  if(is_original(v))
    return ERROR_NOT_INSERTED_VERTEX;
  int deg = m_tri.degree(v);
  int budget = 10 * deg + 10;
  while(deg > 3 && budget-- > 0) {
    bool flipped = false;
    for(double margin : {m_tol.flip_min_relative_area, 0.0}) {
      const int h0 = m_tri.vertex_halfedge[v];
      int h = h0;
      do {
        if(m_tri.source(h) != m_tri.target(h) && is_flippable(h >> 1, margin)) {
          flip(h >> 1);
          flipped = true;
          break;
        }
        h = m_tri.ccw(h);
      } while(h != h0);
      if(flipped)
        break;
    }
    if(!flipped)
      break;
    deg = m_tri.degree(v);
  }
  if(deg == 4)
    return remove_degree_four_vertex(v);
  if(deg != 3)
    return ERROR_INFEASIBLE_OPERATION;
  const int s0 = m_tri.vertex_halfedge[v];
  const int s1 = m_tri.ccw(s0), s2 = m_tri.ccw(s1);
  const int o0 = m_tri.next(s0), o1 = m_tri.next(s1), o2 = m_tri.next(s2);
  const int f0 = m_tri.face(s0), f1 = m_tri.face(s1), f2 = m_tri.face(s2);
  m_tri.make_face(f0, o0, o1, o2);
  for(int o : {o0, o1, o2})
    m_tri.vertex_halfedge[m_tri.source(o)] = o;
  m_tri.delete_face(f1);
  m_tri.delete_face(f2);
  for(int s : {s0, s1, s2})
    m_tri.delete_edge(s >> 1);
  delete_vertex(v);
  return OK;
}

template <class Layout>
Error_code Signpost_core<Layout>::remove_degree_four_vertex(int v) {
  std::array<int, 4> s;
  std::array<Vec2, 4> pos;
  s[0] = m_tri.vertex_halfedge[v];
  double a = 0;
  for(int k = 0; k < 4; ++k) {
    if(k > 0)
      s[k] = m_tri.ccw(s[k - 1]);
    pos[k] = Vec2::polar(m_tri.length(s[k]), a);
    a += m_tri.corner_angle(s[k]);
  }
  for(int r = 0; r < 2; ++r) {
    // diagonal from x_r to x_{r+2}
    const Vec2 &x0 = pos[r], &x1 = pos[r + 1], &x2 = pos[(r + 2) % 4], &x3 = pos[(r + 3) % 4];
    if(!left_turn(x0, x1, x2) || !left_turn(x2, x3, x0))
      continue;
    const int s0 = s[r], s1 = s[r + 1], s2 = s[(r + 2) % 4], s3 = s[(r + 3) % 4];
    const int o0 = m_tri.next(s0), o1 = m_tri.next(s1), o2 = m_tri.next(s2), o3 = m_tri.next(s3);
    const int F0 = m_tri.face(s0), F1 = m_tri.face(s1), F2 = m_tri.face(s2), F3 = m_tri.face(s3);
    const int xv0 = m_tri.target(s0), xv2 = m_tri.target(s2);
    // the edge of s0 becomes the diagonal: d = x2 -> x0, d ^ 1 = x0 -> x2
    const int d = s0;
    m_tri.target_vertex[d] = xv0;
    m_tri.target_vertex[d ^ 1] = xv2;
    m_tri.make_face(F0, o0, o1, d);
    m_tri.make_face(F2, o2, o3, d ^ 1);
    for(int o : {o0, o1, o2, o3})
      m_tri.vertex_halfedge[m_tri.source(o)] = o;
    m_tri.edge_length[d >> 1] = (x2 - x0).norm();
    m_tri.delete_face(F1);
    m_tri.delete_face(F3);
    for(int k : {s1, s2, s3})
      m_tri.delete_edge(k >> 1);
    delete_vertex(v);
    m_tri.update_signpost_from_cw(d);
    m_tri.update_signpost_from_cw(d ^ 1);
    return OK;
  }
  return ERROR_INFEASIBLE_OPERATION;
}

template <class Layout>
void Signpost_core<Layout>::resolve_vertex(int v, const Surface_point* target, int from) {
  // directions at the far ends of the spokes
  const int h0 = m_tri.vertex_halfedge[v];
  int s = h0;
  do {
    if(m_tri.target(s) != from)
      m_tri.update_signpost_from_cw(s ^ 1);
    s = m_tri.ccw(s);
  } while(s != h0);
  // choose the neighbour to trace from: located at an input vertex first, then shortest
  int best = null_index;
  s = h0;
  do {
    const int u = m_tri.target(s);
    if(u != v) {
      if(from != null_index) {
        if(u == from && best == null_index)
          best = s;
      } else if(best == null_index) {
        best = s;
      } else {
        const bool u_vertex = m_location[u].is_vertex();
        const bool b_vertex = m_location[m_tri.target(best)].is_vertex();
        if((u_vertex && !b_vertex) ||
           (u_vertex == b_vertex && m_tri.length(s) < m_tri.length(best)))
          best = s;
      }
    }
    s = m_tri.ccw(s);
  } while(s != h0);
  CGAL_assertion(best != null_index);
  const int back = best ^ 1; // u -> v
  const int u = m_tri.target(best);
  Trace_result tr = trace_on_input(m_location[u], m_tri.signpost[back], m_tri.length(back));
  if(tr.end.is_vertex()) // landed exactly on an input vertex: stop just before it
    tr = trace_on_input(m_location[u], m_tri.signpost[back], m_tri.length(back) * (1 - 1e-9));
  Surface_point loc = tr.end;
  double arrival = tr.arrival_angle;
  if(target && !target->is_vertex() && *target != loc) {
    double a = arrival;
    if(convert_direction(loc, *target, a)) {
      loc = *target;
      arrival = a;
    }
  }
  set_location(v, loc);
  m_tri.signpost[best] = standardize_angle(arrival + pi, two_pi);
  m_tri.accumulate_signposts_ccw(best);
}

template <class Layout>
int Signpost_core<Layout>::new_vertex() {
  const int v = m_tri.new_vertex();
  if(v >= int(m_location.size())) {
    m_location.resize(v + 1);
    m_on_edge_next.resize(v + 1, null_index);
  }
  m_location[v] = Surface_point::face(0, 1.0 / 3, 1.0 / 3, 1.0 / 3);
  m_on_edge_next[v] = null_index;
  return v;
}

template <class Layout>
void Signpost_core<Layout>::unlink(int v) {
  const Surface_point& p = m_location[v];
  if(!p.is_edge())
    return;
  int* link = &m_on_edge_head[p.element];
  while(*link != null_index && *link != v)
    link = &m_on_edge_next[*link];
  if(*link == v)
    *link = m_on_edge_next[v];
  m_on_edge_next[v] = null_index;
}

template <class Layout>
void Signpost_core<Layout>::set_location(int v, const Surface_point& p) {
  unlink(v);
  m_location[v] = p;
  if(p.is_edge()) {
    m_on_edge_next[v] = m_on_edge_head[p.element];
    m_on_edge_head[p.element] = v;
  }
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_INSERTION_H
