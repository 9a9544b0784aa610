// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SHIFTED_SOLVE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SHIFTED_SOLVE_H

// Solutions of shifted systems (K + c P) x = b for several shifts c at once, from a solver of K
// (a factorization) and the solution x0 of K x0 = b. The optimizer needs them for the other
// Laplacian weights of a step (paper Sec. 6.4: K = H + wL P, the weights wL 1.2^l, l = -1, 1).
//
// Conjugate gradients on each shifted system, preconditioned by K^-1 and started at x0, search
// x0 + span{u, A u, A^2 u, ...} with A = K^-1 P and u = K^-1 P x0, whatever the shift (Krylov
// spaces do not change when the operator I + c A is shifted). That space is built here once for
// all the shifts, one solve with K per vector instead of one solve per shift and iteration, and
// each shift takes its Galerkin solution in it (the iterate conjugate gradients would reach in as
// many iterations). A first vector K^-1 (b - K x0) corrects the residual of x0 itself when that
// exceeds the tolerance.

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// the solutions X.col(j) of (K + shifts[j] P) x = b, with x0 = K^-1 b and `solve(v)` = K^-1 v
/// (an empty vector on failure). Vectors are added until every relative residual
/// |b - (K + c P) x| / |b| is at most `tolerance`, for at most `max_vectors` vectors; returns per
/// shift whether it was reached (where not, X.col(j) is the best solution found).
template <class Solve>
std::vector<char> shifted_solutions(const Eigen::SparseMatrix<double>& K,
                                    const Eigen::SparseMatrix<double>& P,
                                    const Eigen::VectorXd& b,
                                    const Eigen::VectorXd& x0,
                                    const std::vector<double>& shifts,
                                    const Solve& solve,
                                    double tolerance,
                                    int max_vectors,
                                    Eigen::MatrixXd& X) {
  const Eigen::Index n = b.size();
  const Eigen::Index m = Eigen::Index(shifts.size());
  std::vector<char> ok(shifts.size(), 0);
  X.resize(0, m);
  if(x0.size() != n || K.rows() != n || K.cols() != n || P.rows() != n || P.cols() != n ||
     max_vectors < 1)
    return ok;
  X = x0.replicate(1, m);
  const double limit = tolerance * b.norm();
  const Eigen::VectorXd r0 = b - K * x0;
  const Eigen::VectorXd Px0 = P * x0;
  // the residual of shift c at x0 + V y is r0 - c P x0 - (K V + c P V) y
  auto residual_at_x0 = [&](double c) -> Eigen::VectorXd { return r0 - c * Px0; };
  // the space grows a few columns at a time (two vectors are typical, `max_vectors` a bound)
  Eigen::MatrixXd V, KV, PV;
  int k = 0;
  // appends the part of v orthogonal to the vectors so far (two Gram-Schmidt passes); false if
  // nothing new is left
  auto append = [&](Eigen::VectorXd v) {
    const double before = v.norm();
    if(v.size() != n || !(before > 0) || !v.allFinite())
      return false;
    for(int pass = 0; pass < 2; ++pass)
      for(int q = 0; q < k; ++q)
        v -= V.col(q).dot(v) * V.col(q);
    const double after = v.norm();
    if(!(after > 1e-12 * before))
      return false;
    if(k == V.cols()) {
      const Eigen::Index columns = std::min<Eigen::Index>(max_vectors, k + 4);
      for(Eigen::MatrixXd* M : {&V, &KV, &PV})
        M->conservativeResize(n, columns);
    }
    V.col(k) = v / after;
    KV.col(k) = K * V.col(k);
    PV.col(k) = P * V.col(k);
    ++k;
    return true;
  };
  auto all_reached = [&]() {
    for(Eigen::Index j = 0; j < m; ++j)
      if(!ok[j])
        return false;
    return true;
  };
  // x0 may already do for some shifts (P x0 = 0, or a shift of 0)
  for(Eigen::Index j = 0; j < m; ++j)
    ok[j] = residual_at_x0(shifts[j]).norm() <= limit;
  bool growing = true;
  if(!all_reached() && r0.norm() > 0.1 * limit)
    growing = append(solve(r0));
  Eigen::VectorXd next = Px0;
  while(growing && !all_reached() && k < max_vectors) {
    // the next Krylov vector: A applied to the last one (to u = K^-1 P x0 at first)
    if(!append(solve(next)))
      break;
    next = PV.col(k - 1);
    for(Eigen::Index j = 0; j < m; ++j) {
      if(ok[j])
        continue;
      const double c = shifts[j];
      const Eigen::MatrixXd KcV = KV.leftCols(k) + c * PV.leftCols(k);
      const Eigen::MatrixXd G = V.leftCols(k).transpose() * KcV;
      const Eigen::VectorXd r = residual_at_x0(c);
      const Eigen::VectorXd y = G.ldlt().solve(V.leftCols(k).transpose() * r);
      if(!y.allFinite())
        continue;
      const Eigen::VectorXd x = x0 + V.leftCols(k) * y;
      X.col(j) = x;
      ok[j] = (r - KcV * y).norm() <= limit;
    }
  }
  return ok;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SHIFTED_SOLVE_H
