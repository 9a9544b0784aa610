// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRIALS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRIALS_H

// Trials of a step (paper Sec. 6.2: a step is feasible when a CIT can still be built): the
// displacement of the images along a direction on their surfaces, snapping near edges, the trial
// CIT (rebuilt, or moved incrementally inside the current one), the backtracking line search with
// its Armijo test, and the switch to energy-lowering flips. Member functions of Optimizer
// (internal/optimizer.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Cit>
bool Optimizer<Cit>::switch_to_energy_flips(State& st, Optimization_report& report) {
  if(m_set.final_energy_flip_margin < 0 || m_cit.initialization_options().energy_flip_margin >= 0)
    return false;
  Initialization_options o = m_cit.initialization_options();
  o.energy_flip_margin = m_set.final_energy_flip_margin;
  o.threads = std::min(2, std::max(1, m_set.threads));
  o.patch_repair_rounds = 0; // the images are the optimizer's own
  const Images x = images(m_cit);
  Cit rebuilt(m_cit);
  if(rebuilt.initialize_from_points(x, o) != OK || !(rebuilt.energy() <= m_cit.energy())) {
    if(!m_set.incremental_trials)
      return false;
    // the images moved inside the CIT (incremental trials): a build from them can fail, or
    // give another connectivity; the same flips in place then
    rebuilt = m_cit;
    rebuilt.flip_to_lower_energy_in_place(o.energy_flip_margin);
    if(!(rebuilt.energy() <= m_cit.energy()))
      return false;
  }
  report.energy_flips_from_step = report.steps;
  report.energy_before_energy_flips = m_cit.energy();
  m_cit = std::move(rebuilt);
  st.first_order = false;
  st.successes = 0;
  st.successes_before = 1;
  m_smax = -1;
  m_history.clear(); // gradients and Hessians of the other connectivity
  return true;
}

template <class Cit>
bool Optimizer<Cit>::face_frame_rotation(const Tri& S, int F, int G, double& angle) {
  if(F == G) {
    angle = 0;
    return true;
  }
  const int E = S.shared_input_edge(F, G);
  if(E == null_index)
    return false;
  angle = S.edge_to_face_angle(E, G, S.face_to_edge_angle(F, E, 0.0));
  return true;
}

template <class Cit>
bool Optimizer<Cit>::displace(const Images& x,
                              const Eigen::VectorXd& d,
                              double s,
                              Images& out,
                              std::vector<double>* rotation,
                              bool snap) const {
  out = x;
  if(rotation)
    rotation->assign(m_n[0] + m_n[1], 0.0);
  for(int side = 0; side < 2; ++side) {
    const Tri& Q = m_cit.core().tri[1 - side];
    const Triangulation& I = Q.input();
    for(int i = 0; i < m_n[side]; ++i) {
      const int k = side == 0 ? i : m_n[0] + i;
      if(m_fixed[k])
        continue;
      const int r = dof(side, i);
      const Eigen::Vector2d v = m_S_unscaled[k] * (s * Eigen::Vector2d(d[r], d[r + 1]));
      const double len = v.norm();
      const Surface_point& p = x[side][i];
      Surface_point q = p;
      // the direction of travel in the frame of the current face of the image
      int face = variable_face(I, p);
      double turn = 0;
      if(len > 0) {
        const double a_start = std::atan2(v[1], v[0]);
        const double angle = p.is_edge() ? Q.face_to_edge_angle(face, p.element, a_start) : a_start;
        const Trace_result tr = Q.trace_on_input(p, angle, len);
        q = tr.end;
        if(q.is_vertex() || !q.is_finite())
          return false;
        face = variable_face(I, q);
        const double a_end = q.is_edge() ? Q.edge_to_face_angle(q.element, face, tr.arrival_angle)
                                         : tr.arrival_angle;
        turn = a_end - a_start;
      }
      if(!(snap ? snap_near_edge(I, q) : reduce_off_vertex(I, q)))
        return false;
      if(rotation) {
        double across = 0;
        if(face_frame_rotation(Q, face, variable_face(I, q), across))
          turn += across;
        (*rotation)[k] = turn;
      }
      out[side][i] = q;
    }
  }
  return true;
}

template <class Cit>
bool Optimizer<Cit>::snap_near_edge(const Triangulation& I, Surface_point& q) const {
  if(q.is_face()) {
    int smallest = 0;
    for(int c = 1; c < 3; ++c)
      if(q.coordinates[c] < q.coordinates[smallest])
        smallest = c;
    if(q.coordinates[smallest] < m_set.snap_threshold) {
      q.coordinates[smallest] = 0;
      const double sum = q.coordinates[0] + q.coordinates[1] + q.coordinates[2];
      for(double& c : q.coordinates)
        c /= sum;
    }
  }
  return reduce_off_vertex(I, q);
}

template <class Cit>
bool Optimizer<Cit>::snap_near_edges(Images& y) const {
  for(int side = 0; side < 2; ++side) {
    const Triangulation& I = m_cit.core().tri[1 - side].input();
    for(int i = 0; i < m_n[side]; ++i)
      if(!m_fixed[side == 0 ? i : m_n[0] + i] && !snap_near_edge(I, y[side][i]))
        return false;
  }
  return true;
}

