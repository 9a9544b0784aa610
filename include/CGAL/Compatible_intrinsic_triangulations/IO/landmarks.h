// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_LANDMARKS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_LANDMARKS_H

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_traits_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/Error_code.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/text_fields.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace IO {

/// \ingroup PkgCITIO
/// is the layout of a landmark file, as detected by `read_landmarks()`.
enum Landmark_file_format {
  LANDMARK_FORMAT_UNKNOWN = 0, ///< nothing detected (empty file or error)
  LANDMARK_FORMAT_INDEX,       ///< one 0-based vertex index per line
  LANDMARK_FORMAT_SHREC_VTS    ///< SHREC `.vts` lines `index x y z` (0-based index)
};

/// \ingroup PkgCITIO
/// returns a short name of `f`: `"index"`, `"shrec_vts"` or `"unknown"`.
inline const char* landmark_format_name(Landmark_file_format f) {
  switch(f) {
  case LANDMARK_FORMAT_UNKNOWN:
    return "unknown";
  case LANDMARK_FORMAT_INDEX:
    return "index";
  case LANDMARK_FORMAT_SHREC_VTS:
    return "shrec_vts";
  }
  return "unknown";
}

/// \ingroup PkgCITIO
/// reports the outcome of `read_landmarks()`.
///
/// On failure, `error` is `ERROR_CANNOT_OPEN_FILE` or `ERROR_INVALID_FILE`, and `message` is
/// `"<file>:<line>: <reason>"` or `"<file>: <reason>"`.
struct Landmark_read_result : Outcome
{
  /// the detected layout.
  Landmark_file_format format = LANDMARK_FORMAT_UNKNOWN;
  /// the landmark vertex indices (0-based, in `vertices(mesh)` order), in file order.
  std::vector<std::size_t> indices;
  /// largest distance between the coordinates of a `.vts` line and its vertex, relative to the
  /// bounding-box diagonal of the mesh (0 for the index format).
  double max_coordinate_mismatch = 0;
};

/// \ingroup PkgCITIO
/// reads a landmark file for `mesh`: one landmark per non-empty line, either a single 0-based
/// vertex index, or a SHREC `.vts` line `index x y z` (0-based index, followed by the
/// coordinates of that vertex). Empty lines and lines starting with `#` are skipped. All lines
/// must have the same layout. For `.vts` lines, the coordinates must match the vertex within
/// `coordinate_tolerance` times the bounding-box diagonal of `mesh`; a mismatch is reported with a
/// hint if the neighbouring index (1-based file) matches instead. Duplicates are not checked here
/// (`compute_orbifold_initial_images()` rejects them).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param filename the landmark file
/// \param mesh the mesh whose vertices the landmarks are
/// \param coordinate_tolerance the largest mismatch of `.vts` coordinates, relative to the
///   bounding-box diagonal of `mesh`
/// \param np optional named parameters: `vertex_point_map` (the points `.vts` coordinates are
///   compared with, default `get(CGAL::vertex_point, mesh)`) and `geom_traits` (a model of
///   `CompatibleIntrinsicTriangulationTraits_3` that reads their coordinates, default the
///   default traits on the kernel of the points)
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Landmark_read_result read_landmarks(const std::string& filename,
                                    const TriangleMesh& mesh,
                                    double coordinate_tolerance = 1e-4,
                                    const NamedParameters& np = parameters::default_values()) {
  Landmark_read_result r;
  std::ifstream in(filename);
  if(!in) {
    r.error = ERROR_CANNOT_OPEN_FILE;
    r.message = filename + ": cannot open file";
    return r;
  }
  auto invalid = [&r](std::string message) {
    r.error = ERROR_INVALID_FILE;
    r.message = std::move(message);
    return r;
  };
  std::vector<std::array<double, 3>> pts;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const auto vpm =
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, mesh));
  typedef typename boost::property_traits<std::remove_const_t<decltype(vpm)>>::value_type Point;
  typedef Compatible_intrinsic_triangulations::internal::Traits_from_parameters<NamedParameters,
                                                                                Point>
      Get_traits;
  const typename Get_traits::type traits = Get_traits::get(np);
  const auto coord_x = traits.compute_x_3_object();
  const auto coord_y = traits.compute_y_3_object();
  const auto coord_z = traits.compute_z_3_object();
  for(auto v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    std::array<double, 3> q = {CGAL::to_double(coord_x(p)), CGAL::to_double(coord_y(p)),
                               CGAL::to_double(coord_z(p))};
    for(int i = 0; i < 3; ++i) {
      lo[i] = (std::min)(lo[i], q[i]);
      hi[i] = (std::max)(hi[i], q[i]);
    }
    pts.push_back(q);
  }
  double diag = 0;
  for(int i = 0; i < 3 && !pts.empty(); ++i)
    diag += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  diag = std::sqrt(diag);
  auto distance_to = [&](std::size_t v, const double* x) {
    double d = 0;
    for(int i = 0; i < 3; ++i)
      d += (pts[v][i] - x[i]) * (pts[v][i] - x[i]);
    return std::sqrt(d);
  };

  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::string where = filename + ":" + std::to_string(line_number) + ": ";
    const std::vector<std::string> fields = internal::split_fields(line);
    if(fields.empty() || fields[0][0] == '#')
      continue;
    Landmark_file_format f = LANDMARK_FORMAT_UNKNOWN;
    if(fields.size() == 1)
      f = LANDMARK_FORMAT_INDEX;
    else if(fields.size() == 4)
      f = LANDMARK_FORMAT_SHREC_VTS;
    else {
      return invalid(where + "expected 'index' or 'index x y z', got " +
                     std::to_string(fields.size()) + " fields");
    }
    if(r.format != LANDMARK_FORMAT_UNKNOWN && r.format != f) {
      return invalid(where + "mixed layouts: earlier lines are '" + landmark_format_name(r.format) +
                     "', this one is '" + landmark_format_name(f) + "'");
    }
    r.format = f;
    std::size_t index = 0;
    const internal::Index_parse parsed = internal::parse_index(fields[0], index);
    if(parsed != internal::Index_parse::OK && parsed != internal::Index_parse::TOO_LARGE) {
      return invalid(where + "'" + fields[0] + "' is not a non-negative vertex index");
    }
    if(parsed == internal::Index_parse::TOO_LARGE || index >= pts.size()) {
      return invalid(where + "vertex index " + fields[0] + " is out of range (the mesh has " +
                     std::to_string(pts.size()) + " vertices, indices are 0-based)");
    }
    if(f == LANDMARK_FORMAT_SHREC_VTS) {
      double x[3];
      for(int i = 0; i < 3; ++i) {
        if(!internal::parse_real(fields[i + 1], x[i]) || !std::isfinite(x[i])) {
          return invalid(where + "'" + fields[i + 1] + "' is not a finite coordinate");
        }
      }
      const double d = distance_to(index, x) / (diag > 0 ? diag : 1.);
      if(d > coordinate_tolerance) {
        std::string hint;
        for(std::size_t other : {index + 1, index - 1})
          if(other < pts.size() &&
             distance_to(other, x) / (diag > 0 ? diag : 1.) <= coordinate_tolerance)
            hint = " (they match vertex " + std::to_string(other) + ": is the file not 0-based?)";
        return invalid(where + "the coordinates do not match vertex " + std::to_string(index) +
                       " (distance " + std::to_string(d) + " of the bounding-box diagonal)" + hint);
      }
      r.max_coordinate_mismatch = (std::max)(r.max_coordinate_mismatch, d);
    }
    r.indices.push_back(index);
  }
  if(r.indices.empty()) {
    return invalid(filename + ": no landmark (the file is empty)");
  }
  return r;
}

} // namespace IO
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_IO_LANDMARKS_H
