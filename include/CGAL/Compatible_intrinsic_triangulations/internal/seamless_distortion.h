// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SEAMLESS_DISTORTION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SEAMLESS_DISTORTION_H

// Flip-free minimization of the symmetric Dirichlet energy of seamless orbifold embeddings, with
// landmark pairs of two embeddings pulled onto each other.
//
// An embedding is a cut mesh laid out in the plane. Its variables are one point per vertex that
// is not a cone; a face corner at a vertex is R x + t for a rigid motion (R, t) of the plane:
// the identity for the vertex's own copy, the seam motion for its copy across a seam (the two
// sides of a cut path are related by a rotation about the orbifold's cone points), and a
// constant for a cone (cones stay where the orbifold puts them). Any variables therefore give a
// seamless embedding into the same orbifold: the seam conditions are exact by construction, not
// penalized.
//
// The energy of a face with Jacobian J (from the face, scaled so that the surface and the
// embedding have the same area, to the plane) is w (|J|_F^2 + |J^-1|_F^2), w its share of the
// surface's area: at least 4 per embedding, 4 exactly for an isometry, infinite for a collapsed
// triangle. Landmark links add mu |x_a - g(x_b)|^2 / L^2 (g a motion of the orbifold's tiling, L
// the square root of the embedding's area).
//
// Minimization (Smith and Schaefer 2015, Bijective parameterization with free boundaries;
// Teran et al. 2005 for the projected Hessian): Newton steps with each face's 4x4 Hessian in J
// projected onto the positive semi-definite cone, a step bounded below the first time any
// triangle's area would vanish (the roots of a quadratic per face), then Armijo backtracking.
// Every iterate is therefore an embedding without flipped or collapsed triangles: a bijective
// seamless orbifold embedding, as the orbifold Tutte embedding it starts from.

#include <CGAL/Compatible_intrinsic_triangulations/internal/sparse_cholesky.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// A rigid motion p -> M p + t of the plane, M = [c -s; s c].
struct Motion
{
  double c = 1, s = 0, tx = 0, ty = 0;
  std::array<double, 2> apply(double x, double y) const {
    return {{c * x - s * y + tx, s * x + c * y + ty}};
  }
  std::array<double, 2> inverse(double x, double y) const {
    const double u = x - tx, v = y - ty;
    return {{c * u + s * v, -s * u + c * v}};
  }
  Motion compose(const Motion& h) const { // this o h
    Motion r;
    r.c = c * h.c - s * h.s;
    r.s = s * h.c + c * h.s;
    const auto t = apply(h.tx, h.ty);
    r.tx = t[0];
    r.ty = t[1];
    return r;
  }
  bool same(const Motion& o) const {
    return std::abs(c - o.c) < 1e-9 && std::abs(s - o.s) < 1e-9 && std::abs(tx - o.tx) < 1e-9 &&
           std::abs(ty - o.ty) < 1e-9;
  }
  static Motion rotation_about(double x, double y, double angle) {
    Motion m;
    m.c = std::cos(angle);
    m.s = std::sin(angle);
    m.tx = x - (m.c * x - m.s * y);
    m.ty = y - (m.s * x + m.c * y);
    return m;
  }
};

// A face corner: motion(x[variable]) if variable >= 0, else the constant (motion.tx, motion.ty).
struct Seam_corner
{
  int variable = -1;
  Motion motion;
};

// One embedding: per face its corners, the inverse of its reference edge matrix
// [r1 - r0, r2 - r0] (row-major) and its weight. Variables are indices into the joint vector of
// points (all embeddings' variables together).
struct Seamless_mesh
{
  std::vector<std::array<Seam_corner, 3>> corners;
  std::vector<std::array<double, 4>> inverse_reference;
  std::vector<double> weight;
  double length_scale = 1; // L
};

// motion(x[b]) should equal x[a].
struct Landmark_link
{
  int a = -1, b = -1;
  Motion motion;
  double length_scale = 1;
};

struct Distortion_options
{
  std::size_t max_iterations = 300;      // Newton iterations of the first stage
  std::size_t max_stage_iterations = 60; // per penalty stage
  double relative_tolerance = 1e-7;      // stage ends when a step lowers E by less (relative)
  double initial_penalty = 1;            // mu of the first landmark stage
  double penalty_growth = 10;            // mu multiplied by this between stages
  std::size_t max_penalty_stages = 14;
  double snap_residual = 1e-7; // links closer than this (times L) are snapped
  double area_weight = -1;     // < 0: symmetric Dirichlet; >= 0: conformal_density() with it
  double step_fraction = 0.9;  // of the largest step that keeps every area positive
};

