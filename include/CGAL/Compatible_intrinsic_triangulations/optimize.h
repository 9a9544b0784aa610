// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZE_H

// The optimization of the map (paper Sec. 6), in a header of its own: it brings in the sparse
// solvers (Eigen's, and CHOLMOD where it is found) that building a CIT and extracting its
// overlay do not need.

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Optimization_settings.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// lowers the symmetric Dirichlet energy of the map of `cit` by moving the vertex images (paper
/// Sec. 6): second-order steps preconditioned by a connection Laplacian, a line search in
/// which a step is feasible when a CIT can be built for it, and first-order steps at local
/// minima. `cit` is replaced by the optimized CIT after every accepted step, so that a
/// cancelled or interrupted run leaves the last accepted map.
///
/// \tparam CompatibleIntrinsicTriangulation a `Compatible_intrinsic_triangulation_3`
/// \param cit a CIT built by `initialize()` (or read back with `read_state()`)
/// \param settings the stopping rules, step control, threads, checkpoints and callback
/// \returns the report of the run: its status (the report says `NOT_COMPATIBLE` if
///   `cit.is_compatible()` is false), one row per accepted step, and the counters
template <class CompatibleIntrinsicTriangulation>
Optimization_report optimize(CompatibleIntrinsicTriangulation& cit,
                             const Optimization_settings& settings = Optimization_settings()) {
  internal::Optimizer<CompatibleIntrinsicTriangulation> optimizer(cit, settings);
  return optimizer.run();
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZE_H
