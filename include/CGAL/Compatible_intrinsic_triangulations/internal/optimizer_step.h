// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_STEP_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_STEP_H

// One step of the optimizer (paper Sec. 6.2): the derivatives and the preconditioner, the
// direction of the current Laplacian weight from one factorization and those of the neighbouring
// weights from shifted solves, the line searches (in parallel with several threads, the result
// independent of their number), and the acceptance of the best. Member functions of Optimizer
// (internal/optimizer.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Cit>
bool Optimizer<Cit>::step(bool first_order, double& wL, double& step_size) {
  Step_work s;
  s.first_order = first_order;
  s.wL = wL;
  // the system K0 = Hs + wL P of the second-order direction: its pattern is known before P's
  // values (P's pattern is kept), so that the pattern and its symbolic analysis are prepared
  // with the derivatives, beside the overlay (for the edge images of the preconditioner); all
  // of them only read the CIT
  s.with_system = !first_order;
  s.with_P = s.with_system && wL != 0;
  auto t = std::chrono::steady_clock::now();
  compute_step_derivatives(s);
  m_stage_seconds[0] += Cit_core<LK>::seconds_since(t);
  s.E0 = m_cit.energy();
  if(first_order || wL == 0)
    s.ls = {0};
  else
    s.ls = {-1, 0, 1};
  s.searches.resize(s.ls.size());
  s.usable.assign(s.ls.size(), 0);
  for(std::size_t q = 0; q < s.ls.size(); ++q)
    if(s.ls[q] == 0)
      s.middle = q;
    else
      s.others.push_back(q);
  t = std::chrono::steady_clock::now();
  current_weight_direction(s);
  m_stage_seconds[1] += Cit_core<LK>::seconds_since(t);
  // the maximum step is carried between steps as the largest displacement of an image
  // (s d_max, on the surfaces scaled to area 1), so that it does not depend on the scale of
  // the direction; after a start or a mode switch it is 0.01 (the paper's s = 0.01 / d_max)
  if(m_smax <= 0)
    m_smax = 0.01;
  t = std::chrono::steady_clock::now();
  Trial_cits_loan loan(s.searches, m_spare_cits, m_cit);
  run_line_searches(s);
  m_stage_seconds[2] += Cit_core<LK>::seconds_since(t);
  return accept_best_search(s, wL, step_size);
}

template <class Cit>
void Optimizer<Cit>::prepare_system(Step_work& s) {
  s.terms.assign(1, &s.D.hessian);
  s.weights.assign(1, 1.0);
  double w = 1;
  for(const History_entry& h : m_history) {
    w *= 0.5;
    s.terms.push_back(&h.hessian);
    s.weights.push_back(w);
  }
  if(s.with_P) {
    s.terms.push_back(&m_assembler.pattern());
    s.weights.push_back(s.wL);
  }
  m_system.set_terms(s.terms);
  s.analyzed = m_cholesky.analyze(m_system.pattern());
  if(s.with_P)
    s.terms.back() = &m_P;
}

template <class Cit>
void Optimizer<Cit>::compute_step_derivatives(Step_work& s) {
  run_beside(
      m_set.threads > 1,
      [&] {
        compute_map_derivatives(m_cit.core(), m_set.hessian_projection_value, s.D, m_set.threads);
        if(s.with_system) {
          if(s.with_P) // the layout for edge images (the overlay is being built)
            set_preconditioner_layout(s.D, true, s.layout);
          prepare_system(s);
        }
      },
      [&] { (void)m_cit.overlay_edge_images(); });
  m_fixed = s.D.fixed;
  s.x = images(m_cit);
  build_preconditioner(s.D, s.x, s.layout);
  // without edge images (a failed overlay) P has another pattern than the one prepared
  if(s.with_P && m_cit.overlay_edge_images().error != OK)
    prepare_system(s);
}

template <class Cit>
template <class Dense>
Dense Optimizer<Cit>::solve_with_factor(Step_work& s, const Dense& b) {
  if(!s.factorized)
    return Dense();
  Dense r = s.use_fallback ? Dense(s.fallback.solve(b)) : Dense(m_cholesky.solve(b));
  if(s.use_fallback && s.fallback.info() != Eigen::Success)
    r.resize(0, b.cols());
  return r;
}

