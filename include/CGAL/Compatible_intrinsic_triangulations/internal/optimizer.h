// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H

// The map optimizer of paper Sec. 6 (second-order steps preconditioned by a connection
// Laplacian, line search where a step is feasible when a CIT can be built, first-order
// fallback at local minima). See the manual for the choices where it departs from the
// reference implementation.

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
  typedef typename Cit::Traits::Layout_kernel LK;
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
    m_n = {{m_cit.triangulation(0).number_of_original_vertices(),
            m_cit.triangulation(1).number_of_original_vertices()}};
    State st;
    st.wL = m_set.initial_laplacian_weight;
    m_smax = -1; // estimated at the first step
    m_inputs = input_fingerprint();
    if(!m_set.resume_file.empty()) {
      std::string error;
      if(!load_checkpoint(m_set.resume_file, st, report, error)) {
        report.status = Optimization_report::RESUME_FAILED;
        report.message = error;
        return report;
      }
      for(const Optimization_step& r : report.rows)
        if(m_set.callback && !m_set.callback(r)) {
          report.status = Optimization_report::CANCELLED;
          report.seconds = elapsed();
          return report;
        }
    } else {
      if(!m_cit.is_compatible()) {
        report.message = "no valid CIT to optimize";
        return report;
      }
      Optimization_step row0;
      row0.energy = m_cit.energy();
      row0.laplacian_weight = st.wL;
      row0.energy_flips = m_cit.initialization_options().energy_flip_margin >= 0;
      report.rows.push_back(row0);
      if(m_set.callback && !m_set.callback(row0)) {
        report.status = Optimization_report::CANCELLED;
        report.seconds = elapsed();
        return report;
      }
    }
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
      report.status = Optimization_report::CHECKPOINT_FAILED;
      report.message = error;
      return false;
    };
    bool checkpoint_failed = false;
    for(;;) {
      if(report.steps - last_checkpoint >= std::max(1, m_set.checkpoint_interval)) {
        last_checkpoint = report.steps;
        if(!checkpoint()) {
          checkpoint_failed = true;
          break;
        }
      }
      if(m_set.max_steps >= 0 && report.steps >= m_set.max_steps) {
        report.status = Optimization_report::MAX_STEPS;
        break;
      }
      const double E0 = m_cit.energy();
      m_builds = 0;
      m_failed_builds = 0;
      m_incremental_trials = 0;
      m_partial_trials = 0;
      double step_size = 0;
      const bool accepted = step(first_order, wL, step_size);
      report.cit_builds += m_builds;
      report.failed_cit_builds += m_failed_builds;
      report.incremental_cit_trials += m_incremental_trials;
      report.partial_cit_trials += m_partial_trials;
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
          report.status = Optimization_report::CANCELLED;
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
        report.status = Optimization_report::CONVERGED;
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
    report.message = std::string(to_string(report.status)) + " after " +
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
  bool switch_to_energy_flips(State& st, Optimization_report& report) {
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

  // ---------------------------------------------------------------- state and checkpoints

  static constexpr int checkpoint_version = 8;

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

  Input_fingerprint input_fingerprint() const {
    Input_fingerprint f;
    Checksum meshes;
    for(int side = 0; side < 2; ++side) {
      const Triangulation& I = m_cit.core().tri[side].input();
      meshes.add(I.next_halfedge);
      meshes.add(I.target_vertex);
      meshes.add(I.edge_length);
    }
    f.meshes = meshes.hex();
    f.images = "-";
    if(m_cit.is_compatible()) {
      Checksum images;
      for(int side = 0; side < 2; ++side)
        for(int i = 0; i < m_n[side]; ++i) {
          const Surface_point& p = m_cit.built_from(side, i);
          images.add(int(p.kind));
          images.add(int(p.element));
          for(double c : p.coordinates)
            images.add(c);
        }
      f.images = images.hex();
      const Initialization_options& o = m_cit.initialization_options();
      f.initial_options = {{"fix_anchors", double(o.fix_anchors)},
                           {"snap_threshold", o.snap_threshold},
                           {"zero_weight", o.zero_weight},
                           {"flip_min_relative_area", o.flip_min_relative_area},
                           {"straight_angle_tolerance", o.straight_angle_tolerance},
                           {"energy_flip_margin", o.energy_flip_margin},
                           {"patch_repair_rounds", double(o.patch_repair_rounds)}};
    }
    const Optimization_settings& z = m_set;
    f.settings = {{"energy_decrease_threshold", z.energy_decrease_threshold},
                  {"armijo", z.armijo},
                  {"initial_laplacian_weight", z.initial_laplacian_weight},
                  {"laplacian_weight_factor", z.laplacian_weight_factor},
                  {"search_every_laplacian_weight", double(z.search_every_laplacian_weight)},
                  {"final_energy_flip_margin", z.final_energy_flip_margin},
                  {"max_step_factor", z.max_step_factor},
                  {"backtracking_factor", z.backtracking_factor},
                  {"hessian_projection_value", z.hessian_projection_value},
                  {"snap_threshold", z.snap_threshold},
                  {"temporal_smoothing", double(z.temporal_smoothing)},
                  {"history_size", double(z.history_size)},
                  {"incremental_trials", double(z.incremental_trials)},
                  {"max_line_search_trials", double(z.max_line_search_trials)}};
    return f;
  }

  static void write_hex(std::ostream& os, double x) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%a", x);
    os << buf;
  }
  template <class T>
  static void write_raw(std::ostream& os, const T* data, std::size_t count) {
    os.write(reinterpret_cast<const char*>(data), std::streamsize(count * sizeof(T)));
  }
  template <class T>
  static bool read_raw(std::istream& is, T* data, std::size_t count) {
    is.read(reinterpret_cast<char*>(data), std::streamsize(count * sizeof(T)));
    return bool(is);
  }
  static bool read_hex(std::istream& is, double& x) {
    std::string tok;
    if(!(is >> tok))
      return false;
    char* end = nullptr;
    x = std::strtod(tok.c_str(), &end);
    return end && *end == '\0';
  }

  // The whole state, in text with exact (hexadecimal) doubles, and two binary blocks; first
  // the fingerprints of what the run started from, last a checksum of all the bytes before it.
  // Version 8 (the first with the fingerprints and the checksum; earlier versions are refused).
  bool save_checkpoint(const std::string& file,
                       const State& st,
                       const Optimization_report& report,
                       std::string& error) const {
    const std::string tmp = file + ".tmp";
    {
      std::ostringstream os(std::ios::binary);
      const Initialization_options& o = m_cit.initialization_options();
      os << "cit-optimizer-checkpoint " << checkpoint_version << '\n';
      m_inputs.write(os);
      os << "vertices " << m_n[0] << ' ' << m_n[1] << "\noptions " << int(o.fix_anchors) << ' ';
      write_hex(os, o.snap_threshold);
      os << ' ';
      write_hex(os, o.zero_weight);
      os << ' ';
      write_hex(os, o.flip_min_relative_area);
      os << ' ';
      write_hex(os, o.energy_flip_margin);
      os << ' ';
      write_hex(os, o.straight_angle_tolerance);
      os << "\nenergy_flips " << report.energy_flips_from_step << ' ';
      write_hex(os, report.energy_before_energy_flips);
      os << "\nstate " << report.steps << ' ';
      write_hex(os, st.wL);
      os << ' ';
      write_hex(os, m_smax);
      os << ' ' << int(st.first_order) << ' ' << st.successes << ' ' << st.successes_before << ' '
         << report.mode_switches << ' ' << report.cit_builds << ' ' << m_history_resets << ' '
         << m_transport_failures << ' ' << report.failed_cit_builds << ' '
         << report.incremental_cit_trials << ' ' << report.partial_cit_trials << '\n';
      // the fill-reducing ordering of the factorizations (with the flops it gave), so that the
      // resumed run factorizes alike
      const std::vector<int>& ordering = m_cholesky.ordering();
      os << "ordering " << ordering.size() << ' ';
      write_hex(os, m_cholesky.ordering_flops());
      for(int i : ordering)
        os << ' ' << i;
      os << "\nrows " << report.rows.size() << '\n';
      for(const Optimization_step& r : report.rows) {
        os << r.step << ' ';
        write_hex(os, r.energy);
        os << ' ';
        write_hex(os, r.step_size);
        os << ' ' << int(r.first_order) << ' ';
        write_hex(os, r.laplacian_weight);
        os << ' ' << r.cit_builds << ' ';
        write_hex(os, r.seconds);
        os << '\n';
      }
      os << "images\n";
      for(int side = 0; side < 2; ++side)
        for(int i = 0; i < m_n[side]; ++i) {
          const Surface_point& p = m_cit.built_from(side, i);
          os << int(p.kind) << ' ' << p.element;
          for(double c : p.coordinates) {
            os << ' ';
            write_hex(os, c);
          }
          os << '\n';
        }
      // the temporal-smoothing history, in the current frames: binary (little-endian doubles
      // and 32-bit indices of the compressed column storage)
      os << "history " << m_history.size() << '\n';
      for(const History_entry& h : m_history) {
        const Sparse& H = h.hessian;
        os << "entry " << h.gradient.size() << ' ' << H.nonZeros() << '\n';
        write_raw(os, h.gradient.data(), std::size_t(h.gradient.size()));
        write_raw(os, H.outerIndexPtr(), std::size_t(H.outerSize()) + 1);
        write_raw(os, H.innerIndexPtr(), std::size_t(H.nonZeros()));
        write_raw(os, H.valuePtr(), std::size_t(H.nonZeros()));
        os << '\n';
      }
      // the CIT itself (binary): with incremental trials, a build from the images need not
      // give it back
      os << "cit\n";
      m_cit.write_state(os);
      os << "\nend\n";
      const std::string body = os.str();
      std::ofstream file_stream(tmp, std::ios::binary);
      file_stream << body << "checksum " << Checksum::to_hex(Checksum::of(body)) << '\n';
      file_stream.close();
      if(!os || !file_stream) {
        error = "cannot write the checkpoint " + tmp;
        return false;
      }
    }
    if(std::rename(tmp.c_str(), file.c_str()) != 0) {
      error = "cannot rename " + tmp + " to " + file;
      return false;
    }
    return true;
  }

  bool load_checkpoint(const std::string& file,
                       State& st,
                       Optimization_report& report,
                       std::string& error) {
    auto bad = [&](const std::string& what) {
      error = file + ": " + what;
      return false;
    };
    std::string contents;
    {
      std::ifstream in(file, std::ios::binary);
      if(!in) {
        error = file + ": cannot open the checkpoint";
        return false;
      }
      std::ostringstream all;
      all << in.rdbuf();
      if(in.bad())
        return bad("cannot read the checkpoint");
      contents = all.str();
    }
    std::string tag;
    int version = 0;
    {
      std::istringstream header(contents.substr(0, 64));
      if(!(header >> tag >> version) || tag != "cit-optimizer-checkpoint")
        return bad("not an optimizer checkpoint");
    }
    if(version != checkpoint_version)
      return bad("a checkpoint of version " + std::to_string(version) + ", this version reads " +
                 std::to_string(checkpoint_version) +
                 " only (the first with a checksum and the fingerprints of the inputs): start "
                 "the optimization again");
    // the last line: "checksum" and 16 hexadecimal digits, over every byte before it
    const std::string checksum_tag = "checksum ";
    const std::size_t line_size = checksum_tag.size() + 17;
    if(contents.size() < line_size || contents.back() != '\n' ||
       contents.compare(contents.size() - line_size, checksum_tag.size(), checksum_tag) != 0 ||
       (contents.size() > line_size && contents[contents.size() - line_size - 1] != '\n'))
      return bad("the checkpoint is truncated or damaged (it does not end with its checksum)");
    const std::string body = contents.substr(0, contents.size() - line_size);
    const std::string saved_sum = contents.substr(contents.size() - 17, 16);
    if(saved_sum != Checksum::to_hex(Checksum::of(body)))
      return bad("the checkpoint is damaged: its checksum does not match its contents");
    contents.clear();
    std::istringstream is(body, std::ios::binary);
    is >> tag >> version;
    Input_fingerprint saved;
    if(!saved.read(is))
      return bad("bad inputs line");
    int na = 0, nb = 0;
    if(!(is >> tag >> na >> nb) || tag != "vertices")
      return bad("missing vertex counts");
    if(na != m_n[0] || nb != m_n[1])
      return bad("written for meshes with " + std::to_string(na) + " and " + std::to_string(nb) +
                 " vertices, these have " + std::to_string(m_n[0]) + " and " +
                 std::to_string(m_n[1]));
    const std::string mismatch = saved.mismatch(m_inputs);
    if(!mismatch.empty())
      return bad("written for other inputs: " + mismatch);
    Initialization_options o;
    int anchors = 0;
    if(!(is >> tag >> anchors) || tag != "options" || !read_hex(is, o.snap_threshold) ||
       !read_hex(is, o.zero_weight) || !read_hex(is, o.flip_min_relative_area))
      return bad("bad options line");
    o.fix_anchors = anchors != 0;
    if(!read_hex(is, o.energy_flip_margin) || !read_hex(is, o.straight_angle_tolerance))
      return bad("bad options line");
    if(!(is >> tag >> report.energy_flips_from_step) || tag != "energy_flips" ||
       !read_hex(is, report.energy_before_energy_flips))
      return bad("bad energy_flips line");
    int first_order = 0;
    if(!(is >> tag >> report.steps) || tag != "state" || !read_hex(is, st.wL) ||
       !read_hex(is, m_smax) ||
       !(is >> first_order >> st.successes >> st.successes_before >> report.mode_switches >>
         report.cit_builds >> m_history_resets >> m_transport_failures >>
         report.failed_cit_builds >> report.incremental_cit_trials >> report.partial_cit_trials))
      return bad("bad state line");
    if(report.steps < 0 || !(std::isfinite(st.wL) && st.wL > 0) || !std::isfinite(m_smax) ||
       st.successes < 0 || st.successes_before < 0 || report.mode_switches < 0 ||
       report.cit_builds < 0 || m_history_resets < 0 || m_transport_failures < 0 ||
       report.failed_cit_builds < 0 || report.incremental_cit_trials < 0 ||
       report.partial_cit_trials < 0)
      return bad("bad state line (a count or weight out of range)");
    st.first_order = first_order != 0;
    std::vector<int> ordering;
    double ordering_flops = 0;
    std::size_t n_ordering = 0;
    if(!(is >> tag >> n_ordering) || tag != "ordering" ||
       (n_ordering != 0 && n_ordering != 2 * std::size_t(m_n[0] + m_n[1])) ||
       !read_hex(is, ordering_flops))
      return bad("bad ordering line");
    ordering.resize(n_ordering);
    std::vector<char> seen(n_ordering, 0);
    for(int& i : ordering) {
      if(!(is >> i) || i < 0 || std::size_t(i) >= n_ordering || seen[i])
        return bad("the ordering is not a permutation");
      seen[i] = 1;
    }
    // row 0 and one row per accepted step, numbered in order
    std::size_t nrows = 0;
    if(!(is >> tag >> nrows) || tag != "rows" || nrows != std::size_t(report.steps) + 1)
      return bad("bad rows line");
    report.rows.clear();
    for(std::size_t k = 0; k < nrows; ++k) {
      Optimization_step r;
      int fo = 0;
      if(!(is >> r.step) || !read_hex(is, r.energy) || !read_hex(is, r.step_size) || !(is >> fo) ||
         !read_hex(is, r.laplacian_weight) || !(is >> r.cit_builds) || !read_hex(is, r.seconds) ||
         r.step != int(k) || !std::isfinite(r.energy))
        return bad("bad step row");
      r.first_order = fo != 0;
      report.rows.push_back(r);
    }
    for(Optimization_step& r : report.rows) {
      r.energy_flips = o.energy_flip_margin >= 0 && (report.energy_flips_from_step < 0 ||
                                                     r.step > report.energy_flips_from_step);
    }
    if(!(is >> tag) || tag != "images")
      return bad("missing images");
    std::array<std::vector<Surface_point>, 2> images;
    for(int side = 0; side < 2; ++side) {
      images[side].resize(m_n[side]);
      const Triangulation& I = m_cit.core().tri[1 - side].input();
      for(Surface_point& p : images[side]) {
        int kind = 0;
        if(!(is >> kind >> p.element) || kind < 0 || kind > 2)
          return bad("bad image line");
        p.kind = Surface_point::Kind(kind);
        for(double& c : p.coordinates)
          if(!read_hex(is, c))
            return bad("bad image coordinates");
        const int cap = p.is_vertex() ? I.vertices_capacity()
                        : p.is_edge() ? I.edges_capacity()
                                      : I.faces_capacity();
        if(p.element < 0 || p.element >= cap)
          return bad("an image refers to a missing element");
      }
    }
    std::size_t nhistory = 0;
    if(!(is >> tag >> nhistory) || tag != "history" || nhistory > 1000)
      return bad("bad history line");
    std::deque<History_entry> history(nhistory);
    const int N = 2 * (m_n[0] + m_n[1]);
    for(History_entry& h : history) {
      long rows = 0, nnz = 0;
      if(!(is >> tag >> rows >> nnz) || tag != "entry" || rows != N || nnz < 0 ||
         nnz > long(N) * N || is.get() != '\n')
        return bad("bad history entry");
      if(!Tri::stream_holds(is, std::uint64_t(N) * sizeof(double) +
                                    (std::uint64_t(N) + 1 + std::uint64_t(nnz)) * sizeof(int) +
                                    std::uint64_t(nnz) * sizeof(double)))
        return bad("truncated history entry");
      h.gradient.resize(N);
      std::vector<int> outer(std::size_t(N) + 1), inner(nnz);
      std::vector<double> values(nnz);
      if(!read_raw(is, h.gradient.data(), std::size_t(N)) ||
         !read_raw(is, outer.data(), outer.size()) || !read_raw(is, inner.data(), inner.size()) ||
         !read_raw(is, values.data(), values.size()))
        return bad("truncated history entry");
      if(outer[0] != 0 || outer[N] != nnz)
        return bad("inconsistent history entry");
      for(int c = 0; c < N; ++c)
        if(outer[c + 1] < outer[c])
          return bad("inconsistent history entry");
      for(int r : inner)
        if(r < 0 || r >= N)
          return bad("inconsistent history entry");
      h.hessian = Eigen::Map<const Sparse>(N, N, nnz, outer.data(), inner.data(), values.data());
    }
    if(!(is >> tag) || tag != "cit" || is.get() != '\n')
      return bad("no saved CIT");
    if(!m_cit.read_state(is, images, o))
      return bad("the saved CIT is damaged: " + m_cit.message());
    for(int side = 0; side < 2; ++side)
      for(int i = 0; i < m_n[side]; ++i)
        if(m_cit.corresponding_vertex(side, i) < 0)
          return bad("the saved CIT is damaged: an input vertex has no partner");
    if(!(is >> tag) || tag != "end")
      return bad("truncated checkpoint");
    if(m_cit.energy() != report.rows.back().energy)
      return bad("the rebuilt CIT has energy " + std::to_string(m_cit.energy()) +
                 " instead of the saved " + std::to_string(report.rows.back().energy));
    m_history = std::move(history);
    m_cholesky.set_ordering(std::move(ordering), ordering_flops);
    // later checkpoints describe the start of the first run, whose images this run may not have
    m_inputs = std::move(saved);
    return true;
  }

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
  static bool cross_edge(const Tri& S, int F, int G, Eigen::Matrix2d& T) {
    double angle = 0;
    if(F == G || !face_frame_rotation(S, F, G, angle))
      return false;
    T = rotation_2(angle) * T;
    return true;
  }
  // from face F to face G around input vertex w, both ways, averaged
  static bool around_vertex(const Tri& S, int w, int F, int G, Eigen::Matrix2d& T) {
    const Triangulation& I = S.input();
    const int h0 = I.vertex_halfedge[w];
    int start = null_index;
    int h = h0;
    do {
      if(I.face(h) == F)
        start = h;
      h = I.ccw(h);
    } while(h != h0);
    if(start == null_index)
      return false;
    Eigen::Matrix2d Tccw = Eigen::Matrix2d::Identity(), Tcw = Eigen::Matrix2d::Identity();
    h = start;
    for(int guard = 0; I.face(h) != G; ++guard) {
      const int n = I.ccw(h);
      if(guard > 1000 || !cross_edge(S, I.face(h), I.face(n), Tccw))
        return false;
      h = n;
    }
    h = start;
    for(int guard = 0; I.face(h) != G; ++guard) {
      const int n = I.cw(h);
      if(guard > 1000 || !cross_edge(S, I.face(h), I.face(n), Tcw))
        return false;
      h = n;
    }
    T = 0.5 * (Tccw + Tcw) * T;
    return true;
  }
  // tangent transport from face F_start to face F_end along a polyline of points of I
  static Eigen::Matrix2d transport_along(
      const Tri& S, const std::vector<Surface_point>& pts, int F_start, int F_end, bool& ok) {
    const Triangulation& I = S.input();
    Eigen::Matrix2d T = Eigen::Matrix2d::Identity();
    ok = true;
    int cur = F_start;
    auto go = [&](const Surface_point& at, int G) {
      if(G == cur)
        return;
      if(!cross_edge(S, cur, G, T) && !(at.is_vertex() && around_vertex(S, at.element, cur, G, T)))
        ok = false;
      cur = G;
    };
    for(std::size_t k = 0; k + 1 < pts.size() && ok; ++k) {
      const int G = common_input_face(I, pts[k], pts[k + 1]);
      if(G == null_index) {
        ok = false;
        break;
      }
      go(pts[k], G);
    }
    if(ok)
      go(pts.back(), F_end);
    return T;
  }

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
                                 Preconditioner_layout& layout) {
    std::vector<Bilaplacian_assembler::Edge>& edges = layout.edges;
    std::array<int, 3>& first_edge = layout.first_edge;
    std::vector<int>& input_edge = layout.input_edge;
    layout.prepared = true;
    layout.with_images = have_images;
    edges.clear();
    input_edge.clear();
    first_edge = {{0, 0, 0}};
    if(have_images)
      for(int s = 0; s < 2; ++s) {
        const Triangulation& IP = m_cit.core().tri[s].input();
        first_edge[s] = int(edges.size());
        for(int E = 0; E < IP.edges_capacity(); ++E) {
          if(!IP.edge_alive(E))
            continue;
          const int i = IP.source(2 * E), j = IP.target(2 * E);
          const int ki = s == 0 ? i : m_n[0] + i, kj = s == 0 ? j : m_n[0] + j;
          if(D.fixed[ki] || D.fixed[kj])
            continue;
          edges.push_back({{ki, kj}});
          input_edge.push_back(E);
        }
      }
    first_edge[2] = int(edges.size());
    const int nk = m_n[0] + m_n[1];
    if(!m_assembler.has_layout(nk, D.fixed, edges, m_n[0]))
      m_assembler.set_layout(nk, D.fixed, edges, m_n[0]);
  }

  // S (metric), M (mass) and the preconditioner P = (S L)^T M (S L) + D of the current CIT;
  // the two sides (their own rows and columns) on two threads when there are several. P is
  // assembled into the pattern of the first step (see Bilaplacian_assembler): the input edges
  // and the fixed vertices do not change. `layout`: the one prepared for this step, if any (set
  // here otherwise, or if it was prepared for edge images the overlay could not give).
  void
  build_preconditioner(const Map_derivatives& D, const Images& x, Preconditioner_layout& layout) {
    const int nk = m_n[0] + m_n[1];
    const Overlay_data& ov = m_cit.overlay_edge_images().data;
    const bool have_images = m_cit.overlay_edge_images().error == OK;
    m_S.assign(nk, Eigen::Matrix2d::Zero());
    m_S_unscaled = m_S;
    if(!layout.prepared || layout.with_images != have_images)
      set_preconditioner_layout(D, have_images, layout);
    const std::vector<Bilaplacian_assembler::Edge>& edges = layout.edges;
    const std::array<int, 3>& first_edge = layout.first_edge;
    const std::vector<int>& input_edge = layout.input_edge;
    std::vector<double> w(edges.size(), 0.0);
    std::vector<Eigen::Matrix2d> t(edges.size()), ti(edges.size());
    std::vector<Eigen::Matrix2d> G(nk, Eigen::Matrix2d::Zero());
    std::array<int, 2> failures{{0, 0}};
    auto side = [&](int s) {
      const Tri& Q = m_cit.core().tri[1 - s];
      const Triangulation& IQ = Q.input();
      const Triangulation& IP = m_cit.core().tri[s].input();
      const double scale_q = m_cit.core().area_scale[1 - s];
      const double scale_p = m_cit.core().area_scale[s];
      // mass: one third of the incident input face areas of the source model
      std::vector<double> mass(m_n[s], 0);
      for(int f = 0; f < IP.faces_capacity(); ++f)
        if(IP.face_alive(f))
          for(int v : IP.face_vertices(f))
            mass[v] += IP.face_area(f) * scale_p * scale_p / 3;
      for(int i = 0; i < m_n[s]; ++i) {
        const int k = s == 0 ? i : m_n[0] + i;
        if(D.fixed[k])
          continue;
        const int F = variable_face(IQ, x[s][i]);
        m_S_unscaled[k] = barycentric_to_tangent(IQ, F, 1.0);
        m_S[k] = scale_q * m_S_unscaled[k];
        G[k] = mass[i] * m_S[k].transpose() * m_S[k];
      }
      // connection Laplacian over the input edges of P, transported along their images on Q
      std::vector<Surface_point> pts;
      for(int e = first_edge[s]; e < first_edge[s + 1]; ++e) {
        const int E = input_edge[e];
        const int ki = edges[e][0], kj = edges[e][1];
        const int i = s == 0 ? ki : ki - m_n[0], j = s == 0 ? kj : kj - m_n[0];
        pts.clear();
        for(int q = ov.edge_image_offsets[s][E]; q < ov.edge_image_offsets[s][E + 1]; ++q)
          pts.push_back(ov.location[ov.edge_image_vertices[s][q]][1 - s]);
        bool ok = false;
        const Eigen::Matrix2d R =
            transport_along(Q, pts, variable_face(IQ, x[s][i]), variable_face(IQ, x[s][j]), ok);
        if(!ok)
          ++failures[s];
        // barycentric transport from i's frame to j's
        t[e] = m_S_unscaled[kj].inverse() * R * m_S_unscaled[ki];
        ti[e] = t[e].inverse();
        w[e] = IP.edge_cotan_weight(E);
      }
    };
    run_beside(
        m_set.threads > 1, [&] { side(0); }, [&] { side(1); });
    m_transport_failures += failures[0] + failures[1];
    m_assembler.assemble(w, t, ti, G, m_set.threads > 1, m_P);
  }

  // ---------------------------------------------------------------- displacement and trials
  // the rotation angle from the frame of input face F to that of face G, equal to F or sharing
  // an edge with it; false otherwise
  static bool face_frame_rotation(const Tri& S, int F, int G, double& angle) {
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

  // the images moved by s * d; false if an image would land on an input vertex. If `rotation`
  // is not null, it receives per input vertex the angle by which the geodesic along which the
  // image moved turns tangent vectors from the frame of its old variable face to that of its
  // new one (the parallel transport of temporal smoothing).
  bool displace(const Images& x,
                const Eigen::VectorXd& d,
                double s,
                Images& out,
                std::vector<double>* rotation = nullptr,
                bool snap = true) const {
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
          const double angle =
              p.is_edge() ? Q.face_to_edge_angle(face, p.element, a_start) : a_start;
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

  // q reduced to its simplest element; false if that is an input vertex (or q is not finite)
  static bool reduce_off_vertex(const Triangulation& I, Surface_point& q) {
    q = Tri::reduce(I, q);
    return !q.is_vertex() && q.is_finite();
  }
  // snaps a near-edge image onto the edge, as the reference does when it reads images, so that
  // images written and read back give the same CIT; then reduce_off_vertex()
  bool snap_near_edge(const Triangulation& I, Surface_point& q) const {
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
  // displace(snap = false) followed by this gives displace(snap = true)
  bool snap_near_edges(Images& y) const {
    for(int side = 0; side < 2; ++side) {
      const Triangulation& I = m_cit.core().tri[1 - side].input();
      for(int i = 0; i < m_n[side]; ++i)
        if(!m_fixed[side == 0 ? i : m_n[0] + i] && !snap_near_edge(I, y[side][i]))
          return false;
    }
    return true;
  }

  // the state of one line search: two CIT objects used in turn (the last feasible trial and
  // the next one), the maximum step and the number of CITs built
  struct Search
  {
    std::unique_ptr<Cit> trial, kept;
    // the growth's lowest-energy trial that met the Armijo condition, before the largest
    // feasible step (see line_search)
    std::unique_ptr<Cit> best;
    double best_s = 0, best_E = std::numeric_limits<double>::infinity();
    double smax = 0;
    int builds = 0;
    int failed_builds = 0; // of builds: no CIT
    int incremental = 0;   // of builds: not built, but the images moved in the current CIT
    int partial = 0;       // of incremental: some images held back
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
  // stay behind (a partial step, still feasible, and `*partial` is set)
  double trial(Search& w,
               const Images& x,
               double s,
               bool allow_partial = false,
               bool* partial = nullptr) const {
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
    if(w.trial->initialize_from_points(y, options) == OK)
      return w.trial->energy();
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
  // the Armijo condition for energy E at step s along w.d from energy E0 (false if infeasible)
  bool armijo(const Search& w, double E0, double s, double E) const {
    return std::isfinite(E) && E < E0 + m_set.armijo * s * w.slope;
  }
  // keeps the last trial (swaps the two objects)
  static void keep(Search& w) { std::swap(w.trial, w.kept); }
  // keeps the last trial during the growth; the one it replaces (at step s, energy E) becomes
  // the growth's best if it meets the Armijo condition with a lower energy than the best so far
  void keep_growing(Search& w, double E0, double s, double E) const {
    keep(w);
    if(w.best && armijo(w, E0, s, E) && E < w.best_E) {
      std::swap(w.trial, w.best);
      w.best_s = s;
      w.best_E = E;
    }
  }

  double max_tangent_length(const Eigen::VectorXd& d) const {
    double m = 0;
    for(int k = 0; k < m_n[0] + m_n[1]; ++k)
      if(!m_fixed[k])
        m = std::max(m, (m_S[k] * Eigen::Vector2d(d[2 * k], d[2 * k + 1])).norm());
    return m;
  }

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
  void line_search(Search& w, const Images& x, double E0) const {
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

  // ---------------------------------------------------------------- directions
  // the smoothed gradient g + sum_k 2^-k g_k (paper Sec. 6.2, history newest first, already
  // transported to the current frames; the Hessian is smoothed alike in the system's terms)
  void smoothed_gradient(const Map_derivatives& D, Eigen::VectorXd& gs) const {
    gs = D.gradient;
    double w = 1;
    for(const History_entry& h : m_history) {
      w *= 0.5;
      gs += w * h.gradient;
    }
  }

  // ---------------------------------------------------------------- temporal transport
  // the temporal transports T = S_new^-1 R S_old per input vertex (A then B): barycentric
  // differentials at the images x_old to those at x_new, where the images moved along
  // geodesics to x_moved (turning tangent frames by `rotation`) and the CIT may have moved them
  // a little further, into a neighbouring face (x_new). Fixed vertices: the identity.
  std::vector<Eigen::Matrix2d> transports(const Images& x_old,
                                          const Images& x_moved,
                                          const Images& x_new,
                                          const std::vector<double>& rotation) {
    std::vector<Eigen::Matrix2d> T(m_n[0] + m_n[1], Eigen::Matrix2d::Identity());
    for(int side = 0; side < 2; ++side) {
      const Tri& Q = m_cit.core().tri[1 - side];
      const Triangulation& I = Q.input();
      for(int i = 0; i < m_n[side]; ++i) {
        const int k = side == 0 ? i : m_n[0] + i;
        if(m_fixed[k])
          continue;
        const int F_old = variable_face(I, x_old[side][i]);
        const int F_new = variable_face(I, x_new[side][i]);
        double turn = rotation[k], across = 0;
        if(face_frame_rotation(Q, variable_face(I, x_moved[side][i]), F_new, across))
          turn += across;
        else
          ++m_transport_failures;
        T[k] = barycentric_to_tangent(I, F_new, 1.0).inverse() * rotation_2(turn) *
               barycentric_to_tangent(I, F_old, 1.0);
      }
    }
    return T;
  }

  // A^T H A for the block-diagonal A by the general product (for a Hessian whose pattern is not
  // made of whole blocks)
  static Sparse general_congruence(const Sparse& H, const std::vector<Eigen::Matrix2d>& A) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(4 * A.size());
    for(std::size_t k = 0; k < A.size(); ++k)
      for(int a = 0; a < 2; ++a)
        for(int b = 0; b < 2; ++b)
          t.emplace_back(2 * int(k) + a, 2 * int(k) + b, A[k](a, b));
    Sparse Am(H.rows(), H.cols());
    Am.setFromTriplets(t.begin(), t.end());
    Sparse r = Sparse(Am.transpose()) * H * Am;
    r.makeCompressed();
    return r;
  }

  // moves the history to the frames of the current CIT: g <- T^-T g and H <- T^-T H T^-1
  void transport_history(const Images& x_old, const std::vector<double>& rotation) {
    if(m_history.empty())
      return;
    const std::vector<Eigen::Matrix2d> T = transports(x_old, m_moved, images(m_cit), rotation);
    std::vector<Eigen::Matrix2d> Tinv(T.size());
    for(std::size_t k = 0; k < T.size(); ++k)
      Tinv[k] = T[k].inverse();
    // the entries are independent: every other one on a second thread when there are several
    auto move_entries = [&](std::size_t first, std::size_t stride) {
      for(std::size_t q = first; q < m_history.size(); q += stride) {
        History_entry& h = m_history[q];
        for(std::size_t k = 0; k < T.size(); ++k) {
          const Eigen::Vector2d g(h.gradient[2 * k], h.gradient[2 * k + 1]);
          const Eigen::Vector2d moved = Tinv[k].transpose() * g;
          h.gradient[2 * k] = moved[0];
          h.gradient[2 * k + 1] = moved[1];
        }
        if(!congruence_by_blocks(h.hessian, Tinv))
          h.hessian = general_congruence(h.hessian, Tinv);
      }
    };
    run_beside(
        m_set.threads > 1 && m_history.size() > 1, [&] { move_entries(0, 2); },
        [&] { move_entries(1, 2); });
  }

  // one step; on success m_cit holds the new CIT
  bool step(bool first_order, double& wL, double& step_size) {
    using Clock = std::chrono::steady_clock;
    auto seconds_since = [](Clock::time_point t) {
      return std::chrono::duration<double>(Clock::now() - t).count();
    };
    auto t = Clock::now();
    Map_derivatives D;
    // the system K0 = Hs + wL P of the second-order direction: its pattern is known before P's
    // values (P's pattern is kept), so that the pattern and its symbolic analysis are prepared
    // with the derivatives, beside the overlay (for the edge images of the preconditioner); all
    // of them only read the CIT. Hs: the Hessian smoothed with the history.
    const bool with_system = !first_order;
    const bool with_P = with_system && wL != 0;
    bool analyzed = false;
    Preconditioner_layout layout; // of P, prepared beside the overlay when P is needed
    std::vector<const Sparse*> terms;
    std::vector<double> weights;
    auto prepare_system = [&]() {
      terms.assign(1, &D.hessian);
      weights.assign(1, 1.0);
      double w = 1;
      for(const History_entry& h : m_history) {
        w *= 0.5;
        terms.push_back(&h.hessian);
        weights.push_back(w);
      }
      if(with_P) {
        terms.push_back(&m_assembler.pattern());
        weights.push_back(wL);
      }
      m_system.set_terms(terms);
      analyzed = m_cholesky.analyze(m_system.pattern());
      if(with_P)
        terms.back() = &m_P;
    };
    run_beside(
        m_set.threads > 1,
        [&] {
          compute_map_derivatives(m_cit.core(), m_set.hessian_projection_value, D, m_set.threads);
          if(with_system) {
            if(with_P) // the layout for edge images (the overlay is being built)
              set_preconditioner_layout(D, true, layout);
            prepare_system();
          }
        },
        [&] { (void)m_cit.overlay_edge_images(); });
    m_fixed = D.fixed;
    const Images x = images(m_cit);
    build_preconditioner(D, x, layout);
    // without edge images (a failed overlay) P has another pattern than the one prepared
    if(with_P && m_cit.overlay_edge_images().error != OK)
      prepare_system();
    m_stage_seconds[0] += seconds_since(t);
    const double E0 = m_cit.energy();
    const Eigen::VectorXd& g = D.gradient;
    const int nk = m_n[0] + m_n[1];

    std::vector<int> ls;
    if(first_order || wL == 0)
      ls = {0};
    else
      ls = {-1, 0, 1};
    std::vector<Search> searches(ls.size());
    std::vector<char> usable(ls.size(), 0);
    std::vector<std::size_t> others;
    std::size_t middle = 0;
    for(std::size_t q = 0; q < ls.size(); ++q)
      if(ls[q] == 0)
        middle = q;
      else
        others.push_back(q);
    // the direction of l = 0 from one factorization of K0 = H + wL P per step (the pattern
    // changes with the intrinsic connectivity at every step, so that only the fill-reducing
    // ordering is kept). With history, a direction that is not a descent direction for the
    // current energy clears the history (as the reference).
    t = Clock::now();
    Eigen::VectorXd gs, d0;
    const Sparse* K0 = nullptr;
    Eigen::SimplicialLDLT<Sparse> fallback;
    bool factorized = false, use_fallback = false, consistent = false;
    auto solve = [&](const auto& b) {
      typedef std::decay_t<decltype(b)> Dense;
      if(!factorized)
        return Dense();
      Dense r = use_fallback ? Dense(fallback.solve(b)) : Dense(m_cholesky.solve(b));
      if(use_fallback && fallback.info() != Eigen::Success)
        r.resize(0, b.cols());
      return r;
    };
    // fixed variables do not move; a direction is usable if it descends
    auto finish = [&](std::size_t q) {
      Search& w = searches[q];
      usable[q] = 0;
      if(w.d.size() != g.size() || !w.d.allFinite())
        return;
      for(int k = 0; k < nk; ++k)
        if(m_fixed[k])
          w.d[2 * k] = w.d[2 * k + 1] = 0;
      w.slope = g.dot(w.d);
      usable[q] = w.slope < 0 && consistent;
    };
    for(bool first_round = true;; first_round = false) {
      if(!first_round && with_system)
        prepare_system(); // without the history
      smoothed_gradient(D, gs);
      consistent = g.dot(gs) >= 0;
      Search& w = searches[middle];
      if(first_order) {
        w.d = -gs;
      } else {
        K0 = &m_system.evaluate(terms, weights);
        // a worn kept ordering (the factorization costs noticeably more than with a fresh one)
        // is replaced for the next steps by one computed beside the numeric factorization
        Sparse_cholesky_with_kept_ordering::Ordering fresh;
        const bool with_values = analyzed && m_cholesky.set_values(*K0);
        const bool worn = with_values && m_cholesky.ordering_is_worn();
        run_beside(
            m_set.threads > 1 && worn,
            [&] { factorized = with_values && m_cholesky.factorize_analyzed(); },
            [&] {
              if(worn)
                fresh = m_cholesky.compute_ordering();
            });
        if(!fresh.permutation.empty())
          m_cholesky.set_ordering(std::move(fresh.permutation), fresh.flops);
        use_fallback = false;
        if(!factorized && Sparse_cholesky_with_kept_ordering::is_cholmod) {
          // Eigen's LDL^T where CHOLMOD's LL^T fails (without CHOLMOD it was that already)
          fallback.compute(*K0);
          factorized = use_fallback = fallback.info() == Eigen::Success;
        }
        w.d = solve(Eigen::VectorXd(-gs));
      }
      d0 = w.d; // before finish() sets the fixed variables
      finish(middle);
      if(usable[middle] || m_history.empty())
        break;
      m_history.clear();
      ++m_history_resets;
    }
    // the other Laplacian weights: K = K0 + c P is close to K0, so that the solutions of the
    // shifted systems are found in a small space built with the factorization of K0, the same
    // for every shift (shifted_solutions(); conjugate gradients preconditioned with the
    // factorization reach the same solutions with one solve per weight and iteration)
    auto other_directions = [&]() {
      const Eigen::Index m = Eigen::Index(others.size());
      std::vector<double> c(others.size());
      for(std::size_t j = 0; j < others.size(); ++j) {
        searches[others[j]].d.resize(0);
        c[j] = wL * (std::pow(m_set.laplacian_weight_factor, ls[others[j]]) - 1);
      }
      if(factorized && m > 0 && d0.size() == gs.size()) {
        Eigen::MatrixXd X;
        const std::vector<char> ok = shifted_solutions(
            *K0, m_P, Eigen::VectorXd(-gs), d0, c,
            [&](const Eigen::VectorXd& v) { return solve(v); }, 1e-12, 20, X);
        for(Eigen::Index j = 0; j < m; ++j) {
          Search& w = searches[others[j]];
          if(ok[j]) {
            w.d = X.col(j);
          } else {
            // far from l = 0 (should not happen): factorize this matrix too
            Eigen::SimplicialLDLT<Sparse> own(Sparse(*K0 + c[j] * m_P));
            w.d = own.solve(-gs);
            if(own.info() != Eigen::Success)
              w.d.resize(0);
          }
        }
      }
      for(std::size_t q : others)
        finish(q);
    };
    m_stage_seconds[1] += seconds_since(t);
    // the maximum step is carried between steps as the largest displacement of an image
    // (s d_max, on the surfaces scaled to area 1), so that it does not depend on the scale of
    // the direction; after a start or a mode switch it is 0.01 (the paper's s = 0.01 / d_max)
    if(m_smax <= 0)
      m_smax = 0.01;
    t = Clock::now();
    auto run_search = [&](std::size_t q) {
      Search& w = searches[q];
      if(!usable[q])
        return;
      const double m = max_tangent_length(w.d);
      w.smax = m > 0 ? m_smax / m : 1;
      line_search(w, x, E0);
    };
    // the other Laplacian weights at the step of the current one: their directions differ
    // little (the energies at a common step agree to about 1e-6), so that one build each tells
    // which weight is best
    auto run_at_step = [&](std::size_t q, const Search& reference) {
      Search& w = searches[q];
      if(!usable[q])
        return;
      const double m = max_tangent_length(w.d);
      const double s = reference.s;
      const double E = trial(w, x, s);
      if(armijo(w, E0, s, E)) {
        keep(w);
        w.s = s;
        w.E = E;
        w.ok = true;
        // the same largest displacement as the reference search
        w.smax = m > 0 ? reference.smax * max_tangent_length(reference.d) / m : reference.smax;
      }
    };
    // the CIT objects of the trials, kept from one step to the next (every build starts
    // afresh from the input meshes, so that only the inputs they share with m_cit matter)
    for(Search& w : searches)
      for(std::unique_ptr<Cit>* p : {&w.trial, &w.kept, &w.best}) {
        if(m_spare_cits.empty()) {
          p->reset(new Cit(m_cit));
        } else {
          *p = std::move(m_spare_cits.back());
          m_spare_cits.pop_back();
        }
      }
    struct Return_cits
    {
      std::vector<Search>& searches;
      std::vector<std::unique_ptr<Cit>>& spare;
      ~Return_cits() {
        for(Search& w : searches)
          for(std::unique_ptr<Cit>* p : {&w.trial, &w.kept, &w.best})
            if(*p)
              spare.push_back(std::move(*p));
      }
    } return_cits{searches, m_spare_cits};
    // with several threads the searches (or the builds at a common step) run in their own
    // threads and the CIT builds share `threads` slots: when one search ends, the others use
    // its slot, and a build with a second free slot processes the two models at once (each
    // search is sequential and the best is chosen after all of them, so the result does not
    // depend on the number of threads)
    Build_slots slots(m_set.threads);
    if(m_set.threads > 1)
      for(Search& w : searches)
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
    if(m_set.search_every_laplacian_weight || others.empty()) {
      other_directions();
      std::vector<std::size_t> all(ls.size());
      for(std::size_t q = 0; q < ls.size(); ++q)
        all[q] = q;
      run_all(all, run_search);
    } else {
      // the other directions are solved while the l = 0 search runs (without a build slot of
      // their own: two solves with the factor take a fraction of one build, and holding a slot
      // would keep the search's first builds on one thread)
      run_beside(
          m_set.threads > 1, [&] { run_search(middle); }, [&] { other_directions(); });
      if(searches[middle].ok) {
        // the builds of the usable weights start together
        const bool side_by_side = std::count_if(others.begin(), others.end(),
                                                [&](std::size_t o) { return usable[o] != 0; }) > 1;
        for(std::size_t q : others)
          searches[q].one_slot = side_by_side;
        run_all(others, [&](std::size_t q) { run_at_step(q, searches[middle]); });
      } else { // no step along the current weight's direction: full searches for the others
        run_all(others, run_search);
      }
    }
    m_stage_seconds[2] += seconds_since(t);
    int best = -1;
    for(std::size_t q = 0; q < ls.size(); ++q) {
      m_builds += searches[q].builds;
      m_failed_builds += searches[q].failed_builds;
      m_incremental_trials += searches[q].incremental;
      m_partial_trials += searches[q].partial;
      if(searches[q].ok && (best < 0 || searches[q].E < searches[best].E))
        best = int(q);
    }
    if(best < 0)
      return false;
    t = Clock::now();
    const Search& w = searches[best];
    // the history gains the current derivatives and moves with the images
    std::vector<double> rotation;
    if(m_set.temporal_smoothing && m_set.history_size > 0) {
      displace(x, w.d, w.s, m_moved, &rotation);
      m_history.push_front(History_entry{D.gradient, D.hessian});
      while(int(m_history.size()) > m_set.history_size)
        m_history.pop_back();
    }
    m_cit = *w.kept;
    if(!m_history.empty())
      transport_history(x, rotation);
    m_stage_seconds[3] += seconds_since(t);
    m_smax = w.smax * max_tangent_length(w.d);
    step_size = w.s;
    if(!first_order)
      wL *= std::pow(m_set.laplacian_weight_factor, ls[best]);
    return true;
  }

  struct History_entry
  {
    Eigen::VectorXd gradient;
    Sparse hessian;
  };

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
  int m_failed_builds = 0;      // of m_builds: trials whose CIT could not be built
  int m_incremental_trials = 0; // of m_builds: images moved in the current CIT instead
  int m_partial_trials = 0;     // of those: some images held back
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

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_H
