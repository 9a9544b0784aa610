// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_VERTEX_IMAGES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_VERTEX_IMAGES_H

#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/text_fields.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace IO {

/// \ingroup PkgCITIO
/// holds the settings of `read_vertex_images()`.
struct Vertex_image_options
{
  /// sets the load-time snapping threshold: a face point whose smallest barycentric coordinate
  /// is smaller than this value is turned into an edge point (that coordinate becomes exactly 0,
  /// the two others are divided by their sum). Valid range [0, 0.5]; 0 disables snapping.
  double snap_threshold = 0.005;

  /// sets the tolerance on the weights of an edge or face point: the reader rejects an image
  /// whose weights sum to `s` with `|s - 1| > weight_sum_tolerance`. Must be finite and >= 0.
  double weight_sum_tolerance = 1e-3;
};

/// \ingroup PkgCITIO
/// reports the outcome of `read_vertex_images()`: success flag, error message and statistics.
///
/// The statistics describe the images as stored, i.e. after snapping: a snapped face point
/// counts as an edge point (and as a snapped point). On success,
/// `number_of_vertex_points + number_of_edge_points + number_of_face_points` equals the number
/// of source vertices.
///
/// On failure, `error` is `ERROR_INVALID_OPTION`, `ERROR_CANNOT_OPEN_FILE` or
/// `ERROR_INVALID_FILE`, and `message` is `"<file>:<line>: <reason>"`, or `"<file>: <reason>"`
/// when no single line is at fault.
struct Vertex_image_read_result : Outcome
{
  /// number of images that are vertices of the target mesh.
  std::size_t number_of_vertex_points = 0;
  /// number of images in the interior of a target edge (including snapped face points).
  std::size_t number_of_edge_points = 0;
  /// number of images in a target face (after snapping).
  std::size_t number_of_face_points = 0;
  /// number of face points turned into edge points by load-time snapping.
  std::size_t number_of_snapped_points = 0;
  /// (source index, target index) for every vertex-to-vertex image, by increasing source index.
  std::vector<std::pair<std::size_t, std::size_t>> vertex_pairs;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

struct Vertex_image_entry
{
  std::size_t dst;
  double weight;
  std::size_t line;
};

template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertex_vector(const TriangleMesh& tm) {
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> result;
  for(auto v : vertices(tm))
    result.push_back(v);
  return result;
}

// Corners of `f` in Face_location order; returns false if `f` is not a triangle.
template <class TriangleMesh>
bool triangle_corners(
    typename boost::graph_traits<TriangleMesh>::face_descriptor f,
    const TriangleMesh& tm,
    std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3>& c) {
  auto h = halfedge(f, tm);
  if(next(next(next(h, tm), tm), tm) != h)
    return false;
  c[0] = source(h, tm);
  c[1] = target(h, tm);
  c[2] = target(next(h, tm), tm);
  return true;
}

// The triangle face with corners (a, b, c) or (a, c, b) in cyclic order, or the null face.
template <class TriangleMesh>
typename boost::graph_traits<TriangleMesh>::face_descriptor
face_spanned_by(typename boost::graph_traits<TriangleMesh>::vertex_descriptor a,
                typename boost::graph_traits<TriangleMesh>::vertex_descriptor b,
                typename boost::graph_traits<TriangleMesh>::vertex_descriptor c,
                const TriangleMesh& tm) {
  using GT = boost::graph_traits<TriangleMesh>;
  const std::pair<typename GT::vertex_descriptor, typename GT::vertex_descriptor> orders[2] = {
      {b, c}, {c, b}};
  for(const auto& o : orders) {
    const auto hb = halfedge(a, o.first, tm);
    if(!hb.second || is_border(hb.first, tm))
      continue;
    const auto n = next(hb.first, tm);
    if(target(n, tm) == o.second && next(next(n, tm), tm) == hb.first)
      return face(hb.first, tm);
  }
  return GT::null_face();
}

template <class Vertex>
int corner_slot(const std::array<Vertex, 3>& c, const Vertex& v) {
  for(int i = 0; i < 3; ++i)
    if(c[i] == v)
      return i;
  return -1;
}

// shortest representation that reads back to `w`
inline std::string number_to_string(double w) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), w);
  if(ec != std::errc())
    return "?";
  return std::string(buffer, ptr);
}