template <class Cit>
void Optimizer<Cit>::finish_direction(Step_work& s, std::size_t q) const {
  Search& w = s.searches[q];
  s.usable[q] = 0;
  const Eigen::VectorXd& g = s.D.gradient;
  if(w.d.size() != g.size() || !w.d.allFinite())
    return;
  const int nk = m_n[0] + m_n[1];
  for(int k = 0; k < nk; ++k)
    if(m_fixed[k])
      w.d[2 * k] = w.d[2 * k + 1] = 0;
  w.slope = g.dot(w.d);
  s.usable[q] = w.slope < 0 && s.consistent;
}

// the direction of l = 0 from one factorization of K0 = H + wL P per step (the pattern changes
// with the intrinsic connectivity at every step, so that only the fill-reducing ordering is
// kept). With history, a direction that is not a descent direction for the current energy
// clears the history (as the reference).
template <class Cit>
void Optimizer<Cit>::current_weight_direction(Step_work& s) {
  const Eigen::VectorXd& g = s.D.gradient;
  for(bool first_round = true;; first_round = false) {
    if(!first_round && s.with_system)
      prepare_system(s); // without the history
    smoothed_gradient(s.D, s.gs);
    s.consistent = g.dot(s.gs) >= 0;
    Search& w = s.searches[s.middle];
    if(s.first_order) {
      w.d = -s.gs;
    } else {
      s.K0 = &m_system.evaluate(s.terms, s.weights);
      // a worn kept ordering (the factorization costs noticeably more than with a fresh one)
      // is replaced for the next steps by one computed beside the numeric factorization
      Sparse_cholesky_with_kept_ordering::Ordering fresh;
      const bool with_values = s.analyzed && m_cholesky.set_values(*s.K0);
      const bool worn = with_values && m_cholesky.ordering_is_worn();
      run_beside(
          m_set.threads > 1 && worn,
          [&] { s.factorized = with_values && m_cholesky.factorize_analyzed(); },
          [&] {
            if(worn)
              fresh = m_cholesky.compute_ordering();
          });
      if(!fresh.permutation.empty())
        m_cholesky.set_ordering(std::move(fresh.permutation), fresh.flops);
      s.use_fallback = false;
      if(!s.factorized && Sparse_cholesky_with_kept_ordering::is_cholmod) {
        // Eigen's LDL^T where CHOLMOD's LL^T fails (without CHOLMOD it was that already)
        s.fallback.compute(*s.K0);
        s.factorized = s.use_fallback = s.fallback.info() == Eigen::Success;
      }
      w.d = solve_with_factor(s, Eigen::VectorXd(-s.gs));
    }
    s.d0 = w.d; // before finish_direction() sets the fixed variables
    finish_direction(s, s.middle);
    if(s.usable[s.middle] || m_history.empty())
      break;
    m_history.clear();
    ++m_history_resets;
  }
}

// the other Laplacian weights: K = K0 + c P is close to K0, so that the solutions of the
// shifted systems are found in a small space built with the factorization of K0, the same for
// every shift (shifted_solutions(); conjugate gradients preconditioned with the factorization
// reach the same solutions with one solve per weight and iteration)
template <class Cit>
void Optimizer<Cit>::other_weight_directions(Step_work& s) {
  const Eigen::Index m = Eigen::Index(s.others.size());
  std::vector<double> c(s.others.size());
  for(std::size_t j = 0; j < s.others.size(); ++j) {
    s.searches[s.others[j]].d.resize(0);
    c[j] = s.wL * (std::pow(m_set.laplacian_weight_factor, s.ls[s.others[j]]) - 1);
  }
  if(s.factorized && m > 0 && s.d0.size() == s.gs.size()) {
    Eigen::MatrixXd X;
    const std::vector<char> ok = shifted_solutions(
        *s.K0, m_P, Eigen::VectorXd(-s.gs), s.d0, c,
        [&](const Eigen::VectorXd& v) { return solve_with_factor(s, v); }, 1e-12, 20, X);
    for(Eigen::Index j = 0; j < m; ++j) {
      Search& w = s.searches[s.others[j]];
      if(ok[j]) {
        w.d = X.col(j);
      } else {
        // far from l = 0 (should not happen): factorize this matrix too
        Eigen::SimplicialLDLT<Sparse> own(Sparse(*s.K0 + c[j] * m_P));
        w.d = own.solve(-s.gs);
        if(own.info() != Eigen::Success)
          w.d.resize(0);
      }
    }
  }
  for(std::size_t q : s.others)
    finish_direction(s, q);
}

