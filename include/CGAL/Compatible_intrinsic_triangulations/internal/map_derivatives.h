// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_MAP_DERIVATIVES_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_MAP_DERIVATIVES_H

// Gradient and Hessian of the symmetric Dirichlet energy of a CIT (paper Eq. 1, Sec. 6.1) with
// respect to the vertex images.
//
// Variables. Input vertex k of side P (A's vertex i: k = i; B's vertex j: k = nA + j) has two
// variables, the barycentric differentials (dl0, dl1) of its image in the input face of the
// other side Q that contains it (the canonical face, face(2e), for an image on an edge e), with
// dl2 = -dl0 - dl1. Rows 2k and 2k+1. Vertices merged with a vertex of the other side (anchors)
// are fixed: their rows are zero.
//
// Per intrinsic face. Each corner is an input vertex of one side and an inserted vertex of the
// other, where its position moves with its image. The energy of the face depends on the corner
// positions in the face's layout on each side (squared edge lengths, symmetric_dirichlet.h).
// Within the input face F holding the image, the position on the surface is linear in the
// barycentrics: dp = S dl with S = [q0 - q2 | q1 - q2] in F's frame. The layout of the
// intrinsic face and F are related by the isometric unfolding along the intrinsic edges (paper
// Fig. 12: the "support patch"), whose rotation is read from one direction: the corner's
// signpost gives the direction of its outgoing intrinsic halfedge in F's frame, the layout
// gives it in the face's frame. So d(layout position)/dl = R S exactly, with no patch to lay
// out. Second derivatives of positions vanish (linear in the barycentrics).
//
// Everything is computed on both surfaces scaled to area 1 (the scales of Cit_core).

#include <CGAL/Compatible_intrinsic_triangulations/internal/cit_core.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/symmetric_dirichlet.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>
#include <vector>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// the gradient and (projected) Hessian of the energy of a CIT
struct Map_derivatives
{
  int n[2] = {0, 0}; ///< input vertex counts of A and B
  double energy = 0; ///< the energy (sum of the face values)
  Eigen::VectorXd gradient;
  Eigen::SparseMatrix<double> hessian; ///< sum of the per-face PSD-projected Hessians
  std::vector<char> fixed;             ///< per input vertex k (A then B): no variables
  int size() const { return 2 * (n[0] + n[1]); }
};

/// the variable index (input vertex k, A then B) of intrinsic vertex v of `side`, and whether
/// it moves on that side (it is an inserted vertex there); -1 for anchors and merged vertices
template <class LK>
int variable_vertex(const Cit_core<LK>& core, int side, int v, bool& moves_on_side) {
  const Vertex_id x = core.id[side][v];
  moves_on_side = false;
  if(core.is_merged_id(x))
    return -1;
  const int k = int(x); // A vertex i -> i, B vertex j -> nA + j
  // the vertex moves on `side` if it is an input vertex of the other side
  moves_on_side = side == 0 ? k >= core.n[0] : k < core.n[0];
  return k;
}

/// the input face holding the location of inserted vertex v of `side` (the canonical face for
/// an edge point), and the direction of halfedge h (leaving v) in that face's frame
template <class LK>
void image_face_and_direction(const Signpost_core<LK>& S, int h, int& F, double& angle) {
  const Triangulation& T = S.intrinsic();
  const Surface_point& loc = S.location(T.source(h));
  if(loc.is_face()) {
    F = loc.element;
    angle = T.signpost[h];
  } else {
    F = S.input().face(2 * loc.element);
    angle = S.edge_to_face_angle(loc.element, F, T.signpost[h]);
  }
}

/// S = [q0 - q2 | q1 - q2] of input face F (in its layout frame), scaled by `scale`
inline Eigen::Matrix2d barycentric_to_tangent(const Triangulation& I, int F, double scale) {
  const std::array<Vec2, 3> q = I.face_layout(F);
  Eigen::Matrix2d S;
  S << q[0].x - q[2].x, q[1].x - q[2].x, q[0].y - q[2].y, q[1].y - q[2].y;
  return scale * S;
}

/// runs work(begin, end) over [0, n) in `threads` contiguous chunks (TBB when linked, else
/// std::thread); the callers write per-index results, so the outcome does not depend on the
/// number of threads
template <class Work>
void parallel_chunks(std::size_t n, int threads, const Work& work) {
  if(threads <= 1 || n < 256) {
    work(std::size_t(0), n);
    return;
  }
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r) { work(r.begin(), r.end()); });
  });
