// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_PRECONDITIONER_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_PRECONDITIONER_H

// The Laplacian preconditioner of the second-order scheme (paper Sec. 6.2): the variables' tangent
// frames laid out around each vertex, the transport of directions between neighbouring frames and
// the assembly of the preconditioning matrix. Member functions of Optimizer
// (internal/optimizer.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Cit>
bool Optimizer<Cit>::cross_edge(const Tri& S, int F, int G, Eigen::Matrix2d& T) {
  double angle = 0;
  if(F == G || !face_frame_rotation(S, F, G, angle))
    return false;
  T = rotation_2(angle) * T;
  return true;
}

template <class Cit>
bool Optimizer<Cit>::around_vertex(const Tri& S, int w, int F, int G, Eigen::Matrix2d& T) {
  const Triangulation& I = S.input();
  const int h0 = I.vertex_halfedge[w];
  int start = null_index;
  int h = h0;
  do {
    if(I.face(h) == F)
      start = h;
    h = I.ccw(h);
  } while(h != h0);
  if(start == null_index)
    return false;
  Eigen::Matrix2d Tccw = Eigen::Matrix2d::Identity(), Tcw = Eigen::Matrix2d::Identity();
  h = start;
  for(int guard = 0; I.face(h) != G; ++guard) {
    const int n = I.ccw(h);
    if(guard > 1000 || !cross_edge(S, I.face(h), I.face(n), Tccw))
      return false;
    h = n;
  }
  h = start;
  for(int guard = 0; I.face(h) != G; ++guard) {
    const int n = I.cw(h);
    if(guard > 1000 || !cross_edge(S, I.face(h), I.face(n), Tcw))
      return false;
    h = n;
  }
  T = 0.5 * (Tccw + Tcw) * T;
  return true;
}

template <class Cit>
Eigen::Matrix2d Optimizer<Cit>::transport_along(
    const Tri& S, const std::vector<Surface_point>& pts, int F_start, int F_end, bool& ok) {
  const Triangulation& I = S.input();
  Eigen::Matrix2d T = Eigen::Matrix2d::Identity();
  ok = true;
  int cur = F_start;
  auto go = [&](const Surface_point& at, int G) {
    if(G == cur)
      return;
    if(!cross_edge(S, cur, G, T) && !(at.is_vertex() && around_vertex(S, at.element, cur, G, T)))
      ok = false;
    cur = G;
  };
  for(std::size_t k = 0; k + 1 < pts.size() && ok; ++k) {
    const int G = common_input_face(I, pts[k], pts[k + 1]);
    if(G == null_index) {
      ok = false;
      break;
    }
    go(pts[k], G);
  }
  if(ok)
    go(pts.back(), F_end);
  return T;
}

template <class Cit>
void Optimizer<Cit>::set_preconditioner_layout(const Map_derivatives& D,
                                               bool have_images,
                                               Preconditioner_layout& layout) {
  std::vector<Bilaplacian_assembler::Edge>& edges = layout.edges;
  std::array<int, 3>& first_edge = layout.first_edge;
  std::vector<int>& input_edge = layout.input_edge;
  layout.prepared = true;
  layout.with_images = have_images;
  edges.clear();
  input_edge.clear();
  first_edge = {{0, 0, 0}};
  if(have_images)
    for(int s = 0; s < 2; ++s) {
      const Triangulation& IP = m_cit.core().tri[s].input();
      first_edge[s] = int(edges.size());
      for(int E = 0; E < IP.edges_capacity(); ++E) {
        if(!IP.edge_alive(E))
          continue;
        const int i = IP.source(2 * E), j = IP.target(2 * E);
        const int ki = s == 0 ? i : m_n[0] + i, kj = s == 0 ? j : m_n[0] + j;
        if(D.fixed[ki] || D.fixed[kj])
          continue;
        edges.push_back({{ki, kj}});
        input_edge.push_back(E);
      }
    }
  first_edge[2] = int(edges.size());
  const int nk = m_n[0] + m_n[1];
  if(!m_assembler.has_layout(nk, D.fixed, edges, m_n[0]))
    m_assembler.set_layout(nk, D.fixed, edges, m_n[0]);
}

