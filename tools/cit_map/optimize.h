// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map run: the optimization of the map (paper Sec. 6, CIT::optimize()): its settings from the
// options (steps, checkpoint and resume, threads), energy.csv and the progress lines written after
// every step, the stop signals, energy.png, and the optimized vertex images.
#ifndef CIT_MAP_OPTIMIZE_H
#define CIT_MAP_OPTIMIZE_H

#include "outputs.h"
#include "pictures.h"
#include "report.h"
#include "stop_signals.h"
#include "types.h"

#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>

#include <algorithm>
#include <array>
#include <climits>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace cit_map {

inline CIT::Optimization_settings optimization_settings(const Options& opt) {
  CIT::Optimization_settings settings;
  settings.max_steps = opt.steps < 0 ? -1 : int(std::min<long>(opt.steps, INT_MAX));
  settings.checkpoint_file = opt.checkpoint;
  settings.checkpoint_interval = int(std::min<long>(opt.checkpoint_every, INT_MAX));
  settings.resume_file = opt.resume;
  settings.incremental_trials = opt.incremental_trials;
  if(opt.energy_flips == "never")
    settings.final_energy_flip_margin = -1;
  if(opt.laplacian_weight >= 0)
    settings.initial_laplacian_weight = opt.laplacian_weight;
  settings.threads = opt.threads > 0 ? int(std::min<long>(opt.threads, 64))
                                     : int(std::max(1u, std::thread::hardware_concurrency()));
  return settings;
}

// What the optimizer's callback does after every step: a row of energy.csv (flushed), a row of
// the energy plot, and unless --quiet a progress line on stderr (updated in place on a
// terminal). It asks the optimizer to stop once a stop signal came.
class Progress
{
public:
  Progress(const Pair_run& run, std::ofstream& csv)
    : m_run(run)
    , m_csv(csv)
    , m_terminal(stderr_is_terminal()) {}

  bool operator()(const CIT::Optimization_step& row) {
    const char* mode = row.first_order ? "first" : "second";
    m_csv << row.step << ',' << shortest(row.energy) << ',' << shortest(row.step_size) << ','
          << mode << ',' << shortest(row.seconds) << '\n'
          << std::flush;
    csv_ok = csv_ok && bool(m_csv);
    plot_rows.push_back(Energy_point{int(row.step), row.energy, row.step_size, row.first_order});
    if(row.step > 0) {
      step_seconds.push_back(row.seconds - m_previous_seconds);
      if(!m_run.opt.quiet)
        print(row, mode);
    }
    m_previous_seconds = row.seconds;
    return interrupted == 0;
  }

  // ends the line updated in place
  void end() const {
    if(m_terminal && m_line_length > 0)
      std::cerr << '\n';
  }

  bool csv_ok = true;
  std::vector<double> step_seconds; // duration of each accepted step
  std::vector<Energy_point> plot_rows;

private:
  void print(const CIT::Optimization_step& row, const char* mode) {
    const long steps = m_run.opt.steps;
    std::ostringstream line;
    line << m_run.prefix << "step " << row.step << "  energy " << fixed(row.energy, 6)
         << "  step size " << std::setprecision(3) << row.step_size << "  mode " << mode
         << (row.energy_flips ? " (energy flips)" : "") << "  elapsed " << fixed(row.seconds, 1)
         << " s";
    if(steps > 0) {
      std::vector<double> d = step_seconds;
      std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
      const double left = d[d.size() / 2] * double(std::max(0L, steps - row.step));
      line << "  ~" << fixed(left, 1) << " s left";
    }
    std::string text = line.str();
    if(m_terminal) {
      const std::size_t length = text.size();
      if(length < m_line_length)
        text.append(m_line_length - length, ' ');
      m_line_length = length;
      std::cerr << '\r' << text << std::flush;
    } else {
      std::cerr << text << '\n' << std::flush;
    }
  }

  const Pair_run& m_run;
  std::ofstream& m_csv;
  const bool m_terminal;
  double m_previous_seconds = 0;
  std::size_t m_line_length = 0; // of the last progress line, on a terminal
};

// How the optimized map ends, once its outputs are written: a resume or checkpoint failure is an
// input error, no CIT a failure; nothing otherwise.
inline std::optional<Stop>
check_optimized(const Pair_run& run, const Cit& cit, const CIT::Optimization_report& r) {
  if(r.error == CIT::ERROR_INVALID_CHECKPOINT || r.error == CIT::ERROR_CANNOT_WRITE_FILE) {
    std::cerr << program << ": error: " << run.prefix << r.message << '\n';
    return input_error(r.message);
  }
  if(r.error == CIT::ERROR_NOT_COMPATIBLE || !cit.is_compatible()) {
    const std::string message = "the optimizer found no valid CIT: " + r.message;
    if(!run.opt.quiet)
      std::cout << run.prefix << "cit_failed: " << message << " -> " << run.report_path.string()
                << '\n';
    return cit_failed(message);
  }
  return std::nullopt;
}

// Optimizes the map for --steps (the overlay written later is that of the optimized CIT) and
// writes energy.csv, energy.png and the optimized images; `summary` gets the part of the
// summary line about it.
inline std::optional<Stop> optimize(Pair_run& run, Cit& cit, std::string& summary) {
  const auto t = Clock::now();
  const fs::path csv_path = run.out_dir / "energy.csv";
  std::ofstream csv(csv_path, std::ios::binary);
  csv << "step,energy,step_size,mode,seconds\n" << std::flush;
  if(!csv)
    return input_error("cannot write " + csv_path.string());
  Progress progress(run, csv);
  CIT::Optimization_settings settings = optimization_settings(run.opt);
  settings.callback = [&progress](const CIT::Optimization_step& row) { return progress(row); };
  const CIT::Optimization_report r = CIT::optimize(cit, settings);
  progress.end();
  const double seconds = seconds_since(t);
  run.timing()["optimize"] = seconds;
  if(r.stop_reason == CIT::Optimization_report::CANCELLED && interrupted != 0 && !run.opt.quiet)
    std::cerr << program << ": " << run.prefix << "interrupted by " << signal_name(interrupted)
              << " after step " << r.steps << "; writing the outputs\n";
  const double final_energy = cit.energy();
  run.report["optimization"] = optimization_to_json(r, progress.step_seconds);
  if(!progress.csv_ok)
    return input_error("cannot write " + csv_path.string());
#ifdef CIT_HAVE_STB
  std::string plot_error;
  if(!write_energy_plot((run.out_dir / "energy.png").string(), progress.plot_rows, plot_error))
    return input_error(plot_error);
#endif
  if(std::optional<Stop> stop = check_optimized(run, cit, r))
    return stop;
  run.report["energy"]["final"] = final_energy;
  const std::string error = write_optimized_images(run, cit);
  if(!error.empty())
    return input_error(error);
  summary = " -> " + fixed(final_energy, 4) + " (" + std::to_string(r.steps) + " steps, " +
            optimization_status(r) +
            (r.stalled ? " (stalled: no step found in either mode)" : std::string()) + ", " +
            fixed(seconds, 2) + " s)";
  return std::nullopt;
}

} // namespace cit_map

#endif // CIT_MAP_OPTIMIZE_H
