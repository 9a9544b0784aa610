// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CIT_OPERATIONS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CIT_OPERATIONS_H

// Operations only the CIT construction needs (paper Sec. 4.4, 4.7; issue 18): collapsing an edge
// into its kept end (merging), splitting a vertex along two spokes, and relocating an inserted
// vertex (its star restored if the move fails). Member functions of Signpost_core
// (internal/signpost_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/signpost_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
Error_code Signpost_core<Layout>::collapse(int h, bool check_only) {
  const int u = m_tri.source(h), w = m_tri.target(h);
  if(is_original(w))
    return ERROR_NOT_INSERTED_VERTEX;
  const int hp = h ^ 1;
  if(u == w || m_tri.face(h) == m_tri.face(hp) || m_tri.degree(w) < 3)
    return ERROR_INFEASIBLE_OPERATION;
  // w's one ring, counterclockwise from w->u, laid out isometrically around w
  std::vector<int> spokes;
  std::vector<Vec2> pos;
  {
    double a = 0;
    int s = hp;
    do {
      spokes.push_back(s);
      pos.push_back(Vec2::polar(m_tri.length(s), a));
      a += m_tri.corner_angle(s);
      s = m_tri.ccw(s);
    } while(s != hp);
  }
  const int m = int(spokes.size());
  // spokes[1] = w->b, spokes[m-1] = w->a; ring edges (x_k, x_k+1) for k = 1 .. m-2
  for(int k = 1; k + 1 < m; ++k)
    if(!left_turn(pos[0], pos[k], pos[k + 1]))
      return ERROR_INFEASIBLE_OPERATION;
  for(int k = 1; k < m; ++k)
    if(m_tri.target(spokes[k]) == u)
      return ERROR_INFEASIBLE_OPERATION; // would create a self-edge at u
  // the lengths of u's spokes after the collapse, to x_1 .. x_m-1 (to b and a: those of the
  // kept edges u-b and u-a), and the strict triangle inequality of the new faces
  std::vector<double> spoke_length(m, 0.0);
  for(int k = 2; k + 1 < m; ++k)
    spoke_length[k] = (pos[k] - pos[0]).norm();
  spoke_length[1] = m_tri.length(m_tri.next(hp));
  spoke_length[m - 1] = m_tri.length(m_tri.next(m_tri.next(h)));
  for(int k = 1; k + 1 < m; ++k)
    if(!strict_triangle(spoke_length[k], spoke_length[k + 1], m_tri.length(m_tri.next(spokes[k]))))
      return ERROR_INFEASIBLE_OPERATION;
  if(check_only)
    return OK;

  const int h1 = m_tri.next(h), h2 = m_tri.next(h1);  // w->a, a->u
  const int g1 = m_tri.next(hp), g2 = m_tri.next(g1); // u->b, b->w
  const int a = m_tri.target(h1), b = m_tri.target(g1);
  const int f1 = m_tri.face(h), f2 = m_tri.face(hp);
  const double phi_ua = m_tri.signpost[h2 ^ 1], phi_au = m_tri.signpost[h2];
  const double phi_ub = m_tri.signpost[g1], phi_bu = m_tri.signpost[g1 ^ 1];
  const double len_ua = m_tri.length(h2), len_ub = m_tri.length(g1);
  // h1 (w->a) takes the place of u->a, g2 (b->w) the place of b->u
  replace_in_face(h2 ^ 1, h1);
  replace_in_face(g1 ^ 1, g2);
  // every halfedge pointing to w now points to u
  for(int k = 1; k < m; ++k)
    m_tri.target_vertex[spokes[k] ^ 1] = u;
  if(m_tri.vertex_halfedge[u] == h || m_tri.vertex_halfedge[u] == g1 ||
     m_tri.vertex_halfedge[u] == (h2 ^ 1))
    m_tri.vertex_halfedge[u] = h1;
  if(m_tri.vertex_halfedge[a] == h2)
    m_tri.vertex_halfedge[a] = h1 ^ 1;
  if(m_tri.vertex_halfedge[b] == (g1 ^ 1))
    m_tri.vertex_halfedge[b] = g2;
  // kept edges u-a and u-b keep their geometry
  m_tri.edge_length[h1 >> 1] = len_ua;
  m_tri.signpost[h1] = phi_ua;
  m_tri.signpost[h1 ^ 1] = phi_au;
  m_tri.edge_length[g2 >> 1] = len_ub;
  m_tri.signpost[g2 ^ 1] = phi_ub;
  m_tri.signpost[g2] = phi_bu;
  for(int k = 2; k + 1 < m; ++k)
    m_tri.edge_length[spokes[k] >> 1] = spoke_length[k];
  m_tri.delete_face(f1);
  m_tri.delete_face(f2);
  m_tri.delete_edge(h >> 1);
  m_tri.delete_edge(h2 >> 1);
  m_tri.delete_edge(g1 >> 1);
  delete_vertex(w);
  // signposts of the re-attached spokes, counterclockwise from u->b, and at their far ends
  for(int k = 2; k + 1 < m; ++k) {
    m_tri.update_signpost_from_cw(spokes[k]);
    m_tri.update_signpost_from_cw(spokes[k] ^ 1);
  }
  return OK;
}

