// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ERROR_CODE_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ERROR_CODE_H

#include <string>
#include <utility>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {

/// \ingroup PkgCITRef
/// lists the outcomes of the package's operations that can fail on valid calls
/// (bad input data, infeasible geometry). Caller bugs are preconditions instead.
enum Error_code {
  OK = 0,                           ///< success
  ERROR_EMPTY_MESH,                 ///< the input mesh has no face
  ERROR_NOT_TRIANGLE_MESH,          ///< a face of the input mesh is not a triangle
  ERROR_NOT_CLOSED,                 ///< the input mesh has a boundary
  ERROR_NON_MANIFOLD,               ///< a vertex of the input mesh is not manifold
  ERROR_NON_FINITE_POINT,           ///< a vertex coordinate is NaN or infinite
  ERROR_DEGENERATE_FACE,            ///< a face of the input mesh has zero area (collinear corners)
  ERROR_ISOLATED_VERTEX,            ///< a vertex of the input mesh has no incident face
  ERROR_GENUS_MISMATCH,             ///< the two input meshes have different genus
  ERROR_INCONSISTENT_VERTEX_IMAGES, ///< vertex images are missing, not mutual vertex-to-vertex
                                    ///< pairs, or two vertices share an image
  ERROR_INCOMPATIBLE_CONNECTIVITY,  ///< no compatible connectivity was reached (see the report)
  ERROR_ORIENTATION_REVERSED,       ///< the connectivities agree but the map reverses orientation
  ERROR_SPLIT_FAILED,               ///< a merged vertex could not be split
  ERROR_NOT_FLIPPABLE,              ///< an edge flip is geometrically or combinatorially infeasible
  ERROR_NOT_INSERTED_VERTEX,        ///< the operation needs an inserted (non-original) vertex
  ERROR_INFEASIBLE_OPERATION,       ///< a collapse, split, removal or relocation would fold a
                                    ///< triangle, make a self-edge or a vertex of degree below
                                    ///< three, or found no way to proceed
  ERROR_NOT_COMPATIBLE,             ///< the operation needs a successfully built CIT
  ERROR_OVERLAY_FAILED,             ///< the overlay of the two meshes could not be assembled
                                    ///< (a traced intrinsic edge missed its endpoint, or the
                                    ///< crossings inside an intrinsic face are inconsistent)
  ERROR_DISCONNECTED_MESH,          ///< the input mesh has several connected components
  ERROR_DUPLICATE_VERTEX,           ///< the two ends of an edge of the input mesh are at one
                                    ///< position (duplicate vertices: a zero-length edge)
  ERROR_DEGENERATE_EDGE_LENGTHS,    ///< a face of the input mesh is so nearly flat that its edge
                                    ///< lengths, in double precision, violate the strict
                                    ///< triangle inequality (e.g. self-touching geometry)
  ERROR_DEGENERATE_INSERTION,       ///< a vertex (image) lies so close to an intrinsic vertex or
                                    ///< edge that a new triangle's edge lengths would violate the
                                    ///< strict triangle inequality
  ERROR_NOT_GENUS_ZERO,             ///< the operation needs genus-0 meshes
  ERROR_CANNOT_OPEN_FILE,           ///< a file could not be opened for reading
  ERROR_CANNOT_WRITE_FILE,          ///< a file could not be created or written
  ERROR_INVALID_FILE,               ///< a file is malformed or does not fit its mesh (the message
                                    ///< names the file, the line and the reason)
  ERROR_INVALID_CHECKPOINT,         ///< an optimization checkpoint is corrupt, or does not fit the
                                    ///< CIT or the settings it is resumed with
  ERROR_INVALID_LANDMARKS,          ///< landmarks out of range, duplicated, too few, or their
                                    ///< counts differ between the two meshes
  ERROR_INVALID_CONES,              ///< the cones given for an orbifold embedding are wrong
                                    ///< (count, range, duplicates)
  ERROR_NO_SEAM,                    ///< no disjoint cut paths between the cones were found
  ERROR_EMBEDDING_FAILED,           ///< the linear solve of an orbifold Tutte embedding failed
  ERROR_EMBEDDING_FOLDED,           ///< an embedding has more flipped triangles than allowed
  ERROR_INVALID_OPTION,             ///< an option is out of its valid range
  ERROR_INVALID_COMBINATORICS       ///< a halfedge of the input mesh names a vertex, face or
                                    ///< halfedge that the mesh does not list (e.g. a removed face)
};

