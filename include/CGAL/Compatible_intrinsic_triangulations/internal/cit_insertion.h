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

template <class LayoutKernel>
Error_code Cit_core<LayoutKernel>::insert_images(int from,
                                                 const std::vector<Surface_point>& images,
                                                 std::string& message,
                                                 int& insertions) {
  const int to = 1 - from;
  insertions = 0;
  {
    // two vertices with exactly the same image cannot both be inserted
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
      if(images[order[k]] == images[order[k - 1]]) {
        message = std::string("vertices ") + std::to_string(order[k - 1]) + " and " +
                  std::to_string(order[k]) + " of " + (from == 0 ? "A" : "B") +
                  " have the same image";
        return ERROR_INCONSISTENT_VERTEX_IMAGES;
      }
  }
  for(int i = 0; i < n[from]; ++i) {
    const int v = tri[to].insert_input_point(images[i]);
    if(v == null_index) {
      message = std::string("the image of vertex ") + std::to_string(i) + " of " +
                (from == 0 ? "A" : "B") +
                " is, in double precision, at a vertex of the intrinsic triangulation (an "
                "input vertex or another image): inserting it would make a degenerate "
                "triangle";
      return ERROR_DEGENERATE_INSERTION;
    }
    if(int(id[to].size()) <= v)
      id[to].resize(v + 1, -1);
    if(v < n[to]) {
      if(is_merged_id(id[to][v])) {
        message = "two vertices have the same image (an input vertex of the other model)";
        return ERROR_INCONSISTENT_VERTEX_IMAGES;
      }
      id[to][v] = from == 0 ? merged_id(i, v) : merged_id(v, i);
    } else {
      if(id[to][v] != -1) {
        message = "two vertices have the same image point";
        return ERROR_INCONSISTENT_VERTEX_IMAGES;
      }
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