inline std::string line_list(const std::vector<Vertex_image_entry>& entries) {
  std::string s = entries.size() > 1 ? "lines " : "line ";
  for(std::size_t i = 0; i < entries.size(); ++i) {
    if(i > 0)
      s += ", ";
    s += std::to_string(entries[i].line);
  }
  return s;
}

// pass 1 of read_vertex_images(): parses the lines of `in` and groups them by source vertex
// (identical duplicate lines collapse)
inline Line_failure group_vertex_image_lines(std::istream& in,
                                             std::size_t n_src,
                                             std::size_t n_dst,
                                             std::vector<std::vector<Vertex_image_entry>>& groups) {
  using Read_failure = Line_failure;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> fields = internal::split_fields(line);
    if(fields.empty())
      continue;
    if(fields.size() < 3)
      return Read_failure(line_number, "expected three fields 'src dst weight', found " +
                                           std::to_string(fields.size()));
    if(fields.size() > 3)
      return Read_failure(line_number,
                          "extra field '" + fields[3] + "' (expected exactly 'src dst weight')");

    std::size_t index[2] = {0, 0};
    const char* role[2] = {"source", "target"};
    for(int k = 0; k < 2; ++k) {
      switch(internal::parse_index(fields[k], index[k])) {
      case internal::Index_parse::OK:
        break;
      case internal::Index_parse::NOT_INTEGER:
        return Read_failure(line_number,
                            std::string(role[k]) + " index '" + fields[k] + "' is not an integer");
      case internal::Index_parse::NEGATIVE:
        return Read_failure(line_number,
                            "negative " + std::string(role[k]) + " index " + fields[k]);
      case internal::Index_parse::TOO_LARGE:
        return Read_failure(line_number, std::string(role[k]) + " vertex " + fields[k] +
                                             " out of range [0, " +
                                             std::to_string(k == 0 ? n_src : n_dst) + ")");
      }
    }
    double w = 0;
    if(!internal::parse_real(fields[2], w))
      return Read_failure(line_number, "weight '" + fields[2] + "' is not a number");
    if(index[0] >= n_src)
      return Read_failure(line_number, "source vertex " + std::to_string(index[0]) +
                                           " out of range [0, " + std::to_string(n_src) + ")");
    if(index[1] >= n_dst)
      return Read_failure(line_number, "target vertex " + std::to_string(index[1]) +
                                           " out of range [0, " + std::to_string(n_dst) + ")");
    if(!std::isfinite(w))
      return Read_failure(line_number, "weight '" + fields[2] + "' is not finite");
    if(w < 0. || w > 1.)
      return Read_failure(line_number, "weight " + fields[2] + " outside [0, 1]");
    if(w == 0.)
      w = 0.; // no negative zero

    std::vector<Vertex_image_entry>& group = groups[index[0]];
    bool duplicate = false;
    for(const Vertex_image_entry& e : group) {
      if(e.dst != index[1])
        continue;
      if(e.weight != w)
        return Read_failure(line_number,
                            "conflicting weights for source vertex " + std::to_string(index[0]) +
                                " and target vertex " + std::to_string(index[1]) + ": " +
                                fields[2] + " here, " + internal::number_to_string(e.weight) +
                                " on line " + std::to_string(e.line) + " (repeated target vertex)");
      duplicate = true; // identical duplicate: collapse
      break;
    }
    if(duplicate)
      continue;
    if(group.size() == 3)
      return Read_failure(line_number, "source vertex " + std::to_string(index[0]) +
                                           " has more than 3 entries (also on " +
                                           internal::line_list(group) + ")");
    group.push_back(Vertex_image_entry{index[1], w, line_number});
  }
  if(in.bad())
    return Read_failure(0, "read error after line " + std::to_string(line_number));

  return Read_failure();
}

