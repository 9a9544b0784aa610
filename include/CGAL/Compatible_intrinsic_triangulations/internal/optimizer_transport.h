// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRANSPORT_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRANSPORT_H

// Directions and their transport over time: the smoothed gradient, and the transport of the
// quasi-Newton history from the previous images' tangent frames to the current ones. Member
// functions of Optimizer (internal/optimizer.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Cit>
void Optimizer<Cit>::smoothed_gradient(const Map_derivatives& D, Eigen::VectorXd& gs) const {
  gs = D.gradient;
  double w = 1;
  for(const History_entry& h : m_history) {
    w *= 0.5;
    gs += w * h.gradient;
  }
}

template <class Cit>
std::vector<Eigen::Matrix2d> Optimizer<Cit>::transports(const Images& x_old,
                                                        const Images& x_moved,
                                                        const Images& x_new,
                                                        const std::vector<double>& rotation) {
  std::vector<Eigen::Matrix2d> T(m_n[0] + m_n[1], Eigen::Matrix2d::Identity());
  for(int side = 0; side < 2; ++side) {
    const Tri& Q = m_cit.core().tri[1 - side];
    const Triangulation& I = Q.input();
    for(int i = 0; i < m_n[side]; ++i) {
      const int k = side == 0 ? i : m_n[0] + i;
      if(m_fixed[k])
        continue;
      const int F_old = variable_face(I, x_old[side][i]);
      const int F_new = variable_face(I, x_new[side][i]);
      double turn = rotation[k], across = 0;
      if(face_frame_rotation(Q, variable_face(I, x_moved[side][i]), F_new, across))
        turn += across;
      else
        ++m_transport_failures;
      T[k] = barycentric_to_tangent(I, F_new, 1.0).inverse() * rotation_2(turn) *
             barycentric_to_tangent(I, F_old, 1.0);
    }
  }
  return T;
}

template <class Cit>
auto Optimizer<Cit>::general_congruence(const Sparse& H, const std::vector<Eigen::Matrix2d>& A)
    -> Sparse {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * A.size());
  for(std::size_t k = 0; k < A.size(); ++k)
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b)
        t.emplace_back(2 * int(k) + a, 2 * int(k) + b, A[k](a, b));
  Sparse Am(H.rows(), H.cols());
  Am.setFromTriplets(t.begin(), t.end());
  Sparse r = Sparse(Am.transpose()) * H * Am;
  r.makeCompressed();
  return r;
}

template <class Cit>
void Optimizer<Cit>::transport_history(const Images& x_old, const std::vector<double>& rotation) {
  if(m_history.empty())
    return;
  const std::vector<Eigen::Matrix2d> T = transports(x_old, m_moved, images(m_cit), rotation);
  std::vector<Eigen::Matrix2d> Tinv(T.size());
  for(std::size_t k = 0; k < T.size(); ++k)
    Tinv[k] = T[k].inverse();
  // the entries are independent: every other one on a second thread when there are several
  auto move_entries = [&](std::size_t first, std::size_t stride) {
    for(std::size_t q = first; q < m_history.size(); q += stride) {
      History_entry& h = m_history[q];
      for(std::size_t k = 0; k < T.size(); ++k) {
        const Eigen::Vector2d g(h.gradient[2 * k], h.gradient[2 * k + 1]);
        const Eigen::Vector2d moved = Tinv[k].transpose() * g;
        h.gradient[2 * k] = moved[0];
        h.gradient[2 * k + 1] = moved[1];
      }
      if(!congruence_by_blocks(h.hessian, Tinv))
        h.hessian = general_congruence(h.hessian, Tinv);
    }
  };
  run_beside(
      m_set.threads > 1 && m_history.size() > 1, [&] { move_entries(0, 2); },
      [&] { move_entries(1, 2); });
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRANSPORT_H
