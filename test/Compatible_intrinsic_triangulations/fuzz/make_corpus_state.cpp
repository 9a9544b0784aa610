// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the seed corpus of the two targets that are not file readers of the package's IO:
// make_corpus_state <output dir>. scripts/fuzz.sh corpus runs it after make_corpus.
// - checkpoint: checkpoints of a few optimizer steps on the fixed pair of
//   fuzz_checkpoint_fixture.h, without their checksum line (the target appends the right one,
//   so that mutations reach the parser behind it), and one complete file;
// - cit_map_options: command lines of cit_map, arguments separated by NUL bytes.
// Separate from make_corpus because it compiles the optimizer.

#include "fuzz_checkpoint_fixture.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace cit_fuzz;

void write_seed(const fs::path& dir, const std::string& name, const std::string& contents) {
  std::ofstream out(dir / name, std::ios::binary);
  out << contents;
  CIT_FUZZ_CHECK(bool(out));
}

std::string read_all(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

// a checkpoint after `steps` optimizer steps on the fixed pair
std::string checkpoint_after(int steps, const fs::path& scratch) {
  const Checkpoint_fixture& f = checkpoint_fixture();
  Cit cit(f.a, f.b);
  CIT_FUZZ_CHECK(cit.initialize(f.a_img, f.b_img) == CIT::OK);
  CIT::Optimization_settings s = Checkpoint_fixture::settings();
  s.max_steps = steps;
  s.checkpoint_file = (scratch / "checkpoint.tmp").string();
  CIT_FUZZ_CHECK(CIT::optimize(cit, s).stop_reason == CIT::Optimization_report::MAX_STEPS);
  return read_all(s.checkpoint_file);
}

std::string without_checksum_line(const std::string& file) {
  const std::size_t line = file.rfind("checksum ");
  CIT_FUZZ_CHECK(line != std::string::npos);
  return file.substr(0, line);
}

std::string command_line(const std::vector<std::string>& args) {
  std::string s;
  for(std::size_t i = 0; i < args.size(); ++i) {
    if(i > 0)
      s += '\0';
    s += args[i];
  }
  return s;
}

} // namespace

int main(int argc, char** argv) {
  if(argc != 2) {
    std::cerr << "usage: make_corpus_state <output dir>\n";
    return 2;
  }
  const fs::path root = argv[1];
  const fs::path checkpoints = root / "checkpoint", options = root / "cit_map_options";
  for(const fs::path& d : {checkpoints, options}) {
    fs::remove_all(d);
    fs::create_directories(d);
  }
  std::size_t bytes = 0;
  for(int steps : {1, 3}) {
    const std::string file = checkpoint_after(steps, checkpoints);
    const std::string body = without_checksum_line(file);
    write_seed(checkpoints, "steps_" + std::to_string(steps) + "_body.txt", body);
    bytes += body.size();
    if(steps == 1) {
      write_seed(checkpoints, "steps_1_complete.txt", file);
      bytes += file.size();
    }
  }
  fs::remove(checkpoints / "checkpoint.tmp");
  const std::vector<std::vector<std::string>> lines = {
      {"--help"},
      {"--demo"},
      {"--demo", "genus1", "--demo-faces", "1000", "--steps", "20", "--out", "out"},
      {"--mesh-a", "A.off", "--mesh-b", "B.off", "--map-ab", "AtoB.txt", "--map-ba", "BtoA.txt",
       "--steps", "0", "--quiet"},
      {"--mesh-a", "A.off", "--mesh-b", "B.off", "--landmarks-a", "a.vts", "--landmarks-b", "b.vts",
       "--cones", "0,3,5,7", "--initial-map", "low-distortion", "--fix-anchors"},
      {"--data-dir", "vase", "--threads", "2", "--checkpoint", "state.txt", "--checkpoint-every",
       "5", "--resume", "old.txt", "--laplacian-weight", "0.5", "--incremental-trials", "off"},
      {"--demo", "genus0", "--uv-atlas-a", "cylindrical", "--texture-a", "checker", "--render",
       "--energy-flips", "never", "--verbose"},
      {"--mesh-a", "A.off", "--demo"},
      {"--steps", "-3"},
      {"--cones", "1,,2"},
  };
  for(std::size_t i = 0; i < lines.size(); ++i) {
    const std::string s = command_line(lines[i]);
    write_seed(options, "line_" + std::to_string(i) + ".bin", s);
    bytes += s.size();
  }
  std::cout << "make_corpus_state: wrote 3 checkpoint and " << lines.size()
            << " command-line seeds, " << bytes << " bytes, to " << root.string() << '\n';
  return 0;
}
