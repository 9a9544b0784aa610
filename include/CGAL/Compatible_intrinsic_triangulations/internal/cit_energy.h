// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H

// The symmetric Dirichlet energy of the piecewise-linear map of a CIT (paper Eq. 1), both
// surfaces scaled to area 1, from the edge lengths of corresponding faces. Member functions of
// Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/symmetric_dirichlet.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class Layout>
double Cit_core<Layout>::energy() const {
  double E = 0;
  const Triangulation& A = T(0);
  const Triangulation& B = T(1);
  for(int f = 0; f < A.faces_capacity(); ++f) {
    if(!A.face_alive(f))
      continue;
    const int h = A.face_halfedge[f];
    const int g = partner_halfedge(0, h);
    E += face_energy(A, h, B, g);
  }
  return E;
}

template <class Layout>
double Cit_core<Layout>::lengths_energy(
    double a0, double a1, double a2, double b0, double b1, double b2) const {
  const double sa = area_scale[0], sb = area_scale[1];
  a0 *= sa;
  a1 *= sa;
  a2 *= sa;
  b0 *= sb;
  b1 *= sb;
  b2 *= sb;
  return symmetric_dirichlet_from_lengths(a0, a1, a2, b0, b1, b2);
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H
