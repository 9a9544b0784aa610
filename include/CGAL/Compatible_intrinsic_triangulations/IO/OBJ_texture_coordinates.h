// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_OBJ_TEXTURE_COORDINATES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_OBJ_TEXTURE_COORDINATES_H

/// \file OBJ_texture_coordinates.h
/// Reading and writing Wavefront OBJ files with per-corner texture coordinates, and writing the
/// matching MTL material file.
///
/// Texture coordinates are stored per halfedge: the value of halfedge `h` is the texture
/// coordinate of the corner `target(h)` in the face `face(h)`. A vertex can thus have different
/// texture coordinates in different faces, which is how UV seams are represented. Border
/// halfedges carry no texture coordinate.

#include <CGAL/Compatible_intrinsic_triangulations/internal/obj_texture_io.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace IO {

/// \ingroup PkgCITIO
/// reports the outcome of `read_OBJ_with_texture_coordinates()`.
///
/// On failure, `error` is `ERROR_CANNOT_OPEN_FILE` or `ERROR_INVALID_FILE`, and `message` is
/// `"<file>:<line>: <reason>"`, or `"<file>: <reason>"` when no single line is at fault.
struct OBJ_read_result : Outcome
{
  /// `true` if the faces reference texture coordinates (the halfedge map was then written).
  bool has_texture_coordinates = false;
};