struct Distortion_report
{
  bool ok = false;           // a finite energy was reached (always, from a valid start)
  double initial_energy = 0; // the distortion energies (no penalty), summed over meshes
  double energy = 0;
  std::vector<double> mesh_energy; // per embedding, at the end
  std::size_t iterations = 0;      // Newton iterations in all
  std::size_t penalty_stages = 0;
  std::size_t links_snapped = 0; // links made exact
  double final_penalty = 0;      // mu of the last penalty stage
  double max_link_residual = 0;  // before the snap, relative to L
};

// Projects a symmetric 4x4 matrix onto the positive semi-definite cone.
inline Eigen::Matrix4d psd_projection(const Eigen::Matrix4d& H) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(H);
  Eigen::Vector4d lambda = eig.eigenvalues();
  if(lambda.minCoeff() >= 0)
    return H;
  for(int i = 0; i < 4; ++i)
    lambda[i] = (std::max)(lambda[i], 0.);
  return eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
}

// The derivative of the cofactor vector (J11, -J10, -J01, J00) of a 2x2 J with respect to J
// (row-major), a constant: the Hessian of det J.
inline Eigen::Matrix4d determinant_hessian() {
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  C(0, 3) = C(3, 0) = 1;
  C(1, 2) = C(2, 1) = -1;
  return C;
}

// The conformal density f(J) = |J|^2 / det + w (det + 1 / det) of a 2x2 J (row-major): its first
// term, sigma_1 / sigma_2 + sigma_2 / sigma_1 (Hormann and Greiner's MIPS energy), is 2 exactly
// for a similarity and measures the angle distortion alone; the second, weighted by w >= 0,
// measures the area distortion (2 for an area-preserving J). Gradient and projected Hessian as
// for `symmetric_dirichlet_density()`. Returns false if det J <= 0.
inline bool conformal_density(const std::array<double, 4>& j,
                              double w,
                              double& f,
                              Eigen::Vector4d* grad,
                              Eigen::Matrix4d* hessian) {
  const double d = j[0] * j[3] - j[1] * j[2];
  if(!(d > 0))
    return false;
  const double n2 = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
  f = n2 / d + w * (d + 1 / d);
  if(grad == nullptr)
    return true;
  const Eigen::Vector4d J(j[0], j[1], j[2], j[3]);
  const Eigen::Vector4d cof(j[3], -j[2], -j[1], j[0]); // d det / d J
  const double id = 1 / d, id2 = id * id, id3 = id2 * id;
  *grad = 2 * id * J + (w * (1 - id2) - n2 * id2) * cof;
  if(hessian == nullptr)
    return true;
  const Eigen::Matrix4d C = determinant_hessian(); // d cof / d J
  const Eigen::Matrix4d H =
      2 * id * Eigen::Matrix4d::Identity() - 2 * id2 * (J * cof.transpose() + cof * J.transpose()) +
      2 * (n2 + w) * id3 * cof * cof.transpose() + (w * (1 - id2) - n2 * id2) * C;
  *hessian = psd_projection(H);
  return true;
}

// The symmetric Dirichlet density f(J) = |J|^2 (1 + 1/det^2) of a 2x2 J (row-major
// j = (J00, J01, J10, J11)), its gradient and its Hessian projected onto the PSD cone.
// Returns false if det J <= 0.
inline bool symmetric_dirichlet_density(const std::array<double, 4>& j,
                                        double& f,
                                        Eigen::Vector4d* grad,
                                        Eigen::Matrix4d* hessian) {
  const double d = j[0] * j[3] - j[1] * j[2];
  if(!(d > 0))
    return false;
  const double n2 = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
  const double id2 = 1 / (d * d), id3 = id2 / d, id4 = id2 * id2;
  f = n2 * (1 + id2);
  if(grad == nullptr)
    return true;
  const Eigen::Vector4d J(j[0], j[1], j[2], j[3]);
  const Eigen::Vector4d cof(j[3], -j[2], -j[1], j[0]); // d det / d J
  *grad = 2 * (1 + id2) * J - 2 * n2 * id3 * cof;
  if(hessian == nullptr)
    return true;
  const Eigen::Matrix4d C = determinant_hessian(); // d cof / d J
  const Eigen::Matrix4d H = 2 * (1 + id2) * Eigen::Matrix4d::Identity() -
                            4 * id3 * (J * cof.transpose() + cof * J.transpose()) +
                            6 * n2 * id4 * cof * cof.transpose() - 2 * n2 * id3 * C;
  *hessian = psd_projection(H);
  return true;
}

