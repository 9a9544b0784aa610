// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_batch: runs cit_map over a list of pairs on one machine, a given number of pairs at a
// time, and writes one summary table (CSV and Markdown) from the pairs' report.json files.
// A half-finished list resumes where it stopped: pairs with a result are not run again.
// On several machines, each row can be run on its own (--row K: a Slurm array task, a GNU
// parallel job) and the table written afterwards (--summarize). Run `cit_batch --help`.

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const char* const usage = R"(usage: cit_batch [options] PAIRS.csv OUT

Runs cit_map on every pair of PAIRS.csv, writing each pair's outputs into OUT/pairs/NAME/
(cit_map's files, log.txt with its stdout and stderr, batch.json with the exit code, the wall
time and the peak memory), then the table OUT/summary.csv and OUT/summary.md (also printed).
A pair with a batch.json is finished and is not run again (unless --rerun): running the same
command after an interruption finishes the list.

PAIRS.csv: a header line naming the columns, then one pair per line; '#' starts a comment line.
  name         required, unique: letters, digits, '.', '_', '-' (the output directory)
  mesh_a, mesh_b           the meshes (cit_map --mesh-a/-b)
  landmarks_a, landmarks_b landmark files (--landmarks-a/-b), or
  map_ab, map_ba           vertex-image files (--map-ab/--map-ba), or
  data_dir                 the reference's layout (--data-dir)
  options      further cit_map options, separated by spaces (for example "--steps 50" or
               "--demo genus0 --demo-faces 500")
Empty cells are left out. Relative paths are relative to the directory of PAIRS.csv. Fields may
be quoted with "..." ("" inside for a quote).

