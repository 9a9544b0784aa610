// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EDGE_IMAGES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EDGE_IMAGES_H

// Step 5 of the overlay (paper Sec. 5.1): the image of every input edge of both sides, the chord
// pieces recorded by the faces and the intrinsic edges running along an input edge chained along
// it from its source to its target. Member functions of Overlay_builder
// (internal/overlay_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
bool Overlay_builder<Layout>::build_edge_images(std::string& message) {
  Overlay_data& out = *m_out;
  const Triangulation& T = m_sp[0]->intrinsic();
  for(int P = 0; P < 2; ++P) {
    std::vector<Piece> pieces;
    // the chords recorded by build_face
    for(const Stored_chord& c : m_stored_chords[P])
      pieces.push_back(Piece{c.E, c.t0, c.begin, c.end});
    // intrinsic edges along input edges of P: corners and events of the other side
    for(int e = 0; e < T.edges_capacity(); ++e) {
      if(!T.edge_alive(e) || !m_side[P][e].along)
        continue;
      const Input_edge_segment& seg = *m_side[P][e].along;
      const int begin = int(m_chord_vertices[P].size());
      std::vector<int>& cv = m_chord_vertices[P];
      cv.push_back(T.source(2 * e));
      for(int k = m_event_offsets[e]; k < m_event_offsets[e + 1]; ++k)
        cv.push_back(m_first_event_vertex + k);
      cv.push_back(T.target(2 * e));
      if(seg.t_target < seg.t_source)
        std::reverse(cv.begin() + begin, cv.end());
      pieces.push_back(
          Piece{seg.input_edge, std::min(seg.t_source, seg.t_target), begin, int(cv.size())});
    }
    std::sort(pieces.begin(), pieces.end(),
              [](const Piece& x, const Piece& y) { return x.E != y.E ? x.E < y.E : x.t0 < y.t0; });
    const Triangulation& I = input(P);
    const int nE = I.edges_capacity();
    std::vector<int>& off = out.edge_image_offsets[P];
    std::vector<int>& img = out.edge_image_vertices[P];
    off.assign(nE + 1, 0);
    img.clear();
    std::size_t k = 0;
    const std::vector<int>& cv = m_chord_vertices[P];
    for(int E = 0; E < nE; ++E) {
      off[E] = int(img.size());
      if(!I.edge_alive(E))
        continue;
      bool first = true;
      for(; k < pieces.size() && pieces[k].E == E; ++k) {
        // Pieces with equal parameters (an input edge through a corner of an intrinsic face
        // within rounding gives pieces of no length there) sort in any order: the piece that
        // continues the image (the first: that starts at the edge's source) is taken.
        const auto continues = [&](const Piece& pc) {
          if(!first)
            return img.back() == cv[pc.begin];
          const Surface_point& s = out.location[cv[pc.begin]][P];
          return s.is_vertex() && s.element == I.source(2 * E);
        };
        if(!continues(pieces[k]))
          for(std::size_t j = k + 1; j < pieces.size() && pieces[j].E == E; ++j)
            if(continues(pieces[j])) {
              std::swap(pieces[k], pieces[j]);
              break;
            }
        const Piece& pc = pieces[k];
        if(!first && img.back() != cv[pc.begin])
          return fail(message, "the image of an input edge is not connected");
        for(int i = pc.begin + (first ? 0 : 1); i < pc.end; ++i)
          img.push_back(cv[i]);
        first = false;
      }
      if(first)
        return fail(message, "an input edge has no image");
      const Surface_point a = out.location[img[off[E]]][P];
      const Surface_point b = out.location[img.back()][P];
      if(!(a.is_vertex() && a.element == I.source(2 * E) && b.is_vertex() &&
           b.element == I.target(2 * E)))
        return fail(message, "the image of an input edge does not join its endpoints");
    }
    off[nE] = int(img.size());
  }
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_EDGE_IMAGES_H