/// \ingroup PkgCITIO
/// reads the Wavefront OBJ file `filename` into `mesh`, with its per-corner texture coordinates
/// if it has any.
///
/// Recognized lines:
/// - `v x y z` adds a vertex. Up to three more numbers (a weight `w` or a colour `r g b`) may
///   follow; they are checked to be numbers and ignored.
/// - `vt u [v [w]]` adds a texture coordinate `(u, v)` (`v` defaults to 0, `w` is ignored).
/// - `f c1 c2 c3 ...` adds a face (a polygon of three or more corners). A corner is `i`, `i/t`,
///   `i/t/n` or `i//n`, with a vertex index `i`, a texture coordinate index `t` and a normal
///   index `n` (checked to be an integer, otherwise ignored). Indices are 1-based; a negative
///   index `-k` refers to the `k`-th last element defined before the line. Positive indices may
///   refer to elements defined later in the file.
/// - `vn`, `vp`, `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p` and `mg` lines are ignored, so
///   are empty lines and comments (`#` up to the end of the line).
/// Any other keyword is an error.
///
/// The vertices are added to `mesh` in file order (including vertices used by no face), then the
/// faces in file order with `CGAL::Euler::add_face()`, keeping the corner order of the file.
/// If the faces reference texture coordinates, every halfedge `h` of every new face receives
/// the texture coordinate of its target's corner: `put(uv, h, UV(u, v))`, where `UV` is the value
/// type of `uv`. Either all faces reference texture coordinates or none does, and in a face
/// either all corners or none. Texture coordinates not used by any face are ignored.
///
/// The function never throws or asserts on bad file contents. It rejects, with a message, an
/// unopenable file, a token that is not a number where one is expected, a non-finite
/// coordinate, a missing coordinate, an index that is zero, not an integer or out of range, a
/// face with fewer than three corners or with a repeated vertex, a file without faces, faces
/// that mix corners with and without texture coordinates, and a face that `add_face()` refuses
/// (for instance at a non-manifold edge or vertex, or with an orientation incompatible with its
/// neighbours). The whole file is checked before `mesh` is modified: on failure, `mesh` and
/// `uv` are left untouched.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible, with an internal
///         vertex point property map whose value type is constructible from three `double`s
/// \tparam HalfedgeUVMap a model of `WritablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%halfedge_descriptor` whose value type is
///         constructible from two `double`s (such as `K::Point_2`) or brace-initializable from
///         them (such as `std::array<double, 2>`)
///
/// \param filename the file to read
/// \param mesh the mesh the vertices and faces are added to (usually empty)
/// \param uv receives the texture coordinates of the halfedges of the new faces
///
/// \returns the outcome, with `has_texture_coordinates` set to `true` if the faces reference
///          texture coordinates (then `uv` was written), to `false` otherwise (then `uv` is
///          untouched).
template <class PolygonMesh, class HalfedgeUVMap>
OBJ_read_result read_OBJ_with_texture_coordinates(const std::string& filename,
                                                  PolygonMesh& mesh,
                                                  HalfedgeUVMap uv) {
  namespace I = internal::obj_texture;
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using VPM = typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using UV = typename boost::property_traits<HalfedgeUVMap>::value_type;

  OBJ_read_result result;
  auto fail_with = [&](const internal::Line_failure& r) {
    result.error = ERROR_INVALID_FILE;
    result.message = r.message(filename);
    return result;
  };
  auto fail_at = [&](std::size_t line, const std::string& reason) {
    return fail_with(internal::Line_failure(line, reason));
  };

  std::ifstream in(filename, std::ios::binary);
  if(!in) {
    result.error = ERROR_CANNOT_OPEN_FILE;
    result.message = filename + ": cannot open file for reading";
    return result;
  }

  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 2>> texture_coordinates;
  std::vector<I::Face_record> faces;

  static const char* const ignored[] = {"vn", "vp",     "o",      "g", "s",
                                        "l",  "usemtl", "mtllib", "p", "mg"};

  // ---- pass 1: syntax, negative indices, per-face checks
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> tokens = I::tokens_of(line);
    if(tokens.empty())
      continue;
    const std::string& keyword = tokens[0];

    if(keyword == "v" || keyword == "vt") {
      const internal::Line_failure r =
          I::read_coordinate_line(tokens, line_number, points, texture_coordinates);
      if(r.failed())
        return fail_with(r);
      continue;
    }

    if(keyword == "f") {
      const internal::Line_failure r =
          I::read_face_line(tokens, line_number, points.size(), texture_coordinates.size(), faces);
      if(r.failed())
        return fail_with(r);
      continue;
    }

    bool known = false;
    for(const char* k : ignored)
      if(keyword == k)
        known = true;
    if(!known)
      return fail_at(line_number, "unknown keyword '" + keyword + "'");
  }
  if(in.bad())
    return fail_at(0, "read error");

  // ---- pass 2: index ranges, repeated vertices, consistency of texture coordinates
  const internal::Line_failure checked =
      I::check_faces(points.size(), texture_coordinates.size(), faces);
  if(checked.failed())
    return fail_with(checked);
  // ---- pass 3: a scratch copy first, so that a refused face leaves `mesh` untouched
  const internal::Line_failure added =
      I::check_faces_can_be_added<PolygonMesh>(points.size(), faces);
  if(added.failed())
    return fail_with(added);
  const bool textured = faces.front().textured;

  // ---- pass 4: the real mesh
  VPM vpm = get(CGAL::vertex_point, mesh);
  std::vector<vertex_descriptor> vs;
  vs.reserve(points.size());
  for(const std::array<double, 3>& p : points) {
    const vertex_descriptor v = add_vertex(mesh);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vs.push_back(v);
  }
  std::vector<vertex_descriptor> corners;
  std::unordered_map<vertex_descriptor, std::size_t> corner_of;
  for(const I::Face_record& face : faces) {
    corners.clear();
    for(const I::Corner& c : face.corners)
      corners.push_back(vs[static_cast<std::size_t>(c.vertex)]);
    const face_descriptor f = CGAL::Euler::add_face(corners, mesh);
    if(f == GT::null_face()) // cannot happen: the scratch mesh accepted the same faces
      return fail_at(face.line, "the face cannot be added to the mesh");
    if(!textured)
      continue;
    corner_of.clear();
    for(std::size_t k = 0; k < corners.size(); ++k)
      corner_of.emplace(corners[k], k);
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      const auto it = corner_of.find(target(h, mesh));
      if(it == corner_of.end())
        continue;
      const std::array<double, 2>& t =
          texture_coordinates[static_cast<std::size_t>(face.corners[it->second].texture)];
      put(uv, h, I::make_uv<UV>(t[0], t[1]));
    }
  }
  result.has_texture_coordinates = textured;
  return result;
}