template <class Cit>
void Optimizer<Cit>::build_preconditioner(const Map_derivatives& D,
                                          const Images& x,
                                          Preconditioner_layout& layout) {
  const int nk = m_n[0] + m_n[1];
  const Overlay_data& ov = m_cit.overlay_edge_images().data;
  const bool have_images = m_cit.overlay_edge_images().error == OK;
  m_S.assign(nk, Eigen::Matrix2d::Zero());
  m_S_unscaled = m_S;
  if(!layout.prepared || layout.with_images != have_images)
    set_preconditioner_layout(D, have_images, layout);
  const std::vector<Bilaplacian_assembler::Edge>& edges = layout.edges;
  const std::array<int, 3>& first_edge = layout.first_edge;
  const std::vector<int>& input_edge = layout.input_edge;
  std::vector<double> w(edges.size(), 0.0);
  std::vector<Eigen::Matrix2d> t(edges.size()), ti(edges.size());
  std::vector<Eigen::Matrix2d> G(nk, Eigen::Matrix2d::Zero());
  std::array<int, 2> failures{{0, 0}};
  auto side = [&](int s) {
    const Tri& Q = m_cit.core().tri[1 - s];
    const Triangulation& IQ = Q.input();
    const Triangulation& IP = m_cit.core().tri[s].input();
    const double scale_q = m_cit.core().area_scale[1 - s];
    const double scale_p = m_cit.core().area_scale[s];
    // mass: one third of the incident input face areas of the source model
    std::vector<double> mass(m_n[s], 0);
    for(int f = 0; f < IP.faces_capacity(); ++f)
      if(IP.face_alive(f))
        for(int v : IP.face_vertices(f))
          mass[v] += IP.face_area(f) * scale_p * scale_p / 3;
    for(int i = 0; i < m_n[s]; ++i) {
      const int k = s == 0 ? i : m_n[0] + i;
      if(D.fixed[k])
        continue;
      const int F = variable_face(IQ, x[s][i]);
      m_S_unscaled[k] = barycentric_to_tangent(IQ, F, 1.0);
      m_S[k] = scale_q * m_S_unscaled[k];
      G[k] = mass[i] * m_S[k].transpose() * m_S[k];
    }
    // connection Laplacian over the input edges of P, transported along their images on Q
    std::vector<Surface_point> pts;
    for(int e = first_edge[s]; e < first_edge[s + 1]; ++e) {
      const int E = input_edge[e];
      const int ki = edges[e][0], kj = edges[e][1];
      const int i = s == 0 ? ki : ki - m_n[0], j = s == 0 ? kj : kj - m_n[0];
      pts.clear();
      for(int q = ov.edge_image_offsets[s][E]; q < ov.edge_image_offsets[s][E + 1]; ++q)
        pts.push_back(ov.location[ov.edge_image_vertices[s][q]][1 - s]);
      bool ok = false;
      const Eigen::Matrix2d R =
          transport_along(Q, pts, variable_face(IQ, x[s][i]), variable_face(IQ, x[s][j]), ok);
      if(!ok)
        ++failures[s];
      // barycentric transport from i's frame to j's
      t[e] = m_S_unscaled[kj].inverse() * R * m_S_unscaled[ki];
      ti[e] = t[e].inverse();
      w[e] = IP.edge_cotan_weight(E);
    }
  };
  run_beside(
      m_set.threads > 1, [&] { side(0); }, [&] { side(1); });
  m_transport_failures += failures[0] + failures[1];
  m_assembler.assemble(w, t, ti, G, m_set.threads > 1, m_P);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_PRECONDITIONER_H
