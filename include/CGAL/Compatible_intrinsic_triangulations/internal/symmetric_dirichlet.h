// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SYMMETRIC_DIRICHLET_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SYMMETRIC_DIRICHLET_H

// Per-face symmetric Dirichlet energy (paper Eq. 1) and its exact first and second derivatives.
//
// A face is a pair of triangles T_A, T_B with corresponding corners 0, 1, 2. Edge i runs from
// corner i to corner i+1. J is the linear map taking T_A onto T_B, and
//
//   E = Area_B * |J|_F^2 + Area_A * |J^-1|_F^2.
//
// E depends only on the six squared edge lengths a = (a_0, a_1, a_2) of T_A and b of T_B. With
// the symmetric bilinear form
//
//   P(x, y) = sum_i x_i (y_j + y_k - y_i) = (sum x)(sum y) - 2 x.y,    i.e. P(x, y) = x^T M y,
//   M = 1 1^T - 2 I,                          ((j, k) are the two edges other than i)
//
// Heron's formula reads 16 Area^2 = P(x, x), and the cotangent formula of the Dirichlet energy
// reads |J|^2 = 2 P(a, b) / P(a, a) = sum_i a_i (b_j + b_k - b_i) / (8 Area_A^2).
// Since |J^-1|^2 = |J|^2 / det(J)^2 and det J = Area_B / Area_A, |J^-1|^2 = 2 P(a, b) / P(b, b).
// With alpha = P(a, a), beta = P(b, b), gamma = P(a, b), s = sqrt(alpha), t = sqrt(beta):
//
//   E = gamma / 2 * (t / alpha + s / beta).
//
// For two non-degenerate triangles, gamma >= s t > 0 (M has signature (+, -, -), and a and b lie
// in the same half of its positive cone), with equality iff T_B is similar to T_A. Hence
// E >= (s^3 + t^3) / (2 s t), and E = 4 Area when T_A and T_B are congruent. E is homogeneous of
// degree 1 in (a, b): scaling both triangles by k multiplies E by k^2.
//
// Evaluation. alpha and beta use Kahan's ordering of the lengths sqrt(a_i) (the same expression
// as area_from_lengths() in triangulation.h). Computing gamma by the sum above loses accuracy for
// thin triangles that are nearly similar (the terms cancel by a factor up to
// (length / height)^2), so gamma is obtained as gamma = alpha |J|^2 / 2, with |J|^2 evaluated on
// the layouts corner 0 = (0, 0), corner 1 = (l_0, 0), corner 2 = (x, y),
//   x = (a_0 + (a_2 - a_1)) / (2 l_0),   y = 2 Area / l_0,
// the layout of symmetric_dirichlet_from_lengths() (a_2 - a_1 is exact when a_1 and a_2 are
// close, as (l_2 - l_1)(l_2 + l_1) is there), which evaluates the value itself, for the CIT and
// for the derivatives alike. The closed forms below use this gamma; they are the derivatives of
// the same function, so value and derivatives agree up to rounding even for needles and caps.
//
// Derivatives with respect to the squared lengths. With u = M a, v = M b:
//   d alpha = 2 u . da,  d beta = 2 v . db,  d gamma = v . da + u . db,
//   second derivatives: alpha -> 2 M (a, a block), beta -> 2 M (b, b), gamma -> M (a, b and b, a).
// With g(alpha, beta) = t / alpha + s / beta, E = gamma g / 2, and
//   g_a  = -t / alpha^2 + 1 / (2 s beta),       g_b  = 1 / (2 t alpha) - s / beta^2,
//   g_aa = 2 t / alpha^3 - 1 / (4 s^3 beta),    g_bb = 2 s / beta^3 - 1 / (4 t^3 alpha),
//   g_ab = -1 / (2 t alpha^2) - 1 / (2 s beta^2),
// the chain rule gives (E_x for the partial derivatives of E(alpha, beta, gamma); E_gg = 0)
//   grad_a = 2 E_a u + E_g v,                grad_b = 2 E_b v + E_g u,
//   H_aa = 4 E_aa u u^T + 2 E_ag (u v^T + v u^T) + 2 E_a M,
//   H_bb = 4 E_bb v v^T + 2 E_bg (u v^T + v u^T) + 2 E_b M,
//   H_ab = 4 E_ab u v^T + 2 E_ag u u^T + 2 E_bg v v^T + E_g M,    H_ba = H_ab^T,
// with E_a = gamma g_a / 2, E_b = gamma g_b / 2, E_g = g / 2, E_aa = gamma g_aa / 2,
// E_bb = gamma g_bb / 2, E_ab = gamma g_ab / 2, E_ag = g_a / 2, E_bg = g_b / 2.
//
// Derivatives with respect to corner variables. Corner c of a side has a position p_c in a flat
// layout and a 2x2 Jacobian J_c = d p_c / d(x_2c, x_2c+1) (zero for a fixed corner); positions
// are affine in the variables. For edge e_i = p_{i+1} - p_i of a side, with D_i the 2x6 matrix
// holding -J_i in the columns of corner i and J_{i+1} in those of corner i+1,
//   d s_i = 2 e_i^T D_i dx,   d^2 s_i = 2 D_i^T D_i,
// so with L the 6x6 matrix of rows d s_k (k = A0, A1, A2, B0, B1, B2) and (G, H) the squared-length
// derivatives, grad = L^T G and Hess = L^T H L + sum_k 2 G_k D_k^T D_k.
//
// The energy only sees squared lengths: a reflected layout has the same energy as the original.
// Orientation (and the injectivity of the map) are the caller's concern.