template <class Cit>
void Optimizer<Cit>::run_line_searches(Step_work& s) {
  auto run_search = [&](std::size_t q) {
    Search& w = s.searches[q];
    if(!s.usable[q])
      return;
    const double m = max_tangent_length(w.d);
    w.smax = m > 0 ? m_smax / m : 1;
    w.E0 = s.E0;
    line_search(w, s.x, s.E0);
  };
  // the other Laplacian weights at the step of the current one: their directions differ
  // little (the energies at a common step agree to about 1e-6), so that one build each tells
  // which weight is best
  auto run_at_step = [&](std::size_t q, const Search& reference) {
    Search& w = s.searches[q];
    if(!s.usable[q])
      return;
    const double m = max_tangent_length(w.d);
    const double s_ref = reference.s;
    w.E0 = s.E0;
    const double E = trial(w, s.x, s_ref);
    if(armijo(w, s.E0, s_ref, E)) {
      keep(w);
      w.s = s_ref;
      w.E = E;
      w.ok = true;
      // the same largest displacement as the reference search
      w.smax = m > 0 ? reference.smax * max_tangent_length(reference.d) / m : reference.smax;
    }
  };
  // with several threads the searches (or the builds at a common step) run in their own
  // threads and the CIT builds share `threads` slots: when one search ends, the others use
  // its slot, and a build with a second free slot processes the two models at once (each
  // search is sequential and the best is chosen after all of them, so the result does not
  // depend on the number of threads)
  Build_slots slots(m_set.threads);
  if(m_set.threads > 1)
    for(Search& w : s.searches)
      w.slots = &slots;
  // runs run(q) for every q of `which`, in parallel with several threads
  auto run_all = [&](const std::vector<std::size_t>& which, const auto& run) {
    std::function<void(std::size_t)> from = [&](std::size_t k) {
      if(k + 1 == which.size())
        run(which[k]);
      else if(k < which.size())
        run_beside(
            m_set.threads > 1, [&] { run(which[k]); }, [&] { from(k + 1); });
    };
    from(0);
  };
  if(m_set.search_every_laplacian_weight || s.others.empty()) {
    other_weight_directions(s);
    std::vector<std::size_t> all(s.ls.size());
    for(std::size_t q = 0; q < s.ls.size(); ++q)
      all[q] = q;
    run_all(all, run_search);
  } else {
    // the other directions are solved while the l = 0 search runs (without a build slot of
    // their own: two solves with the factor take a fraction of one build, and holding a slot
    // would keep the search's first builds on one thread)
    run_beside(
        m_set.threads > 1, [&] { run_search(s.middle); }, [&] { other_weight_directions(s); });
    if(s.searches[s.middle].ok) {
      // the builds of the usable weights start together
      const bool side_by_side = std::count_if(s.others.begin(), s.others.end(),
                                              [&](std::size_t o) { return s.usable[o] != 0; }) > 1;
      for(std::size_t q : s.others)
        s.searches[q].one_slot = side_by_side;
      run_all(s.others, [&](std::size_t q) { run_at_step(q, s.searches[s.middle]); });
    } else { // no step along the current weight's direction: full searches for the others
      run_all(s.others, run_search);
    }
  }
  for(Search& w : s.searches)
    w.slots = nullptr; // the slots end here
}

template <class Cit>
bool Optimizer<Cit>::accept_best_search(Step_work& s, double& wL, double& step_size) {
  int best = -1;
  for(std::size_t q = 0; q < s.ls.size(); ++q) {
    m_builds += s.searches[q].builds;
    m_failed_builds += s.searches[q].failed_builds;
    m_incremental_trials += s.searches[q].incremental;
    m_partial_trials += s.searches[q].partial;
    m_in_place_over_rebuilt += s.searches[q].in_place_over_rebuilt;
    if(s.searches[q].ok && (best < 0 || s.searches[q].E < s.searches[best].E))
      best = int(q);
  }
  if(best < 0)
    return false;
  const auto t = std::chrono::steady_clock::now();
  const Search& w = s.searches[best];
  // the history gains the current derivatives and moves with the images
  std::vector<double> rotation;
  if(m_set.temporal_smoothing && m_set.history_size > 0) {
    displace(s.x, w.d, w.s, m_moved, &rotation);
    m_history.push_front(History_entry{s.D.gradient, s.D.hessian});
    while(int(m_history.size()) > m_set.history_size)
      m_history.pop_back();
  }
  m_cit = *w.kept;
  if(!m_history.empty())
    transport_history(s.x, rotation);
  m_stage_seconds[3] += Cit_core<LK>::seconds_since(t);
  m_smax = w.smax * max_tangent_length(w.d);
  step_size = w.s;
  if(!s.first_order)
    wL *= std::pow(m_set.laplacian_weight_factor, s.ls[best]);
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_STEP_H
