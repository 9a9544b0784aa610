// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZATION_SETTINGS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZATION_SETTINGS_H

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// describes one accepted step of `optimize()` (row 0 of
/// a report is the initial state).
struct Optimization_step
{
  int step = 0;                ///< 0 for the initial state, then 1, 2, ...
  double energy = 0;           ///< the energy after the step
  double step_size = 0;        ///< the accepted step size `s` (0 for row 0)
  bool first_order = false;    ///< whether the step was taken in first-order mode
  double laplacian_weight = 0; ///< `wL` after the step
  int cit_builds = 0;          ///< CITs built to find this step (line-search trials)
  /// whether the CIT after the step has energy flips (see
  /// `Optimization_settings::final_energy_flip_margin`)
  bool energy_flips = false;
  double seconds = 0; ///< time since the start of `optimize()`
};

/// \ingroup PkgCITRef
/// holds the knobs of `optimize()` (paper Sec. 6). The
/// defaults are those of the reference implementation except `initial_laplacian_weight`,
/// `search_every_laplacian_weight` and `final_energy_flip_margin` (the reference has no energy
/// flips); 1e9, true and -1 give its behaviour.
struct Optimization_settings
{
  /// the largest number of accepted steps; negative: until converged
  int max_steps = -1;
  /// a step lowering the energy by at most this value counts as unsuccessful for the stopping
  /// rule (it is still accepted): the optimizer switches between second- and first-order mode
  /// after an unsuccessful step and stops when neither mode makes a successful step
  double energy_decrease_threshold = 1e-5;
  /// the Armijo constant of the backtracking line search
  double armijo = 1e-6;
  /// the initial weight `wL` of the Laplacian preconditioner (paper Eq. 3). Both surfaces are
  /// scaled to area 1, so that 1 balances the Hessian and the Laplacian term whatever the size
  /// of the meshes. The reference implementation starts at 1e9: then the first hundred steps
  /// or so are nearly pure Laplacian smoothing (`wL` falls by at most `laplacian_weight_factor`
  /// per step), which converges far more slowly (see the manual).
  double initial_laplacian_weight = 1;
  /// each second-order step tries `wL * factor^l` for l = -1, 0, 1 and keeps the best
  double laplacian_weight_factor = 1.2;
  /// true: a full line search (maximum step, then backtracking) along each of the three
  /// directions, as the reference implementation does; false: the full search along the
  /// direction of the current weight (l = 0), the two others built at the step it accepts
  /// (two CIT builds instead of two searches: the three directions differ little), with full
  /// searches for them only when the l = 0 search finds no step
  bool search_every_laplacian_weight = false;
  /// the connectivity phase (a departure from the paper, see the manual): when the optimization
  /// converges with a CIT whose connectivity is the paper's (max-min-angle flips only,
  /// `Initialization_options::energy_flip_margin` negative), the CIT is rebuilt from the same
  /// images with energy-lowering flips of this relative margin and the optimization goes on
  /// with them until it converges again. The energy jumps where the max-min-angle connectivity
  /// changes, and the first convergence is at such a jump; the energy flips lower the energy
  /// of the same images and let the steps go on. Negative: stop at the first convergence.
  double final_energy_flip_margin = 1e-9;
  /// the factor by which the maximum step grows or shrinks while it is searched
  double max_step_factor = 1.2;
  /// the factor by which a step is shortened while the Armijo condition fails
  double backtracking_factor = 0.8;
  /// negative eigenvalues of the per-face Hessians are replaced by this value
  double hessian_projection_value = 1e-10;
  /// an image whose smallest barycentric coordinate falls below this value after a step is
  /// moved onto the edge (as the reference does when it loads images)
  double snap_threshold = 0.005;
  /// temporal smoothing (paper Sec. 6.2): the descent direction uses the gradient and Hessian
  /// summed with those of the last `history_size` accepted steps, weighted 1/2, 1/4, ...,
  /// transported to the current frames along the paths the images travelled. The history is
  /// cleared whenever it would give a direction that is not a descent direction.
  bool temporal_smoothing = true;
  /// the number of previous steps in the temporal smoothing
  int history_size = 5;
  /// when the CIT of a line-search trial cannot be built from its images, move the images
  /// inside the current CIT instead (every image relocated within the star of its vertex, the
  /// connectivity kept, then max-min-angle flips; see the manual): the trial is feasible if
  /// every triangle stays positively oriented on both surfaces. Small steps are then always
  /// feasible, so that the line search does not die where the construction from scratch
  /// fails for every step size. Also when a trial's CIT builds but its energy is not below the
  /// current one, the images are moved inside the current CIT as well and the lower energy
  /// kept: a rebuilt CIT can have another connectivity than the current one (reached by such
  /// moves, or by energy flips in place), whose energy then need not approach the current
  /// energy as the step shrinks, and no step, however small, would meet the sufficient
  /// decrease. false: trials are built from scratch only (the reference)
  bool incremental_trials = true;
  /// the largest number of CITs built in one line search before it gives up
  int max_line_search_trials = 200;
  /// the number of threads: the per-face derivatives, the overlay and the two sides of the
  /// preconditioner, the CIT builds of the line searches (which share this many slots; a
  /// build with a second free slot processes both models at once) and the directions of the
  /// other Laplacian weights beside the l = 0 search run in parallel; the results do not
  /// depend on this number
  int threads = 1;
  /// if not empty, the whole optimizer state is saved to this file every
  /// `checkpoint_interval` accepted steps and when the optimization stops (written to a
  /// temporary file first, then renamed over the old one, so that a crash never leaves a
  /// broken checkpoint)
  std::string checkpoint_file;
  /// accepted steps between two checkpoints
  int checkpoint_interval = 1;
  /// if not empty, the optimization continues from this checkpoint (written by a run on the
  /// same two meshes): the CIT is rebuilt from the saved images, which gives the same CIT, and
  /// the optimizer state is restored, so that the continued run takes exactly the steps the
  /// uninterrupted one would have taken. `max_steps` counts the steps of both runs together.
  std::string resume_file;
  /// called after every accepted step (and with row 0 before the first); returning `false`
  /// stops the optimization after that step
  std::function<bool(const Optimization_step&)> callback;
};