// The density of the minimizer: symmetric Dirichlet if area_weight < 0, else conformal.
inline bool distortion_density(const std::array<double, 4>& j,
                               double area_weight,
                               double& f,
                               Eigen::Vector4d* grad,
                               Eigen::Matrix4d* hessian) {
  return area_weight < 0 ? symmetric_dirichlet_density(j, f, grad, hessian)
                         : conformal_density(j, area_weight, f, grad, hessian);
}

// The minimizer over a joint vector of points x (2 doubles per variable).
class Seamless_distortion_minimizer
{
public:
  typedef Eigen::SparseMatrix<double> Sparse;

  Seamless_distortion_minimizer(std::vector<const Seamless_mesh*> meshes,
                                std::vector<Landmark_link> links,
                                std::size_t number_of_variables)
    : m_meshes(std::move(meshes))
    , m_links(std::move(links))
    , m_n(number_of_variables) {
    build_pattern();
  }

  // the distortion energy of mesh `k` at x (infinite if a triangle is flipped or collapsed)
  double mesh_energy(std::size_t k, const Eigen::VectorXd& x) const {
    return mesh_energy(k, x, m_area_weight);
  }

  // the same with the density of `area_weight` (negative: symmetric Dirichlet)
  double mesh_energy(std::size_t k, const Eigen::VectorXd& x, double area_weight) const {
    return energy(*m_meshes[k], x, area_weight);
  }

  // the energy of `m` at x with the density of `area_weight` (no minimizer needed)
  static double energy(const Seamless_mesh& m, const Eigen::VectorXd& x, double area_weight) {
    double e = 0;
    for(std::size_t f = 0; f < m.corners.size(); ++f) {
      double v = 0;
      if(!distortion_density(jacobian(m, f, x), area_weight, v, nullptr, nullptr))
        return std::numeric_limits<double>::infinity();
      e += m.weight[f] * v;
    }
    return e;
  }

  double distortion_energy(const Eigen::VectorXd& x) const {
    double e = 0;
    for(std::size_t k = 0; k < m_meshes.size(); ++k)
      e += mesh_energy(k, x);
    return e;
  }

  double link_residual(const Landmark_link& l, const Eigen::VectorXd& x) const {
    const auto q = l.motion.apply(x[2 * l.b], x[2 * l.b + 1]);
    return std::hypot(x[2 * l.a] - q[0], x[2 * l.a + 1] - q[1]) / l.length_scale;
  }

  double penalty(double mu, const Eigen::VectorXd& x) const {
    double p = 0;
    for(const Landmark_link& l : m_links) {
      const double r = link_residual(l, x);
      p += mu * r * r;
    }
    return p;
  }

  // Runs the stages: the distortion alone, then with the links at growing penalties until every
  // link is within `snap_residual`; the links are then made exact by moving x[b] onto
  // motion^-1(x[a]) (kept only if no triangle flips). x must be a valid start (finite energy).
  Distortion_report minimize(Eigen::VectorXd& x, const Distortion_options& options) {
    m_area_weight = options.area_weight;
    Distortion_report report;
    report.initial_energy = distortion_energy(x);
    if(!std::isfinite(report.initial_energy))
      return report;
    report.iterations += run_stage(x, 0., options.max_iterations, options);
    if(!m_links.empty()) {
      double mu = options.initial_penalty;
      for(std::size_t stage = 0; stage < options.max_penalty_stages; ++stage) {
        report.iterations += run_stage(x, mu, options.max_stage_iterations, options);
        ++report.penalty_stages;
        double worst = 0;
        for(const Landmark_link& l : m_links)
          worst = (std::max)(worst, link_residual(l, x));
        report.max_link_residual = worst;
        report.final_penalty = mu;
        if(worst <= options.snap_residual)
          break;
        mu *= options.penalty_growth;
      }
      for(const Landmark_link& l : m_links) {
        if(link_residual(l, x) > options.snap_residual)
          continue;
        const double old_x = x[2 * l.b], old_y = x[2 * l.b + 1];
        const auto q = l.motion.inverse(x[2 * l.a], x[2 * l.a + 1]);
        x[2 * l.b] = q[0];
        x[2 * l.b + 1] = q[1];
        if(std::isfinite(distortion_energy(x)))
          ++report.links_snapped;
        else {
          x[2 * l.b] = old_x;
          x[2 * l.b + 1] = old_y;
        }
      }
    }
    report.mesh_energy.resize(m_meshes.size());
    report.energy = 0;
    for(std::size_t k = 0; k < m_meshes.size(); ++k) {
      report.mesh_energy[k] = mesh_energy(k, x);
      report.energy += report.mesh_energy[k];
    }
    report.ok = std::isfinite(report.energy);
    return report;
  }

private:
  static std::array<double, 2> corner(const Seam_corner& c, const Eigen::VectorXd& x) {
    if(c.variable < 0)
      return {{c.motion.tx, c.motion.ty}};
    return c.motion.apply(x[2 * c.variable], x[2 * c.variable + 1]);
  }

