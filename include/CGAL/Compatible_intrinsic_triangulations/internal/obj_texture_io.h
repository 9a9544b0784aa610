// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OBJ_TEXTURE_IO_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OBJ_TEXTURE_IO_H

// The details of IO/OBJ_texture_coordinates.h: tokens and numbers of OBJ lines, the records of
// the faces read, the checks of the passes of read_OBJ_with_texture_coordinates(), and the
// writing of vertices and numbers.

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/text_fields.h>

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

inline Outcome write_file(const std::string& filename, const std::string& contents) {
  std::ofstream out(filename, std::ios::binary);
  if(!out)
    return Outcome(ERROR_CANNOT_WRITE_FILE, filename + ": cannot open file for writing");
  out << contents;
  out.flush();
  if(!out)
    return Outcome(ERROR_CANNOT_WRITE_FILE, filename + ": write error");
  return Outcome();
}

// Writes the `v` lines of `mesh` into `os` and fills `index` (0-based position in
// `vertices(mesh)`).
template <class PolygonMesh, class VertexPointMap>
Outcome
write_vertices(std::ostream& os,
               const PolygonMesh& mesh,
               VertexPointMap vpm,
               std::unordered_map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor,
                                  std::size_t>& index,
               const std::string& filename) {
  std::size_t i = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      return Outcome(ERROR_NON_FINITE_POINT,
                     filename + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    os << "v " << write_real(c[0]) << ' ' << write_real(c[1]) << ' ' << write_real(c[2]) << '\n';
    index.emplace(v, i++);
  }
  return Outcome();
}

// a 'v' or 'vt' line (tokens[0] is the keyword): appended to `points` or `texture_coordinates`
inline Line_failure read_coordinate_line(const std::vector<std::string>& tokens,
                                         std::size_t line_number,
                                         std::vector<std::array<double, 3>>& points,
                                         std::vector<std::array<double, 2>>& texture_coordinates) {
  const std::string& keyword = tokens[0];
  const bool is_vertex = (keyword == "v");
  const std::size_t min_count = is_vertex ? 3 : 1;
  const std::size_t max_count = is_vertex ? 6 : 3;
  const std::size_t count = tokens.size() - 1;
  if(count < min_count)
    return Line_failure(line_number, "'" + keyword + "' needs at least " +
                                         std::to_string(min_count) + " coordinate" +
                                         (min_count > 1 ? "s" : "") + ", found " +
                                         std::to_string(count));
  if(count > max_count)
    return Line_failure(line_number, "'" + keyword + "' has " + std::to_string(count) +
                                         " values (at most " + std::to_string(max_count) + ")");
  std::array<double, 3> c{0., 0., 0.};
  for(std::size_t k = 1; k < tokens.size(); ++k) {
    double x = 0;
    if(!parse_real(tokens[k], x))
      return Line_failure(line_number, "'" + tokens[k] + "' is not a finite number");
    if(k <= 3)
      c[k - 1] = x;
  }
  if(is_vertex)
    points.push_back(c);
  else
    texture_coordinates.push_back(std::array<double, 2>{c[0], c[1]});
  return Line_failure();
}