// pass 2 of read_vertex_images(): turns the group of entries of every source vertex into a face
// location of the target mesh (vertex, edge or face point, face points near an edge snapped)
template <class TriangleMesh, class Location>
class Vertex_image_locator
{
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using FT = typename Location::second_type::value_type;

public:
  Vertex_image_locator(const TriangleMesh& target,
                       const std::vector<vertex_descriptor>& dst_vertices,
                       double snap_threshold,
                       double sum_tolerance)
    : target(target)
    , dst_vertices(dst_vertices)
    , threshold(snap_threshold)
    , sum_tolerance(sum_tolerance) {
    for(auto e : edges(target))
      canonical.insert(halfedge(e, target));
  }

  // the location of source vertex s from its entries `all_entries`; counts the kinds of points
  // and the vertex-to-vertex pairs in `counts`
  Line_failure locate(std::size_t s,
                      std::size_t n_src,
                      const std::vector<Vertex_image_entry>& all_entries,
                      Location& loc,
                      Vertex_image_read_result& counts) const {
    using Read_failure = Line_failure;
    if(all_entries.empty())
      return Read_failure(0, "missing source vertex: source vertex " + std::to_string(s) +
                                 " has no image (every source vertex in [0, " +
                                 std::to_string(n_src) + ") needs one)");
    const std::size_t at = all_entries.front().line;
    const std::string who =
        "source vertex " + std::to_string(s) + " (" + line_list(all_entries) + "): ";

    // summed in increasing order: floating-point addition is not associative, and the verdict
    // must not depend on the order of the lines (write_vertex_images() writes corner order)
    std::array<double, 3> sorted = {0., 0., 0.};
    for(std::size_t k = 0; k < all_entries.size(); ++k)
      sorted[k] = all_entries[k].weight;
    std::sort(sorted.begin(), sorted.begin() + all_entries.size());
    double sum = 0;
    for(std::size_t k = 0; k < all_entries.size(); ++k)
      sum += sorted[k];
    if(all_entries.size() >= 2 && !(std::abs(sum - 1.) <= sum_tolerance))
      return Read_failure(at, who + "weights sum to " + number_to_string(sum) +
                                  ", not 1 (tolerance " + number_to_string(sum_tolerance) + ")");
    const std::vector<Vertex_image_entry>& group = all_entries;
    // an edge point with weight 0 at one end is the vertex point of the other end, which must
    // be given as such (one line of weight 1, as write_vertex_images() writes it): as for a
    // face point that snapping would turn into a vertex point, a vertex-to-vertex image is a
    // decision (the pair must be mutual), not a rounding
    if(group.size() == 2 && (group[0].weight == 0. || group[1].weight == 0.))
      return Read_failure(at, who +
                                  "an edge point with weight 0 at one end is a vertex point: give "
                                  "it as the single line '" +
                                  std::to_string(s) + " " +
                                  std::to_string(group[group[0].weight == 0. ? 1 : 0].dst) + " 1'");
    std::string error;
    if(group.size() == 1) {
      error = vertex_location(group.front(), loc);
      if(error.empty()) {
        ++counts.number_of_vertex_points;
        counts.vertex_pairs.emplace_back(s, group.front().dst);
      }
    } else if(group.size() == 2) {
      error = edge_location(group[0].dst, group[0].weight, group[1].dst, group[1].weight, loc);
      if(error.empty())
        ++counts.number_of_edge_points;
    } else {
      error = face_location(group, loc, counts);
    }
    if(!error.empty())
      return Read_failure(at, who + error);
    return Read_failure();
  }

private:
  // vertex point (weight exactly 1), stored in the face of an incoming halfedge of the target
  // vertex
  std::string vertex_location(const Vertex_image_entry& e, Location& loc) const {
    if(e.weight != 1.)
      return "a vertex point must have weight exactly 1, found " + number_to_string(e.weight);
    const vertex_descriptor v = dst_vertices[e.dst];
    face_descriptor f = GT::null_face();
    if(halfedge(v, target) != GT::null_halfedge()) {
      for(halfedge_descriptor h : halfedges_around_target(v, target))
        if(!is_border(h, target)) {
          f = face(h, target);
          break;
        }
    }
    if(f == GT::null_face())
      return "target vertex " + std::to_string(e.dst) + " has no incident face";
    std::array<vertex_descriptor, 3> corners;
    if(!triangle_corners(f, target, corners))
      return "a face incident to target vertex " + std::to_string(e.dst) + " is not a triangle";
    const int slot = corner_slot(corners, v);
    loc.first = f;
    loc.second = {FT(0), FT(0), FT(0)};
    loc.second[slot] = FT(1);
    return std::string();
  }

