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

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace obj_texture {

template <class T, class = void>
struct Has_xy : std::false_type
{
};

template <class T>
struct Has_xy<
    T,
    std::void_t<decltype(std::declval<const T&>().x()), decltype(std::declval<const T&>().y())>>
  : std::true_type
{
};

// Component i (0 or 1) of a 2D value: x()/y() for CGAL points, operator[] otherwise.
template <class T>
double uv_component(const T& p, int i) {
  if constexpr(Has_xy<T>::value)
    return CGAL::to_double(i == 0 ? p.x() : p.y());
  else
    return CGAL::to_double(p[i]);
}

template <class T>
T make_uv(double u, double v) {
  if constexpr(std::is_constructible<T, double, double>::value)
    return T(u, v);
  else
    return T{u, v};
}

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

inline bool has_space(const std::string& s) {
  for(char c : s)
    if(is_space(c))
      return true;
  return false;
}

// Splits a line into whitespace-separated tokens; a '#' starts a comment that runs to the end of
// the line.
inline std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while(i < n) {
    while(i < n && is_space(line[i]))
      ++i;
    if(i < n && line[i] == '#')
      break;
    std::size_t j = i;
    while(j < n && !is_space(line[j]) && line[j] != '#')
      ++j;
    if(j > i)
      tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

// Parses a whole token as a finite double, locale independent.
inline bool parse_real(const std::string& s, double& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if(first != last && *first == '+') {
    ++first;
    if(first != last && (*first == '+' || *first == '-'))
      return false;
  }
  if(first == last)
    return false;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if(ec != std::errc() || ptr != last || !std::isfinite(v))
    return false;
  value = v;
  return true;
}

// Parses a whole token as a signed integer. Returns false if it is not an integer; sets
// `overflow` if it is one that does not fit.
inline bool parse_integer(const std::string& s, long long& value, bool& overflow) {
  overflow = false;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if(first != last && *first == '+') {
    ++first;
    if(first != last && *first == '-')
      return false;
  }
  const char* digits = (first != last && *first == '-') ? first + 1 : first;
  if(digits == last)
    return false;
  for(const char* p = digits; p != last; ++p)
    if(*p < '0' || *p > '9')
      return false;
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if(ec == std::errc::result_out_of_range) {
    overflow = true;
    return true;
  }
  if(ec != std::errc() || ptr != last)
    return false;
  value = v;
  return true;
}

// One corner of an `f` line, before the positive indices are checked against the final counts.
// Indices are 0-based; `-1` for an absent texture coordinate.
struct Corner
{
  long long vertex = -1;
  long long texture = -1;
};

struct Face_record
{
  std::vector<Corner> corners;
  std::size_t line = 0;
  bool textured = false;
};

inline std::string write_real(double x) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(std::numeric_limits<double>::max_digits10);
  os << x;
  return os.str();
}

inline bool
write_file(const std::string& filename, const std::string& contents, std::string& error) {
  std::ofstream out(filename, std::ios::binary);
  if(!out) {
    error = filename + ": cannot open file for writing";
    return false;
  }
  out << contents;
  out.flush();
  if(!out) {
    error = filename + ": write error";
    return false;
  }
  return true;
}

// Writes the `v` lines of `mesh` into `os` and fills `index` (0-based position in
// `vertices(mesh)`).
template <class PolygonMesh, class VertexPointMap>
bool write_vertices(std::ostream& os,
                    const PolygonMesh& mesh,
                    VertexPointMap vpm,
                    std::unordered_map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor,
                                       std::size_t>& index,
                    const std::string& filename,
                    std::string& error) {
  std::size_t i = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2])) {
      error = filename + ": vertex " + std::to_string(i) + " has a non-finite coordinate";
      return false;
    }
    os << "v " << write_real(c[0]) << ' ' << write_real(c[1]) << ' ' << write_real(c[2]) << '\n';
    index.emplace(v, i++);
  }
  return true;
}

} // namespace obj_texture
} // namespace internal
#endif // DOXYGEN_RUNNING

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
/// \param has_texture_coordinates set to `true` if the faces reference texture coordinates (then
///        `uv` was written), to `false` otherwise (then `uv` is untouched)
/// \param error empty on success; otherwise `"<file>:<line>: <reason>"`, or `"<file>: <reason>"`
///        when no single line is at fault
///
/// \returns `true` on success.
template <class PolygonMesh, class HalfedgeUVMap>
bool read_OBJ_with_texture_coordinates(const std::string& filename,
                                       PolygonMesh& mesh,
                                       HalfedgeUVMap uv,
                                       bool& has_texture_coordinates,
                                       std::string& error) {
  namespace I = internal::obj_texture;
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using VPM = typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using UV = typename boost::property_traits<HalfedgeUVMap>::value_type;

  has_texture_coordinates = false;
  error.clear();
  auto fail = [&](const std::string& reason) {
    error = filename + ": " + reason;
    return false;
  };
  auto fail_at = [&](std::size_t line, const std::string& reason) {
    error = filename + ":" + std::to_string(line) + ": " + reason;
    return false;
  };

  std::ifstream in(filename, std::ios::binary);
  if(!in)
    return fail("cannot open file for reading");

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
      const bool is_vertex = (keyword == "v");
      const std::size_t min_count = is_vertex ? 3 : 1;
      const std::size_t max_count = is_vertex ? 6 : 3;
      const std::size_t count = tokens.size() - 1;
      if(count < min_count)
        return fail_at(line_number, "'" + keyword + "' needs at least " +
                                        std::to_string(min_count) + " coordinate" +
                                        (min_count > 1 ? "s" : "") + ", found " +
                                        std::to_string(count));
      if(count > max_count)
        return fail_at(line_number, "'" + keyword + "' has " + std::to_string(count) +
                                        " values (at most " + std::to_string(max_count) + ")");
      std::array<double, 3> c{0., 0., 0.};
      for(std::size_t k = 1; k < tokens.size(); ++k) {
        double x = 0;
        if(!I::parse_real(tokens[k], x))
          return fail_at(line_number, "'" + tokens[k] + "' is not a finite number");
        if(k <= 3)
          c[k - 1] = x;
      }
      if(is_vertex)
        points.push_back(c);
      else
        texture_coordinates.push_back(std::array<double, 2>{c[0], c[1]});
      continue;
    }

    if(keyword == "f") {
      I::Face_record face;
      face.line = line_number;
      const std::size_t count = tokens.size() - 1;
      if(count < 3)
        return fail_at(line_number, "face has " + std::to_string(count) + " corner" +
                                        (count == 1 ? "" : "s") + " (at least 3 needed)");
      for(std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string& token = tokens[k];
        // split at '/': i, i/t, i/t/n or i//n
        std::vector<std::string> parts(1);
        for(char ch : token) {
          if(ch == '/')
            parts.emplace_back();
          else
            parts.back().push_back(ch);
        }
        if(parts.size() > 3 || parts[0].empty() || (parts.size() == 2 && parts[1].empty()) ||
           (parts.size() == 3 && parts[2].empty()))
          return fail_at(line_number,
                         "malformed face corner '" + token + "' (expected i, i/t, i/t/n or i//n)");
        const std::size_t defined[2] = {points.size(), texture_coordinates.size()};
        const char* what[3] = {"vertex", "texture coordinate", "normal"};
        long long resolved[2] = {-1, -1};
        for(std::size_t p = 0; p < parts.size(); ++p) {
          if(parts[p].empty())
            continue;
          long long value = 0;
          bool overflow = false;
          if(!I::parse_integer(parts[p], value, overflow))
            return fail_at(line_number,
                           std::string(what[p]) + " index '" + parts[p] + "' is not an integer");
          if(overflow)
            return fail_at(line_number,
                           std::string(what[p]) + " index " + parts[p] + " is out of range");
          if(value == 0)
            return fail_at(line_number,
                           std::string(what[p]) + " index 0 is invalid (OBJ indices start at 1)");
          if(p == 2)
            continue; // normal indices are ignored
          if(value < 0) {
            // compare without negating `value`: -LLONG_MIN overflows
            if(value < -static_cast<long long>(defined[p]))
              return fail_at(line_number, "relative " + std::string(what[p]) + " index " +
                                              parts[p] + " refers before the first " + what[p] +
                                              " (" + std::to_string(defined[p]) +
                                              " defined so far)");
            resolved[p] = static_cast<long long>(defined[p]) + value;
          } else {
            resolved[p] = value - 1; // checked against the final count in pass 2
          }
        }
        const bool textured = (resolved[1] >= 0);
        if(k == 1)
          face.textured = textured;
        else if(textured != face.textured)
          return fail_at(line_number, "face mixes corners with and without texture coordinates");
        face.corners.push_back(I::Corner{resolved[0], resolved[1]});
      }
      faces.push_back(std::move(face));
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
    return fail("read error");

  // ---- pass 2: index ranges, repeated vertices, consistency of texture coordinates
  if(faces.empty())
    return fail("the file has no face");
  const bool textured = faces.front().textured;
  std::vector<long long> face_vertices;
  for(const I::Face_record& face : faces) {
    if(face.textured != textured) {
      const I::Face_record& with = textured ? faces.front() : face;
      const I::Face_record& without = textured ? face : faces.front();
      return fail_at(face.line, "the face at line " + std::to_string(with.line) +
                                    " has texture coordinates but the face at line " +
                                    std::to_string(without.line) + " has none");
    }
    for(std::size_t k = 0; k < face.corners.size(); ++k) {
      const I::Corner& c = face.corners[k];
      if(c.vertex >= static_cast<long long>(points.size()))
        return fail_at(face.line, "vertex index " + std::to_string(c.vertex + 1) +
                                      " out of range [1, " + std::to_string(points.size()) + "]");
      if(c.texture >= static_cast<long long>(texture_coordinates.size()))
        return fail_at(face.line, "texture coordinate index " + std::to_string(c.texture + 1) +
                                      " out of range [1, " +
                                      std::to_string(texture_coordinates.size()) + "]");
    }
    // a repeated vertex, in O(k log k) for a face of k corners
    face_vertices.clear();
    for(const I::Corner& c : face.corners)
      face_vertices.push_back(c.vertex);
    std::sort(face_vertices.begin(), face_vertices.end());
    const auto repeated = std::adjacent_find(face_vertices.begin(), face_vertices.end());
    if(repeated != face_vertices.end())
      return fail_at(face.line, "vertex " + std::to_string(*repeated + 1) +
                                    " appears more than once in the face");
  }

  // ---- pass 3: build a scratch copy first, so that a refused face leaves `mesh` untouched
  {
    PolygonMesh scratch;
    std::vector<vertex_descriptor> vs;
    vs.reserve(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      vs.push_back(add_vertex(scratch));
    std::vector<vertex_descriptor> corners;
    for(const I::Face_record& face : faces) {
      corners.clear();
      for(const I::Corner& c : face.corners)
        corners.push_back(vs[static_cast<std::size_t>(c.vertex)]);
      if(CGAL::Euler::add_face(corners, scratch) == GT::null_face())
        return fail_at(face.line, "the face cannot be added to the mesh (non-manifold edge or "
                                  "vertex, or orientation incompatible with its neighbours)");
    }
    // add_face() accepts a vertex where several fans of faces meet (each fan ends on the
    // border there, and the fans are chained through the border halfedges): a manifold vertex
    // has at most one incoming border halfedge
    std::unordered_map<vertex_descriptor, std::size_t> border_in;
    for(auto h : halfedges(scratch))
      if(is_border(h, scratch))
        ++border_in[target(h, scratch)];
    for(std::size_t i = 0; i < vs.size(); ++i) {
      const auto it = border_in.find(vs[i]);
      if(it != border_in.end() && it->second > 1)
        return fail("vertex " + std::to_string(i + 1) +
                    " is non-manifold: several fans of faces meet there");
    }
  }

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
  has_texture_coordinates = textured;
  return true;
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
/// \param error empty on success; otherwise `"<file>: <reason>"`
///
/// \returns `true` on success; `false` if a name is invalid, a coordinate is not finite or the
///          file cannot be written.
template <class PolygonMesh, class VertexPointMap, class HalfedgeUVMap>
bool write_OBJ_with_texture_coordinates(const std::string& filename,
                                        const PolygonMesh& mesh,
                                        VertexPointMap vpm,
                                        HalfedgeUVMap uv,
                                        const std::string& mtl_filename,
                                        const std::string& material_name,
                                        std::string& error) {
  namespace I = internal::obj_texture;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  error.clear();

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "# OBJ with per-corner texture coordinates\n";
  if(!mtl_filename.empty()) {
    if(I::has_space(mtl_filename)) {
      error = filename + ": the material file name '" + mtl_filename + "' contains whitespace";
      return false;
    }
    if(material_name.empty() || I::has_space(material_name)) {
      error = filename + ": invalid material name '" + material_name +
              "' (must be non-empty, without whitespace)";
      return false;
    }
    os << "mtllib " << mtl_filename << '\n';
  }

  std::unordered_map<vertex_descriptor, std::size_t> index;
  if(!I::write_vertices(os, mesh, vpm, index, filename, error))
    return false;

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
      if(!std::isfinite(value.first) || !std::isfinite(value.second)) {
        error = filename + ": face " + std::to_string(face_position) +
                " has a non-finite texture coordinate";
        return false;
      }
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
  return I::write_file(filename, os.str(), error);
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
/// \param error empty on success; otherwise `"<file>: <reason>"`
///
/// \returns `true` on success; `false` if a coordinate is not finite or the file cannot be
///          written.
template <class PolygonMesh, class VertexPointMap>
bool write_OBJ_polygons(const std::string& filename,
                        const PolygonMesh& mesh,
                        VertexPointMap vpm,
                        std::string& error) {
  namespace I = internal::obj_texture;
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  error.clear();

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "# OBJ polygons\n";
  std::unordered_map<vertex_descriptor, std::size_t> index;
  if(!I::write_vertices(os, mesh, vpm, index, filename, error))
    return false;
  for(auto f : faces(mesh)) {
    os << 'f';
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
      os << ' ' << (index.at(target(h, mesh)) + 1);
    os << '\n';
  }
  return I::write_file(filename, os.str(), error);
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
/// \param error empty on success; otherwise `"<file>: <reason>"`
///
/// \returns `true` on success; `false` if a name is invalid or the file cannot be written.
inline bool write_MTL(const std::string& filename,
                      const std::string& material_name,
                      const std::string& texture_image,
                      std::string& error) {
  namespace I = internal::obj_texture;
  error.clear();
  if(material_name.empty() || I::has_space(material_name)) {
    error = filename + ": invalid material name '" + material_name +
            "' (must be non-empty, without whitespace)";
    return false;
  }
  if(I::has_space(texture_image)) {
    error = filename + ": the texture image name '" + texture_image + "' contains whitespace";
    return false;
  }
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
  return I::write_file(filename, os.str(), error);
}

} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_OBJ_TEXTURE_COORDINATES_H
