// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H

// The map optimizer of paper Sec. 6 (second-order steps preconditioned by a connection
// Laplacian, line search where a step is feasible when a CIT can be built, first-order
// fallback at local minima). See the manual for the choices where it departs from the
// reference implementation.
//
// This header holds the class and the run; the member functions of one step
// (optimizer_step.h), of its trials and line search (optimizer_trials.h), of the
// preconditioner (optimizer_preconditioner.h), of the history transport (optimizer_transport.h)
// and of the checkpoint format (optimizer_checkpoint.h) are defined in headers of their own,
// included at the end of this one.

#include <CGAL/Compatible_intrinsic_triangulations/Optimization_settings.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/checksum.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/map_derivatives.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/parallel.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/shifted_solve.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/sparse_blocks.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/sparse_cholesky.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

inline Eigen::Matrix2d rotation_2(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

template <class Cit>
class Optimizer
{
  typedef typename Cit::Signpost::Layout LK;
  typedef Signpost_core<LK> Tri;
  typedef Eigen::SparseMatrix<double> Sparse;

public:
  /// vertex images: of A's vertices on B, of B's vertices on A
  typedef std::array<std::vector<Surface_point>, 2> Images;

  Optimizer(Cit& cit, const Optimization_settings& settings)
    : m_cit(cit)
    , m_set(settings) {}

  Optimization_report run() {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    Optimization_report report;
    State st;
    if(!start_run(st, report, t0))
      return report;
    const double seconds_before = report.rows.back().seconds;
    double& wL = st.wL;
    bool& first_order = st.first_order;
    int& successes = st.successes;
    int& successes_before = st.successes_before;
    int last_checkpoint = report.steps;
    auto checkpoint = [&]() {
      std::string error;
      if(m_set.checkpoint_file.empty() || save_checkpoint(m_set.checkpoint_file, st, report, error))
        return true;
      report.error = ERROR_CANNOT_WRITE_FILE;
      report.stop_reason = Optimization_report::STOPPED_BY_ERROR;
      report.message = error;
      return false;
    };
    bool checkpoint_failed = false;
    int rejected_in_a_row = 0; // attempts that found no step, since the last accepted one
    for(;;) {
      if(report.steps - last_checkpoint >= std::max(1, m_set.checkpoint_interval)) {
        last_checkpoint = report.steps;
        if(!checkpoint()) {
          checkpoint_failed = true;
          break;
        }
      }
      if(m_set.max_steps >= 0 && report.steps >= m_set.max_steps) {
        report.stop_reason = Optimization_report::MAX_STEPS;
        break;
      }
      const double E0 = m_cit.energy();
      m_builds = 0;
      m_failed_builds = 0;
      m_incremental_trials = 0;
      m_partial_trials = 0;
      m_in_place_over_rebuilt = 0;
      double step_size = 0;
      const bool accepted = step(first_order, wL, step_size);
      rejected_in_a_row = accepted ? 0 : rejected_in_a_row + 1;
      report.cit_builds += m_builds;
      report.failed_cit_builds += m_failed_builds;
      report.incremental_cit_trials += m_incremental_trials;
      report.partial_cit_trials += m_partial_trials;
      report.in_place_over_rebuilt_trials += m_in_place_over_rebuilt;
      if(accepted) {
        ++report.steps;
        Optimization_step r;
        r.step = report.steps;
        r.energy = m_cit.energy();
        r.step_size = step_size;
        r.first_order = first_order;
        r.laplacian_weight = wL;
        r.cit_builds = m_builds;
        r.energy_flips = m_cit.initialization_options().energy_flip_margin >= 0;
        r.seconds = seconds_before + elapsed();
        report.rows.push_back(r);
        if(m_set.callback && !m_set.callback(r)) {
          report.stop_reason = Optimization_report::CANCELLED;
          break;
        }
      }
      if(accepted && E0 - m_cit.energy() > m_set.energy_decrease_threshold) {
        ++successes;
        continue;
      }
      if(successes == 0 && successes_before == 0) {
        if(switch_to_energy_flips(st, report))
          continue;
        report.stop_reason = Optimization_report::CONVERGED;
        // this attempt and the previous mode's only one were both not successes
        report.stalled = rejected_in_a_row >= 2;
        break;
      }
      first_order = !first_order;
      ++report.mode_switches;
      successes_before = successes;
      successes = 0;
      m_smax = -1; // re-estimated for the new mode
    }
    report.derivative_seconds = m_stage_seconds[0];
    report.direction_seconds = m_stage_seconds[1];
    report.line_search_seconds = m_stage_seconds[2];
    report.transport_seconds = m_stage_seconds[3];
    report.history_resets = m_history_resets;
    report.transport_failures = m_transport_failures;
    if(checkpoint_failed)
      return report;
    if(last_checkpoint != report.steps && !checkpoint())
      return report;
    report.seconds = elapsed();
    report.message = std::string(to_string(report.stop_reason)) + " after " +
                     std::to_string(report.steps) + " steps, energy " +
                     std::to_string(m_cit.energy());
    return report;
  }

  /// testing hook: the images of the current CIT displaced by s d (d: two barycentric
  /// variables per input vertex, A then B) and the temporal transports T of the displacement
  /// (per input vertex, from the barycentric frame of its image to that of the moved image)
  bool displace_for_testing(const Eigen::VectorXd& d,
                            double s,
                            Images& moved,
                            std::vector<Eigen::Matrix2d>& T) {
    m_n = {{m_cit.triangulation(0).number_of_original_vertices(),
            m_cit.triangulation(1).number_of_original_vertices()}};
    Map_derivatives D;
    compute_map_derivatives(m_cit.core(), m_set.hessian_projection_value, D, m_set.threads);
    m_fixed = D.fixed;
    const Images x = images(m_cit);
    Preconditioner_layout layout;
    build_preconditioner(D, x, layout);
    std::vector<double> rotation;
    if(!displace(x, d, s, moved, &rotation))
      return false;
    T = transports(x, moved, moved, rotation);
    return true;
  }

private:
  // what the optimizer carries from one step to the next (besides the CIT and m_smax)
  struct State
  {
    double wL = 0;
    bool first_order = false;
    int successes = 0, successes_before = 1;
  };

  // ---------------------------------------------------------------- energy flips
  // At the first convergence with the paper's connectivity (no energy flips), rebuilds the CIT
  // from the same images with energy-lowering flips (Optimization_settings::
  // final_energy_flip_margin) and restarts the mode schedule: the trial CITs inherit the
  // option. Returns false (nothing changed) if the switch is off, was made already, or the
  // rebuild fails.
  bool switch_to_energy_flips(State& st, Optimization_report& report);

  // ---------------------------------------------------------------- state and checkpoints

  static constexpr int checkpoint_version = 9;

  typedef std::vector<std::pair<std::string, double>> Named_values;

  // What a run started from, written in its checkpoints; a run resumed from one must start
  // from the same, or it would not take the steps of the uninterrupted run.
  struct Input_fingerprint
  {
    std::string meshes;    // checksum of the two input meshes (connectivity and edge lengths)
    std::string images;    // checksum of the initial images; "-": no CIT when optimize() began
    Named_values settings; // the Optimization_settings that change the path
    Named_values initial_options; // the CIT's Initialization_options (but the threads)

    void write(std::ostream& os) const {
      os << "inputs meshes " << meshes << " images " << images << '\n';
      write_values(os, "settings", settings);
      write_values(os, "initial_options", initial_options);
    }
    bool read(std::istream& is) {
      std::string t1, t2, t3;
      return bool(is >> t1 >> t2 >> meshes >> t3 >> images) && t1 == "inputs" && t2 == "meshes" &&
             t3 == "images" && read_values(is, "settings", settings) &&
             read_values(is, "initial_options", initial_options);
    }
    // why a run that starts from `now` cannot resume from this; empty if it can. The images and
    // the initial options are compared only if both are known.
    std::string mismatch(const Input_fingerprint& now) const {
      std::string why;
      auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
      if(meshes != now.meshes)
        add("the meshes differ (the same vertex counts, but other connectivity or edge "
            "lengths)");
      if(images != "-" && now.images != "-" && images != now.images)
        add("the initial vertex images differ");
      const std::string s = differing_names(settings, now.settings);
      if(!s.empty())
        add("optimization settings differ (" + s + ")");
      if(!initial_options.empty() && !now.initial_options.empty()) {
        const std::string o = differing_names(initial_options, now.initial_options);
        if(!o.empty())
          add("CIT construction options differ (" + o + ")");
      }
      return why;
    }

  private:
    static void write_values(std::ostream& os, const char* tag, const Named_values& v) {
      os << tag << ' ' << v.size();
      for(const auto& nv : v) {
        os << ' ' << nv.first << ' ';
        write_hex(os, nv.second);
      }
      os << '\n';
    }
    static bool read_values(std::istream& is, const char* tag, Named_values& v) {
      std::string t;
      std::size_t n = 0;
      if(!(is >> t >> n) || t != tag || n > 100)
        return false;
      v.resize(n);
      for(auto& nv : v)
        if(!(is >> nv.first) || !read_hex(is, nv.second))
          return false;
      return true;
    }
    static std::string differing_names(const Named_values& a, const Named_values& b) {
      std::string names;
      for(const auto& x : a) {
        bool same = false;
        for(const auto& y : b)
          if(y.first == x.first)
            same = y.second == x.second || (std::isnan(y.second) && std::isnan(x.second));
        if(!same)
          names += (names.empty() ? "" : ", ") + x.first;
      }
      for(const auto& y : b) {
        bool found = false;
        for(const auto& x : a)
          found = found || x.first == y.first;
        if(!found)
          names += (names.empty() ? "" : ", ") + y.first;
      }
      return names;
    }
  };

  Input_fingerprint input_fingerprint() const;

  static void write_hex(std::ostream& os, double x);
  template <class T>
  static void write_raw(std::ostream& os, const T* data, std::size_t count) {
    os.write(reinterpret_cast<const char*>(data), std::streamsize(count * sizeof(T)));
  }
  template <class T>
  static bool read_raw(std::istream& is, T* data, std::size_t count);
  static bool read_hex(std::istream& is, double& x);

  // The whole state, in text with exact (hexadecimal) doubles, and two binary blocks; first
  // the fingerprints of what the run started from, last a checksum of all the bytes before it.
  // Version 8 (the first with the fingerprints and the checksum; earlier versions are refused).
  bool save_checkpoint(const std::string& file,
                       const State& st,
                       const Optimization_report& report,
                       std::string& error) const;

  bool load_checkpoint(const std::string& file,
                       State& st,
                       Optimization_report& report,
                       std::string& error);

  // ---------------------------------------------------------------- variables
  int dof(int side, int i) const { return 2 * (side == 0 ? i : m_n[0] + i); }

  // the images of the input vertices, from the current CIT
  Images images(const Cit& c) const {
    Images x;
    for(int s = 0; s < 2; ++s) {
      x[s].resize(m_n[s]);
      for(int i = 0; i < m_n[s]; ++i)
        x[s][i] = c.core().tri[1 - s].location(c.corresponding_vertex(s, i));
    }
    return x;
  }

  // the input face of Q in which the barycentric variables of image p live
  static int variable_face(const Triangulation& I, const Surface_point& p) {
    if(p.is_face())
      return p.element;
    if(p.is_edge())
      return I.face(2 * p.element);
    return null_index;
  }

  // ---------------------------------------------------------------- preconditioner
  // rotation of tangent frames from face F to face G of I across their common edge
  static bool cross_edge(const Tri& S, int F, int G, Eigen::Matrix2d& T);
  // from face F to face G around input vertex w, both ways, averaged
  static bool around_vertex(const Tri& S, int w, int F, int G, Eigen::Matrix2d& T);
  // tangent transport from face F_start to face F_end along a polyline of points of I
  static Eigen::Matrix2d transport_along(
      const Tri& S, const std::vector<Surface_point>& pts, int F_start, int F_end, bool& ok);

  // the edges of L (as pairs of variable vertices): the input edges of both sides whose ends
  // move, side 0's first (first_edge[s]: the first of side s, first_edge[2]: their number);
  // none without edge images; input_edge: the input edge of each
  struct Preconditioner_layout
  {
    std::vector<Bilaplacian_assembler::Edge> edges;
    std::array<int, 3> first_edge{{0, 0, 0}};
    std::vector<int> input_edge;
    bool prepared = false, with_images = false;
  };
  // sets `layout` for the current step, and the pattern of P for its edges (kept while they
  // and the fixed vertices stay the same)
  void set_preconditioner_layout(const Map_derivatives& D,
                                 bool have_images,
                                 Preconditioner_layout& layout);

  // S (metric), M (mass) and the preconditioner P = (S L)^T M (S L) + D of the current CIT;
  // the two sides (their own rows and columns) on two threads when there are several. P is
  // assembled into the pattern of the first step (see Bilaplacian_assembler): the input edges
  // and the fixed vertices do not change. `layout`: the one prepared for this step, if any (set
  // here otherwise, or if it was prepared for edge images the overlay could not give).
  void
  build_preconditioner(const Map_derivatives& D, const Images& x, Preconditioner_layout& layout);

  // ---------------------------------------------------------------- displacement and trials
  // the rotation angle from the frame of input face F to that of face G, equal to F or sharing
  // an edge with it; false otherwise
  static bool face_frame_rotation(const Tri& S, int F, int G, double& angle);

  // the images moved by s * d; false if an image would land on an input vertex. If `rotation`
  // is not null, it receives per input vertex the angle by which the geodesic along which the
  // image moved turns tangent vectors from the frame of its old variable face to that of its
  // new one (the parallel transport of temporal smoothing).
  bool displace(const Images& x,
                const Eigen::VectorXd& d,
                double s,
                Images& out,
                std::vector<double>* rotation = nullptr,
                bool snap = true) const;

  // q reduced to its simplest element; false if that is an input vertex (or q is not finite)
  static bool reduce_off_vertex(const Triangulation& I, Surface_point& q) {
    q = Tri::reduce(I, q);
    return !q.is_vertex() && q.is_finite();
  }
  // snaps a near-edge image onto the edge, as the reference does when it reads images, so that
  // images written and read back give the same CIT; then reduce_off_vertex()
  bool snap_near_edge(const Triangulation& I, Surface_point& q) const;
  // displace(snap = false) followed by this gives displace(snap = true)
  bool snap_near_edges(Images& y) const;

  // the state of one line search: two CIT objects used in turn (the last feasible trial and
  // the next one), the maximum step and the number of CITs built
  struct Search
  {
    std::unique_ptr<Cit> trial, kept;
    // the images moved inside the current CIT beside a rebuild that did not lower the energy
    // (see trial), allocated on first use
    std::unique_ptr<Cit> moved_in_place;
    double E0 = std::numeric_limits<double>::infinity(); // the energy of the current CIT
    // the growth's lowest-energy trial that met the Armijo condition, before the largest
    // feasible step (see line_search)
    std::unique_ptr<Cit> best;
    double best_s = 0, best_E = std::numeric_limits<double>::infinity();
    double smax = 0;
    int builds = 0;
    int failed_builds = 0;         // of builds: no CIT
    int in_place_over_rebuilt = 0; // of incremental: a CIT was built too, with a higher energy
    int incremental = 0; // of builds: the images moved in the current CIT instead (not built, or
                         // built with a higher energy)
    int partial = 0;     // of incremental: some images held back
    double s = 0, E = std::numeric_limits<double>::infinity(); // result
    Eigen::VectorXd d;
    double slope = 0;
    bool ok = false;
    Build_slots* slots = nullptr; // shared by the searches of a step run in parallel
    // never take a second slot: the build runs beside another one started at the same time
    // (two builds on one thread each finish sooner than the same two one after the other on
    // two threads each)
    bool one_slot = false;
  };

  // builds the CIT of x + s d into w.trial; returns its energy (infinity if infeasible). If
  // no CIT builds from those images, they move inside the current CIT instead
  // (incremental_trials); with `allow_partial`, images that cannot reach their targets there
  // stay behind (a partial step, still feasible, and `*partial` is set). If the rebuilt CIT's
  // energy is not below w.E0, the images moved inside the current CIT are tried as well, and
  // the lower of the two energies is kept
  double trial(Search& w,
               const Images& x,
               double s,
               bool allow_partial = false,
               bool* partial = nullptr) const;
  // the Armijo condition for energy E at step s along w.d from energy E0 (false if infeasible)
  bool armijo(const Search& w, double E0, double s, double E) const {
    return std::isfinite(E) && E < E0 + m_set.armijo * s * w.slope;
  }
  // keeps the last trial (swaps the two objects)
  static void keep(Search& w) { std::swap(w.trial, w.kept); }
  // keeps the last trial during the growth; the one it replaces (at step s, energy E) becomes
  // the growth's best if it meets the Armijo condition with a lower energy than the best so far
  void keep_growing(Search& w, double E0, double s, double E) const;

  double max_tangent_length(const Eigen::VectorXd& d) const;

  // line search along w.d (paper Sec. 6.3): the largest feasible step from w.smax (grown or
  // shrunk by the maximum-step factor), then backtracking until the Armijo condition holds.
  // Unlike the reference, which shortens the step by a constant factor, the next step
  // minimizes the quadratic through E(0), the slope and E(s), clamped to
  // [0.1 s, backtracking_factor * s]: far fewer CITs are built when the accepted step is much
  // shorter than the largest feasible one. (Stopping the growth as soon as the energy rises
  // was tried too: it builds fewer CITs per step but the steps are so much shorter that the
  // vase needs about twice the time.) Unlike the reference too, when the largest feasible step
  // fails the Armijo condition but a shorter step of the growth met it, the lowest-energy such
  // step is taken at once instead of backtracking from the largest (the reference would build
  // one or more CITs more and often end at a much shorter step with a higher energy). On
  // success w.kept holds the new CIT, w.s and w.E its step and energy, w.smax the largest
  // feasible step.
  void line_search(Search& w, const Images& x, double E0) const;

  // ---------------------------------------------------------------- directions
  // the smoothed gradient g + sum_k 2^-k g_k (paper Sec. 6.2, history newest first, already
  // transported to the current frames; the Hessian is smoothed alike in the system's terms)
  void smoothed_gradient(const Map_derivatives& D, Eigen::VectorXd& gs) const;

  // ---------------------------------------------------------------- temporal transport
  // the temporal transports T = S_new^-1 R S_old per input vertex (A then B): barycentric
  // differentials at the images x_old to those at x_new, where the images moved along
  // geodesics to x_moved (turning tangent frames by `rotation`) and the CIT may have moved them
  // a little further, into a neighbouring face (x_new). Fixed vertices: the identity.
  std::vector<Eigen::Matrix2d> transports(const Images& x_old,
                                          const Images& x_moved,
                                          const Images& x_new,
                                          const std::vector<double>& rotation);

  // A^T H A for the block-diagonal A by the general product (for a Hessian whose pattern is not
  // made of whole blocks)
  static Sparse general_congruence(const Sparse& H, const std::vector<Eigen::Matrix2d>& A);

  // moves the history to the frames of the current CIT: g <- T^-T g and H <- T^-T H T^-1
  void transport_history(const Images& x_old, const std::vector<double>& rotation);

  // the state of a new run (its first report row), or of the checkpoint it resumes; false if
  // the run ends there (no CIT, a checkpoint that cannot be read, or a cancelling callback)
  bool start_run(State& st, Optimization_report& report, std::chrono::steady_clock::time_point t0) {
    auto elapsed = [&]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    m_n = {{m_cit.triangulation(0).number_of_original_vertices(),
            m_cit.triangulation(1).number_of_original_vertices()}};
    st.wL = m_set.initial_laplacian_weight;
    m_smax = -1; // estimated at the first step
    m_inputs = input_fingerprint();
    if(!m_set.resume_file.empty()) {
      std::string error;
      if(!load_checkpoint(m_set.resume_file, st, report, error)) {
        report.error = ERROR_INVALID_CHECKPOINT;
        report.message = error;
        return false;
      }
      for(const Optimization_step& r : report.rows)
        if(m_set.callback && !m_set.callback(r)) {
          report.stop_reason = Optimization_report::CANCELLED;
          report.seconds = elapsed();
          return false;
        }
      return true;
    }
    if(!m_cit.is_compatible()) {
      report.error = ERROR_NOT_COMPATIBLE;
      report.message = "no valid CIT to optimize";
      return false;
    }
    Optimization_step row0;
    row0.energy = m_cit.energy();
    row0.laplacian_weight = st.wL;
    row0.energy_flips = m_cit.initialization_options().energy_flip_margin >= 0;
    report.rows.push_back(row0);
    if(m_set.callback && !m_set.callback(row0)) {
      report.stop_reason = Optimization_report::CANCELLED;
      report.seconds = elapsed();
      return false;
    }
    return true;
  }

  // ---------------------------------------------------------------- one step
  // what the stages of one step share: the derivatives, the system K0 = Hs + wL P of the
  // second-order direction (Hs: the Hessian smoothed with the history) and its factorization,
  // and one line search per Laplacian weight tried (ls: the exponents of the weight factor)
  struct Step_work
  {
    bool first_order = false;
    double wL = 0;
    bool with_system = false, with_P = false, analyzed = false;
    Map_derivatives D;
    Preconditioner_layout layout; // of P, prepared beside the overlay when P is needed
    std::vector<const Sparse*> terms;
    std::vector<double> weights;
    Images x;
    double E0 = 0;
    std::vector<int> ls;
    std::vector<Search> searches;
    std::vector<char> usable;
    std::vector<std::size_t> others; // the searches of the weights other than the current one
    std::size_t middle = 0;          // the search of the current weight (ls = 0)
    Eigen::VectorXd gs, d0;
    const Sparse* K0 = nullptr;
    Eigen::SimplicialLDLT<Sparse> fallback;
    bool factorized = false, use_fallback = false, consistent = false;
  };

  // one step; on success m_cit holds the new CIT
  bool step(bool first_order, double& wL, double& step_size);
  // the derivatives, the overlay's edge images (beside them) and the preconditioner
  void compute_step_derivatives(Step_work& s);
  // the pattern of K0 and its symbolic analysis
  void prepare_system(Step_work& s);
  // the direction of the current Laplacian weight (ls = 0)
  void current_weight_direction(Step_work& s);
  // the solution of K0 x = b with the factorization of the step (empty if there is none)
  template <class Dense>
  Dense solve_with_factor(Step_work& s, const Dense& b);
  // fixed variables do not move; a direction is usable if it descends
  void finish_direction(Step_work& s, std::size_t q) const;
  // the directions of the other Laplacian weights
  void other_weight_directions(Step_work& s);
  // the line searches of the step (every weight's, or the current one's and the others at its
  // step); the trial CITs are taken from m_spare_cits
  void run_line_searches(Step_work& s);
  // the best search's CIT becomes the current one, the history moves with the images
  bool accept_best_search(Step_work& s, double& wL, double& step_size);

  // lends trial CIT objects to the searches of a step and takes them back at its end (every
  // build starts afresh from the input meshes, so that only the inputs they share with m_cit
  // matter)
  struct Trial_cits_loan
  {
    std::vector<Search>& searches;
    std::vector<std::unique_ptr<Cit>>& spare;
    Trial_cits_loan(std::vector<Search>& searches,
                    std::vector<std::unique_ptr<Cit>>& spare,
                    const Cit& current)
      : searches(searches)
      , spare(spare) {
      for(Search& w : searches)
        for(std::unique_ptr<Cit>* p : {&w.trial, &w.kept, &w.best}) {
          if(spare.empty()) {
            p->reset(new Cit(current));
          } else {
            *p = std::move(spare.back());
            spare.pop_back();
          }
        }
    }
    ~Trial_cits_loan() {
      for(Search& w : searches)
        for(std::unique_ptr<Cit>* p : {&w.trial, &w.kept, &w.best})
          if(*p)
            spare.push_back(std::move(*p));
    }
  };

  struct History_entry
  {
    Eigen::VectorXd gradient;
    Sparse hessian;
  };

  // parts of load_checkpoint(); each returns the problem found, or an empty string
  // the contents of the checkpoint before its checksum line, once its tag, version and checksum
  // are checked
  static std::string read_checked_checkpoint(const std::string& file, std::string& body);
  // the images of both sides (their elements checked against the input meshes)
  std::string read_checkpoint_images(std::istream& is, Images& images) const;
  // the transported history: gradients and Hessians in compressed columns (checked)
  std::string read_checkpoint_history(std::istream& is, std::deque<History_entry>& history) const;

  Cit& m_cit;
  const Optimization_settings& m_set;
  std::array<int, 2> m_n{{0, 0}};
  std::vector<char> m_fixed;
  std::vector<Eigen::Matrix2d> m_S, m_S_unscaled; // per input vertex (A then B)
  Sparse m_P;
  Bilaplacian_assembler m_assembler;              // the pattern of m_P
  Sparse_sum m_system;                            // K0 = Hs + wL P, with its pattern
  Sparse_cholesky_with_kept_ordering m_cholesky;  // of H + wL P; its ordering is state
  std::vector<std::unique_ptr<Cit>> m_spare_cits; // for the trials of the next step
  double m_smax = -1;
  int m_builds = 0;
  int m_failed_builds = 0;         // of m_builds: trials whose CIT could not be built
  int m_incremental_trials = 0;    // of m_builds: images moved in the current CIT instead
  int m_partial_trials = 0;        // of those: some images held back
  int m_in_place_over_rebuilt = 0; // of those: a CIT was built too, with a higher energy
  int m_transport_failures = 0;
  Input_fingerprint m_inputs; // of the run, written in the checkpoints
  int m_history_resets = 0;
  std::deque<History_entry> m_history; // newest first, in the frames of the current CIT
  Images m_moved;                      // the images of the accepted step before the CIT build
  // seconds in: derivatives and preconditioner, directions, line searches, history transport
  std::array<double, 4> m_stage_seconds{{0, 0, 0, 0}};
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

// the member functions of Optimizer, one header per concern
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer_checkpoint.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer_preconditioner.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer_step.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer_transport.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer_trials.h>

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H
