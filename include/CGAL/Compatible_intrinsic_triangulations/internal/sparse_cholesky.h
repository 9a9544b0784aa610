// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_CHOLESKY_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_CHOLESKY_H

// A sparse Cholesky factorization for a sequence of matrices whose patterns drift slowly (the
// optimizer's systems, one per step: the pattern follows the intrinsic connectivity). The
// fill-reducing ordering is the expensive part of the analysis (a nested dissection takes
// about half as long as the numeric factorization at 10k unknowns), so it is kept from one
// matrix to the next while the factorization it gives costs at most `max_flop_growth` times
// the flops it cost on the matrix it was computed for; then a new ordering is computed (nested
// dissection by METIS, AMD where CHOLMOD has no METIS). The ordering is part of the optimizer's
// state (a resumed run must factorize in the same order to give the same steps), hence its
// accessors. `analyze()` and `factorize_analyzed()` split `factorize()`, so that a new ordering
// can be computed for the analyzed pattern beside the numeric factorization.
//
// With SuiteSparse (CGAL_CIT_USE_CHOLMOD) this is CHOLMOD's supernodal LL^T; without it,
// Eigen's SimplicialLDLT with its own AMD ordering at every matrix (no ordering is kept).

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_CIT_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <vector>

#if defined(CGAL_CIT_USE_CHOLMOD) && defined(__unix__)
#include <dlfcn.h>
#endif

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

// Runs the CHOLMOD calls of its scope without OpenMP parallel regions. CHOLMOD (as Debian and
// most distributions build it) runs a few short loops of its supernodal factorization as OpenMP
// regions with a fixed team of 4 threads; on the optimizer's two cores, beside its own threads,
// their start-up and spinning workers cost far more than they give (vase: 0.19 s instead of
// 0.24 s per step for the directions, the same factors to the last bit, since those loops only
// clear and scatter). The scope sets OpenMP's max-active-levels to 0 on the calling thread (every
// region then runs on that thread alone) and restores it; the OpenMP runtime is looked up in the
// process (it is there when CHOLMOD was linked with it), so that the package does not depend on
// OpenMP.
class Serial_openmp_scope
{
public:
  Serial_openmp_scope() {
    const Api& api = runtime();
    if(api.get != nullptr && api.set != nullptr) {
      m_previous = api.get();
      api.set(0);
    }
  }
  ~Serial_openmp_scope() {
    if(m_previous >= 0)
      runtime().set(m_previous);
  }
  Serial_openmp_scope(const Serial_openmp_scope&) = delete;
  Serial_openmp_scope& operator=(const Serial_openmp_scope&) = delete;

private:
  struct Api
  {
    int (*get)() = nullptr;
    void (*set)(int) = nullptr;
  };
  static const Api& runtime() {
    static const Api api = [] {
      Api a;
#if defined(CGAL_CIT_USE_CHOLMOD) && defined(__unix__)
      a.get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
      a.set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
#endif
      return a;
    }();
    return api;
  }
  int m_previous = -1;
};

class Sparse_cholesky_with_kept_ordering
{
public:
  typedef Eigen::SparseMatrix<double> Sparse;

  /// a kept ordering is replaced before the factorization when the flops of a factorization
  /// with it would exceed this factor times the flops it gave on the matrix it was computed for
  double max_flop_growth = 1.6;
  /// a kept ordering is worn when the flops exceed this factor times its own: then a new one
  /// is worth computing beside other work (`compute_ordering()`, `set_ordering()`)
  double refresh_flop_growth = 1.15;

  /// a fill-reducing ordering and the flops of the factorization it gives
  struct Ordering
  {
    std::vector<int> permutation;
    double flops = 0;
  };

#ifdef CGAL_CIT_USE_CHOLMOD
  /// whether the factorization is CHOLMOD's (else Eigen's simplicial LDL^T)
  static constexpr bool is_cholmod = true;
#else
  static constexpr bool is_cholmod = false;
#endif