template <class Cit>
double Optimizer<Cit>::trial(
    Search& w, const Images& x, double s, bool allow_partial, bool* partial) const {
  if(partial)
    *partial = false;
  // a slot for the build, and a second one if free (the build then processes the two models
  // at once where it can: the result is the same)
  const Slot_holder slot(w.slots, !w.one_slot);
  // the images moved, then snapped near edges for the build (the incremental trial takes
  // them unsnapped, see below)
  Images moved, y;
  if(!displace(x, w.d, s, moved, nullptr, false))
    return std::numeric_limits<double>::infinity();
  y = moved;
  if(!snap_near_edges(y))
    return std::numeric_limits<double>::infinity();
  ++w.builds;
  Initialization_options options = m_cit.initialization_options();
  options.threads = slot.has_second() ? 2 : 1;
  options.patch_repair_rounds = 0; // a trial's images are the line search's, not to repair
  if(w.trial->initialize_from_points(y, options) == OK) {
    const double E = w.trial->energy();
    if(!m_set.incremental_trials || E < w.E0)
      return E;
    // The rebuild does not lower the energy. Its connectivity can differ from the current
    // CIT's (one reached by incremental trials or by energy flips in place), so that its energy
    // need not tend to w.E0 as s tends to 0, and no step would then be accepted however small:
    // the images moved inside the current CIT, whose energy does, are tried too.
    if(!w.moved_in_place)
      w.moved_in_place = std::make_unique<Cit>(m_cit);
    else
      *w.moved_in_place = m_cit;
    int held = 0;
    if(w.moved_in_place->relocate_images_from_points(moved, &held) == OK &&
       (held == 0 || allow_partial) && w.moved_in_place->energy() < E)
    {
      std::swap(w.trial, w.moved_in_place);
      ++w.incremental;
      ++w.in_place_over_rebuilt;
      if(held > 0) {
        ++w.partial;
        if(partial)
          *partial = true;
      }
      return w.trial->energy();
    }
    return E;
  }
  if(m_set.incremental_trials) {
    // the images moved inside the current CIT, its connectivity kept. They are not snapped
    // onto input edges: the snap makes images written and read back build the same CIT,
    // which a CIT reached this way need not be anyway, and an image snapped onto an edge of
    // its vertex's star could not move there
    *w.trial = m_cit;
    int held = 0;
    if(w.trial->relocate_images_from_points(moved, &held) == OK && (held == 0 || allow_partial)) {
      ++w.incremental;
      if(held > 0) {
        ++w.partial;
        if(partial)
          *partial = true;
      }
      return w.trial->energy();
    }
  }
  ++w.failed_builds;
  return std::numeric_limits<double>::infinity();
}

template <class Cit>
void Optimizer<Cit>::keep_growing(Search& w, double E0, double s, double E) const {
  keep(w);
  if(w.best && armijo(w, E0, s, E) && E < w.best_E) {
    std::swap(w.trial, w.best);
    w.best_s = s;
    w.best_E = E;
  }
}

template <class Cit>
double Optimizer<Cit>::max_tangent_length(const Eigen::VectorXd& d) const {
  double m = 0;
  for(int k = 0; k < m_n[0] + m_n[1]; ++k)
    if(!m_fixed[k])
      m = std::max(m, (m_S[k] * Eigen::Vector2d(d[2 * k], d[2 * k + 1])).norm());
  return m;
}

template <class Cit>
void Optimizer<Cit>::line_search(Search& w, const Images& x, double E0) const {
  const double factor = m_set.max_step_factor;
  const double dnorm = w.d.norm();
  double s = w.smax;
  // the first trial is also the first of the downward search: a partial step ends it
  bool partial = false;
  double E = trial(w, x, s, true, &partial);
  int budget = m_set.max_line_search_trials;
  if(!std::isfinite(E) || partial) { // down to the largest feasible step
    while(--budget > 0 && !std::isfinite(E)) {
      s /= factor;
      if(s * dnorm < 1e-30)
        return;
      E = trial(w, x, s, true);
    }
    if(!std::isfinite(E))
      return;
    keep(w);
    w.smax = s;
  } else {
    keep(w);
    w.smax = s;
    while(--budget > 0) { // up to the largest feasible step
      const double E2 = trial(w, x, s * factor);
      if(!std::isfinite(E2))
        break;
      keep_growing(w, E0, s, E);
      s *= factor;
      E = E2;
    }
    w.smax = s;
    if(!armijo(w, E0, s, E) && std::isfinite(w.best_E)) { // the growth's best step
      std::swap(w.kept, w.best);
      w.s = w.best_s;
      w.E = w.best_E;
      w.ok = true;
      return;
    }
  }
  // backtracking; the first candidate is the largest feasible step, already built (kept)
  double prev_E = std::numeric_limits<double>::quiet_NaN();
  for(; budget > 0; --budget) {
    if(armijo(w, E0, s, E)) {
      w.s = s;
      w.E = E;
      w.ok = true;
      return;
    }
    if(std::isfinite(E) && E == prev_E)
      return; // no change any more
    double next = m_set.backtracking_factor * s;
    if(std::isfinite(E)) {
      prev_E = E;
      // minimizer of q(t) = E0 + slope t + c t^2 with q(s) = E
      const double c = (E - E0 - w.slope * s) / (s * s);
      if(c > 0)
        next = std::max(0.1 * s, std::min(next, -w.slope / (2 * c)));
    }
    s = next;
    if(s * dnorm < 1e-30)
      return;
    E = trial(w, x, s, true);
    if(std::isfinite(E))
      keep(w);
  }
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_TRIALS_H