#else
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + std::size_t(threads) - 1) / std::size_t(threads);
  for(int t = 1; t < threads; ++t) {
    const std::size_t b = std::min(n, chunk * std::size_t(t)), e = std::min(n, b + chunk);
    if(b < e)
      pool.emplace_back([&work, b, e] { work(b, e); });
  }
  work(std::size_t(0), std::min(n, chunk));
  for(std::thread& t : pool)
    t.join();
#endif
}

/// computes the energy, gradient and projected Hessian of a valid CIT; the per-face terms are
/// computed in `threads` threads and assembled in face order (the same result for any number)
template <class LK>
void compute_map_derivatives(const Cit_core<LK>& core,
                             double projection_value,
                             Map_derivatives& out,
                             int threads = 1) {
  const Signpost_core<LK>* sp[2] = {&core.tri[0], &core.tri[1]};
  const Triangulation& A = sp[0]->intrinsic();
  const Triangulation& B = sp[1]->intrinsic();
  out.n[0] = core.n[0];
  out.n[1] = core.n[1];
  const int N = out.size();
  out.gradient.setZero(N);
  out.energy = 0;
  out.fixed.assign(core.n[0] + core.n[1], 0);
  for(int s = 0; s < 2; ++s)
    for(int i = 0; i < core.n[s]; ++i)
      if(core.is_merged(s, i))
        out.fixed[s == 0 ? i : core.n[0] + i] = 1;
  const double scale[2] = {core.area_scale[0], core.area_scale[1]};

  struct Face_terms
  {
    Face_energy_derivatives fd;
    std::array<int, 3> var{{-1, -1, -1}};
    std::array<bool, 6> active{{false, false, false, false, false, false}};
  };
  std::vector<int> faces;
  faces.reserve(std::size_t(A.number_of_faces()));
  for(int f = 0; f < A.faces_capacity(); ++f)
    if(A.face_alive(f))
      faces.push_back(f);
  std::vector<Face_terms> terms(faces.size());

  parallel_chunks(faces.size(), threads, [&](std::size_t first, std::size_t last) {
    for(std::size_t q = first; q < last; ++q) {
      Face_terms& ft = terms[q];
      const std::array<int, 3> ha = A.face_halfedges(faces[q]);
      std::array<int, 3> hb;
      for(int c = 0; c < 3; ++c)
        hb[c] = core.partner_halfedge(0, ha[c]);
      std::array<Corner_parametrization, 3> corner[2];
      for(int s = 0; s < 2; ++s) {
        const Triangulation& T = s == 0 ? A : B;
        const std::array<int, 3>& h = s == 0 ? ha : hb;
        const double l0 = T.length(h[0]), l1 = T.length(h[1]), l2 = T.length(h[2]);
        const Vec2 p2 = third_corner(l0, l1, l2);
        const std::array<Vec2, 3> L{{Vec2(0, 0), Vec2(l0, 0), p2}};
        for(int c = 0; c < 3; ++c) {
          Corner_parametrization& cp = corner[s][c];
          cp.position = Eigen::Vector2d(scale[s] * L[c].x, scale[s] * L[c].y);
          cp.jacobian.setZero();
          bool moves = false;
          const int k = variable_vertex(core, s, T.source(h[c]), moves);
          if(k < 0 || !moves)
            continue;
          ft.var[c] = k;
          ft.active[2 * c] = ft.active[2 * c + 1] = true;
          int F;
          double angle_in_face;
          image_face_and_direction(*sp[s], h[c], F, angle_in_face);
          const Vec2 d = L[(c + 1) % 3] - L[c];
          const double rot = std::atan2(d.y, d.x) - angle_in_face;
          Eigen::Matrix2d R;
          R << std::cos(rot), -std::sin(rot), std::sin(rot), std::cos(rot);
          cp.jacobian = R * barycentric_to_tangent(sp[s]->input(), F, scale[s]);
        }
      }
      ft.fd = symmetric_dirichlet_derivatives(corner[0], corner[1]);
      project_to_positive_semidefinite(ft.fd.hessian, ft.active, projection_value);
    }
  });

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(faces.size() * 36);
  for(const Face_terms& ft : terms) {
    out.energy += ft.fd.value;
    for(int a = 0; a < 6; ++a) {
      if(!ft.active[a])
        continue;
      const int ra = 2 * ft.var[a / 2] + (a & 1);
      out.gradient[ra] += ft.fd.gradient[a];
      for(int b = 0; b < 6; ++b) // zeros too: the pattern is made of whole 2x2 blocks
        if(ft.active[b])
          triplets.emplace_back(ra, 2 * ft.var[b / 2] + (b & 1), ft.fd.hessian(a, b));
    }
  }
  out.hessian.resize(N, N);
  out.hessian.setFromTriplets(triplets.begin(), triplets.end());
}

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_MAP_DERIVATIVES_H