  static std::array<double, 4>
  jacobian(const Seamless_mesh& m, std::size_t f, const Eigen::VectorXd& x) {
    const auto p0 = corner(m.corners[f][0], x), p1 = corner(m.corners[f][1], x),
               p2 = corner(m.corners[f][2], x);
    const double x00 = p1[0] - p0[0], x01 = p2[0] - p0[0], x10 = p1[1] - p0[1], x11 = p2[1] - p0[1];
    const auto& M = m.inverse_reference[f];
    return {{x00 * M[0] + x01 * M[2], x00 * M[1] + x01 * M[3], x10 * M[0] + x11 * M[2],
             x10 * M[1] + x11 * M[3]}};
  }

  // position in the value array of entry (r, c) of the pattern
  int position(int r, int c) const {
    const int* begin = m_pattern.innerIndexPtr() + m_pattern.outerIndexPtr()[c];
    const int* end = m_pattern.innerIndexPtr() + m_pattern.outerIndexPtr()[c + 1];
    return int(std::lower_bound(begin, end, r) - m_pattern.innerIndexPtr());
  }

  void build_pattern() {
    std::vector<Eigen::Triplet<double>> t;
    auto block = [&](int u, int v) {
      for(int a = 0; a < 2; ++a)
        for(int b = 0; b < 2; ++b)
          t.emplace_back(2 * u + a, 2 * v + b, 0.);
    };
    for(std::size_t v = 0; v < m_n; ++v)
      block(int(v), int(v));
    for(const Seamless_mesh* m : m_meshes)
      for(const auto& c : m->corners)
        for(int k = 0; k < 3; ++k)
          for(int l = 0; l < 3; ++l)
            if(c[std::size_t(k)].variable >= 0 && c[std::size_t(l)].variable >= 0)
              block(c[std::size_t(k)].variable, c[std::size_t(l)].variable);
    for(const Landmark_link& l : m_links) {
      block(l.a, l.b);
      block(l.b, l.a);
    }
    m_pattern.resize(Eigen::Index(2 * m_n), Eigen::Index(2 * m_n));
    m_pattern.setFromTriplets(t.begin(), t.end());
    m_pattern.makeCompressed();
    // per face, the positions of its 3x3 blocks of 2x2 entries (-1: a constant corner)
    for(const Seamless_mesh* m : m_meshes) {
      std::vector<std::array<int, 36>> pos(m->corners.size());
      for(std::size_t f = 0; f < m->corners.size(); ++f)
        for(int k = 0; k < 3; ++k)
          for(int l = 0; l < 3; ++l)
            for(int a = 0; a < 2; ++a)
              for(int b = 0; b < 2; ++b) {
                const int u = m->corners[f][std::size_t(k)].variable,
                          v = m->corners[f][std::size_t(l)].variable;
                pos[f][std::size_t(((k * 3 + l) * 2 + a) * 2 + b)] =
                    u >= 0 && v >= 0 ? position(2 * u + a, 2 * v + b) : -1;
              }
      m_positions.push_back(std::move(pos));
    }
    for(const Landmark_link& l : m_links) {
      std::array<int, 16> p;
      const int ends[2] = {l.a, l.b};
      for(int i = 0; i < 2; ++i)
        for(int j = 0; j < 2; ++j)
          for(int a = 0; a < 2; ++a)
            for(int b = 0; b < 2; ++b)
              p[std::size_t(((i * 2 + j) * 2 + a) * 2 + b)] =
                  position(2 * ends[i] + a, 2 * ends[j] + b);
      m_link_positions.push_back(p);
    }
    m_diagonal.resize(2 * m_n);
    for(std::size_t i = 0; i < 2 * m_n; ++i)
      m_diagonal[i] = position(int(i), int(i));
  }

