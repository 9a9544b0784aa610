// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H

// The symmetric Dirichlet energy of the piecewise-linear map of a CIT (paper Eq. 1), both
// surfaces scaled to area 1, from the edge lengths of corresponding faces. Member functions of
// Cit_core (internal/cit_core.h).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

template <class LayoutKernel>
double Cit_core<LayoutKernel>::energy() const {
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

template <class LayoutKernel>
double Cit_core<LayoutKernel>::lengths_energy(
    double a0, double a1, double a2, double b0, double b1, double b2) const {
  const double sa = area_scale[0], sb = area_scale[1];
  a0 *= sa;
  a1 *= sa;
  a2 *= sa;
  b0 *= sb;
  b1 *= sb;
  b2 *= sb;
  const Vec2 pa = third_corner(a0, a1, a2), pb = third_corner(b0, b1, b2);
  // D = [c1 - c0, c2 - c0] with c0 = 0, c1 = (l0, 0)
  const double areaA = 0.5 * a0 * pa.y, areaB = 0.5 * b0 * pb.y;
  // J = DB DA^-1, DA = [[a0, pa.x], [0, pa.y]]
  const double inv00 = 1 / a0, inv01 = -pa.x / (a0 * pa.y), inv11 = 1 / pa.y;
  const double j00 = b0 * inv00, j01 = b0 * inv01 + pb.x * inv11, j10 = 0, j11 = pb.y * inv11;
  const double J2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
  const double detJ = j00 * j11 - j01 * j10;
  const double Jinv2 = J2 / (detJ * detJ); // ||J^-1||^2 = ||J||^2 / det^2 in 2D
  return areaB * J2 + areaA * Jinv2;
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_CIT_ENERGY_H