template <class Layout>
void Signpost_core<Layout>::replace_in_face(int old, int by) {
  const int f = m_tri.face(old);
  const int p = m_tri.prev(old), n = m_tri.next(old);
  m_tri.next_halfedge[p] = by;
  m_tri.next_halfedge[by] = n;
  m_tri.incident_face[by] = f;
  if(m_tri.face_halfedge[f] == old)
    m_tri.face_halfedge[f] = by;
}

template <class Layout>
int Signpost_core<Layout>::split_vertex(
    int hA, int hB, double d_angle, double d_len, Error_code* error) {
  auto fail = [&](Error_code c) {
    if(error)
      *error = c;
    return null_index;
  };
  const int v = m_tri.source(hA);
  if(m_tri.source(hB) != v || hA == hB || !(d_len > 0))
    return fail(ERROR_INFEASIBLE_OPERATION);
  const double theta = m_tri.angle_sum(v);
  // order: counterclockwise from hA one meets d, then hB
  const double rel_d = standardize_angle(d_angle - m_tri.signpost[hA], theta);
  const double rel_b = standardize_angle(m_tri.signpost[hB] - m_tri.signpost[hA], theta);
  if(rel_b < rel_d)
    std::swap(hA, hB);
  // fan from hA to hB, laid out with hA on +x
  std::vector<int> fan; // outgoing halfedges hA .. hB
  std::vector<Vec2> pos;
  double a = 0;
  for(int s = hA;; s = m_tri.ccw(s)) {
    fan.push_back(s);
    pos.push_back(Vec2::polar(m_tri.length(s), a));
    if(s == hB)
      break;
    a += m_tri.corner_angle(s);
    if(fan.size() > std::size_t(m_tri.halfedges_capacity()))
      return fail(ERROR_INFEASIBLE_OPERATION);
  }
  if(!(a < two_pi))
    return fail(ERROR_INFEASIBLE_OPERATION);
  // the new position, in the fan's layout (the fan is flat around v)
  const double span = standardize_angle(m_tri.signpost[hB] - m_tri.signpost[hA], theta);
  const double rel = standardize_angle(d_angle - m_tri.signpost[hA], theta);
  if(!(rel > 0 && rel < span))
    return fail(ERROR_INFEASIBLE_OPERATION);
  const Vec2 p = Vec2::polar(d_len, rel * a / span);
  for(std::size_t k = 0; k + 1 < fan.size(); ++k)
    if(!left_turn(p, pos[k], pos[k + 1]))
      return fail(ERROR_INFEASIBLE_OPERATION);
  if(!left_turn(Vec2(0, 0), pos.front(), p) || !left_turn(Vec2(0, 0), p, pos.back()))
    return fail(ERROR_INFEASIBLE_OPERATION);
  // the lengths of the new vertex's edges (to the fan's vertices, and to v), and the strict
  // triangle inequality of its faces: the fan's and the two new ones at v
  std::vector<double> to_new(fan.size());
  for(std::size_t k = 0; k < fan.size(); ++k)
    to_new[k] = (pos[k] - p).norm();
  const double v_to_new = p.norm();
  for(std::size_t k = 0; k + 1 < fan.size(); ++k)
    if(!strict_triangle(to_new[k], to_new[k + 1], m_tri.length(m_tri.next(fan[k]))))
      return fail(ERROR_INFEASIBLE_OPERATION);
  if(!strict_triangle(v_to_new, m_tri.length(hA), to_new.front()) ||
     !strict_triangle(v_to_new, m_tri.length(hB), to_new.back()))
    return fail(ERROR_INFEASIBLE_OPERATION);

  const int K = int(fan.size()) - 1; // fan faces 0 .. K-1
  std::vector<int> mid(K), in(K), fan_face(K);
  for(int i = 0; i < K; ++i) {
    mid[i] = m_tri.next(fan[i]);
    in[i] = m_tri.next(mid[i]);
    fan_face[i] = m_tri.face(fan[i]);
  }
  const int ya = m_tri.target(hA), yb = m_tri.target(hB);
  const int n = new_vertex();
  const int E1 = m_tri.new_edge(), E2 = m_tri.new_edge(), E3 = m_tri.new_edge();
  const int pv = 2 * E1, pn = 2 * E1 + 1; // v->n, n->v
  const int q = 2 * E2, qr = 2 * E2 + 1;  // n->ya, ya->n
  const int r = 2 * E3, rr = 2 * E3 + 1;  // n->yb, yb->n
  m_tri.target_vertex[pv] = n;
  m_tri.target_vertex[pn] = v;
  m_tri.target_vertex[q] = ya;
  m_tri.target_vertex[qr] = n;
  m_tri.target_vertex[r] = yb;
  m_tri.target_vertex[rr] = n;
  for(int i = 0; i < K; ++i) {
    const int first = i == 0 ? q : fan[i];
    const int last = i == K - 1 ? rr : in[i];
    m_tri.make_face(fan_face[i], first, mid[i], last);
    if(i < K - 1)
      m_tri.target_vertex[in[i]] = n; // twin of fan[i+1], which now leaves n
  }
  const int G1 = m_tri.new_face(), G2 = m_tri.new_face();
  m_tri.make_face(G1, pn, hA, qr);
  m_tri.make_face(G2, pv, r, hB ^ 1);
  m_tri.vertex_halfedge[v] = pv;
  m_tri.vertex_halfedge[n] = pn;
  m_tri.vertex_angle_sum[n] = two_pi;
  // lengths from the fan layout
  m_tri.edge_length[E1] = v_to_new;
  m_tri.edge_length[E2] = to_new.front();
  m_tri.edge_length[E3] = to_new.back();
  for(int i = 1; i < K; ++i)
    m_tri.edge_length[fan[i] >> 1] = to_new[i];
  // signposts: v -> n from hA, then n is resolved by tracing from v
  m_tri.update_signpost_from_cw(pv);
  resolve_vertex(n, nullptr, v);
  if(error)
    *error = OK;
  return pv;
}

