// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_CHECKPOINT_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_CHECKPOINT_H

// The optimizer's checkpoint format: a versioned text file with the run's settings, the history
// of the quasi-Newton scheme, the report rows and the CIT state of both sides (binary blocks as
// hexadecimal), fingerprinted by the input meshes so that a checkpoint cannot resume another pair.
// Member functions of Optimizer (internal/optimizer.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Cit>
auto Optimizer<Cit>::input_fingerprint() const -> Input_fingerprint {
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
                         {"patch_repair_rounds", double(o.patch_repair_rounds)},
                         {"separate_coinciding_images", double(o.separate_coinciding_images)},
                         {"flip_toward_other_metric", double(o.flip_toward_other_metric)}};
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

template <class Cit>
void Optimizer<Cit>::write_hex(std::ostream& os, double x) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a", x);
  os << buf;
}

template <class Cit>
template <class T>
bool Optimizer<Cit>::read_raw(std::istream& is, T* data, std::size_t count) {
  is.read(reinterpret_cast<char*>(data), std::streamsize(count * sizeof(T)));
  return bool(is);
}

template <class Cit>
bool Optimizer<Cit>::read_hex(std::istream& is, double& x) {
  std::string tok;
  if(!(is >> tok))
    return false;
  char* end = nullptr;
  x = std::strtod(tok.c_str(), &end);
  return end && *end == '\0';
}

