// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of IO::read_OBJ_with_texture_coordinates() into a Surface_mesh with a halfedge
// UV map, as in test_texture_io.cpp. The input is the OBJ file. Besides crashes, sanitizer
// reports and uncaught exceptions (the reader is documented never to throw on bad contents), it
// checks the documented contract: on failure a message and an untouched (here: empty) mesh; on
// success a valid mesh, and the same vertices, faces and texture coordinates when the mesh is
// written with write_OBJ_with_texture_coordinates() (or write_OBJ_polygons() without texture
// coordinates) and read back, since the writers document that numbers read back exactly.

#include "fuzz_common.h"

#include <CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h>

#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

namespace {

namespace CIT = CGAL::Compatible_intrinsic_triangulations;
namespace CITIO = CGAL::Compatible_intrinsic_triangulations::IO;
using namespace cit_fuzz;

using P2 = K::Point_2;
using UV_map = Mesh::Property_map<H, P2>;

// (vertex index, u, v) around a face, starting at target(halfedge(f)).
using Corner = std::tuple<std::size_t, double, double>;

std::vector<Corner> corners_of(F f, const Mesh& m, UV_map uv) {
  std::vector<Corner> c;
  for(H h : halfedges_around_face(halfedge(f, m), m))
    c.emplace_back(std::size_t(target(h, m)), get(uv, h).x(), get(uv, h).y());
  return c;
}

// Equal up to a rotation: the writer starts each face at target(halfedge(f)), and the face
// built when reading it back may start elsewhere. A face has no repeated vertex, so the
// rotation is fixed by the first vertex.
bool same_cycle(const std::vector<Corner>& a, const std::vector<Corner>& b) {
  if(a.size() != b.size() || a.empty())
    return false;
  for(std::size_t shift = 0; shift < b.size(); ++shift) {
    if(std::get<0>(b[shift]) != std::get<0>(a[0]))
      continue;
    for(std::size_t k = 0; k < a.size(); ++k)
      if(a[k] != b[(k + shift) % b.size()])
        return false;
    return true;
  }
  return false;
}

// CGAL::is_valid_polygon_mesh() refuses isolated vertices, which OBJ files may have (vertices
// no face uses): check a copy without them.
bool is_valid_but_for_isolated_vertices(const Mesh& mesh) {
  bool isolated = false;
  for(V v : vertices(mesh))
    isolated = isolated || mesh.is_isolated(v);
  if(!isolated)
    return CGAL::is_valid_polygon_mesh(mesh);
  Mesh copy = mesh;
  for(V v : vertices(mesh))
    if(copy.is_isolated(v))
      copy.remove_vertex(v);
  return CGAL::is_valid_polygon_mesh(copy);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input_file& file = Input_file::instance("obj_texture_coordinates");
  file.write(data, size);

  Mesh mesh;
  const UV_map uv = mesh.add_property_map<H, P2>("h:uv", P2(0, 0)).first;
  const CITIO::OBJ_read_result read =
      CITIO::read_OBJ_with_texture_coordinates(file.path(), mesh, uv);
  const bool textured = read.has_texture_coordinates;
  if(!read) {
    CIT_FUZZ_CHECK(!read.message.empty());
    CIT_FUZZ_CHECK(read.error == CIT::ERROR_INVALID_FILE);
    CIT_FUZZ_CHECK(!textured);
    CIT_FUZZ_CHECK(num_vertices(mesh) == 0 && num_halfedges(mesh) == 0 && num_faces(mesh) == 0);
    return 0;
  }
  CIT_FUZZ_CHECK(read.message.empty());
  CIT_FUZZ_CHECK(num_faces(mesh) > 0);
  // the reader refuses faces that pinch a vertex (two fans around it), which add_face() accepts
  // (regressions/obj_texture_coordinates/non_manifold_vertex_accepted.obj)
  CIT_FUZZ_CHECK(is_valid_but_for_isolated_vertices(mesh));

  // round trip through the same file
  const CIT::Outcome written =
      textured
          ? CITIO::write_OBJ_with_texture_coordinates(file.path(), mesh, mesh.points(), uv, "", "")
          : CITIO::write_OBJ_polygons(file.path(), mesh, mesh.points());
  CIT_FUZZ_CHECK(written.ok());
  Mesh again;
  const UV_map uv_again = again.add_property_map<H, P2>("h:uv", P2(0, 0)).first;
  const CITIO::OBJ_read_result read_again =
      CITIO::read_OBJ_with_texture_coordinates(file.path(), again, uv_again);
  CIT_FUZZ_CHECK(read_again.ok());
  CIT_FUZZ_CHECK(read_again.has_texture_coordinates == textured);
  CIT_FUZZ_CHECK(num_vertices(again) == num_vertices(mesh));
  CIT_FUZZ_CHECK(num_faces(again) == num_faces(mesh));
  for(V v : vertices(mesh))
    CIT_FUZZ_CHECK(again.point(v) == mesh.point(v));
  for(F f : faces(mesh))
    CIT_FUZZ_CHECK(same_cycle(corners_of(f, mesh, uv), corners_of(f, again, uv_again)));
  return 0;
}