/// \ingroup PkgCITRef
/// is the outcome of `optimize()`: `error` is `OK` when the run stopped by one of its rules
/// (`stop_reason`), `ERROR_NOT_COMPATIBLE` if there was no valid CIT to start from,
/// `ERROR_INVALID_CHECKPOINT` if the checkpoint to resume from could not be read or does not fit,
/// `ERROR_CANNOT_WRITE_FILE` if a checkpoint could not be written (the steps taken until then are
/// kept). `message` is a readable summary.
struct Optimization_report : Outcome
{
  /// why a run without error stopped
  enum Stop_reason {
    STOPPED_BY_ERROR, ///< the run ended with `error` (or did not start)
    CONVERGED,        ///< neither mode found a step lowering the energy by more than the threshold
    MAX_STEPS,        ///< `Optimization_settings::max_steps` steps were taken
    CANCELLED         ///< the callback returned `false`
  };
  Stop_reason stop_reason = STOPPED_BY_ERROR; ///< why it stopped
  /// with `CONVERGED`: the last attempt of each mode found no step at all (every trial either
  /// could not be built or did not lower the energy enough), instead of a step that lowered the
  /// energy by less than `Optimization_settings::energy_decrease_threshold`. At an exact minimum
  /// that is expected; elsewhere the run ended in a trap (the step size collapsed), not because
  /// the energy stopped decreasing. Counted since the run (or its resumption) started; always
  /// `false` with any other stop reason.
  bool stalled = false;
  int steps = 0;         ///< accepted steps
  int mode_switches = 0; ///< switches between second- and first-order mode
  int cit_builds = 0;    ///< CITs built in total
  /// of `cit_builds`: the trials whose CIT could not be built (infeasible steps)
  int failed_cit_builds = 0;
  /// of `cit_builds`: trials whose images moved inside the current CIT
  /// (`Optimization_settings::incremental_trials`), because no CIT could be built from them or
  /// because the one built had a higher energy than both the current CIT and the moved one
  int incremental_cit_trials = 0;
  /// of `incremental_cit_trials`: trials in which some images could not reach their targets
  /// and stayed behind (partial steps, taken only while the step is shortened)
  int partial_cit_trials = 0;
  /// of `incremental_cit_trials`: trials whose CIT did build, but with an energy not below the
  /// current one and above that of the images moved inside the current CIT
  int in_place_over_rebuilt_trials = 0;
  double seconds = 0;     ///< total time
  int history_resets = 0; ///< times the temporal-smoothing history was cleared
  /// frame transports (of the preconditioner along the input edges' images, or of the history
  /// along an image's path) that could not be followed and fell back to the identity
  int transport_failures = 0;
  /// seconds spent in this run on the derivatives and the preconditioner
  double derivative_seconds = 0;
  /// seconds spent on the descent directions (factorization and solves)
  double direction_seconds = 0;
  /// seconds spent in the line searches (CIT builds), wall time
  double line_search_seconds = 0;
  /// seconds spent on the temporal transport of the history
  double transport_seconds = 0;
  /// the number of accepted steps after which the CIT was rebuilt with energy flips (see
  /// `Optimization_settings::final_energy_flip_margin`), -1 if it was not
  int energy_flips_from_step = -1;
  /// the energy at that point, before the rebuild (the result with the paper's connectivity);
  /// NaN if there was no rebuild
  double energy_before_energy_flips = std::numeric_limits<double>::quiet_NaN();
  std::vector<Optimization_step> rows; ///< row 0: initial state, then one per accepted step
};

/// \ingroup PkgCITRef
/// returns a readable name of a stop reason.
inline const char* to_string(Optimization_report::Stop_reason s) {
  switch(s) {
  case Optimization_report::STOPPED_BY_ERROR:
    return "stopped_by_error";
  case Optimization_report::CONVERGED:
    return "converged";
  case Optimization_report::MAX_STEPS:
    return "max_steps";
  case Optimization_report::CANCELLED:
    return "cancelled";
  }
  return "unknown";
}

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_OPTIMIZATION_SETTINGS_H