  Sparse_cholesky_with_kept_ordering() {
#ifdef CGAL_CIT_USE_CHOLMOD
    start(m_common);
#endif
  }
  ~Sparse_cholesky_with_kept_ordering() {
#ifdef CGAL_CIT_USE_CHOLMOD
    free_factor();
    cholmod_finish(&m_common);
#endif
  }
  Sparse_cholesky_with_kept_ordering(const Sparse_cholesky_with_kept_ordering&) = delete;
  Sparse_cholesky_with_kept_ordering& operator=(const Sparse_cholesky_with_kept_ordering&) = delete;

  /// factorizes the symmetric positive definite `K` (both triangles stored, the lower one read);
  /// false on failure (not positive definite, out of memory)
  bool factorize(const Sparse& K) { return analyze(K) && factorize_analyzed(); }

  /// the first half of `factorize()`: the symbolic analysis of `K` with the kept ordering (or
  /// a new one, see `max_flop_growth`); afterwards `ordering_is_worn()` and `compute_ordering()`
  /// refer to K, and `compute_ordering()` may run beside `factorize_analyzed()`
  bool analyze(const Sparse& K) {
    m_ok = m_analyzed = false;
#ifdef CGAL_CIT_USE_CHOLMOD
    free_factor();
    m_lower = K.triangularView<Eigen::Lower>();
    m_lower.makeCompressed();
    cholmod_sparse A = Eigen::viewAsCholmod(m_lower);
    A.stype = -1;
    const int n = int(K.rows());
    if(int(m_ordering.size()) == n) {
      m_common.nmethods = 1;
      m_common.method[0].ordering = CHOLMOD_GIVEN;
      m_factor = cholmod_analyze_p(&A, m_ordering.data(), nullptr, 0, &m_common);
      if(m_factor && !(m_common.fl <= max_flop_growth * m_ordering_flops))
        free_factor();
      else if(m_factor)
        ++m_kept;
    }
    if(!m_factor) {
      m_common.nmethods = 1;
      m_common.method[0].ordering = CHOLMOD_METIS;
      m_factor = cholmod_analyze(&A, &m_common);
      if(!m_factor) { // CHOLMOD without METIS
        m_common.method[0].ordering = CHOLMOD_AMD;
        m_factor = cholmod_analyze(&A, &m_common);
      }
      if(!m_factor)
        return false;
      const int* perm = static_cast<const int*>(m_factor->Perm);
      m_ordering.assign(perm, perm + n);
      m_ordering_flops = m_common.fl;
      ++m_computed;
    }
    m_last_flops = m_common.fl;
#else
    m_pending = K;
    ++m_computed;
#endif
    m_analyzed = true;
    return true;
  }

  /// the second half of `factorize()`, after a successful `analyze()`
  bool factorize_analyzed() {
    if(!m_analyzed)
      return false;
#ifdef CGAL_CIT_USE_CHOLMOD
    cholmod_sparse A = Eigen::viewAsCholmod(m_lower);
    A.stype = -1;
    {
      const Serial_openmp_scope serial;
      cholmod_factorize(&A, m_factor, &m_common);
    }
    m_ok = m_common.status == CHOLMOD_OK && m_factor->minor == m_factor->n;
#else
    m_simplicial.compute(m_pending);
    // LDL^T also factorizes indefinite matrices: positive definite means a positive D
    m_ok = m_simplicial.info() == Eigen::Success && (m_simplicial.vectorD().array() > 0).all();
#endif
    return m_ok;
  }

  /// takes the values of `K`, a compressed matrix with the pattern of the analyzed one, for
  /// the next `factorize_analyzed()` (the analysis only reads the pattern: it can be done
  /// before the values are known); false (and no factorization) if the patterns differ
  bool set_values(const Sparse& K) {
    if(!m_analyzed)
      return false;
#ifdef CGAL_CIT_USE_CHOLMOD
    bool same = K.isCompressed() && K.rows() == m_lower.rows() && K.cols() == m_lower.cols();
    double* v = m_lower.valuePtr();
    const int* li = m_lower.innerIndexPtr();
    int q = 0;
    for(int c = 0; same && c < int(K.cols()); ++c) {
      if(q != m_lower.outerIndexPtr()[c]) {
        same = false;
        break;
      }
      for(int p = K.outerIndexPtr()[c]; p < K.outerIndexPtr()[c + 1]; ++p) {
        const int r = K.innerIndexPtr()[p];
        if(r < c)
          continue;
        if(q >= m_lower.outerIndexPtr()[c + 1] || li[q] != r) {
          same = false;
          break;
        }
        v[q++] = K.valuePtr()[p];
      }
    }
    if(!same || q != m_lower.nonZeros()) {
      m_analyzed = m_ok = false;
      return false;
    }
#else
    m_pending = K;
#endif
    return true;
  }