/// \ingroup PkgCITIO
/// writes `mesh` to the Wavefront OBJ file `filename` with the per-corner texture coordinates
/// `uv`, and optionally a reference to a material file.
///
/// The file holds, in this order:
/// - if `mtl_filename` is not empty, the line `mtllib <mtl_filename>` (`mtl_filename` is
///   written as given, so it is usually a path relative to the directory of `filename`, where
///   viewers look for it);
/// - one line `v x y z` per vertex, in the order of `vertices(mesh)`: the vertex at position `i`
///   of that range has OBJ index `i + 1`. Two meshes with the same vertex and face orders (for
///   instance two overlay meshes of the same common subdivision) thus give files whose faces
///   have identical `v` indices;
/// - one line `vt u v` per distinct texture coordinate used by the faces, numbered in order of
///   first use when the faces are scanned as below; two corners share a `vt` line exactly when
///   their values converted to `double` are equal;
/// - if `mtl_filename` is not empty, the line `usemtl <material_name>`;
/// - one line `f v1/t1 v2/t2 ...` per face, in the order of `faces(mesh)`, with the corners
///   `target(h)` for `h` = `halfedge(f)`, `next(h)`, ... around the face: the first corner of
///   the line is `target(halfedge(f))`, and the corner of `target(h)` gets the texture
///   coordinate `get(uv, h)`.
///
/// Numbers are written with `std::numeric_limits<double>::max_digits10` significant digits in
/// the classic locale, so they read back to the same `double`s. The file is assembled in memory
/// and written only if every value is finite.
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%vertex_descriptor` and a point value type with
///         `x()`, `y()` and `z()` convertible with `CGAL::to_double()`
/// \tparam HalfedgeUVMap a model of `ReadablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%halfedge_descriptor` and a 2D value type with
///         `x()` and `y()` (such as `K::Point_2`) or `operator[]` (such as
///         `std::array<double, 2>`)
///
/// \param filename the file to write
/// \param mesh the mesh
/// \param vpm the vertex positions
/// \param uv the texture coordinate of `target(h)` in `face(h)` for every non-border halfedge `h`
/// \param mtl_filename the material library to reference, or empty for none
/// \param material_name the material to use (required, without whitespace, if `mtl_filename`
///        is not empty)
///
/// \returns `OK`, `ERROR_INVALID_OPTION` if a name is invalid, `ERROR_NON_FINITE_POINT` if a
///          coordinate is not finite, or `ERROR_CANNOT_WRITE_FILE`; the message is
///          `"<file>: <reason>"`.
template <class PolygonMesh, class VertexPointMap, class HalfedgeUVMap>
Outcome write_OBJ_with_texture_coordinates(const std::string& filename,
                                           const PolygonMesh& mesh,
                                           VertexPointMap vpm,
                                           HalfedgeUVMap uv,
                                           const std::string& mtl_filename,
                                           const std::string& material_name) {
  namespace I = internal::obj_texture;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "# OBJ with per-corner texture coordinates\n";
  if(!mtl_filename.empty()) {
    if(I::has_space(mtl_filename))
      return Outcome(ERROR_INVALID_OPTION, filename + ": the material file name '" + mtl_filename +
                                               "' contains whitespace");
    if(material_name.empty() || I::has_space(material_name))
      return Outcome(ERROR_INVALID_OPTION, filename + ": invalid material name '" + material_name +
                                               "' (must be non-empty, without whitespace)");
    os << "mtllib " << mtl_filename << '\n';
  }

  std::unordered_map<vertex_descriptor, std::size_t> index;
  const Outcome vertices_written = I::write_vertices(os, mesh, vpm, index, filename);
  if(!vertices_written)
    return vertices_written;

  // texture coordinates, numbered in order of first use
  std::map<std::pair<double, double>, std::size_t> uv_index;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> face_corners;
  face_corners.reserve(static_cast<std::size_t>(num_faces(mesh)));
  std::size_t face_position = 0;
  for(auto f : faces(mesh)) {
    std::vector<std::pair<std::size_t, std::size_t>> corners;
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      const auto t = get(uv, h);
      const std::pair<double, double> value(I::uv_component(t, 0), I::uv_component(t, 1));
      if(!std::isfinite(value.first) || !std::isfinite(value.second))
        return Outcome(ERROR_NON_FINITE_POINT, filename + ": face " +
                                                   std::to_string(face_position) +
                                                   " has a non-finite texture coordinate");
      const auto inserted = uv_index.emplace(value, uv_index.size());
      if(inserted.second)
        os << "vt " << I::write_real(value.first) << ' ' << I::write_real(value.second) << '\n';
      corners.emplace_back(index.at(target(h, mesh)), inserted.first->second);
    }
    face_corners.push_back(std::move(corners));
    ++face_position;
  }

  if(!mtl_filename.empty())
    os << "usemtl " << material_name << '\n';
  for(const auto& corners : face_corners) {
    os << 'f';
    for(const auto& c : corners)
      os << ' ' << (c.first + 1) << '/' << (c.second + 1);
    os << '\n';
  }
  return I::write_file(filename, os.str());
}

/// \ingroup PkgCITIO
/// writes `mesh` to the Wavefront OBJ file `filename` without texture coordinates.
///
/// The `v` lines follow the order of `vertices(mesh)` (position `i` has OBJ index `i + 1`) and
/// the `f` lines the order of `faces(mesh)`, each with the corners `target(h)` for `h` =
/// `halfedge(f)`, `next(h)`, ..., exactly as in `write_OBJ_with_texture_coordinates()`.
/// Numbers are written with `std::numeric_limits<double>::max_digits10` significant digits.
///
/// \tparam PolygonMesh a model of `FaceListGraph`
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with key type
///         `boost::graph_traits<PolygonMesh>::%vertex_descriptor` and a point value type with
///         `x()`, `y()` and `z()` convertible with `CGAL::to_double()`
///
/// \param filename the file to write
/// \param mesh the mesh
/// \param vpm the vertex positions
///
/// \returns `OK`, `ERROR_NON_FINITE_POINT` if a coordinate is not finite, or
///          `ERROR_CANNOT_WRITE_FILE`; the message is `"<file>: <reason>"`.
template <class PolygonMesh, class VertexPointMap>
Outcome
write_OBJ_polygons(const std::string& filename, const PolygonMesh& mesh, VertexPointMap vpm) {
  namespace I = internal::obj_texture;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "# OBJ polygons\n";
  std::unordered_map<vertex_descriptor, std::size_t> index;
  const Outcome vertices_written = I::write_vertices(os, mesh, vpm, index, filename);
  if(!vertices_written)
    return vertices_written;
  for(auto f : faces(mesh)) {
    os << 'f';
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      os << ' ' << (index.at(target(h, mesh)) + 1);
    os << '\n';
  }
  return I::write_file(filename, os.str());
}

/// \ingroup PkgCITIO
/// writes the Wavefront material file `filename` with one material `material_name`: white
/// ambient and diffuse colour, no specular term, opaque, and, if `texture_image` is not empty,
/// the diffuse texture map `map_Kd <texture_image>`.
///
/// `texture_image` is written as given; viewers resolve it relative to the directory of the MTL
/// file.
///
/// \param filename the file to write
/// \param material_name the name used by `usemtl` in the OBJ file; non-empty, without whitespace
/// \param texture_image the texture image file, or empty for none; without whitespace
///
/// \returns `OK`, `ERROR_INVALID_OPTION` if a name is invalid, or `ERROR_CANNOT_WRITE_FILE`; the
///          message is `"<file>: <reason>"`.
inline Outcome write_MTL(const std::string& filename,
                         const std::string& material_name,
                         const std::string& texture_image) {
  namespace I = internal::obj_texture;
  if(material_name.empty() || I::has_space(material_name))
    return Outcome(ERROR_INVALID_OPTION, filename + ": invalid material name '" + material_name +
                                             "' (must be non-empty, without whitespace)");
  if(I::has_space(texture_image))
    return Outcome(ERROR_INVALID_OPTION, filename + ": the texture image name '" + texture_image +
                                             "' contains whitespace");
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "# MTL material\n"
     << "newmtl " << material_name << '\n'
     << "Ka 1 1 1\n"
     << "Kd 1 1 1\n"
     << "Ks 0 0 0\n"
     << "d 1\n"
     << "illum 1\n";
  if(!texture_image.empty())
    os << "map_Kd " << texture_image << '\n';
  return I::write_file(filename, os.str());
}

} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_OBJ_TEXTURE_COORDINATES_H