options:
  --jobs N        pairs run at once (default 1)
  --threads N     cit_map --threads for every pair (default: the hardware threads divided by
                  --jobs, at least 1)
  --cit-map PATH  the cit_map program (default: cit_map next to cit_batch, else on PATH)
  --row K         run only data row K (1-based, comment lines not counted) and write no table:
                  one task of a Slurm job array or of GNU parallel (see the manual)
  --rows          print the number of data rows and exit (for sbatch --array=1-N)
  --summarize     run nothing, only write the table from OUT/pairs/*
  --rerun         run finished pairs again
  --quiet         print only errors
  --help, -h      print this help

The table has one row per pair, in the order of PAIRS.csv: status (cit_map's, or "not run"),
CIT built, initial and final energy, optimization status and steps, failed/total trial CIT
builds, largest landmark error (fraction of the bounding-box diagonal), wall time, peak memory
(resident set of the cit_map process) and cit_map's exit code.

exit codes: 0 every pair run (whatever its outcome), 1 some pair could not be started or was
interrupted, or the table could not be written, 2 bad input (options, PAIRS.csv, OUT).
)";

struct Pair_row
{
  std::string name;
  std::map<std::string, std::string> cells;
};

// SIGINT, SIGTERM and SIGHUP stop the list: no pair is started any more, and the signal is
// passed on once to every running cit_map (each in a process group of its own, so that a
// terminal's Ctrl-C reaches it only through cit_batch), which then writes its outputs and
// stops. The interrupted pairs are left unfinished (no batch.json) and run again next time.
std::atomic<int> interrupted{0};
constexpr int max_jobs = 1024;
std::atomic<pid_t> running[max_jobs]; // per worker: the cit_map it waits for, or 0
extern "C" void on_signal(int s) {
  if(interrupted.exchange(s) != 0)
    return;
  for(std::atomic<pid_t>& pid : running) {
    const pid_t p = pid.load();
    if(p > 0)
      kill(-p, s);
  }
}

// Splits a CSV line into fields ("..." quoting, "" a quote); false if a quote is not closed.
bool split_csv(const std::string& line, std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  bool quoted = false;
  for(std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if(quoted) {
      if(c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if(c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if(c == '"') {
      quoted = true;
    } else if(c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  for(std::string& f : fields) { // trim spaces around unquoted content
    const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? std::string() : f.substr(a, b - a + 1);
  }
  return !quoted;
}

// Reads PAIRS.csv; an empty error on success.
std::string read_pairs(const fs::path& file, std::vector<Pair_row>& rows) {
  std::ifstream in(file, std::ios::binary);
  if(!in)
    return file.string() + ": cannot read file";
  static const char* const known[] = {"name",   "mesh_a", "mesh_b",   "landmarks_a", "landmarks_b",
                                      "map_ab", "map_ba", "data_dir", "options"};
  std::vector<std::string> header;
  std::string line;
  int number = 0;
  std::map<std::string, int> names;
  while(std::getline(in, line)) {
    ++number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if(first == std::string::npos || line[first] == '#')
      continue;
    if(line.find('\0') != std::string::npos)
      return file.string() + ":" + std::to_string(number) + ": NUL byte in the line";
    std::vector<std::string> fields;
    if(!split_csv(line, fields))
      return file.string() + ":" + std::to_string(number) + ": unclosed quote";
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if(header.empty()) {
      header = fields;
      for(const std::string& h : header)
        if(std::find(std::begin(known), std::end(known), h) == std::end(known))
          return where + "unknown column '" + h +
                 "' (columns: name, mesh_a, mesh_b, landmarks_a, landmarks_b, map_ab, "
                 "map_ba, data_dir, options)";
      for(std::size_t i = 0; i < header.size(); ++i)
        for(std::size_t j = 0; j < i; ++j)
          if(header[i] == header[j])
            return where + "column '" + header[i] + "' given twice";
      if(std::find(header.begin(), header.end(), "name") == header.end())
        return where + "no 'name' column";
      continue;
    }
    if(fields.size() != header.size())
      return where + std::to_string(fields.size()) + " fields, the header has " +
             std::to_string(header.size());
    Pair_row row;
    for(std::size_t i = 0; i < header.size(); ++i)
      if(!fields[i].empty())
        row.cells[header[i]] = fields[i];
    row.name = row.cells["name"];
    row.cells.erase("name");
    if(row.name.empty())
      return where + "empty name";
    for(char c : row.name)
      if(!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
        return where + "name '" + row.name + "': only letters, digits, '.', '_' and '-'";
    if(row.name == "." || row.name == "..")
      return where + "name '" + row.name + "' is not a directory name";
    if(names.count(row.name))
      return where + "name '" + row.name + "' already used on line " +
             std::to_string(names[row.name]);
    names[row.name] = number;
    rows.push_back(row);
  }
  if(header.empty())
    return file.string() + ": no header line";
  return std::string();
}

// the cit_map command line of a row (program first)
std::vector<std::string> command_of(const Pair_row& row,
                                    const fs::path& base,
                                    const std::string& cit_map,
                                    int threads,
                                    const fs::path& out) {
  std::vector<std::string> cmd = {cit_map};
  static const std::pair<const char*, const char*> file_options[] = {
      {"mesh_a", "--mesh-a"},           {"mesh_b", "--mesh-b"}, {"landmarks_a", "--landmarks-a"},
      {"landmarks_b", "--landmarks-b"}, {"map_ab", "--map-ab"}, {"map_ba", "--map-ba"},
      {"data_dir", "--data-dir"}};
  for(const auto& fo : file_options) {
    auto it = row.cells.find(fo.first);
    if(it == row.cells.end())
      continue;
    fs::path p(it->second);
    if(p.is_relative())
      p = base / p;
    cmd.push_back(fo.second);
    cmd.push_back(p.lexically_normal().string());
  }
  auto it = row.cells.find("options");
  if(it != row.cells.end()) {
    std::istringstream words(it->second);
    std::string w;
    while(words >> w)
      cmd.push_back(w);
  }
  cmd.push_back("--threads");
  cmd.push_back(std::to_string(threads));
  cmd.push_back("--out");
  cmd.push_back(out.string());
  return cmd;
}

std::string quote_for_shell(const std::string& s) {
  if(!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                       "0123456789-_./=:,+") == std::string::npos)
    return s;
  std::string q = "'";
  for(char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool write_text(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if(!(out.flush()))
      return false;
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  return !ec;
}

// Runs one pair; returns false if it could not be started or was interrupted (no batch.json).
bool run_pair(const Pair_row& row,
              const fs::path& base,
              const std::string& cit_map,
              int threads,
              const fs::path& out_root,
              bool quiet,
              std::mutex& print,
              std::atomic<pid_t>& slot) {
  const fs::path dir = out_root / "pairs" / row.name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if(ec) {
    std::lock_guard<std::mutex> lock(print);
    std::cerr << "cit_batch: " << row.name << ": cannot create " << dir << ": " << ec.message()
              << '\n';
    return false;
  }
  fs::remove(dir / "batch.json", ec);
  const std::vector<std::string> cmd = command_of(row, base, cit_map, threads, dir);
  std::string command_line;
  for(const std::string& w : cmd)
    command_line += (command_line.empty() ? "" : " ") + quote_for_shell(w);
  if(!quiet) {
    std::lock_guard<std::mutex> lock(print);
    std::cout << "cit_batch: " << row.name << ": " << command_line << '\n' << std::flush;
  }
  const std::string log = (dir / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for(const std::string& w : cmd)
    argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0); // a process group of its own
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if(spawned == 0) {
    slot = pid;
    if(interrupted != 0) // the signal came before the slot was set
      kill(-pid, interrupted.load());
  }
  if(spawned != 0) {
    std::lock_guard<std::mutex> lock(print);
    std::cerr << "cit_batch: " << row.name << ": cannot start " << cmd[0] << ": "
              << std::strerror(spawned) << '\n';
    return false;
  }
  int status = 0;
  struct rusage usage;
  std::memset(&usage, 0, sizeof(usage));
  while(wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  slot = 0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int exit_code = -1;
  if(WIFEXITED(status))
    exit_code = WEXITSTATUS(status);
  else if(WIFSIGNALED(status))
    exit_code = 128 + WTERMSIG(status);
  if(interrupted != 0) { // stopped by the user or the scheduler: not finished
    std::lock_guard<std::mutex> lock(print);
    std::cerr << "cit_batch: " << row.name << ": interrupted, left unfinished\n";
    return false;
  }
  Json b;
  b["command"] = command_line;
  b["exit_code"] = exit_code;
  b["wall_s"] = seconds;
  b["peak_memory_mb"] = double(usage.ru_maxrss) / 1024.; // kilobytes on Linux
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  b["host"] = host;
  if(!write_text(dir / "batch.json", b.dump(2) + "\n")) {
    std::lock_guard<std::mutex> lock(print);
    std::cerr << "cit_batch: " << row.name << ": cannot write " << dir / "batch.json" << '\n';
    return false;
  }
  if(!quiet) {
    std::lock_guard<std::mutex> lock(print);
    std::cout << "cit_batch: " << row.name << ": exit " << exit_code << " after " << std::fixed
              << std::setprecision(2) << seconds << " s\n"
              << std::flush;
  }
  return true;
}

bool finished(const fs::path& out_root, const Pair_row& row) {
  return fs::exists(out_root / "pairs" / row.name / "batch.json");
}

// the value at a path of keys, or null
Json at(const Json& j, std::initializer_list<const char*> keys) {
  const Json* x = &j;
  for(const char* k : keys) {
    if(!x->is_object() || !x->contains(k))
      return Json();
    x = &(*x)[k];
  }
  return *x;
}

std::string number_text(const Json& v, int precision) {
  if(!v.is_number())
    return "";
  std::ostringstream os;
  os << std::setprecision(precision) << v.get<double>();
  return os.str();
}

// Writes OUT/summary.csv and OUT/summary.md, the Markdown one also into `table`; false if they
// cannot be written.
bool summarize(const std::vector<Pair_row>& rows, const fs::path& out_root, std::string& table) {
  const std::vector<std::string> columns = {
      "name",         "status",         "cit_built",     "initial_energy", "final_energy",
      "optimization", "steps",          "failed_trials", "trials",         "landmark_error_max",
      "wall_s",       "peak_memory_mb", "exit_code"};
  std::ostringstream csv, md;
  for(std::size_t i = 0; i < columns.size(); ++i)
    csv << (i ? "," : "") << columns[i];
  csv << '\n';
  md << "| pair | status | CIT | initial energy | final energy | optimization | steps | failed / "
        "total trials | landmark error | time (s) | memory (MB) | exit |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Pair_row& row : rows) {
    const fs::path dir = out_root / "pairs" / row.name;
    Json report, batch;
    auto load = [&](const fs::path& f, Json& j) {
      std::ifstream in(f, std::ios::binary);
      if(!in)
        return false;
      try {
        in >> j;
      } catch(const std::exception&) {
        j = Json();
        return false;
      }
      return true;
    };
    const bool has_batch = load(dir / "batch.json", batch);
    const bool has_report = load(dir / "report.json", report);
    std::vector<std::string> v(columns.size());
    v[0] = row.name;
    if(!has_batch) {
      v[1] = "not run";
    } else if(!has_report) {
      v[1] = "no report";
    } else {
      const Json s = at(report, {"status"});
      v[1] = s.is_string() ? s.get<std::string>() : "?";
      const Json cit = at(report, {"cit", "valid"});
      v[2] = cit.is_boolean() ? (cit.get<bool>() ? "yes" : "no") : "";
      v[3] = number_text(at(report, {"energy", "initial"}), 7);
      v[4] = number_text(at(report, {"energy", "final"}), 7);
      const Json os = at(report, {"optimization", "status"});
      v[5] = os.is_string() ? os.get<std::string>() : "";
      v[6] = number_text(at(report, {"optimization", "steps"}), 10);
      v[7] = number_text(at(report, {"optimization", "cit_builds_failed"}), 10);
      v[8] = number_text(at(report, {"optimization", "cit_builds"}), 10);
      v[9] = number_text(at(report, {"landmark_error", "max"}), 4);
    }
    if(has_batch) {
      v[10] = number_text(at(batch, {"wall_s"}), 4);
      v[11] = number_text(at(batch, {"peak_memory_mb"}), 4);
      v[12] = number_text(at(batch, {"exit_code"}), 4);
    }
    for(std::size_t i = 0; i < v.size(); ++i) {
      const bool needs_quotes = v[i].find_first_of(",\"") != std::string::npos;
      std::string cell = v[i];
      if(needs_quotes) {
        std::string q = "\"";
        for(char c : cell)
          q += c == '"' ? std::string("\"\"") : std::string(1, c);
        cell = q + "\"";
      }
      csv << (i ? "," : "") << cell;
    }
    csv << '\n';
    auto md_cell = [](std::string s) {
      std::string r;
      for(char c : s)
        r += c == '|' ? std::string("\\|") : std::string(1, c);
      return r;
    };
    const std::string trials = v[8].empty() ? "" : v[7] + " / " + v[8];
    md << "| " << md_cell(v[0]) << " | " << v[1] << " | " << v[2] << " | " << v[3] << " | " << v[4]
       << " | " << v[5] << " | " << v[6] << " | " << trials << " | " << v[9] << " | " << v[10]
       << " | " << v[11] << " | " << v[12] << " |\n";
  }
  table = md.str();
  if(!write_text(out_root / "summary.csv", csv.str()) ||
     !write_text(out_root / "summary.md", table)) {
    std::cerr << "cit_batch: cannot write " << out_root / "summary.csv"
              << " or summary.md\n";
    return false;
  }
  return true;
}

bool parse_count(const std::string& s, long lo, long hi, long& value) {
  if(s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  value = std::stol(s);
  return value >= lo && value <= hi;
}

} // namespace

int main(int argc, char** argv) {
  long jobs = 1, threads = 0, only_row = 0;
  bool summarize_only = false, rerun = false, quiet = false, print_rows = false;
  std::string cit_map;
  std::vector<std::string> positional;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* what) -> std::string {
      if(i + 1 >= argc) {
        std::cerr << "cit_batch: " << arg << " needs " << what << "\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if(arg == "--help" || arg == "-h") {
      std::cout << usage;
      return 0;
    } else if(arg == "--jobs") {
      if(!parse_count(value("a count"), 1, max_jobs, jobs)) {
        std::cerr << "cit_batch: --jobs: expected 1 to 1024\n";
        return 2;
      }
    } else if(arg == "--threads") {
      if(!parse_count(value("a count"), 1, 1024, threads)) {
        std::cerr << "cit_batch: --threads: expected 1 to 1024\n";
        return 2;
      }
    } else if(arg == "--row") {
      if(!parse_count(value("a row number"), 1, 100000000, only_row)) {
        std::cerr << "cit_batch: --row: expected a data row number from 1\n";
        return 2;
      }
    } else if(arg == "--cit-map") {
      cit_map = value("a program");
    } else if(arg == "--rows") {
      print_rows = true;
    } else if(arg == "--summarize") {
      summarize_only = true;
    } else if(arg == "--rerun") {
      rerun = true;
    } else if(arg == "--quiet") {
      quiet = true;
    } else if(!arg.empty() && arg[0] == '-') {
      std::cerr << "cit_batch: unknown option " << arg << " (see --help)\n";
      return 2;
    } else {
      positional.push_back(arg);
    }
  }
  if(positional.size() != (print_rows ? 1u : 2u)) {
    std::cerr << "cit_batch: expected PAIRS.csv and OUT (see --help)\n";
    return 2;
  }
  const fs::path pairs_file = positional[0];
  std::vector<Pair_row> rows;
  const std::string error = read_pairs(pairs_file, rows);
  if(!error.empty()) {
    std::cerr << "cit_batch: " << error << '\n';
    return 2;
  }
  if(print_rows) {
    std::cout << rows.size() << '\n';
    return 0;
  }
  if(only_row > long(rows.size())) {
    std::cerr << "cit_batch: --row " << only_row << ": " << pairs_file.string() << " has "
              << rows.size() << " data rows\n";
    return 2;
  }
  const fs::path out_root = positional[1];
  std::error_code ec;
  if(fs::exists(out_root) && !fs::is_directory(out_root)) {
    std::cerr << "cit_batch: " << out_root.string() << " exists and is not a directory\n";
    return 2;
  }
  fs::create_directories(out_root / "pairs", ec);
  if(ec) {
    std::cerr << "cit_batch: cannot create " << (out_root / "pairs").string() << ": "
              << ec.message() << '\n';
    return 2;
  }
  if(cit_map.empty()) {
    char self[4096] = {0};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    const fs::path next_to =
        n > 0 ? fs::path(std::string(self, std::size_t(n))).parent_path() / "cit_map" : fs::path();
    cit_map = !next_to.empty() && fs::exists(next_to) ? next_to.string() : std::string("cit_map");
  }
  if(threads == 0)
    threads = std::max(1L, long(std::max(1u, std::thread::hardware_concurrency())) / jobs);
  const fs::path base = fs::absolute(pairs_file).parent_path();

  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for(int s : {SIGINT, SIGTERM, SIGHUP})
    sigaction(s, &action, nullptr);

  std::vector<std::size_t> todo;
  std::size_t skipped = 0;
  if(!summarize_only)
    for(std::size_t i = 0; i < rows.size(); ++i) {
      if(only_row > 0 && long(i + 1) != only_row)
        continue;
      if(!rerun && finished(out_root, rows[i])) {
        ++skipped;
        continue;
      }
      todo.push_back(i);
    }
  if(!quiet && !summarize_only)
    std::cout << "cit_batch: " << todo.size() << " pair(s) to run, " << skipped
              << " already finished, " << jobs << " at a time, " << threads << " thread(s) each\n"
              << std::flush;
  std::mutex print;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> all_ok{true};
  std::vector<std::thread> workers;
  for(long w = 0; w < std::min<long>(jobs, long(todo.size())); ++w)
    workers.emplace_back([&, w]() {
      for(;;) {
        const std::size_t k = next++;
        if(k >= todo.size() || interrupted != 0)
          return;
        if(!run_pair(rows[todo[k]], base, cit_map, int(threads), out_root, quiet, print,
                     running[w]))
          all_ok = false;
      }
    });
  for(std::thread& t : workers)
    t.join();
  if(interrupted != 0) {
    std::cerr << "cit_batch: interrupted; run the same command again to finish the list\n";
    return 1;
  }
  if(only_row > 0)
    return all_ok ? 0 : 1;
  std::string table;
  if(!summarize(rows, out_root, table))
    return 1;
  if(!quiet)
    std::cout << "\n"
              << table << "\ncit_batch: " << (out_root / "summary.csv").string() << ", "
              << (out_root / "summary.md").string() << '\n';
  return all_ok ? 0 : 1;
}