  // gradient and projected Hessian (values into m_pattern) of E + penalty at x
  void derivatives(const Eigen::VectorXd& x, double mu, Eigen::VectorXd& g) {
    g.setZero(Eigen::Index(2 * m_n));
    double* values = m_pattern.valuePtr();
    std::fill(values, values + m_pattern.nonZeros(), 0.);
    for(std::size_t k = 0; k < m_meshes.size(); ++k) {
      const Seamless_mesh& m = *m_meshes[k];
      for(std::size_t f = 0; f < m.corners.size(); ++f) {
        double v = 0;
        Eigen::Vector4d gj = Eigen::Vector4d::Zero();
        Eigen::Matrix4d hj = Eigen::Matrix4d::Zero();
        distortion_density(jacobian(m, f, x), m_area_weight, v, &gj, &hj); // x valid: det J > 0
        // D: d vec(J) / d (corner coordinates), J = X M
        const auto& M = m.inverse_reference[f];
        Eigen::Matrix<double, 4, 6> D = Eigen::Matrix<double, 4, 6>::Zero();
        for(int a = 0; a < 2; ++a)
          for(int b = 0; b < 2; ++b) {
            const double m0 = M[std::size_t(b)], m1 = M[std::size_t(2 + b)];
            D(2 * a + b, 2 + a) = m0;
            D(2 * a + b, 4 + a) = m1;
            D(2 * a + b, a) = -(m0 + m1);
          }
        // corner coordinates to variables: the rotation of each corner's motion
        for(int c = 0; c < 3; ++c) {
          const Seam_corner& sc = m.corners[f][std::size_t(c)];
          Eigen::Matrix2d R;
          if(sc.variable < 0)
            R.setZero();
          else
            R << sc.motion.c, -sc.motion.s, sc.motion.s, sc.motion.c;
          D.middleCols<2>(2 * c) = (D.middleCols<2>(2 * c) * R).eval();
        }
        const double w = m.weight[f];
        const Eigen::Matrix<double, 6, 1> gz = w * D.transpose() * gj;
        const Eigen::Matrix<double, 6, 6> hz = w * D.transpose() * hj * D;
        const auto& pos = m_positions[k][f];
        for(int c = 0; c < 3; ++c) {
          const int u = m.corners[f][std::size_t(c)].variable;
          if(u < 0)
            continue;
          g[2 * u] += gz[2 * c];
          g[2 * u + 1] += gz[2 * c + 1];
          for(int d = 0; d < 3; ++d)
            for(int a = 0; a < 2; ++a)
              for(int b = 0; b < 2; ++b) {
                const int p = pos[std::size_t(((c * 3 + d) * 2 + a) * 2 + b)];
                if(p >= 0)
                  values[p] += hz(2 * c + a, 2 * d + b);
              }
        }
      }
    }
    for(std::size_t i = 0; i < m_links.size() && mu > 0; ++i) {
      const Landmark_link& l = m_links[i];
      const double s = mu / (l.length_scale * l.length_scale);
      const auto q = l.motion.apply(x[2 * l.b], x[2 * l.b + 1]);
      const Eigen::Vector2d r(x[2 * l.a] - q[0], x[2 * l.a + 1] - q[1]);
      Eigen::Matrix2d R;
      R << l.motion.c, -l.motion.s, l.motion.s, l.motion.c;
      g.segment<2>(2 * l.a) += 2 * s * r;
      g.segment<2>(2 * l.b) -= 2 * s * R.transpose() * r;
      Eigen::Matrix2d blocks[2][2];
      blocks[0][0] = blocks[1][1] = 2 * s * Eigen::Matrix2d::Identity();
      blocks[0][1] = -2 * s * R;
      blocks[1][0] = -2 * s * R.transpose();
      for(int e = 0; e < 2; ++e)
        for(int h = 0; h < 2; ++h)
          for(int a = 0; a < 2; ++a)
            for(int b = 0; b < 2; ++b)
              values[m_link_positions[i][std::size_t(((e * 2 + h) * 2 + a) * 2 + b)]] +=
                  blocks[e][h](a, b);
    }
  }

