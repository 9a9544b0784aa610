// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of IO::read_landmarks() on a fixed 42-vertex icosphere (fuzz_common.h). The
// input is the landmark file. One target covers both layouts: the reader detects the layout from
// the number of fields of each line (one field: index format, four: SHREC .vts), not from the
// file name, so no selector byte is needed; the seed corpus holds files of both layouts. Besides
// crashes, sanitizer reports and uncaught exceptions, it checks the documented result: a message
// on failure; on success a detected layout, in-range indices and a coordinate mismatch within the
// tolerance (0 for the index layout).

#include "fuzz_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h>

#include <cstddef>
#include <cstdint>

namespace {

namespace CITIO = CGAL::Compatible_intrinsic_triangulations::IO;
using namespace cit_fuzz;

// the default of read_landmarks()
constexpr double coordinate_tolerance = 1e-4;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Mesh mesh = landmark_mesh();
  Input_file& file = Input_file::instance("landmarks");
  file.write(data, size);

  const CITIO::Landmark_read_result r =
      CITIO::read_landmarks(file.path(), mesh, coordinate_tolerance);
  CIT_FUZZ_CHECK(bool(r) == r.ok());
  if(!r.ok()) {
    CIT_FUZZ_CHECK(!r.message.empty());
    return 0;
  }
  CIT_FUZZ_CHECK(r.message.empty());
  CIT_FUZZ_CHECK(!r.indices.empty());
  for(std::size_t i : r.indices)
    CIT_FUZZ_CHECK(i < num_vertices(mesh));
  CIT_FUZZ_CHECK(r.format == CITIO::LANDMARK_FORMAT_INDEX ||
                 r.format == CITIO::LANDMARK_FORMAT_SHREC_VTS);
  if(r.format == CITIO::LANDMARK_FORMAT_INDEX)
    CIT_FUZZ_CHECK(r.max_coordinate_mismatch == 0.);
  else
    CIT_FUZZ_CHECK(r.max_coordinate_mismatch >= 0. &&
                   r.max_coordinate_mismatch <= coordinate_tolerance);
  return 0;
}