  // edge point on the target edge joining dst vertices i0 and i1, stored in the face of the
  // edge's canonical halfedge (its opposite if that one is a border halfedge)
  std::string
  edge_location(std::size_t i0, double w0, std::size_t i1, double w1, Location& loc) const {
    const vertex_descriptor v0 = dst_vertices[i0];
    const vertex_descriptor v1 = dst_vertices[i1];
    const std::string name = std::to_string(i0) + "-" + std::to_string(i1);
    const std::pair<halfedge_descriptor, bool> hb = halfedge(v0, v1, target);
    if(!hb.second)
      return "target vertices " + std::to_string(i0) + " and " + std::to_string(i1) +
             " are not joined by an edge";
    // canonical halfedge (the one `halfedge(e)` gives for `e` in `edges(target)`; Surface_mesh's
    // `edge(h)` remembers `h`, so `halfedge(edge(h))` may be either halfedge of the edge)
    halfedge_descriptor h = hb.first;
    if(canonical.count(h) == 0)
      h = opposite(h, target);
    if(is_border(h, target))
      h = opposite(h, target);
    if(is_border(h, target))
      return "target edge " + name + " has no incident face";
    const face_descriptor f = face(h, target);
    std::array<vertex_descriptor, 3> c;
    if(!triangle_corners(f, target, c))
      return "a face incident to target edge " + name + " is not a triangle";
    loc.first = f;
    loc.second = {FT(0), FT(0), FT(0)};
    loc.second[corner_slot(c, v0)] = FT(w0);
    loc.second[corner_slot(c, v1)] = FT(w1);
    return std::string();
  }

  // face point in the target face spanned by the three vertices, snapped to the edge opposite
  // its smallest coordinate if that is below the snap threshold
  std::string face_location(const std::vector<Vertex_image_entry>& group,
                            Location& loc,
                            Vertex_image_read_result& counts) const {
    const vertex_descriptor v[3] = {dst_vertices[group[0].dst], dst_vertices[group[1].dst],
                                    dst_vertices[group[2].dst]};
    const face_descriptor f = face_spanned_by(v[0], v[1], v[2], target);
    if(f == GT::null_face())
      return "target vertices " + std::to_string(group[0].dst) + " " +
             std::to_string(group[1].dst) + " " + std::to_string(group[2].dst) +
             " do not span a target face";
    std::array<vertex_descriptor, 3> corners;
    triangle_corners(f, target, corners);
    std::array<double, 3> b = {0., 0., 0.};
    std::array<std::size_t, 3> slot_dst = {0, 0, 0};
    for(int k = 0; k < 3; ++k) {
      const int slot = corner_slot(corners, v[k]);
      b[slot] = group[k].weight;
      slot_dst[slot] = group[k].dst;
    }
    const int m = int(std::min_element(b.begin(), b.end()) - b.begin());
    if(b[m] < threshold) {
      // snap: drop the smallest coordinate, renormalize the others, store as an edge point
      const int i = (m + 1) % 3, j = (m + 2) % 3;
      const double rest = b[i] + b[j];
      const double wi = b[i] / rest, wj = b[j] / rest;
      if(wi == 0. || wj == 0.)
        return "snapping the face point would make it a vertex point";
      const std::string error = edge_location(slot_dst[i], wi, slot_dst[j], wj, loc);
      if(!error.empty())
        return error;
      ++counts.number_of_snapped_points;
      ++counts.number_of_edge_points;
    } else {
      loc.first = f;
      loc.second = {FT(b[0]), FT(b[1]), FT(b[2])};
      ++counts.number_of_face_points;
    }
    return std::string();
  }