#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// returns 16 Area^2 of a triangle with squared edge lengths `sq`, by Kahan's ordering of the
/// lengths (accurate for needles and for flat triangles); the result is <= 0 for a degenerate or
/// impossible triangle, and NaN for negative or NaN input
inline double sixteen_squared_area_from_squared_lengths(const std::array<double, 3>& sq) {
  return sixteen_squared_area_from_lengths(std::sqrt(sq[0]), std::sqrt(sq[1]), std::sqrt(sq[2]));
}

/// returns the symmetric Dirichlet energy Area_B |J|^2 + Area_A |J^-1|^2 of the face whose
/// triangles have edge lengths (a0, a1, a2) on side A and (b0, b1, b2) on side B, edge i running
/// from corner i to corner i+1. This is the one evaluation of the energy's value: the CIT's
/// energy (`Cit_core::face_energy()`), its energy flips and the value of the derivatives below all
/// use it. Both triangles are laid out with corner 0 at the origin and corner 1 at (l0, 0)
/// (third_corner()); a degenerate triangle gives an infinite or NaN value.
inline double
symmetric_dirichlet_from_lengths(double a0, double a1, double a2, double b0, double b1, double b2) {
  const Vec2 pa = third_corner(a0, a1, a2), pb = third_corner(b0, b1, b2);
  // D = [c1 - c0, c2 - c0] with c0 = 0, c1 = (l0, 0)
  const double areaA = 0.5 * a0 * pa.y, areaB = 0.5 * b0 * pb.y;
  // J = DB DA^-1, DA = [[a0, pa.x], [0, pa.y]]
  const double inv00 = 1 / a0, inv01 = -pa.x / (a0 * pa.y), inv11 = 1 / pa.y;
  const double j00 = b0 * inv00, j01 = b0 * inv01 + pb.x * inv11, j10 = 0, j11 = pb.y * inv11;
  const double J2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
  const double detJ = j00 * j11 - j01 * j10;
  const double Jinv2 = J2 / (detJ * detJ); // ||J^-1||^2 = ||J||^2 / det^2 in 2D
  return areaB * J2 + areaA * Jinv2;
}

/// the quantities the symmetric Dirichlet energy of a face is made of (see the file comment)
struct Symmetric_dirichlet_invariants
{
  double s;     ///< sqrt(alpha) = 4 Area_A
  double t;     ///< sqrt(beta) = 4 Area_B
  double J2;    ///< |J|_F^2 of the map from A to B
  double gamma; ///< P(a, b) = alpha |J|^2 / 2
};

/// computes the invariants of the face with squared edge lengths `a2` (side A) and `b2` (side
/// B); returns false (and leaves `inv` unspecified) if either triangle is degenerate, that is its
/// stable 16 Area^2 is not positive
inline bool symmetric_dirichlet_invariants(const std::array<double, 3>& a2,
                                           const std::array<double, 3>& b2,
                                           Symmetric_dirichlet_invariants& inv) {
  const double alpha = sixteen_squared_area_from_squared_lengths(a2);
  const double beta = sixteen_squared_area_from_squared_lengths(b2);
  if(!(alpha > 0) || !(beta > 0)) // also catches NaN
    return false;
  inv.s = std::sqrt(alpha);
  inv.t = std::sqrt(beta);
  // layouts: corner 0 at the origin, corner 1 at (l0, 0), corner 2 at (x, y)
  const double la = std::sqrt(a2[0]), lb = std::sqrt(b2[0]);
  const double xa = (a2[0] + (a2[2] - a2[1])) / (2 * la), ya = inv.s / (2 * la);
  const double xb = (b2[0] + (b2[2] - b2[1])) / (2 * lb), yb = inv.t / (2 * lb);
  // J = D_B D_A^-1 with D = [[l0, x], [0, y]]
  const double j00 = lb / la, j01 = (xb - j00 * xa) / ya, j11 = yb / ya;
  inv.J2 = j00 * j00 + j01 * j01 + j11 * j11;
  inv.gamma = 0.5 * alpha * inv.J2;
  return std::isfinite(inv.J2);
}