  /// `Eigen::Success` after a successful factorization
  Eigen::ComputationInfo info() const { return m_ok ? Eigen::Success : Eigen::NumericalIssue; }

  /// the solution of K x = b for the last factorized K (empty on failure)
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    Eigen::MatrixXd x = solve(Eigen::MatrixXd(b));
    return x.size() == 0 ? Eigen::VectorXd() : Eigen::VectorXd(x.col(0));
  }

  /// the solutions of K X = B for the columns of B at once (one pass over the factor for all
  /// of them with CHOLMOD); empty on failure
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const {
    Eigen::MatrixXd x;
    if(!m_ok)
      return x;
#ifdef CGAL_CIT_USE_CHOLMOD
    Eigen::MatrixXd rhs = b;
    cholmod_dense B = Eigen::viewAsCholmod(rhs);
    const Serial_openmp_scope serial;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, m_factor, &B, &m_common);
    if(!X)
      return x;
    x = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(X->x), b.rows(), b.cols());
    cholmod_free_dense(&X, &m_common);
#else
    x = m_simplicial.solve(b);
#endif
    return x;
  }

  /// whether the last analysis used a worn kept ordering
  bool ordering_is_worn() const {
    return m_analyzed && !m_ordering.empty() &&
           m_last_flops > refresh_flop_growth * m_ordering_flops;
  }

  /// a new ordering for the pattern of the last analyzed matrix (nested dissection); reads only
  /// that pattern, so that it may run beside `factorize_analyzed()` and `solve()`. Empty
  /// without CHOLMOD.
  Ordering compute_ordering() const {
    Ordering o;
#ifdef CGAL_CIT_USE_CHOLMOD
    if(!m_analyzed)
      return o;
    cholmod_common common;
    start(common);
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_METIS;
    cholmod_sparse A = Eigen::viewAsCholmod(m_lower);
    A.stype = -1;
    cholmod_factor* L = cholmod_analyze(&A, &common);
    if(L) {
      const int* perm = static_cast<const int*>(L->Perm);
      o.permutation.assign(perm, perm + m_lower.rows());
      o.flops = common.fl;
      cholmod_free_factor(&L, &common);
    }
    cholmod_finish(&common);
#endif
    return o;
  }

  /// the kept ordering (empty if none: before the first factorization, or without CHOLMOD)
  const std::vector<int>& ordering() const { return m_ordering; }
  /// the flops of the factorization for which the kept ordering was computed
  double ordering_flops() const { return m_ordering_flops; }
  /// replaces the kept ordering (from a checkpoint); ignored without CHOLMOD
  void set_ordering(std::vector<int> ordering, double flops) {
#ifdef CGAL_CIT_USE_CHOLMOD
    m_ordering = std::move(ordering);
    m_ordering_flops = flops;
#else
    (void)ordering;
    (void)flops;
#endif
  }
  /// factorizations with a newly computed ordering, and with a kept one
  int orderings_computed() const { return m_computed; }
  int orderings_kept() const { return m_kept; }

private:
#ifdef CGAL_CIT_USE_CHOLMOD
  static void start(cholmod_common& common) {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.final_asis = 1;
  }
  void free_factor() {
    if(m_factor)
      cholmod_free_factor(&m_factor, &m_common);
    m_factor = nullptr;
  }
  mutable cholmod_common m_common;
  cholmod_factor* m_factor = nullptr;
  Sparse m_lower;
#else
  Eigen::SimplicialLDLT<Sparse> m_simplicial;
  Sparse m_pending; // analyzed, not yet factorized
#endif
  std::vector<int> m_ordering;
  double m_ordering_flops = 0, m_last_flops = 0;
  bool m_ok = false, m_analyzed = false;
  int m_computed = 0, m_kept = 0;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_SPARSE_CHOLESKY_H
