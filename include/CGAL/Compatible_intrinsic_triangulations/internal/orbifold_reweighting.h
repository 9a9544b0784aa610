// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_REWEIGHTING_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_REWEIGHTING_H

// Conductivity updates of the orbifold Tutte embedding (not in the paper; the user manual's
// orbifold initialization page describes them): the solver of CGAL's orbifold system that scales
// the Laplacian weights by per-vertex conductivities, the thread-local hook that hands them to it,
// and the update that lowers the conductivity where the embedding shrinks the surface.

#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_embedding.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/orbifold_mesh.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {
namespace Orbifold {

// Per seam-mesh vertex conductivities for the next orbifold solve of this thread (null: none).
// CGAL's parameterizer builds its system internally and default-constructs its solver traits,
// so that the conductivities reach the solver through this pointer (set by Conductivity_scope).
inline thread_local const std::vector<double>* orbifold_conductivity = nullptr;

struct Conductivity_scope
{
  explicit Conductivity_scope(const std::vector<double>* c) { orbifold_conductivity = c; }
  ~Conductivity_scope() { orbifold_conductivity = nullptr; }
  Conductivity_scope(const Conductivity_scope&) = delete;
  Conductivity_scope& operator=(const Conductivity_scope&) = delete;
};

// The solver of CGAL's orbifold system (L A'; A 0) that first scales the Laplacian block L:
// the weight of edge ij (rows 2i, 2i+1; columns 2j, 2j+1) is multiplied by sqrt(c_i c_j) and
// the diagonal is set to minus the sum of its row's new weights. The constraint blocks are
// unchanged, so that the cones and the seam rotations are those of CGAL.
class Reweighted_orbifold_solver
  : public CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
      Base;

public:
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    const std::vector<double>* c = orbifold_conductivity;
    if(c == nullptr)
      return Base::linear_solver(A, B, X, D);
    typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
    Eigen_matrix M = A.eigen_object();
    const Eigen::Index laplacian = Eigen::Index(2 * c->size());
    std::vector<double> row_sum(std::size_t(laplacian), 0.);
    for(Eigen::Index col = 0; col < (std::min)(laplacian, M.outerSize()); ++col)
      for(Eigen_matrix::InnerIterator it(M, col); it; ++it) {
        const Eigen::Index row = it.row();
        if(row >= laplacian || row == col)
          continue;
        it.valueRef() *= std::sqrt((*c)[std::size_t(row / 2)] * (*c)[std::size_t(col / 2)]);
        row_sum[std::size_t(row)] += it.value();
      }
    for(Eigen::Index i = 0; i < laplacian; ++i)
      M.coeffRef(i, i) = -row_sum[std::size_t(i)];
    // every Laplacian row (with its constraint columns and right-hand side) divided by its
    // diagonal: the same solution, and rows of small conductivity keep their accuracy
    Vector scaled_B = B;
    std::vector<double> row_scale(std::size_t(M.rows()), 1.);
    for(Eigen::Index i = 0; i < laplacian; ++i)
      if(row_sum[std::size_t(i)] != 0)
        row_scale[std::size_t(i)] = 1. / std::abs(row_sum[std::size_t(i)]);
    for(Eigen::Index col = 0; col < M.outerSize(); ++col)
      for(Eigen_matrix::InnerIterator it(M, col); it; ++it)
        it.valueRef() *= row_scale[std::size_t(it.row())];
    for(Eigen::Index i = 0; i < laplacian; ++i)
      scaled_B[i] *= row_scale[std::size_t(i)];
    return Base::linear_solver(Matrix(M), scaled_B, X, D);
  }
};

// Lowers the conductivity where the embedding shrinks the surface: a harmonic map shrinks a
// protrusion without a cone exponentially along it, and a conductivity decreasing along the
// protrusion slows that decay. Each vertex's conductivity is multiplied by its area ratio
// (embedding over surface, both relative to their totals; geometric mean over its faces) below
// 1e-2, at most by 1e-16 per update (and kept above 1e-150). The solver divides each row by its
// diagonal, so that the rows of small conductivity are solved as accurately.
inline void update_conductivities(const Plain_mesh& m,
                                  const Embedding& e,
                                  const std::vector<double>& surface_share,
                                  std::vector<double>& conductivity) {
  double total_area = 0;
  for(double a : e.area)
    total_area += std::abs(a);
  std::vector<double> log_ratio(conductivity.size(), 0.);
  std::vector<int> count(conductivity.size(), 0);
  for(std::size_t f = 0; f < m.corners.size(); ++f) {
    const double r =
        surface_share[f] > 0 && e.area[f] > 0 ? (e.area[f] / total_area) / surface_share[f] : 1e-30;
    for(int v : m.corners[f]) {
      log_ratio[std::size_t(v)] += std::log(r);
      ++count[std::size_t(v)];
    }
  }
  for(std::size_t v = 0; v < conductivity.size(); ++v)
    if(count[v] > 0) {
      const double r = std::exp(log_ratio[v] / count[v]) / 1e-2;
      conductivity[v] = (std::max)(1e-150, conductivity[v] * (std::max)(1e-16, (std::min)(1., r)));
    }
}

} // namespace Orbifold
} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_ORBIFOLD_REWEIGHTING_H