  const TriangleMesh& target;
  const std::vector<vertex_descriptor>& dst_vertices;
  double threshold, sum_tolerance;
  std::unordered_set<halfedge_descriptor> canonical;
};

} // namespace internal
#endif // DOXYGEN_RUNNING

/// \ingroup PkgCITIO
/// reads the images of the vertices of `source` on `target` from the triplet file `filename`
/// and stores them in `images`.
///
/// The file holds whitespace-separated triplets `src dst w`, one per line (blank lines are
/// allowed, lines may come in any order): `src` is the 0-based position of a vertex in
/// `vertices(source)`, `dst` the 0-based position of a vertex in `vertices(target)`, `w` its
/// barycentric weight. Lines are grouped by `src`; identical duplicate lines collapse. A source
/// vertex with
/// - 1 entry is a vertex point (`w` must be exactly 1). It is stored in the face of an incoming
///   halfedge of the target vertex, with weight exactly 1 at that vertex and 0 elsewhere;
/// - 2 entries is an edge point on the target edge joining both vertices. It is stored in the
///   face of the edge's canonical halfedge `halfedge(e, target)` for `e` as enumerated by
///   `edges(target)` (its opposite if that one is a border halfedge), with weight exactly 0 at
///   the third corner;
/// - 3 entries is a face point in the target face spanned by the three vertices (either cyclic
///   order). Its weights are stored as given, in the face's corner order, unless it is snapped
///   (see `Vertex_image_options::snap_threshold`): then it becomes an edge point on the edge
///   opposite the dropped corner, stored like any edge point (the stored face is thus the
///   canonical face of that edge, not necessarily the face named in the file).
///
/// Every source vertex must receive an image. Weights must be finite and in [0, 1]; the weights
/// of edge and face points must sum to 1 within `options.weight_sum_tolerance`. An edge point
/// with weight 0 at one end is refused (it is the vertex point of the other end, to be given as
/// one line of weight 1, as `write_vertex_images()` writes it), as is a face point that snapping
/// would turn into a vertex point.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \tparam ImageMap a model of `WritablePropertyMap` with key type
///   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value type
///   `std::pair<boost::graph_traits<TriangleMesh>::%face_descriptor, std::array<FT, 3> >`
///   (PMP's `Face_location`); `FT` must be constructible from `double`
///
/// \param filename the file to read
/// \param source the mesh whose vertices are mapped
/// \param target the mesh on which the images lie
/// \param images receives the image of every vertex of `source`; it is left untouched on failure
/// \param options the snapping threshold and the weight tolerance
///
/// \returns the result: `ok()` and statistics on success; otherwise the error and a message
///   naming the file, the 1-based line at fault if any, and the reason. The function never
///   throws or asserts on bad file contents.
template <class TriangleMesh, class ImageMap>
Vertex_image_read_result read_vertex_images(const std::string& filename,
                                            const TriangleMesh& source,
                                            const TriangleMesh& target,
                                            ImageMap images,
                                            const Vertex_image_options& options = {}) {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Location = typename boost::property_traits<ImageMap>::value_type;
  using FT = typename Location::second_type::value_type;
  static_assert(std::is_same<typename Location::first_type, face_descriptor>::value,
                "ImageMap values must be std::pair<face_descriptor, std::array<FT, 3> >");
  static_assert(std::is_same<typename Location::second_type, std::array<FT, 3>>::value,
                "ImageMap values must be std::pair<face_descriptor, std::array<FT, 3> >");
  using Entry = internal::Vertex_image_entry;

  Vertex_image_read_result result;
  auto fail = [&](Error_code error, const std::string& message) {
    result = Vertex_image_read_result();
    result.error = error;
    result.message = message;
    return result;
  };

  const double threshold = options.snap_threshold;
  if(!(threshold >= 0. && threshold <= 0.5))
    return fail(ERROR_INVALID_OPTION, filename + ": invalid snap threshold " +
                                          internal::number_to_string(threshold) +
                                          " (valid range [0, 0.5])");
  const double sum_tolerance = options.weight_sum_tolerance;
  if(!(sum_tolerance >= 0. && std::isfinite(sum_tolerance)))
    return fail(ERROR_INVALID_OPTION, filename + ": invalid weight sum tolerance " +
                                          internal::number_to_string(sum_tolerance));

  const std::vector<vertex_descriptor> src_vertices = internal::vertex_vector(source);
  const std::vector<vertex_descriptor> dst_vertices = internal::vertex_vector(target);
  const std::size_t n_src = src_vertices.size();
  const std::size_t n_dst = dst_vertices.size();

  std::ifstream in(filename);
  if(!in)
    return fail(ERROR_CANNOT_OPEN_FILE, filename + ": cannot open file for reading");

  // pass 1: parse and group the lines by source vertex
  std::vector<std::vector<Entry>> groups(n_src);
  internal::Line_failure failure = internal::group_vertex_image_lines(in, n_src, n_dst, groups);
  // pass 2: turn every group into a face location
  std::vector<Location> locations(n_src);
  const internal::Vertex_image_locator<TriangleMesh, Location> locator(target, dst_vertices,
                                                                       threshold, sum_tolerance);
  for(std::size_t s = 0; s < n_src && !failure.failed(); ++s)
    failure = locator.locate(s, n_src, groups[s], locations[s], result);
  if(failure.failed())
    return fail(ERROR_INVALID_FILE, failure.message(filename));

  for(std::size_t s = 0; s < n_src; ++s)
    put(images, src_vertices[s], locations[s]);
  return result;
}