template <class Cit>
bool Optimizer<Cit>::save_checkpoint(const std::string& file,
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
       << report.incremental_cit_trials << ' ' << report.partial_cit_trials << ' '
       << report.in_place_over_rebuilt_trials << '\n';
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

template <class Cit>
std::string Optimizer<Cit>::read_checked_checkpoint(const std::string& file, std::string& body) {
  std::string contents;
  {
    std::ifstream in(file, std::ios::binary);
    if(!in)
      return "cannot open the checkpoint";
    std::ostringstream all;
    all << in.rdbuf();
    if(in.bad())
      return "cannot read the checkpoint";
    contents = all.str();
  }
  std::string tag;
  int version = 0;
  {
    std::istringstream header(contents.substr(0, 64));
    if(!(header >> tag >> version) || tag != "cit-optimizer-checkpoint")
      return "not an optimizer checkpoint";
  }
  if(version != checkpoint_version)
    return "a checkpoint of version " + std::to_string(version) + ", this version reads " +
           std::to_string(checkpoint_version) +
           " only (the first with a checksum and the fingerprints of the inputs): start "
           "the optimization again";
  // the last line: "checksum" and 16 hexadecimal digits, over every byte before it
  const std::string checksum_tag = "checksum ";
  const std::size_t line_size = checksum_tag.size() + 17;
  if(contents.size() < line_size || contents.back() != '\n' ||
     contents.compare(contents.size() - line_size, checksum_tag.size(), checksum_tag) != 0 ||
     (contents.size() > line_size && contents[contents.size() - line_size - 1] != '\n'))
    return "the checkpoint is truncated or damaged (it does not end with its checksum)";
  body = contents.substr(0, contents.size() - line_size);
  const std::string saved_sum = contents.substr(contents.size() - 17, 16);
  if(saved_sum != Checksum::to_hex(Checksum::of(body)))
    return "the checkpoint is damaged: its checksum does not match its contents";
  return std::string();
}

template <class Cit>
std::string Optimizer<Cit>::read_checkpoint_images(std::istream& is, Images& images) const {
  for(int side = 0; side < 2; ++side) {
    images[side].resize(m_n[side]);
    const Triangulation& I = m_cit.core().tri[1 - side].input();
    for(Surface_point& p : images[side]) {
      int kind = 0;
      if(!(is >> kind >> p.element) || kind < 0 || kind > 2)
        return "bad image line";
      p.kind = Surface_point::Kind(kind);
      for(double& c : p.coordinates)
        if(!read_hex(is, c))
          return "bad image coordinates";
      const int cap = p.is_vertex() ? I.vertices_capacity()
                      : p.is_edge() ? I.edges_capacity()
                                    : I.faces_capacity();
      if(p.element < 0 || p.element >= cap)
        return "an image refers to a missing element";
    }
  }
  return std::string();
}

template <class Cit>
std::string Optimizer<Cit>::read_checkpoint_history(std::istream& is,
                                                    std::deque<History_entry>& history) const {
  std::string tag;
  std::size_t nhistory = 0;
  if(!(is >> tag >> nhistory) || tag != "history" || nhistory > 1000)
    return "bad history line";
  history.resize(nhistory);
  const int N = 2 * (m_n[0] + m_n[1]);
  for(History_entry& h : history) {
    long rows = 0, nnz = 0;
    if(!(is >> tag >> rows >> nnz) || tag != "entry" || rows != N || nnz < 0 || nnz > long(N) * N ||
       is.get() != '\n')
      return "bad history entry";
    if(!Tri::stream_holds(is, std::uint64_t(N) * sizeof(double) +
                                  (std::uint64_t(N) + 1 + std::uint64_t(nnz)) * sizeof(int) +
                                  std::uint64_t(nnz) * sizeof(double)))
      return "truncated history entry";
    h.gradient.resize(N);
    std::vector<int> outer(std::size_t(N) + 1), inner(nnz);
    std::vector<double> values(nnz);
    if(!read_raw(is, h.gradient.data(), std::size_t(N)) ||
       !read_raw(is, outer.data(), outer.size()) || !read_raw(is, inner.data(), inner.size()) ||
       !read_raw(is, values.data(), values.size()))
      return "truncated history entry";
    if(outer[0] != 0 || outer[N] != nnz)
      return "inconsistent history entry";
    for(int c = 0; c < N; ++c)
      if(outer[c + 1] < outer[c])
        return "inconsistent history entry";
    for(int r : inner)
      if(r < 0 || r >= N)
        return "inconsistent history entry";
    h.hessian = Eigen::Map<const Sparse>(N, N, nnz, outer.data(), inner.data(), values.data());
  }
  return std::string();
}

template <class Cit>
bool Optimizer<Cit>::load_checkpoint(const std::string& file,
                                     State& st,
                                     Optimization_report& report,
                                     std::string& error) {
  auto bad = [&](const std::string& what) {
    error = file + ": " + what;
    return false;
  };
  std::string body;
  const std::string problem = read_checked_checkpoint(file, body);
  if(!problem.empty())
    return bad(problem);
  std::istringstream is(body, std::ios::binary);
  std::string tag;
  int version = 0;
  is >> tag >> version; // checked by read_checked_checkpoint()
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
  // the options the options line does not hold are those of the CIT given, which the
  // fingerprint just compared with the saved ones
  Initialization_options o = m_cit.initialization_options();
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
       report.cit_builds >> m_history_resets >> m_transport_failures >> report.failed_cit_builds >>
       report.incremental_cit_trials >> report.partial_cit_trials >>
       report.in_place_over_rebuilt_trials))
    return bad("bad state line");
  if(report.steps < 0 || !(std::isfinite(st.wL) && st.wL > 0) || !std::isfinite(m_smax) ||
     st.successes < 0 || st.successes_before < 0 || report.mode_switches < 0 ||
     report.cit_builds < 0 || m_history_resets < 0 || m_transport_failures < 0 ||
     report.failed_cit_builds < 0 || report.incremental_cit_trials < 0 ||
     report.partial_cit_trials < 0 || report.in_place_over_rebuilt_trials < 0)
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
    r.energy_flips = o.energy_flip_margin >= 0 &&
                     (report.energy_flips_from_step < 0 || r.step > report.energy_flips_from_step);
  }
  if(!(is >> tag) || tag != "images")
    return bad("missing images");
  std::array<std::vector<Surface_point>, 2> images;
  const std::string problem_images = read_checkpoint_images(is, images);
  if(!problem_images.empty())
    return bad(problem_images);
  std::deque<History_entry> history;
  const std::string problem_history = read_checkpoint_history(is, history);
  if(!problem_history.empty())
    return bad(problem_history);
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

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OPTIMIZER_CHECKPOINT_H