template <class Layout>
Error_code Signpost_core<Layout>::relocate(int v,
                                           const Surface_point& p_int,
                                           bool check_only,
                                           const Surface_point* input_target) {
  if(is_original(v))
    return ERROR_NOT_INSERTED_VERTEX;
  const Surface_point p = reduce(m_tri, p_int);
  if(p.is_vertex())
    return ERROR_INFEASIBLE_OPERATION;
  // ring layout around v
  std::vector<int> spokes;
  std::vector<Vec2> pos;
  double a = 0;
  const int h0 = m_tri.vertex_halfedge[v];
  int s = h0;
  do {
    spokes.push_back(s);
    pos.push_back(Vec2::polar(m_tri.length(s), a));
    a += m_tri.corner_angle(s);
    s = m_tri.ccw(s);
  } while(s != h0);
  const int m = int(spokes.size());
  Vec2 r;
  bool found = false;
  for(int k = 0; k < m && !found; ++k) {
    const int sk = spokes[k];
    if(p.is_face() && m_tri.face(sk) == p.element) {
      // corners of face(sk): v, x_k, x_k+1 in the ring layout
      const std::array<int, 3> fh = m_tri.face_halfedges(p.element);
      r = Vec2(0, 0);
      for(int c = 0; c < 3; ++c) {
        Vec2 cp = fh[c] == sk ? Vec2(0, 0) : (m_tri.next(sk) == fh[c] ? pos[k] : pos[(k + 1) % m]);
        r = r + p.coordinates[c] * cp;
      }
      found = true;
    } else if(p.is_edge() && (sk >> 1) == p.element) {
      const double frac = (sk & 1) ? 1.0 - p.t() : p.t();
      r = frac * pos[k];
      found = true;
    }
  }
  if(!found)
    return ERROR_INFEASIBLE_OPERATION;
  // the spokes' lengths after the move, and the strict triangle inequality of the star
  std::vector<double> spoke_length(m);
  for(int k = 0; k < m; ++k)
    spoke_length[k] = (pos[k] - r).norm();
  for(int k = 0; k < m; ++k)
    if(!left_turn(r, pos[k], pos[(k + 1) % m]) ||
       !strict_triangle(spoke_length[k], spoke_length[(k + 1) % m],
                        m_tri.length(m_tri.next(spokes[k]))))
      return ERROR_INFEASIBLE_OPERATION;
  if(check_only)
    return OK;
  for(int k = 0; k < m; ++k)
    m_tri.edge_length[spokes[k] >> 1] = spoke_length[k];
  resolve_vertex(v, input_target);
  return OK;
}

template <class Layout>
template <class ForEachSpoke>
void Signpost_core<Layout>::restore_star(int v,
                                         const Surface_point& location,
                                         const ForEachSpoke& for_each_spoke) {
  for_each_spoke([&](int h, double length, double out, double in) {
    m_tri.edge_length[h >> 1] = length;
    m_tri.signpost[h] = out;
    m_tri.signpost[h ^ 1] = in;
  });
  set_location(v, location);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SIGNPOST_CIT_OPERATIONS_H