/// \ingroup PkgCITRef
/// returns a human-readable description of `code`.
inline const char* get_error_message(Error_code code) {
  switch(code) {
  case OK:
    return "Success";
  case ERROR_EMPTY_MESH:
    return "The input mesh has no face";
  case ERROR_NOT_TRIANGLE_MESH:
    return "The input mesh has a face that is not a triangle";
  case ERROR_NOT_CLOSED:
    return "The input mesh is not closed (it has boundary edges)";
  case ERROR_NON_MANIFOLD:
    return "The input mesh has a non-manifold vertex";
  case ERROR_NON_FINITE_POINT:
    return "The input mesh has a vertex with a non-finite coordinate";
  case ERROR_DEGENERATE_FACE:
    return "The input mesh has a degenerate (zero-area) face";
  case ERROR_ISOLATED_VERTEX:
    return "The input mesh has a vertex with no incident face";
  case ERROR_GENUS_MISMATCH:
    return "The two input meshes have different genus";
  case ERROR_INCONSISTENT_VERTEX_IMAGES:
    return "The vertex images are inconsistent (vertex-to-vertex images must be mutual and "
           "no two vertices may share an image)";
  case ERROR_INCOMPATIBLE_CONNECTIVITY:
    return "No compatible intrinsic triangulation was reached: incompatible edges remain";
  case ERROR_ORIENTATION_REVERSED:
    return "The compatible connectivity maps faces with reversed orientation";
  case ERROR_SPLIT_FAILED:
    return "A merged vertex could not be split without folding triangles";
  case ERROR_NOT_FLIPPABLE:
    return "The edge cannot be flipped";
  case ERROR_NOT_INSERTED_VERTEX:
    return "The vertex is an original vertex of the input mesh";
  case ERROR_INFEASIBLE_OPERATION:
    return "The operation would create folded or degenerate triangles";
  case ERROR_NOT_COMPATIBLE:
    return "No compatible intrinsic triangulation has been built";
  case ERROR_OVERLAY_FAILED:
    return "The overlay mesh could not be assembled from the traced intrinsic edges";
  case ERROR_DISCONNECTED_MESH:
    return "The input mesh has several connected components (one closed surface is needed)";
  case ERROR_DUPLICATE_VERTEX:
    return "The input mesh has an edge whose two vertices are at one position (duplicate "
           "vertices)";
  case ERROR_DEGENERATE_EDGE_LENGTHS:
    return "The input mesh has a face so nearly flat that its edge lengths violate the strict "
           "triangle inequality in double precision";
  case ERROR_DEGENERATE_INSERTION:
    return "A vertex image is so close to another vertex or to an edge that inserting it would "
           "make a degenerate triangle";
  case ERROR_NOT_GENUS_ZERO:
    return "The input mesh is not of genus 0";
  case ERROR_CANNOT_OPEN_FILE:
    return "A file could not be opened for reading";
  case ERROR_CANNOT_WRITE_FILE:
    return "A file could not be written";
  case ERROR_INVALID_FILE:
    return "A file is malformed or does not fit its mesh";
  case ERROR_INVALID_CHECKPOINT:
    return "The checkpoint is corrupt or does not fit this CIT and these settings";
  case ERROR_INVALID_LANDMARKS:
    return "The landmarks are invalid (out of range, duplicated, too few, or unequal counts)";
  case ERROR_INVALID_CONES:
    return "The orbifold cones are invalid (count, range or duplicates)";
  case ERROR_NO_SEAM:
    return "No disjoint cut paths between the orbifold cones were found";
  case ERROR_EMBEDDING_FAILED:
    return "The linear solve of the orbifold Tutte embedding failed";
  case ERROR_EMBEDDING_FOLDED:
    return "The orbifold embedding has too many flipped triangles";
  case ERROR_INVALID_OPTION:
    return "An option is out of its valid range";
  case ERROR_INVALID_COMBINATORICS:
    return "A halfedge of the input mesh names an element that the mesh does not list";
  }
  return "Unknown error";
}

/// \ingroup PkgCITRef
/// is the outcome of an operation that can fail: an error code and, on failure, a message with
/// the details (the file, the line, the mesh concerned). The package's result structs
/// (`Vertex_image_read_result`, `Landmark_read_result`, `Orbifold_initialization_result`,
/// `Landmark_initialization_result`, `Optimization_report`) derive from it, and the writing and
/// reading functions of OBJ files return it.
struct Outcome
{
  /// `OK` on success
  Error_code error = OK;
  /// empty on success (except where a result documents otherwise); on failure the details,
  /// such as `"<file>:<line>: <reason>"`
  std::string message;

  /// constructs a success.
  Outcome() = default;
  /// constructs the outcome `error` with the details `message`.
  Outcome(Error_code error, std::string message)
    : error(error)
    , message(std::move(message)) {}

  /// returns `true` on success.
  bool ok() const { return error == OK; }
  /// returns `ok()`.
  explicit operator bool() const { return ok(); }
  /// returns `message` if it is not empty, otherwise `get_error_message(error)`.
  std::string description() const {
    return message.empty() ? std::string(get_error_message(error)) : message;
  }
};

} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_ERROR_CODE_H