// an 'f' line: its corners (indices resolved against the `defined_points` vertices and the
// `defined_texture_coordinates` texture coordinates read so far) appended to `faces`
inline Line_failure read_face_line(const std::vector<std::string>& tokens,
                                   std::size_t line_number,
                                   std::size_t defined_points,
                                   std::size_t defined_texture_coordinates,
                                   std::vector<Face_record>& faces) {
  Face_record face;
  face.line = line_number;
  const std::size_t count = tokens.size() - 1;
  if(count < 3)
    return Line_failure(line_number, "face has " + std::to_string(count) + " corner" +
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
      return Line_failure(line_number,
                          "malformed face corner '" + token + "' (expected i, i/t, i/t/n or i//n)");
    const std::size_t defined[2] = {defined_points, defined_texture_coordinates};
    const char* what[3] = {"vertex", "texture coordinate", "normal"};
    long long resolved[2] = {-1, -1};
    for(std::size_t p = 0; p < parts.size(); ++p) {
      if(parts[p].empty())
        continue;
      long long value = 0;
      bool overflow = false;
      if(!parse_integer(parts[p], value, overflow))
        return Line_failure(line_number,
                            std::string(what[p]) + " index '" + parts[p] + "' is not an integer");
      if(overflow)
        return Line_failure(line_number,
                            std::string(what[p]) + " index " + parts[p] + " is out of range");
      if(value == 0)
        return Line_failure(line_number,
                            std::string(what[p]) + " index 0 is invalid (OBJ indices start at 1)");
      if(p == 2)
        continue; // normal indices are ignored
      if(value < 0) {
        // compare without negating `value`: -LLONG_MIN overflows
        if(value < -static_cast<long long>(defined[p]))
          return Line_failure(line_number, "relative " + std::string(what[p]) + " index " +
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
      return Line_failure(line_number, "face mixes corners with and without texture coordinates");
    face.corners.push_back(Corner{resolved[0], resolved[1]});
  }
  faces.push_back(std::move(face));
  return Line_failure();
}

// pass 2: index ranges, repeated vertices, consistency of texture coordinates over the faces
inline Line_failure check_faces(std::size_t number_of_points,
                                std::size_t number_of_texture_coordinates,
                                const std::vector<Face_record>& faces) {
  if(faces.empty())
    return Line_failure(0, "the file has no face");
  const bool textured = faces.front().textured;
  std::vector<long long> face_vertices;
  for(const Face_record& face : faces) {
    if(face.textured != textured) {
      const Face_record& with = textured ? faces.front() : face;
      const Face_record& without = textured ? face : faces.front();
      return Line_failure(face.line, "the face at line " + std::to_string(with.line) +
                                         " has texture coordinates but the face at line " +
                                         std::to_string(without.line) + " has none");
    }
    for(std::size_t k = 0; k < face.corners.size(); ++k) {
      const Corner& c = face.corners[k];
      if(c.vertex >= static_cast<long long>(number_of_points))
        return Line_failure(face.line, "vertex index " + std::to_string(c.vertex + 1) +
                                           " out of range [1, " + std::to_string(number_of_points) +
                                           "]");
      if(c.texture >= static_cast<long long>(number_of_texture_coordinates))
        return Line_failure(face.line, "texture coordinate index " + std::to_string(c.texture + 1) +
                                           " out of range [1, " +
                                           std::to_string(number_of_texture_coordinates) + "]");
    }
    // a repeated vertex, in O(k log k) for a face of k corners
    face_vertices.clear();
    for(const Corner& c : face.corners)
      face_vertices.push_back(c.vertex);
    std::sort(face_vertices.begin(), face_vertices.end());
    const auto repeated = std::adjacent_find(face_vertices.begin(), face_vertices.end());
    if(repeated != face_vertices.end())
      return Line_failure(face.line, "vertex " + std::to_string(*repeated + 1) +
                                         " appears more than once in the face");
  }

  return Line_failure();
}

// pass 3: the faces added to a scratch mesh first, so that a refused face leaves the user's mesh
// untouched
template <class PolygonMesh>
Line_failure check_faces_can_be_added(std::size_t number_of_points,
                                      const std::vector<Face_record>& faces) {
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  PolygonMesh scratch;
  std::vector<vertex_descriptor> vs;
  vs.reserve(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i)
    vs.push_back(add_vertex(scratch));
  std::vector<vertex_descriptor> corners;
  for(const Face_record& face : faces) {
    corners.clear();
    for(const Corner& c : face.corners)
      corners.push_back(vs[static_cast<std::size_t>(c.vertex)]);
    if(CGAL::Euler::add_face(corners, scratch) == GT::null_face())
      return Line_failure(face.line, "the face cannot be added to the mesh (non-manifold edge or "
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
      return Line_failure(0, "vertex " + std::to_string(i + 1) +
                                 " is non-manifold: several fans of faces meet there");
  }
  return Line_failure();
}

} // namespace obj_texture
} // namespace internal
} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OBJ_TEXTURE_IO_H