/// returns the symmetric Dirichlet energy of symmetric_dirichlet_from_lengths() for the face
/// whose triangles have squared edge lengths `a2` (side A) and `b2` (side B); returns +infinity
/// if either triangle is degenerate (its stable 16 Area^2 is not positive)
inline double symmetric_dirichlet_from_squared_lengths(const std::array<double, 3>& a2,
                                                       const std::array<double, 3>& b2) {
  if(!(sixteen_squared_area_from_squared_lengths(a2) > 0) ||
     !(sixteen_squared_area_from_squared_lengths(b2) > 0))
    return std::numeric_limits<double>::infinity();
  return symmetric_dirichlet_from_lengths(std::sqrt(a2[0]), std::sqrt(a2[1]), std::sqrt(a2[2]),
                                          std::sqrt(b2[0]), std::sqrt(b2[1]), std::sqrt(b2[2]));
}

/// the value, gradient and Hessian of a face energy with respect to six variables
struct Face_energy_derivatives
{
  double value;
  Eigen::Matrix<double, 6, 1> gradient;
  Eigen::Matrix<double, 6, 6> hessian;
};

/// returns the energy of symmetric_dirichlet_from_squared_lengths() and its gradient and Hessian
/// with respect to (a2[0], a2[1], a2[2], b2[0], b2[1], b2[2]); for a degenerate face the value is
/// +infinity and the gradient and the Hessian are zero
inline Face_energy_derivatives
symmetric_dirichlet_derivatives_from_squared_lengths(const std::array<double, 3>& a2,
                                                     const std::array<double, 3>& b2) {
  Face_energy_derivatives d;
  d.gradient.setZero();
  d.hessian.setZero();
  Symmetric_dirichlet_invariants inv;
  if(!symmetric_dirichlet_invariants(a2, b2, inv)) {
    d.value = std::numeric_limits<double>::infinity();
    return d;
  }
  const double s = inv.s, t = inv.t, alpha = s * s, beta = t * t, gamma = inv.gamma;
  const double ia = 1 / alpha, ib = 1 / beta;
  d.value = symmetric_dirichlet_from_squared_lengths(a2, b2);

  // g(alpha, beta) = t / alpha + s / beta and its derivatives
  const double g = t * ia + s * ib;
  const double g_a = -t * ia * ia + 0.5 * ib / s;
  const double g_b = 0.5 * ia / t - s * ib * ib;
  const double g_aa = 2 * t * ia * ia * ia - 0.25 * ib / (s * alpha);
  const double g_bb = 2 * s * ib * ib * ib - 0.25 * ia / (t * beta);
  const double g_ab = -0.5 * ia * ia / t - 0.5 * ib * ib / s;
  // E = gamma g / 2
  const double E_a = 0.5 * gamma * g_a, E_b = 0.5 * gamma * g_b, E_g = 0.5 * g;
  const double E_aa = 0.5 * gamma * g_aa, E_bb = 0.5 * gamma * g_bb, E_ab = 0.5 * gamma * g_ab;
  const double E_ag = 0.5 * g_a, E_bg = 0.5 * g_b;

  const Eigen::Vector3d a(a2[0], a2[1], a2[2]), b(b2[0], b2[1], b2[2]);
  const Eigen::Matrix3d M = Eigen::Matrix3d::Ones() - 2 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d u = M * a, v = M * b;
  const Eigen::Matrix3d uu = u * u.transpose(), vv = v * v.transpose(), uv = u * v.transpose();
  const Eigen::Matrix3d uv_sym = uv + uv.transpose();

  d.gradient.head<3>() = 2 * E_a * u + E_g * v;
  d.gradient.tail<3>() = 2 * E_b * v + E_g * u;
  d.hessian.topLeftCorner<3, 3>() = 4 * E_aa * uu + 2 * E_ag * uv_sym + 2 * E_a * M;
  d.hessian.bottomRightCorner<3, 3>() = 4 * E_bb * vv + 2 * E_bg * uv_sym + 2 * E_b * M;
  d.hessian.topRightCorner<3, 3>() = 4 * E_ab * uv + 2 * E_ag * uu + 2 * E_bg * vv + E_g * M;
  d.hessian.bottomLeftCorner<3, 3>() = d.hessian.topRightCorner<3, 3>().transpose();
  return d;
}