/// \ingroup PkgCITIO
/// checks that the vertex-point images of two reads are mutually consistent: if the first maps
/// source vertex `a` to target vertex `b`, the second must map `b` to `a`, and conversely.
///
/// \param a_to_b the result of reading the images of A's vertices on B
/// \param b_to_a the result of reading the images of B's vertices on A
///
/// \returns `OK` if the pairs are consistent, otherwise `ERROR_INCONSISTENT_VERTEX_IMAGES` and a
///   message naming the first inconsistent pair (pairs of `a_to_b` are checked first). If either
///   read failed, that read's outcome.
inline Outcome check_vertex_pair_consistency(const Vertex_image_read_result& a_to_b,
                                             const Vertex_image_read_result& b_to_a) {
  if(!a_to_b.ok())
    return a_to_b;
  if(!b_to_a.ok())
    return b_to_a;

  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
  auto check = [](const Pairs& forward, const Pairs& backward, const char* fwd_name,
                  const char* bwd_name) -> std::string {
    std::unordered_map<std::size_t, std::size_t> back;
    for(const auto& p : backward)
      back.emplace(p.first, p.second);
    for(const auto& p : forward) {
      auto it = back.find(p.second);
      if(it != back.end() && it->second == p.first)
        continue;
      std::string msg = "inconsistent vertex pair: " + std::string(fwd_name) + " maps vertex " +
                        std::to_string(p.first) + " to vertex " + std::to_string(p.second) +
                        ", but " + bwd_name + " maps vertex " + std::to_string(p.second);
      if(it == back.end())
        msg += " to a non-vertex point";
      else
        msg += " to vertex " + std::to_string(it->second);
      return msg;
    }
    return std::string();
  };
  std::string msg = check(a_to_b.vertex_pairs, b_to_a.vertex_pairs, "A->B", "B->A");
  if(msg.empty())
    msg = check(b_to_a.vertex_pairs, a_to_b.vertex_pairs, "B->A", "A->B");
  if(msg.empty())
    return Outcome();
  return Outcome(ERROR_INCONSISTENT_VERTEX_IMAGES, msg);
}

