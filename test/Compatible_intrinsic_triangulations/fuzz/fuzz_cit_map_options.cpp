// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of cit_map's command-line parser (tools/cit_map/options.cpp). The input is a
// command line: its arguments separated by NUL bytes (at most 64 of them). The parser must return
// an error message or options that hold together, and never crash or hang.

#include "fuzz_common.h"

#include "options.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using cit_map::Options;
  std::vector<std::string> args(1, "cit_map");
  std::string current;
  for(std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if(data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += char(data[i]);
    }
  }
  if(args.size() < 64)
    args.push_back(current);
  std::vector<char*> argv;
  for(std::string& a : args)
    argv.push_back(&a[0]);
  argv.push_back(nullptr);
  Options o;
  const std::string error = cit_map::parse_arguments(int(args.size()), argv.data(), o);
  if(error.empty() && !o.help) {
    // what the program relies on after a successful parse
    if(o.mode == Options::FILES) {
      CIT_FUZZ_CHECK(!o.mesh_a.empty() && !o.mesh_b.empty());
      CIT_FUZZ_CHECK((!o.map_ab.empty() && !o.map_ba.empty()) ||
                     (!o.landmarks_a.empty() && !o.landmarks_b.empty()));
    }
    if(o.mode == Options::DEMO)
      CIT_FUZZ_CHECK(!o.demos.empty());
    if(o.mode == Options::DATA_DIR)
      CIT_FUZZ_CHECK(!o.data_dir.empty());
    CIT_FUZZ_CHECK(!o.out.empty());
    CIT_FUZZ_CHECK(o.threads >= 0 && o.checkpoint_every >= 0);
  } else if(!o.help) {
    CIT_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