/// a corner of a face in a flattened patch: its 2D position and the derivative of that position
/// with respect to the corner's two variables (the zero matrix for a fixed corner)
struct Corner_parametrization
{
  Eigen::Vector2d position;
  Eigen::Matrix2d jacobian;
};

/// returns the symmetric Dirichlet energy of the face whose corners are `a` (side A) and `b`
/// (side B), and its gradient and Hessian with respect to the six corner variables: variables
/// 2c and 2c+1 are those of corner c, and move a[c] by a[c].jacobian and b[c] by b[c].jacobian
/// (either, both or neither may be zero). Positions are taken as affine in the variables. The
/// squared lengths are |p[i+1] - p[i]|^2 on each side. For a degenerate face the value is
/// +infinity and the gradient and the Hessian are zero. The Hessian is exactly symmetric, and the
/// rows and columns of variables with zero Jacobians on both sides are exactly zero.
inline Face_energy_derivatives
symmetric_dirichlet_derivatives(const std::array<Corner_parametrization, 3>& a,
                                const std::array<Corner_parametrization, 3>& b) {
  // D[k]: derivative of edge vector k (k = 0..2 on A, 3..5 on B) with respect to the variables
  std::array<Eigen::Matrix<double, 2, 6>, 6> D;
  std::array<Eigen::Vector2d, 6> e;
  std::array<double, 3> a2, b2;
  for(int side = 0; side < 2; ++side) {
    const std::array<Corner_parametrization, 3>& p = side == 0 ? a : b;
    for(int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = 3 * side + i;
      e[k] = p[j].position - p[i].position;
      D[k].setZero();
      D[k].middleCols<2>(2 * j) = p[j].jacobian;
      D[k].middleCols<2>(2 * i) = -p[i].jacobian;
      (side == 0 ? a2 : b2)[i] = e[k].squaredNorm();
    }
  }
  Face_energy_derivatives sq = symmetric_dirichlet_derivatives_from_squared_lengths(a2, b2);
  if(!std::isfinite(sq.value))
    return sq; // zero gradient and Hessian

  Eigen::Matrix<double, 6, 6> L; // row k: gradient of squared length k
  for(int k = 0; k < 6; ++k)
    L.row(k) = 2 * (D[k].transpose() * e[k]).transpose();

  Face_energy_derivatives d;
  d.value = sq.value;
  d.gradient = L.transpose() * sq.gradient;
  d.hessian = L.transpose() * sq.hessian * L;
  for(int k = 0; k < 6; ++k)
    d.hessian += (2 * sq.gradient[k]) * (D[k].transpose() * D[k]);
  d.hessian = 0.5 * (d.hessian + d.hessian.transpose()).eval();
  return d;
}

/// projects the sub-block of `H` formed by the rows and columns `i` with `active[i]` onto the
/// positive semidefinite matrices: the block (its lower triangle) is eigen-decomposed, every
/// negative eigenvalue is replaced by `replacement` (zero eigenvalues stay zero) and the block is
/// rebuilt; a block without negative eigenvalues is left exactly as it was. The inactive rows and
/// columns are set to 0. A block with a non-finite entry (or whose decomposition fails) becomes
/// `replacement` times the identity. (A template on the matrix type `Matrix6`, an
/// `Eigen::Matrix<double, 6, 6>`, so that only the programs that use it instantiate Eigen's
/// eigen-solver: a third of the time of parsing this header otherwise.)
template <class Matrix6>
void project_to_positive_semidefinite(Matrix6& H,
                                      const std::array<bool, 6>& active,
                                      double replacement = 1e-10) {
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> Block;
  std::array<int, 6> index;
  int n = 0;
  for(int i = 0; i < 6; ++i)
    if(active[i])
      index[n++] = i;
  Block B(n, n);
  for(int r = 0; r < n; ++r)
    for(int c = 0; c < n; ++c)
      B(r, c) = H(index[r], index[c]);
  H.setZero();
  if(n == 0)
    return;

  Eigen::SelfAdjointEigenSolver<Block> solver;
  if(B.allFinite())
    solver.compute(B);
  if(!B.allFinite() || solver.info() != Eigen::Success) {
    B = replacement * Block::Identity(n, n);
  } else if(solver.eigenvalues().minCoeff() < 0) {
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> lambda = solver.eigenvalues();
    for(int i = 0; i < n; ++i)
      if(lambda[i] < 0)
        lambda[i] = replacement;
    const Block V = solver.eigenvectors();
    B = V * lambda.asDiagonal() * V.transpose();
    B = 0.5 * (B + B.transpose()).eval();
  }
  for(int r = 0; r < n; ++r)
    for(int c = 0; c < n; ++c)
      H(index[r], index[c]) = B(r, c);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SYMMETRIC_DIRICHLET_H
