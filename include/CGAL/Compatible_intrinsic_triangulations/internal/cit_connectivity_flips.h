// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CONNECTIVITY_FLIPS_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CONNECTIVITY_FLIPS_H

// Connectivity of the final CIT (paper Sec. 4.8): pairs of corresponding edges flipped while the
// smallest angle of both sides grows, or while the energy drops. Member functions of Cit_core
// (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
double Cit_core<Layout>::min_angle_cosine(double a, double b, double c) {
  if(b < a)
    std::swap(a, b);
  if(c < a)
    std::swap(a, c);
  const double denominator = 2 * b * c;
  return denominator > 0 ? (b * b + c * c - a * a) / denominator : 1.;
}

template <class Layout>
double Cit_core<Layout>::flipped_diagonal(int side, int e) const {
  Vec2 i, j, k, l;
  tri[side].diamond_layout(e, i, j, k, l);
  return std::sqrt(dot(k - l, k - l));
}

template <class Layout>
double Cit_core<Layout>::min_angle_cosine_after_flip(int side, int e) const {
  const Triangulation& t = T(side);
  const double diagonal = flipped_diagonal(side, e);
  const int h = 2 * e, g = 2 * e + 1;
  return std::max(min_angle_cosine(diagonal, t.length(t.prev(g)), t.length(t.next(h))),
                  min_angle_cosine(diagonal, t.length(t.prev(h)), t.length(t.next(g))));
}

template <class Layout>
template <class Improves>
long Cit_core<Layout>::flip_pairs_while(const Improves& improves) {
  const Triangulation& t = T(0);
  const int ne = t.edges_capacity();
  std::vector<char> queued(ne, 1);
  std::deque<int> q;
  for(int e = 0; e < ne; ++e)
    if(t.edge_alive(e))
      q.push_back(e);
    else
      queued[e] = 0;
  long flips = 0;
  while(!q.empty()) {
    const int e = q.front();
    q.pop_front();
    queued[e] = 0;
    const int eB = partner_edge(0, e);
    if(eB == null_index || t.face(2 * e) == t.face(2 * e + 1) ||
       T(1).face(2 * eB) == T(1).face(2 * eB + 1))
      continue;
    if(!improves(e, eB) || !flippable(0, e) || !flippable(1, eB))
      continue;
    do_flip(0, e);
    do_flip(1, eB);
    ++flips;
    for(int g : {t.next(2 * e), t.prev(2 * e), t.next(2 * e + 1), t.prev(2 * e + 1)})
      if(!queued[g >> 1]) {
        queued[g >> 1] = 1;
        q.push_back(g >> 1);
      }
  }
  return flips;
}

template <class Layout>
void Cit_core<Layout>::flip_to_maximize_min_angle() {
  stats.min_angle_flips += flip_pairs_while([&](int e, int eB) {
    const double before = std::max({min_angle_cosine_of(T(0), T(0).face(2 * e)),
                                    min_angle_cosine_of(T(0), T(0).face(2 * e + 1)),
                                    min_angle_cosine_of(T(1), T(1).face(2 * eB)),
                                    min_angle_cosine_of(T(1), T(1).face(2 * eB + 1))});
    // max(a0, a1) < before fails when a0 >= before already: side 1 is then not laid out
    const double a0 = min_angle_cosine_after_flip(0, e);
    if(a0 >= before)
      return false;
    return std::max(a0, min_angle_cosine_after_flip(1, eB)) < before;
  });
}

template <class Layout>
void Cit_core<Layout>::flip_to_lower_energy(double margin) {
  const Triangulation& A = T(0);
  const Triangulation& B = T(1);
  stats.energy_flips += flip_pairs_while([&](int e, int eB) {
    const int h = 2 * e, g = h ^ 1;
    const int hB = partner_halfedge(0, h), gB = hB ^ 1;
    const double before = face_energy(A, h, B, hB) + face_energy(A, g, B, gB);
    const double dA = flipped_diagonal(0, e), dB = flipped_diagonal(1, eB);
    // the faces after the flip, corners in corresponding order: (l, j, k) and (k, i, l)
    const double after = lengths_energy(dA, A.length(A.prev(g)), A.length(A.next(h)), dB,
                                        B.length(B.prev(gB)), B.length(B.next(hB))) +
                         lengths_energy(dA, A.length(A.prev(h)), A.length(A.next(g)), dB,
                                        B.length(B.prev(hB)), B.length(B.next(gB)));
    return after < before * (1 - margin);
  });
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_CONNECTIVITY_FLIPS_H
