// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_POLYGONS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_POLYGONS_H

// Step 4 of the overlay (paper Sec. 5.2): every polygon found by the face walk of an intrinsic
// face, with the input face of A and of B it lies in (from its sides: a border piece lies in one
// face of each trace gap, a chord piece has the face of its input edge on its left), and the
// point location (the polygons of every input face). Member functions of Overlay_builder
// (internal/overlay_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/overlay_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
int Overlay_builder<Layout>::face_left_of(int d, int P) const {
  const Dart& D = m_darts[d];
  if(D.kind == 2 || D.kind == 3) {
    const Chord& C = m_chords[D.chord];
    if(C.side != P)
      return null_index;
    return input(P).face(D.kind == 2 ? 2 * C.E : 2 * C.E + 1);
  }
  // forward border piece starting at border position D.piece
  const Border_item& it = m_border[D.piece];
  const int i = it.f_side;
  const int h = m_face_halfedges[i];
  const int e = h >> 1;
  const Side_trace& st = m_side[P][e];
  if(st.along) {
    // the input halfedge along h has f on its left
    const bool along_canonical_e = st.along->t_target > st.along->t_source;
    const bool h_canonical = (h & 1) == 0;
    const int E = st.along->input_edge;
    return input(P).face(along_canonical_e == h_canonical ? 2 * E : 2 * E + 1);
  }
  // number of P-events of e before the piece, in e's canonical order
  const int b = m_event_offsets[e], n = m_event_offsets[e + 1] - b;
  int lower; // merged index of the last event at or before the piece start, canonical order
  if(h & 1) {
    // traversing against the canonical order: the piece [item, next item] corresponds to
    // canonical interval [merged(next), merged(item)]
    lower = it.corner >= 0 ? n - 1 : it.merged - 1;
  } else {
    lower = it.corner >= 0 ? -1 : it.merged;
  }
  // P-events among merged[0..lower]
  int g;
  if(lower < 0)
    g = 0;
  else {
    const Event& x = m_events[b + lower];
    g = x.gap[P]; // events of P before x, +1 if x itself is of side P
  }
  if(g >= int(st.gap_face.size()))
    return null_index;
  return st.gap_face[g];
}

template <class Layout>
bool Overlay_builder<Layout>::emit_polygon(int f, int m, std::string& message) {
  Overlay_data& out = *m_out;
  // A region bounded by two darts joins the same two nodes by two straight segments in the
  // layout of the face (a chord and a border piece, or chords of both sides): it has no area.
  // It arises where an input edge runs along an intrinsic edge or through a corner and the
  // traces put a crossing within rounding of the corner. It is not emitted: its two sides
  // then bound the polygons on either side, which Euler::add_face glues along the vertex pair.
  if(m_poly.size() == 2) {
    const Dart& d0 = m_darts[m_poly[0]];
    const Dart& d1 = m_darts[m_poly[1]];
    if(d0.from == d1.to && d0.to == d1.from) {
      ++m_out->skipped_digons;
      return true;
    }
  }
  if(m_poly.size() < 3)
    return fail(message, "an overlay polygon has fewer than three corners");
  std::array<int, 2> face{{null_index, null_index}};
  for(int P = 0; P < 2; ++P)
    for(int d : m_poly) {
      const int g = face_left_of(d, P);
      if(g == null_index)
        continue;
      if(face[P] == null_index)
        face[P] = g;
      else if(face[P] != g)
        return fail(message, "an overlay polygon lies in two input faces");
    }
  if(face[0] == null_index || face[1] == null_index)
    return fail(message, "an overlay polygon has no input face");
  for(int d : m_poly) {
    const int u = m_darts[d].from;
    const int w = u < m ? m_border[u].vertex : m_crossings[u - m].vertex;
    std::array<double, 3> bary;
    for(int P = 0; P < 2; ++P)
      if(!express_in_face(input(P), out.location[w][P], face[P], bary))
        return fail(message, "an overlay vertex is not on the input face of its polygon");
    out.corner_vertex.push_back(w);
  }
  out.polygon_offsets.push_back(int(out.corner_vertex.size()));
  out.polygon_input_face.push_back(face);
  out.polygon_intrinsic_face.push_back(f);
  return true;
}

template <class Layout>
bool Overlay_builder<Layout>::build_point_location(std::string&) {
  Overlay_data& out = *m_out;
  for(int P = 0; P < 2; ++P) {
    const int nf = input(P).faces_capacity();
    std::vector<int>& off = out.face_polygon_offsets[P];
    std::vector<int>& pol = out.face_polygons[P];
    off.assign(nf + 1, 0);
    for(const std::array<int, 2>& fp : out.polygon_input_face)
      ++off[fp[P] + 1];
    for(int f = 0; f < nf; ++f)
      off[f + 1] += off[f];
    pol.assign(out.polygon_input_face.size(), -1);
    std::vector<int> fill(off.begin(), off.end() - 1);
    for(int p = 0; p < out.number_of_polygons(); ++p)
      pol[fill[out.polygon_input_face[p][P]]++] = p;
  }
  return true;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_OVERLAY_POLYGONS_H
