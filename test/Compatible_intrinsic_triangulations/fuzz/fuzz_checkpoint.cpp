// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of the optimizer's checkpoint loader (Optimization_settings::resume_file).
// A checkpoint ends with a checksum of every byte before it, so that random bytes would only
// ever reach the checksum test. The input is therefore the body of a checkpoint, to which the
// target appends the right checksum line (unless the input ends with a checksum line of its
// own, which exercises the test itself); the loader must then refuse it with RESUME_FAILED and
// a message naming the file, or accept it, and never crash, hang or leak.

#include "fuzz_checkpoint_fixture.h"

#include <CGAL/Compatible_intrinsic_triangulations/internal/checksum.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cit_fuzz;
  const Checkpoint_fixture& f = checkpoint_fixture();
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string tag = "checksum ";
  const bool has_checksum = bytes.size() >= tag.size() + 17 && bytes.back() == '\n' &&
                            bytes.compare(bytes.size() - tag.size() - 17, tag.size(), tag) == 0;
  if(!has_checksum)
    bytes += tag + CIT::internal::Checksum::to_hex(CIT::internal::Checksum::of(bytes)) + "\n";
  Input_file& file = Input_file::instance("checkpoint");
  file.write(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  // a CIT only constructed on the meshes (a copy of the fixture's, which saves reading and
  // validating the meshes for every input): the checkpoint restores it from the file alone
  Cit cit(f.constructed);
  CIT::Optimization_settings s = Checkpoint_fixture::settings();
  s.resume_file = file.path();
  s.max_steps = 0; // only the loading: no step after it
  const CIT::Optimization_report r = CIT::optimize(cit, s);
  if(r.error == CIT::ERROR_INVALID_CHECKPOINT) {
    CIT_FUZZ_CHECK(r.message.find(file.path()) != std::string::npos);
  } else {
    // accepted: a valid CIT whose energy is the saved one
    CIT_FUZZ_CHECK(r.stop_reason == CIT::Optimization_report::MAX_STEPS);
    CIT_FUZZ_CHECK(cit.is_compatible());
    CIT_FUZZ_CHECK(!r.rows.empty() && cit.energy() == r.rows.back().energy);
  }
  return 0;
}
