// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fixed pair and optimizer settings of the checkpoint fuzz target, shared with the seed
// generator (make_corpus), which writes a checkpoint of three steps on them: a checkpoint is
// only accepted for the meshes and path-changing settings it was written for.

#ifndef CIT_FUZZ_CHECKPOINT_FIXTURE_H
#define CIT_FUZZ_CHECKPOINT_FIXTURE_H

#include "fuzz_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/demo_pairs.h>

#include <memory>
#include <string>

namespace cit_fuzz {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
typedef CIT::Compatible_intrinsic_triangulation_3<Mesh> Cit;
typedef Cit::Face_location Loc;

struct Checkpoint_fixture
{
  Mesh a, b;
  Mesh::Property_map<V, Loc> a_img, b_img;
  // a CIT constructed on the meshes, not initialized (what a resumed run starts from)
  std::unique_ptr<Cit> constructed_cit;
  const Cit& constructed;
  Checkpoint_fixture()
    : constructed(make(a, b, a_img, b_img, constructed_cit)) {}

private:
  static const Cit& make(Mesh& a,
                         Mesh& b,
                         Mesh::Property_map<V, Loc>& a_img,
                         Mesh::Property_map<V, Loc>& b_img,
                         std::unique_ptr<Cit>& cit) {
    a_img = a.add_property_map<V, Loc>("v:image").first;
    b_img = b.add_property_map<V, Loc>("v:image").first;
    CIT::Demo_pair_options o;
    o.target_faces = 60; // a small pair: checkpoints of about 35 kB without the history
    CIT::make_demo_pair_genus1(a, b, a_img, b_img, o);
    cit = std::make_unique<Cit>(a, b);
    CIT_FUZZ_CHECK(cit->error_code() == CIT::OK);
    return *cit;
  }

public:
  // without temporal smoothing, so that the checkpoints carry no history matrices (the
  // history's binary block is read like the CIT's, which stays)
  static CIT::Optimization_settings settings() {
    CIT::Optimization_settings s;
    s.temporal_smoothing = false;
    return s;
  }
};

inline const Checkpoint_fixture& checkpoint_fixture() {
  static const Checkpoint_fixture f;
  return f;
}

} // namespace cit_fuzz

#endif // CIT_FUZZ_CHECKPOINT_FIXTURE_H
