// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of IO::read_vertex_images(): the input is the triplet file ("src dst w"
// lines, the reference's IJV format, the only one the reader accepts) mapping the vertices of a
// fixed octahedron onto a fixed target mesh (see fuzz_common.h). Besides crashes, sanitizer
// reports and uncaught exceptions (the reader is documented never to throw on bad contents), it
// checks the documented contract of the result:
// - on failure, a message and an untouched image map;
// - on success, statistics that add up, valid face locations, and an identical result when the
//   images are written with write_vertex_images() and read back;
// and runs check_vertex_pair_consistency() on the result.

#include "fuzz_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace CITIO = CGAL::Compatible_intrinsic_triangulations::IO;
using namespace cit_fuzz;

using Loc = std::pair<F, std::array<K::FT, 3>>;
using Image_map = Mesh::Property_map<V, Loc>;

// A value the reader never stores, to detect writes on failure.
const Loc sentinel(Mesh::null_face(), {{-1., -1., -1.}});

struct Fixture
{
  Mesh source = octahedron();
  Mesh target = vertex_image_target();
  Image_map images, images_again;
  CITIO::Vertex_image_read_result failed; // a failed read, for check_vertex_pair_consistency()

  Fixture() {
    failed.error = CIT::ERROR_INVALID_FILE;
    images = source.add_property_map<V, Loc>("v:image", sentinel).first;
    images_again = source.add_property_map<V, Loc>("v:image_again", sentinel).first;
  }

  // Property maps are created once and reset for every input, so that an input allocates
  // nothing that outlives it.
  void reset() {
    for(V v : vertices(source)) {
      put(images, v, sentinel);
      put(images_again, v, sentinel);
    }
  }
};

bool is_triangle(F f, const Mesh& m) {
  const H h = halfedge(f, m);
  return next(next(next(h, m), m), m) == h;
}

// An image that is not a vertex point (not in `vertex_pairs`) with fewer than two non-zero
// weights. The reader refuses them ("s a 0" and "s b 1" must be given as "s b 1"), so that
// there is none: such an edge point would be written back as the single line "s b 1", a vertex
// point possibly in another face, and not survive a round trip.
bool has_zero_weight_edge_point(const Mesh& source,
                                Image_map images,
                                const CITIO::Vertex_image_read_result& r) {
  std::size_t s = 0, next_pair = 0;
  for(V v : vertices(source)) {
    const bool vertex_point =
        next_pair < r.vertex_pairs.size() && r.vertex_pairs[next_pair].first == s;
    if(vertex_point)
      ++next_pair;
    else {
      const Loc loc = get(images, v);
      int nonzero = 0;
      for(double w : loc.second)
        nonzero += (w != 0.);
      if(nonzero < 2)
        return true;
    }
    ++s;
  }
  return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fx;
  Input_file& file = Input_file::instance("vertex_images");
  fx.reset();
  file.write(data, size);

  const CITIO::Vertex_image_read_result r =
      CITIO::read_vertex_images(file.path(), fx.source, fx.target, fx.images);
  CIT_FUZZ_CHECK(bool(r) == r.ok());
  if(!r.ok()) {
    CIT_FUZZ_CHECK(!r.message.empty());
    for(V v : vertices(fx.source))
      CIT_FUZZ_CHECK(get(fx.images, v) == sentinel);
    CIT_FUZZ_CHECK(!CITIO::check_vertex_pair_consistency(r, r).ok());
    return 0;
  }

  // the statistics and the stored locations
  CIT_FUZZ_CHECK(r.message.empty());
  CIT_FUZZ_CHECK(r.number_of_vertex_points + r.number_of_edge_points + r.number_of_face_points ==
                 num_vertices(fx.source));
  CIT_FUZZ_CHECK(r.number_of_snapped_points <= r.number_of_edge_points);
  CIT_FUZZ_CHECK(r.vertex_pairs.size() == r.number_of_vertex_points);
  for(std::size_t i = 1; i < r.vertex_pairs.size(); ++i)
    CIT_FUZZ_CHECK(r.vertex_pairs[i - 1].first < r.vertex_pairs[i].first);
  const double tolerance = CITIO::Vertex_image_options().weight_sum_tolerance;
  for(V v : vertices(fx.source)) {
    const Loc loc = get(fx.images, v);
    CIT_FUZZ_CHECK(loc.first != Mesh::null_face());
    CIT_FUZZ_CHECK(std::size_t(loc.first) < fx.target.num_faces());
    CIT_FUZZ_CHECK(!fx.target.is_removed(loc.first));
    CIT_FUZZ_CHECK(is_triangle(loc.first, fx.target));
    double sum = 0;
    for(double w : loc.second) {
      CIT_FUZZ_CHECK(std::isfinite(w) && w >= 0. && w <= 1.);
      sum += w;
    }
    // the reader sums the weights in file order, this loop in corner order: allow for the
    // different rounding of a sum that is exactly at the tolerance
    CIT_FUZZ_CHECK(std::abs(sum - 1.) <= tolerance + 1e-12);
  }

  // vertex pairs: consistency with itself is a pure function of the pairs (a -> b needs b -> a)
  const CIT::Outcome self = CITIO::check_vertex_pair_consistency(r, r);
  bool involution = true;
  for(const auto& p : r.vertex_pairs) {
    bool back = false;
    for(const auto& q : r.vertex_pairs)
      back = back || (q.first == p.second && q.second == p.first);
    involution = involution && back;
  }
  CIT_FUZZ_CHECK(self.ok() == involution);
  CIT_FUZZ_CHECK(self.ok() || self.error == CIT::ERROR_INCONSISTENT_VERTEX_IMAGES);
  CIT_FUZZ_CHECK(!CITIO::check_vertex_pair_consistency(r, fx.failed).ok());

  // round trip through the same file: write_vertex_images() documents that reading back gives
  // the same locations (exact weights with its default precision of 17 digits)
  CIT_FUZZ_CHECK(!has_zero_weight_edge_point(fx.source, fx.images, r));
  CIT_FUZZ_CHECK(CITIO::write_vertex_images(file.path(), fx.source, fx.target, fx.images));
  const CITIO::Vertex_image_read_result again =
      CITIO::read_vertex_images(file.path(), fx.source, fx.target, fx.images_again);
  CIT_FUZZ_CHECK(again.ok());
  for(V v : vertices(fx.source))
    CIT_FUZZ_CHECK(get(fx.images, v) == get(fx.images_again, v));
  CIT_FUZZ_CHECK(again.number_of_vertex_points == r.number_of_vertex_points);
  CIT_FUZZ_CHECK(again.number_of_face_points == r.number_of_face_points);
  CIT_FUZZ_CHECK(again.vertex_pairs == r.vertex_pairs);
  return 0;
}