  // the largest t such that every triangle keeps a positive area along x + t d
  double max_step(const Eigen::VectorXd& x, const Eigen::VectorXd& d) const {
    double t_max = std::numeric_limits<double>::infinity();
    for(const Seamless_mesh* m : m_meshes)
      for(const auto& c : m->corners) {
        std::array<double, 2> p[3], q[3];
        for(int k = 0; k < 3; ++k) {
          p[k] = corner(c[std::size_t(k)], x);
          if(c[std::size_t(k)].variable < 0)
            q[k] = {{0, 0}};
          else {
            const Motion& g = c[std::size_t(k)].motion;
            const int v = c[std::size_t(k)].variable;
            q[k] = {{g.c * d[2 * v] - g.s * d[2 * v + 1], g.s * d[2 * v] + g.c * d[2 * v + 1]}};
          }
        }
        // det(E + t F) = a t^2 + b t + c0, E, F the edge matrices of the positions, directions
        const double e00 = p[1][0] - p[0][0], e01 = p[2][0] - p[0][0], e10 = p[1][1] - p[0][1],
                     e11 = p[2][1] - p[0][1];
        const double f00 = q[1][0] - q[0][0], f01 = q[2][0] - q[0][0], f10 = q[1][1] - q[0][1],
                     f11 = q[2][1] - q[0][1];
        const double a = f00 * f11 - f01 * f10;
        const double b = e00 * f11 + f00 * e11 - e01 * f10 - f01 * e10;
        const double c0 = e00 * e11 - e01 * e10;
        t_max = (std::min)(t_max, smallest_positive_root(a, b, c0));
      }
    return t_max;
  }

  static double smallest_positive_root(double a, double b, double c) {
    const double inf = std::numeric_limits<double>::infinity();
    if(std::abs(a) <= 1e-300 * (std::abs(b) + std::abs(c))) {
      if(b < 0)
        return -c / b;
      return inf;
    }
    const double disc = b * b - 4 * a * c;
    if(disc < 0)
      return inf;
    const double sq = std::sqrt(disc);
    // stable roots
    const double q = -0.5 * (b + (b >= 0 ? sq : -sq));
    double r1 = q / a, r2 = q != 0 ? c / q : inf;
    double best = inf;
    if(r1 > 0)
      best = (std::min)(best, r1);
    if(r2 > 0)
      best = (std::min)(best, r2);
    return best;
  }

  // Newton iterations at penalty mu; returns the number of iterations
  std::size_t run_stage(Eigen::VectorXd& x,
                        double mu,
                        std::size_t max_iterations,
                        const Distortion_options& options) {
    Eigen::VectorXd g;
    double energy = distortion_energy(x) + penalty(mu, x);
    std::size_t it = 0;
    for(; it < max_iterations; ++it) {
      derivatives(x, mu, g);
      // a small multiple of the identity keeps the system definite (the projection may leave
      // zero eigenvalues); raised when the factorization fails
      double mean_diagonal = 0;
      for(int p : m_diagonal)
        mean_diagonal += m_pattern.valuePtr()[p];
      mean_diagonal /= double((std::max)(std::size_t(1), m_diagonal.size()));
      Eigen::VectorXd d;
      for(double shift = 1e-10; shift < 1e2 && d.size() == 0; shift *= 100) {
        Sparse K = m_pattern;
        for(int p : m_diagonal)
          K.valuePtr()[p] += shift * mean_diagonal;
        if(m_solver.factorize(K))
          d = m_solver.solve(Eigen::VectorXd(-g));
      }
      if(d.size() == 0 || !d.allFinite())
        break;
      const double slope = g.dot(d);
      if(!(slope < 0))
        break;
      double t = (std::min)(1., options.step_fraction * max_step(x, d));
      double next = std::numeric_limits<double>::infinity();
      Eigen::VectorXd y;
      for(int k = 0; k < 60; ++k, t *= 0.5) {
        y = x + t * d;
        next = distortion_energy(y) + penalty(mu, y);
        if(next <= energy + 1e-4 * t * slope)
          break;
      }
      if(!(next <= energy))
        break;
      x = y;
      const double decrease = energy - next;
      energy = next;
      if(decrease <= options.relative_tolerance * energy)
        break;
    }
    return it;
  }

  std::vector<const Seamless_mesh*> m_meshes;
  std::vector<Landmark_link> m_links;
  std::size_t m_n = 0;
  Sparse m_pattern;
  std::vector<std::vector<std::array<int, 36>>> m_positions;
  std::vector<std::array<int, 16>> m_link_positions;
  std::vector<int> m_diagonal;
  double m_area_weight = -1;
  Sparse_cholesky_with_kept_ordering m_solver;
};

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SEAMLESS_DISTORTION_H
