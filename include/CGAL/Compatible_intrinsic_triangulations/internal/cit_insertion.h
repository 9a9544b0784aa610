// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INSERTION_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INSERTION_H

// Vertex insertion (paper Sec. 4.1): the images of one model's vertices are inserted
// into the other model's intrinsic triangulation, with their ids. Member functions of Cit_core
// (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

// the point at fraction t of the way from p (a face or edge point of input mesh I) to the
// centroid of its input face (for an edge point, the face of the edge's canonical halfedge)
inline Surface_point
toward_face_centroid(const Triangulation& I, const Surface_point& p, double t) {
  int F = p.element;
  std::array<double, 3> b = p.coordinates;
  if(p.is_edge()) {
    F = I.face(2 * p.element);
    point_in_face(I, p, F, b);
  }
  for(double& w : b)
    w = (1 - t) * w + t / 3;
  return Surface_point::face(F, b[0], b[1], b[2]);
}

template <class Layout>
Error_code Cit_core<Layout>::insert_images(int from,
                                           std::vector<Surface_point>& images,
                                           bool separate,
                                           std::string& message,
                                           int& insertions,
                                           int& separated) {
  const int to = 1 - from;
  const char* model = from == 0 ? "A" : "B";
  insertions = 0;
  separated = 0;
  {
    // two vertices with exactly the same image cannot both be inserted; with `separate`, only
    // vertex images (anchors, never moved) are refused here, the others are separated below
    std::vector<int> order(n[from]);
    for(int i = 0; i < n[from]; ++i)
      order[i] = i;
    auto rank = [&](const Surface_point& p) {
      return std::make_tuple(int(p.kind), p.element, p.coordinates[0], p.coordinates[1],
                             p.coordinates[2]);
    };
    std::sort(order.begin(), order.end(),
              [&](int x, int y) { return rank(images[x]) < rank(images[y]); });
    for(int k = 1; k < n[from]; ++k)
      if(images[order[k]] == images[order[k - 1]] && (!separate || images[order[k]].is_vertex())) {
        message = std::string("vertices ") + std::to_string(order[k - 1]) + " and " +
                  std::to_string(order[k]) + " of " + model + " have the same image";
        return ERROR_INCONSISTENT_VERTEX_IMAGES;
      }
  }
  // inserts p into `v`; returns OK, or (with `why`) the error code if p is, in double
  // precision, an intrinsic vertex that cannot take it (another image, or an input vertex
  // already merged)
  auto insert = [&](const Surface_point& p, int& v, std::string& why) {
    v = tri[to].insert_input_point(p);
    if(v == null_index) {
      why = " is, in double precision, at a vertex of the intrinsic triangulation (an input "
            "vertex or another image): inserting it would make a degenerate triangle";
      return ERROR_DEGENERATE_INSERTION;
    }
    if(int(id[to].size()) <= v)
      id[to].resize(v + 1, -1);
    if(v < n[to] ? is_merged_id(id[to][v]) : id[to][v] != -1) {
      why = v < n[to] ? " is the image of another vertex too (an input vertex of the other model)"
                      : " is the image point of another vertex too";
      v = null_index;
      return ERROR_INCONSISTENT_VERTEX_IMAGES;
    }
    return OK;
  };
  for(int i = 0; i < n[from]; ++i) {
    std::string why;
    int v = null_index;
    const Error_code refusal = insert(images[i], v, why);
    // an image that cannot be inserted as given (where an embedding collapsed a region, several
    // images can coincide) moves toward the centroid of its input face, by a growing fraction
    // of the face, until it can (Initialization_options::separate_coinciding_images)
    if(v == null_index && separate && !images[i].is_vertex()) {
      double t = separation_first_step;
      for(int k = 0; k < separation_tries && v == null_index; ++k, t *= separation_growth) {
        const Surface_point moved_image = toward_face_centroid(tri[to].input(), images[i], t);
        std::string ignored;
        insert(moved_image, v, ignored);
        if(v != null_index) {
          images[i] = moved_image;
          moved[from][i] = 1; // off the image given
          ++separated;
        }
      }
    }
    if(v == null_index) {
      message = std::string("the image of vertex ") + std::to_string(i) + " of " + model + why;
      return refusal;
    }
    if(v < n[to])
      id[to][v] = from == 0 ? merged_id(i, v) : merged_id(v, i);
    else {
      id[to][v] = plain_id(from, i);
      ++insertions;
    }
  }
  return OK;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_INSERTION_H