/// \ingroup PkgCITIO
/// writes the images of the vertices of `source` on `target` to `filename` in the triplet
/// format read by `read_vertex_images()`.
///
/// For every source vertex, in the order of `vertices(source)`, one line `src dst w` is written
/// per non-zero barycentric weight (0-based indices, space separated): a vertex point gives one
/// line, an edge point two, a face point three. Reading the file back gives the same locations
/// whenever they are in the canonical form produced by `read_vertex_images()` (with the same or
/// a smaller snap threshold); with `precision >= 17` the weights are exact.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \tparam ImageMap a model of `ReadablePropertyMap` with key type
///   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value type
///   `std::pair<boost::graph_traits<TriangleMesh>::%face_descriptor, std::array<FT, 3> >`
///
/// \param filename the file to write
/// \param source the mesh whose vertices are mapped
/// \param target the mesh on which the images lie
/// \param images the image of every vertex of `source`
/// \param precision the number of significant digits of the weights
///
/// \returns `ERROR_INCONSISTENT_VERTEX_IMAGES` if an image has no face, a non-triangle face, a
///   non-finite weight or no non-zero weight, `ERROR_CANNOT_WRITE_FILE` if the file cannot be
///   written (nothing is written then, and the message names the file and the vertex); `OK`
///   otherwise.
template <class TriangleMesh, class ImageMap>
Outcome write_vertex_images(const std::string& filename,
                            const TriangleMesh& source,
                            const TriangleMesh& target,
                            ImageMap images,
                            int precision = 17) {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;

  std::unordered_map<vertex_descriptor, std::size_t> dst_index;
  {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(target))
      dst_index.emplace(v, i++);
  }

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(precision);
  auto bad_image = [&](std::size_t s, const char* why) {
    return Outcome(ERROR_INCONSISTENT_VERTEX_IMAGES,
                   filename + ": the image of source vertex " + std::to_string(s) + " " + why);
  };
  std::array<vertex_descriptor, 3> corners;
  std::size_t s = 0;
  for(vertex_descriptor v : vertices(source)) {
    const auto loc = get(images, v);
    if(loc.first == GT::null_face() || !internal::triangle_corners(loc.first, target, corners))
      return bad_image(s, "has no triangle face");
    bool written = false;
    for(int k = 0; k < 3; ++k) {
      const double w = CGAL::to_double(loc.second[k]);
      if(!std::isfinite(w))
        return bad_image(s, "has a non-finite weight");
      if(w == 0.)
        continue;
      const auto it = dst_index.find(corners[k]);
      if(it == dst_index.end())
        return bad_image(s, "is in a face of another mesh");
      os << s << ' ' << it->second << ' ' << w << '\n';
      written = true;
    }
    if(!written)
      return bad_image(s, "has no non-zero weight");
    ++s;
  }

  std::ofstream out(filename);
  if(out) {
    out << os.str();
    out.flush();
  }
  if(!out)
    return Outcome(ERROR_CANNOT_WRITE_FILE, filename + ": cannot write the file");
  return Outcome();
}

} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_VERTEX_IMAGES_H
