// SPDX-License-Identifier: GPL-3.0-or-later
// Derivatives of the map energy and the optimizer (paper Sec. 6).
#include "test_pairs.h"

#include <CGAL/Compatible_intrinsic_triangulations/Compatible_intrinsic_triangulation_3.h>
#include <CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/map_derivatives.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/shifted_solve.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/sparse_blocks.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/sparse_cholesky.h>
#include <CGAL/Compatible_intrinsic_triangulations/optimize.h>
#include <cit_support/demo_pairs.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <random>
#include <sstream>

using namespace cit_test;

namespace {

// the energy of the faces around vertex v of `side` (the only ones that change when v moves)
double star_energy(const Cit& c, int side, int v) {
  const auto& core = c.core();
  const auto& T = core.tri[side].intrinsic();
  double e = 0;
  const int h0 = T.vertex_halfedge[v];
  int h = h0;
  do {
    const int ha = side == 0 ? h : core.partner_halfedge(1, h);
    e += core.face_energy(core.tri[0].intrinsic(), ha, core.tri[1].intrinsic(),
                          core.partner_halfedge(0, ha));
    h = T.ccw(h);
  } while(h != h0);
  return e;
}

// moves inserted vertex v of `side` by a small step inside one of its intrinsic faces (fixed
// connectivity) and returns the change of the variables (in the input face of its image) and
// the new energy; false if the move left the input face or was refused
bool move_vertex(const Cit& cit,
                 int side,
                 int v,
                 double eps,
                 double turn,
                 std::array<double, 2>& dl,
                 double& energy) {
  Cit c = cit;
  auto& S = c.core().tri[side];
  const auto& T = S.intrinsic();
  const Surface_point before = S.location(v);
  if(!before.is_face())
    return false;
  const int h = T.vertex_halfedge[v];
  const int f = T.face(h);
  const auto L = T.face_layout(f);
  const int i = T.index_in_face(h);
  const auto p = L[i], q = L[(i + 1) % 3], r = L[(i + 2) % 3];
  // a direction inside the corner at v: between the two edges, turned by `turn` in (0, 1)
  const double a0 = std::atan2(q.y - p.y, q.x - p.x);
  double a1 = std::atan2(r.y - p.y, r.x - p.x);
  while(a1 < a0)
    a1 += 2 * CGAL_PI;
  const double a = a0 + turn * (a1 - a0);
  const double len = eps * std::min((q - p).norm(), (r - p).norm());
  const CIT::internal::Vec2 x = p + CIT::internal::Vec2::polar(len, a);
  // barycentric coordinates of x in the layout
  const double det = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  const double wq = ((x.x - p.x) * (r.y - p.y) - (x.y - p.y) * (r.x - p.x)) / det;
  const double wr = ((q.x - p.x) * (x.y - p.y) - (q.y - p.y) * (x.x - p.x)) / det;
  std::array<double, 3> b{{0, 0, 0}};
  b[i] = 1 - wq - wr;
  b[(i + 1) % 3] = wq;
  b[(i + 2) % 3] = wr;
  if(S.relocate(v, Surface_point::face(f, b[0], b[1], b[2]), false) != CIT::OK)
    return false;
  const Surface_point after = S.location(v);
  if(!after.is_face() || after.element != before.element)
    return false;
  dl = {
      {after.coordinates[0] - before.coordinates[0], after.coordinates[1] - before.coordinates[1]}};
  energy = star_energy(c, side, v);
  return true;
}

void check_gradient(const Cit& cit, const char* name) {
  CIT::internal::Map_derivatives d;
  CIT::internal::compute_map_derivatives(cit.core(), 1e-10, d);
  INFO(name);
  REQUIRE(d.energy == Approx(cit.energy()).epsilon(1e-12));
  REQUIRE(d.gradient.allFinite());
  // the assembled Hessian is symmetric and PSD
  const Eigen::SparseMatrix<double> asym =
      d.hessian - Eigen::SparseMatrix<double>(d.hessian.transpose());
  REQUIRE(asym.norm() <= 1e-12 * d.hessian.norm());
  // central differences through relocation of single vertices (fixed connectivity)
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  int checked = 0;
  double worst = 0;
  for(int side = 0; side < 2 && checked < 200; ++side) {
    const auto& T = cit.triangulation(side);
    for(int v = T.number_of_original_vertices();
        v < T.vertex_capacity() && checked < 100 * (side + 1); ++v)
    {
      if(!T.is_vertex_alive(v))
        continue;
      bool moves = false;
      const int k = CIT::internal::variable_vertex(cit.core(), side, v, moves);
      if(k < 0 || !moves)
        continue;
      const double turn = u(gen);
      std::array<double, 2> dp, dm;
      double ep, em;
      // one-sided second-order difference: 4 E(h) - E(2h) - 3 E(0) = 2 g h + O(h^3)
      const double e0 = star_energy(cit, side, v);
      if(!move_vertex(cit, side, v, 1e-6, turn, dp, ep) ||
         !move_vertex(cit, side, v, 2e-6, turn, dm, em))
        continue;
      const double fd = (4 * ep - em - 3 * e0) / 2; // = g . dp + O(h^3)
      const double pred = d.gradient[2 * k] * dp[0] + d.gradient[2 * k + 1] * dp[1];
      const double scale = std::abs(d.gradient[2 * k]) * std::abs(dp[0]) +
                           std::abs(d.gradient[2 * k + 1]) * std::abs(dp[1]);
      if(scale < 1e-12)
        continue;
      worst = std::max(worst, std::abs(fd - pred) / scale);
      ++checked;
    }
  }
  WARN(name << ": gradient vs relocation differences on " << checked
            << " vertices, worst relative error " << worst);
  REQUIRE(checked > 20);
  REQUIRE(worst < 1e-6);
}

} // namespace

TEST_CASE("energy gradient of generated pairs", "[optimization]") {
  Pair p;
  make_generated_pair(p, 1500);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  check_gradient(cit, "genus 1");
}

TEST_CASE("map derivatives do not depend on the number of threads", "[optimization]") {
  Pair p;
  make_generated_pair(p, 1500);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  CIT::internal::Map_derivatives one, four;
  CIT::internal::compute_map_derivatives(cit.core(), 1e-10, one, 1);
  CIT::internal::compute_map_derivatives(cit.core(), 1e-10, four, 4);
  REQUIRE(one.energy == four.energy);
  REQUIRE(one.energy == Approx(cit.energy()).epsilon(1e-12));
  REQUIRE((one.gradient - four.gradient).norm() == 0);
  REQUIRE(one.hessian.nonZeros() == four.hessian.nonZeros());
  REQUIRE(Eigen::SparseMatrix<double>(one.hessian - four.hessian).norm() == 0);
}

TEST_CASE("energy gradient of the vase", "[optimization][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  check_gradient(cit, "vase");
}

namespace {

// The temporal transport T of a displacement maps barycentric differentials at the old image
// to those at the moved image (paper Sec. 6.2). Along a geodesic, stepping further by eps d
// moves the end point by eps times the transported direction: so the derivative of the moved
// image with respect to the step size, in the barycentrics of its face, must equal T d.
void check_transport(Cit& cit, const char* name) {
  const CIT::Optimization_settings settings;
  CIT::internal::Optimizer<Cit> opt(cit, settings);
  const int n = cit.triangulation(0).number_of_original_vertices() +
                cit.triangulation(1).number_of_original_vertices();
  Eigen::VectorXd d(2 * n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for(int r = 0; r < 2 * n; ++r)
    d[r] = u(rng);
  const double eps = 1e-7;
  CIT::internal::Optimizer<Cit>::Images y1, y2;
  std::vector<Eigen::Matrix2d> T1, T2;
  REQUIRE(opt.displace_for_testing(d, 1.0, y1, T1));
  REQUIRE(opt.displace_for_testing(d, 1.0 + eps, y2, T2));
  int checked = 0, crossed = 0;
  double worst = 0;
  for(int side = 0; side < 2; ++side) {
    const int ns = cit.triangulation(side).number_of_original_vertices();
    for(int i = 0; i < ns; ++i) {
      const int k = side == 0 ? i : cit.triangulation(0).number_of_original_vertices() + i;
      const Surface_point& p1 = y1[side][i];
      const Surface_point& p2 = y2[side][i];
      const Surface_point& p0 =
          cit.core().tri[1 - side].location(cit.corresponding_vertex(side, i));
      if(!p1.is_face() || !p2.is_face() || p1.element != p2.element || !p0.is_face())
        continue;
      if(*std::min_element(p1.coordinates.begin(), p1.coordinates.end()) < 0.01)
        continue; // near a snap
      const Eigen::Vector2d predicted = T1[k] * Eigen::Vector2d(d[2 * k], d[2 * k + 1]);
      const Eigen::Vector2d measured((p2.coordinates[0] - p1.coordinates[0]) / eps,
                                     (p2.coordinates[1] - p1.coordinates[1]) / eps);
      worst = std::max(worst, (predicted - measured).norm() / std::max(1e-3, predicted.norm()));
      ++checked;
      if(p1.element != p0.element)
        ++crossed;
    }
  }
  WARN(name << ": transport checked at " << checked << " images (" << crossed
            << " moved to another face), worst relative error " << worst);
  REQUIRE(checked > n / 2);
  REQUIRE(crossed > 50);
  REQUIRE(worst < 1e-4);
}

} // namespace

TEST_CASE("temporal transport follows the displacement", "[optimization]") {
  Pair p;
  make_generated_pair(p, 1500);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  check_transport(cit, "genus 1");
}

TEST_CASE("temporal transport on the vase", "[optimization][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  check_transport(cit, "vase");
}

namespace {

// runs the optimizer and checks what every run must satisfy
CIT::Optimization_report
run_optimizer(Cit& cit, const CIT::Optimization_settings& s, const Pair& p) {
  std::vector<double> energies;
  CIT::Optimization_settings settings = s;
  settings.callback = [&](const CIT::Optimization_step& r) {
    energies.push_back(r.energy);
    return true;
  };
  const CIT::Optimization_report report = CIT::optimize(cit, settings);
  INFO(report.message);
  REQUIRE(cit.is_compatible());
  REQUIRE(report.rows.size() == std::size_t(report.steps) + 1);
  REQUIRE(energies.size() == report.rows.size());
  // the energy never increases across accepted steps, and the CIT stays valid
  for(std::size_t k = 1; k < energies.size(); ++k)
    REQUIRE(energies[k] <= energies[k - 1]);
  REQUIRE(cit.energy() == Approx(energies.back()).epsilon(1e-12));
  std::ostringstream os;
  (void)p;
  require_valid(cit.triangulation(0));
  require_valid(cit.triangulation(1));
  REQUIRE(cit.core().maps_consistent());
  return report;
}

} // namespace

TEST_CASE("optimizing a generated pair lowers the energy", "[optimization]") {
  Pair p;
  make_generated_pair(p, 800);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  const double E0 = cit.energy();
  CIT::Optimization_settings s;
  s.max_steps = 10;
  const CIT::Optimization_report r = run_optimizer(cit, s, p);
  WARN("genus 1 demo: energy " << E0 << " -> " << cit.energy() << " in " << r.steps << " steps, "
                               << r.cit_builds << " CIT builds, " << r.seconds << " s, status "
                               << CIT::to_string(r.stop_reason));
  REQUIRE(r.steps > 0);
  REQUIRE(cit.energy() < E0);
}

TEST_CASE("incremental trials keep every accepted CIT valid", "[optimization]") {
  // images scrambled inside their faces: the builds of many trials fail, and the images then
  // move inside the current CIT instead (Optimization_settings::incremental_trials)
  Pair p;
  make_generated_pair(p, 800, 0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  auto scramble = [&](const Mesh& m, Mesh::Property_map<Mesh::Vertex_index, Loc>& img) {
    for(auto v : vertices(m)) {
      Loc& l = img[v];
      if(*std::max_element(l.second.begin(), l.second.end()) >= 1)
        continue; // vertex-to-vertex images stay
      std::array<double, 3> w{{u(rng), u(rng), u(rng)}};
      const double sum = w[0] + w[1] + w[2];
      for(int k = 0; k < 3; ++k)
        l.second[k] = 0.6 * l.second[k] + 0.4 * w[k] / sum;
    }
  };
  scramble(p.a, p.a_img);
  scramble(p.b, p.b_img);
  Cit start(p.a, p.b);
  REQUIRE(start.initialize(p.a_img, p.b_img) == CIT::OK);
  CIT::Optimization_settings s;
  s.max_steps = 15;
  std::array<CIT::Optimization_report, 2> r;
  std::array<double, 2> E;
  for(int incremental = 0; incremental < 2; ++incremental) {
    Cit cit = start;
    s.incremental_trials = incremental != 0;
    r[incremental] = run_optimizer(cit, s, p);
    E[incremental] = cit.energy();
    const CIT::Optimization_report& x = r[incremental];
    REQUIRE(x.failed_cit_builds + x.incremental_cit_trials <= x.cit_builds);
    REQUIRE(x.partial_cit_trials <= x.incremental_cit_trials);
    if(!incremental)
      REQUIRE(x.incremental_cit_trials == 0);
    // the overlay of the last accepted CIT is built (its tiling is checked in test_overlay on
    // CITs with moved images)
    REQUIRE(cit.overlay_status() == CIT::OK);
    REQUIRE(cit.overlay().data.number_of_polygons() > 0);
  }
  WARN("scrambled genus-0 pair: energy "
       << start.energy() << " -> " << E[0] << " with builds only (" << r[0].failed_cit_builds
       << " of " << r[0].cit_builds << " failed), " << E[1] << " with incremental trials ("
       << r[1].failed_cit_builds << " of " << r[1].cit_builds << " failed, "
       << r[1].incremental_cit_trials << " incremental, " << r[1].partial_cit_trials
       << " partial)");
  REQUIRE(r[1].steps > 0);
}

TEST_CASE("the overlay's edge images alone equal those of the whole overlay", "[optimization]") {
  Pair p;
  make_generated_pair(p, 800);
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  Cit light = cit;
  light.invalidate_overlay();
  const auto& whole = cit.overlay();
  const auto& images = light.overlay_edge_images();
  REQUIRE(whole.error == CIT::OK);
  REQUIRE(images.error == CIT::OK);
  CHECK(images.data.number_of_polygons() == 0);
  CHECK(whole.data.number_of_polygons() > 0);
  REQUIRE(images.data.location.size() == whole.data.location.size());
  bool same_locations = true;
  for(std::size_t v = 0; v < whole.data.location.size(); ++v)
    for(int side = 0; side < 2; ++side)
      same_locations =
          same_locations && images.data.location[v][side] == whole.data.location[v][side];
  CHECK(same_locations);
  for(int side = 0; side < 2; ++side) {
    CHECK(images.data.edge_image_offsets[side] == whole.data.edge_image_offsets[side]);
    CHECK(images.data.edge_image_vertices[side] == whole.data.edge_image_vertices[side]);
  }
  // once the whole overlay exists it serves both
  (void)light.overlay();
  CHECK(light.overlay_edge_images().data.number_of_polygons() == whole.data.number_of_polygons());
}

TEST_CASE("optimizer steps do not depend on the number of threads", "[optimization]") {
  // the line searches of a step (or the builds at the step of l = 0) run in their own threads
  // and share the build slots, a build with a free second slot processes both models at once,
  // the other directions are solved beside the l = 0 search
  const bool every = GENERATE(false, true);
  INFO("search_every_laplacian_weight " << every);
  std::vector<CIT::Optimization_step> rows[3];
  const int threads[3] = {1, 2, 3};
  for(int k = 0; k < 3; ++k) {
    Pair p;
    make_generated_pair(p, 800);
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
    CIT::Optimization_settings s;
    s.max_steps = 6;
    s.threads = threads[k];
    s.search_every_laplacian_weight = every;
    const CIT::Optimization_report r = run_optimizer(cit, s, p);
    REQUIRE(r.steps > 0);
    REQUIRE(r.rows.back().energy < r.rows.front().energy);
    rows[k] = r.rows;
  }
  for(int k = 1; k < 3; ++k) {
    REQUIRE(rows[k].size() == rows[0].size());
    for(std::size_t i = 0; i < rows[0].size(); ++i) {
      INFO("threads " << threads[k] << ", step " << i);
      CHECK(rows[k][i].energy == rows[0][i].energy);
      CHECK(rows[k][i].step_size == rows[0][i].step_size);
      CHECK(rows[k][i].cit_builds == rows[0][i].cit_builds);
      CHECK(rows[k][i].first_order == rows[0][i].first_order);
    }
  }
}

TEST_CASE("sparse Cholesky with a kept ordering", "[optimization]") {
  typedef Eigen::SparseMatrix<double> Sparse;
  // a grid Laplacian plus a diagonal: symmetric positive definite, 2D fill like the optimizer's
  auto grid = [](int n, double diagonal, double coupling) {
    std::vector<Eigen::Triplet<double>> t;
    auto id = [n](int i, int j) { return i * n + j; };
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) {
        t.emplace_back(id(i, j), id(i, j), 4 * coupling + diagonal);
        if(i + 1 < n) {
          t.emplace_back(id(i, j), id(i + 1, j), -coupling);
          t.emplace_back(id(i + 1, j), id(i, j), -coupling);
        }
        if(j + 1 < n) {
          t.emplace_back(id(i, j), id(i, j + 1), -coupling);
          t.emplace_back(id(i, j + 1), id(i, j), -coupling);
        }
      }
    Sparse K(n * n, n * n);
    K.setFromTriplets(t.begin(), t.end());
    return K;
  };
  const Sparse K1 = grid(40, 0.1, 1.0), K2 = grid(40, 0.3, 2.0);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(K1.rows(), -1, 2);
  CIT::internal::Sparse_cholesky_with_kept_ordering chol;
  for(const Sparse* K : {&K1, &K2}) {
    REQUIRE(chol.factorize(*K));
    REQUIRE(chol.info() == Eigen::Success);
    const Eigen::VectorXd x = chol.solve(b);
    REQUIRE(x.size() == b.size());
    CHECK((*K * x - b).norm() <= 1e-12 * b.norm());
    Eigen::SimplicialLDLT<Sparse> reference(*K);
    CHECK((x - reference.solve(b)).norm() <= 1e-10 * x.norm());
  }
  const Sparse not_definite = -K1;
  CHECK(!chol.factorize(not_definite));
  CHECK(chol.info() != Eigen::Success);
  CHECK(chol.solve(b).size() == 0);
#ifdef CGAL_CIT_USE_CHOLMOD
  // the same pattern: the ordering of the first matrix is kept for the second
  CHECK(chol.orderings_computed() == 1);
  CHECK(chol.orderings_kept() == 2);
  const std::vector<int> kept = chol.ordering();
  REQUIRE(kept.size() == std::size_t(K1.rows()));
  std::vector<int> sorted = kept;
  std::sort(sorted.begin(), sorted.end());
  for(int i = 0; i < int(sorted.size()); ++i)
    REQUIRE(sorted[i] == i);
  REQUIRE(chol.factorize(K1));
  CHECK(!chol.ordering_is_worn());
  const CIT::internal::Sparse_cholesky_with_kept_ordering::Ordering fresh = chol.compute_ordering();
  CHECK(fresh.permutation.size() == kept.size());
  CHECK(fresh.flops > 0);
  // an ordering set from outside (a checkpoint) is used: the identity costs more flops than
  // nested dissection, beyond the growth limit, so that a new one is computed
  std::vector<int> identity(kept.size());
  for(int i = 0; i < int(identity.size()); ++i)
    identity[i] = i;
  chol.set_ordering(identity, 1.0);
  REQUIRE(chol.factorize(K1));
  CHECK(chol.orderings_computed() == 2);
  CHECK((K1 * chol.solve(b) - b).norm() <= 1e-12 * b.norm());
#endif
}

TEST_CASE("the preconditioner's assembly equals the sparse product", "[optimization]") {
  typedef Eigen::SparseMatrix<double> Sparse;
  typedef CIT::internal::Bilaplacian_assembler Assembler;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  // two triangulated grids (two "sides"): vertices 0..n*n-1 and n*n..2n*n-1
  const int n = 9, per_side = n * n, nk = 2 * per_side;
  std::vector<char> fixed(nk, 0);
  for(int k : {0, 40, per_side + 3, per_side + 77})
    fixed[k] = 1;
  std::vector<Assembler::Edge> edges;
  for(int s = 0; s < 2; ++s)
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) {
        const int v = s * per_side + i * n + j;
        std::vector<int> to;
        if(j + 1 < n)
          to.push_back(v + 1);
        if(i + 1 < n)
          to.push_back(v + n);
        if(i + 1 < n && j + 1 < n)
          to.push_back(v + n + 1);
        for(int q : to)
          if(!fixed[v] && !fixed[q])
            edges.push_back((q + v) % 3 == 0 ? Assembler::Edge{{q, v}} : Assembler::Edge{{v, q}});
      }
  auto random_matrix = [&] {
    Eigen::Matrix2d m;
    m << 1 + 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng), 1 + 0.3 * u(rng);
    return m;
  };
  Assembler assembler;
  for(int round = 0; round < 2; ++round) {
    std::vector<double> w(edges.size());
    std::vector<Eigen::Matrix2d> t(edges.size()), ti(edges.size());
    for(std::size_t e = 0; e < edges.size(); ++e) {
      w[e] = u(rng); // cotangent weights may be negative
      t[e] = random_matrix();
      ti[e] = t[e].inverse();
    }
    std::vector<Eigen::Matrix2d> S(nk, Eigen::Matrix2d::Zero()), G(nk, Eigen::Matrix2d::Zero());
    std::vector<double> mass(nk, 0);
    std::vector<Eigen::Triplet<double>> Lt, St, Mt, Dt;
    for(int k = 0; k < nk; ++k) {
      if(fixed[k]) {
        Dt.emplace_back(2 * k, 2 * k, 1.0);
        Dt.emplace_back(2 * k + 1, 2 * k + 1, 1.0);
        continue;
      }
      S[k] = random_matrix();
      mass[k] = 0.5 + 0.5 * u(rng);
      G[k] = mass[k] * S[k].transpose() * S[k];
      for(int a = 0; a < 2; ++a) {
        for(int b = 0; b < 2; ++b)
          St.emplace_back(2 * k + a, 2 * k + b, S[k](a, b));
        Mt.emplace_back(2 * k + a, 2 * k + a, mass[k]);
      }
    }
    for(std::size_t e = 0; e < edges.size(); ++e) {
      const int i = edges[e][0], j = edges[e][1];
      for(int a = 0; a < 2; ++a)
        for(int b = 0; b < 2; ++b) {
          if(a == b) {
            Lt.emplace_back(2 * i + a, 2 * i + b, -w[e]);
            Lt.emplace_back(2 * j + a, 2 * j + b, -w[e]);
          }
          Lt.emplace_back(2 * i + a, 2 * j + b, w[e] * ti[e](a, b));
          Lt.emplace_back(2 * j + a, 2 * i + b, w[e] * t[e](a, b));
        }
    }
    const int N = 2 * nk;
    Sparse L(N, N), Sm(N, N), M(N, N), Dm(N, N);
    L.setFromTriplets(Lt.begin(), Lt.end());
    Sm.setFromTriplets(St.begin(), St.end());
    M.setFromTriplets(Mt.begin(), Mt.end());
    Dm.setFromTriplets(Dt.begin(), Dt.end());
    const Sparse SL = Sm * L;
    const Sparse reference = Sparse(Sparse(SL.transpose()) * M * SL) + Dm;
    REQUIRE(assembler.has_layout(nk, fixed, edges, per_side) == (round > 0));
    if(round == 0)
      assembler.set_layout(nk, fixed, edges, per_side);
    REQUIRE(assembler.has_layout(nk, fixed, edges, per_side));
    for(bool parallel : {false, true}) {
      Sparse P;
      assembler.assemble(w, t, ti, G, parallel, P);
      REQUIRE(P.rows() == N);
      REQUIRE(P.cols() == N);
      CHECK(P.isCompressed());
      const double error = Eigen::MatrixXd(P - reference).cwiseAbs().maxCoeff();
      CHECK(error <= 1e-12 * Eigen::MatrixXd(reference).cwiseAbs().maxCoeff());
      // the pattern is the reference's structure (2-rings and the fixed diagonals)
      CHECK(P.nonZeros() >= reference.nonZeros());
      CHECK(Eigen::MatrixXd(P).isApprox(Eigen::MatrixXd(P.transpose())));
    }
    // a different fixed set needs a new layout
    fixed[per_side + 10] = 1;
    CHECK(!assembler.has_layout(nk, fixed, edges, per_side));
    fixed[per_side + 10] = 0;
  }
}

TEST_CASE("the block congruence equals the sparse product", "[optimization]") {
  typedef Eigen::SparseMatrix<double> Sparse;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int blocks = 30, N = 2 * blocks;
  std::vector<Eigen::Triplet<double>> t;
  for(int q = 0; q < 60; ++q) {
    const int k = int(rng() % blocks), l = int(rng() % blocks);
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b) {
        const double x = u(rng);
        t.emplace_back(2 * k + a, 2 * l + b, x);
        t.emplace_back(2 * l + b, 2 * k + a, x);
      }
  }
  Sparse H(N, N);
  H.setFromTriplets(t.begin(), t.end());
  std::vector<Eigen::Matrix2d> A(blocks);
  std::vector<Eigen::Triplet<double>> at;
  for(int k = 0; k < blocks; ++k) {
    A[k] << u(rng), u(rng), u(rng), u(rng);
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b)
        at.emplace_back(2 * k + a, 2 * k + b, A[k](a, b));
  }
  Sparse Am(N, N);
  Am.setFromTriplets(at.begin(), at.end());
  const Eigen::MatrixXd reference = Eigen::MatrixXd(Sparse(Am.transpose()) * H * Am);
  Sparse G = H;
  REQUIRE(CIT::internal::congruence_by_blocks(G, A));
  CHECK(G.nonZeros() == H.nonZeros());
  CHECK((Eigen::MatrixXd(G) - reference).cwiseAbs().maxCoeff() <=
        1e-14 * reference.cwiseAbs().maxCoeff());
  // a pattern with a partial block is refused and left alone
  Sparse P = H;
  P.coeffRef(0, 2 * blocks - 1) += 1.0; // one entry of a block absent from H
  P.coeffRef(1, 2 * blocks - 1) = 0.0;
  P.prune([](int r, int c, double) { return !(r == 1 && c == 2 * blocks - 1); });
  P.makeCompressed();
  const Sparse before = P;
  CHECK(!CIT::internal::congruence_by_blocks(P, A));
  CHECK(Eigen::MatrixXd(P - before).cwiseAbs().maxCoeff() == 0);
}

TEST_CASE("a sparse sum with a kept pattern", "[optimization]") {
  typedef Eigen::SparseMatrix<double> Sparse;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const int N = 40;
  auto random_symmetric = [&](int entries) {
    std::vector<Eigen::Triplet<double>> t;
    for(int q = 0; q < entries; ++q) {
      const int i = int(rng() % N), j = int(rng() % N);
      const double x = u(rng);
      t.emplace_back(i, j, x);
      t.emplace_back(j, i, x);
    }
    for(int i = 0; i < N; ++i)
      t.emplace_back(i, i, 4.0 * N);
    Sparse m(N, N);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  Sparse A = random_symmetric(60), B = random_symmetric(30), C = random_symmetric(90);
  CIT::internal::Sparse_sum sum;
  sum.set_terms({&A, &B, &C});
  CHECK(sum.pattern().nonZeros() == Sparse(A + B + C).nonZeros());
  const Sparse& S = sum.evaluate({&A, &B, &C}, {1.0, 0.5, -2.0});
  CHECK((Eigen::MatrixXd(S) - Eigen::MatrixXd(A + 0.5 * B - 2.0 * C)).cwiseAbs().maxCoeff() <=
        1e-13);
  // new values in the same patterns
  A *= 3.0;
  const Sparse& S2 = sum.evaluate({&A, &B, &C}, {1.0, 1.0, 1.0});
  CHECK((Eigen::MatrixXd(S2) - Eigen::MatrixXd(A + B + C)).cwiseAbs().maxCoeff() <= 1e-13);
  // a term with another pattern is refused
  Sparse D(N, N);
  D.setIdentity();
  REQUIRE(D.nonZeros() != A.nonZeros());
  CHECK(sum.evaluate({&D, &B, &C}, {1.0, 1.0, 1.0}).size() == 0);
  // and the sum stays empty, even for the former terms, until the terms are set again
  CHECK(sum.evaluate({&A, &B, &C}, {1.0, 1.0, 1.0}).size() == 0);
  // the Cholesky factorization analyzed on the pattern takes the values afterwards
  sum.set_terms({&A, &B});
  CIT::internal::Sparse_cholesky_with_kept_ordering chol;
  REQUIRE(chol.analyze(sum.pattern()));
  const Sparse& K = sum.evaluate({&A, &B}, {1.0, 1.0});
  REQUIRE(chol.set_values(K));
  REQUIRE(chol.factorize_analyzed());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(N, -1, 1);
  CHECK((K * chol.solve(b) - b).norm() <= 1e-12 * b.norm());
#ifdef CGAL_CIT_USE_CHOLMOD
  // values of another pattern are refused
  CHECK(!chol.set_values(C));
  CHECK(!chol.factorize_analyzed());
#endif
}

TEST_CASE("shifted systems solved in one space built with the unshifted factorization",
          "[optimization]") {
  typedef Eigen::SparseMatrix<double> Sparse;
  // K = H + w P as in the optimizer: H a grid Laplacian plus a diagonal, P a bilaplacian-like
  // positive semidefinite matrix (Q^T Q for a grid difference Q)
  const int n = 30, N = n * n;
  auto id = [n](int i, int j) { return i * n + j; };
  std::vector<Eigen::Triplet<double>> th, tq;
  int row = 0;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      th.emplace_back(id(i, j), id(i, j), 0.05 + 4.0);
      for(const auto& d : {std::make_pair(1, 0), std::make_pair(0, 1)}) {
        const int i2 = i + d.first, j2 = j + d.second;
        if(i2 >= n || j2 >= n)
          continue;
        th.emplace_back(id(i, j), id(i2, j2), -1.0);
        th.emplace_back(id(i2, j2), id(i, j), -1.0);
        tq.emplace_back(row, id(i, j), 1.0);
        tq.emplace_back(row, id(i2, j2), -1.0);
        ++row;
      }
    }
  Sparse H(N, N), Q(row, N);
  H.setFromTriplets(th.begin(), th.end());
  Q.setFromTriplets(tq.begin(), tq.end());
  const Sparse P = Sparse(Q.transpose()) * Q;
  const double w = 2.0;
  const Sparse K = H + w * P;
  CIT::internal::Sparse_cholesky_with_kept_ordering chol;
  REQUIRE(chol.factorize(K));
  auto solve = [&](const Eigen::VectorXd& v) { return chol.solve(v); };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(N);
  for(int i = 0; i < N; ++i)
    b[i] = u(rng);
  const Eigen::VectorXd x0 = solve(b);
  REQUIRE(x0.size() == N);
  // the optimizer's shifts: the weights w 1.2^-1 and w 1.2, and a larger one
  const std::vector<double> shifts = {w * (1 / 1.2 - 1), w * (1.2 - 1), 3 * w};
  Eigen::MatrixXd X;
  const std::vector<char> ok =
      CIT::internal::shifted_solutions(K, P, b, x0, shifts, solve, 1e-12, 40, X);
  REQUIRE(ok.size() == shifts.size());
  REQUIRE(X.cols() == Eigen::Index(shifts.size()));
  for(std::size_t j = 0; j < shifts.size(); ++j) {
    const Sparse Kc = K + shifts[j] * P;
    CHECK(ok[j]);
    CHECK((b - Kc * X.col(Eigen::Index(j))).norm() <= 1e-12 * b.norm());
    Eigen::SimplicialLDLT<Sparse> reference(Kc);
    const Eigen::VectorXd x = reference.solve(b);
    CHECK((X.col(Eigen::Index(j)) - x).norm() <= 1e-9 * x.norm());
  }
  // too few vectors for the large shift: reported, with the best solution found
  const std::vector<char> short_of =
      CIT::internal::shifted_solutions(K, P, b, x0, {3 * w}, solve, 1e-12, 1, X);
  CHECK(!short_of[0]);
  CHECK((b - Sparse(K + 3 * w * P) * X.col(0)).norm() < (b - Sparse(K + 3 * w * P) * x0).norm());
  // a shift of 0 is solved by x0 itself; an x0 of the wrong size is refused
  CHECK(CIT::internal::shifted_solutions(K, P, b, x0, {0.0}, solve, 1e-12, 5, X)[0]);
  CHECK((X.col(0) - x0).norm() == 0);
  CHECK(
      !CIT::internal::shifted_solutions(K, P, b, Eigen::VectorXd(3), {0.5}, solve, 1e-12, 5, X)[0]);
}

TEST_CASE("ten optimizer steps on the vase lower the energy", "[optimization][data]") {
  Pair p;
  if(!load_vase(p))
    return;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  const double E0 = cit.energy();
  CIT::Optimization_settings s;
  s.max_steps = 10;
  s.threads = 2;
  const CIT::Optimization_report r = run_optimizer(cit, s, p);
  WARN("vase: energy " << E0 << " -> " << cit.energy() << " in " << r.steps << " steps, "
                       << r.cit_builds << " CIT builds, " << r.seconds << " s, status "
                       << CIT::to_string(r.stop_reason) << ", history resets " << r.history_resets);
  REQUIRE(r.steps == 10);
  REQUIRE(r.stop_reason == CIT::Optimization_report::MAX_STEPS);
  // the initial map has 10.4458; ten steps take it well below (measured: about 6)
  REQUIRE(cit.energy() < 0.8 * E0);
  std::array<std::vector<Surface_point>, 2> images;
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < cit.triangulation(side).number_of_original_vertices(); ++i)
      images[side].push_back(cit.built_from(side, i));
  // the optimized CIT written and read back: the same CIT (incremental trials may have moved
  // the images inside it, so that a build from them need not give it back)
  std::stringstream state;
  cit.write_state(state);
  Cit restored(p.a, p.b);
  REQUIRE(restored.read_state(state, images, cit.initialization_options()));
  REQUIRE(restored.energy() == cit.energy());
  // with builds only, the optimized images reload to the same CIT
  Cit built_only(p.a, p.b);
  REQUIRE(built_only.initialize(p.a_img, p.b_img) == CIT::OK);
  s.incremental_trials = false;
  const CIT::Optimization_report r2 = run_optimizer(built_only, s, p);
  REQUIRE(r2.incremental_cit_trials == 0);
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < built_only.triangulation(side).number_of_original_vertices(); ++i)
      images[side][std::size_t(i)] = built_only.built_from(side, i);
  Cit again(p.a, p.b);
  REQUIRE(again.initialize_from_points(images, built_only.initialization_options()) == CIT::OK);
  REQUIRE(again.energy() == Approx(built_only.energy()).epsilon(1e-12));
}

TEST_CASE("anchors stay fixed during optimization", "[optimization]") {
  CIT::Demo_pair_options o;
  o.target_faces = 800;
  o.equal_vertex_counts = true;
  o.offset_parameters = false;
  Pair p;
  CIT::make_demo_pair_genus1(p.a, p.b, p.a_img, p.b_img, o);
  Cit cit(p.a, p.b);
  CIT::Initialization_options io;
  io.fix_anchors = true;
  REQUIRE(cit.initialize(p.a_img, p.b_img, io) == CIT::OK);
  std::vector<int> anchors;
  for(int v = 0; v < cit.triangulation(0).number_of_original_vertices(); ++v)
    if(cit.vertex_kind(0, v) == Cit::ANCHOR)
      anchors.push_back(v);
  REQUIRE(!anchors.empty());
  CIT::Optimization_settings s;
  s.max_steps = 5;
  const double E0 = cit.energy();
  run_optimizer(cit, s, p);
  REQUIRE(cit.energy() <= E0);
  for(int v : anchors) {
    REQUIRE(cit.vertex_kind(0, v) == Cit::ANCHOR);
    const Surface_point q = cit.triangulation(1).location(cit.corresponding_vertex(0, v));
    REQUIRE(q.is_vertex());
  }
}

TEST_CASE("checkpoint and resume continue exactly", "[optimization]") {
  for(int anchored = 0; anchored < 2; ++anchored) {
    CIT::Demo_pair_options o;
    o.target_faces = 600;
    if(anchored) {
      o.equal_vertex_counts = true;
      o.offset_parameters = false;
    }
    Pair p;
    CIT::make_demo_pair_genus1(p.a, p.b, p.a_img, p.b_img, o);
    CIT::Initialization_options io;
    io.fix_anchors = anchored != 0;
    // a tolerance other than the default, which the checkpoint must carry over
    io.straight_angle_tolerance = anchored ? 0.0 : 1e-7;
    const std::string file = std::string("cit_checkpoint_test_") + char('0' + anchored) + ".txt";
    // uninterrupted: 10 steps
    Cit whole(p.a, p.b);
    REQUIRE(whole.initialize(p.a_img, p.b_img, io) == CIT::OK);
    CIT::Optimization_settings s;
    s.max_steps = 10;
    const CIT::Optimization_report r_whole = CIT::optimize(whole, s);
    INFO("anchored " << anchored << ": " << r_whole.message);
    REQUIRE(r_whole.rows.size() == 11);
    // 5 steps with a checkpoint, then a fresh object resumes from it (the temporal-smoothing
    // history of the first 5 steps matters for the next ones: it must be in the checkpoint)
    Cit first(p.a, p.b);
    REQUIRE(first.initialize(p.a_img, p.b_img, io) == CIT::OK);
    CIT::Optimization_settings s1 = s;
    s1.max_steps = 5;
    s1.checkpoint_file = file;
    const CIT::Optimization_report r_first = CIT::optimize(first, s1);
    REQUIRE(r_first.ok());
    REQUIRE(r_first.stop_reason == CIT::Optimization_report::MAX_STEPS);
    Cit second(p.a, p.b); // not initialized: the checkpoint rebuilds the CIT
    CIT::Optimization_settings s2 = s;
    s2.resume_file = file;
    const CIT::Optimization_report r_second = CIT::optimize(second, s2);
    INFO(r_second.message);
    REQUIRE(r_second.error != CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r_second.rows.size() == r_whole.rows.size());
    for(std::size_t k = 0; k < r_whole.rows.size(); ++k) {
      REQUIRE(r_second.rows[k].energy == Approx(r_whole.rows[k].energy).epsilon(1e-12));
      REQUIRE(r_second.rows[k].step_size == Approx(r_whole.rows[k].step_size).epsilon(1e-12));
    }
    REQUIRE(second.energy() == Approx(whole.energy()).epsilon(1e-12));
    REQUIRE(r_second.history_resets == r_whole.history_resets);
    REQUIRE(r_second.transport_failures == r_whole.transport_failures);
    REQUIRE(r_second.cit_builds == r_whole.cit_builds);
    REQUIRE(r_second.failed_cit_builds == r_whole.failed_cit_builds);
    REQUIRE(r_whole.failed_cit_builds <= r_whole.cit_builds);
    REQUIRE(second.initialization_options().straight_angle_tolerance ==
            io.straight_angle_tolerance);
    if(anchored)
      for(int v = 0; v < second.triangulation(0).number_of_original_vertices(); ++v)
        REQUIRE(second.vertex_kind(0, v) == whole.vertex_kind(0, v));
    // a broken checkpoint is refused with a message
    {
      std::ofstream os(file);
      os << "cit-optimizer-checkpoint 1\nvertices 1 2\n";
    }
    Cit third(p.a, p.b);
    const CIT::Optimization_report r_bad = CIT::optimize(third, s2);
    REQUIRE(r_bad.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r_bad.stop_reason == CIT::Optimization_report::STOPPED_BY_ERROR);
    REQUIRE(r_bad.message.find(file) != std::string::npos);
    std::remove(file.c_str());
    // no CIT to start from, and a checkpoint that cannot be written
    Cit fourth(p.a, p.b);
    const CIT::Optimization_report r_none = CIT::optimize(fourth, s);
    REQUIRE(r_none.error == CIT::ERROR_NOT_COMPATIBLE);
    REQUIRE(r_none.stop_reason == CIT::Optimization_report::STOPPED_BY_ERROR);
    REQUIRE(r_none.rows.empty());
    CIT::Optimization_settings s3 = s1;
    s3.checkpoint_file = file + ".missing_directory/checkpoint";
    const CIT::Optimization_report r_unwritable = CIT::optimize(first, s3);
    REQUIRE(r_unwritable.error == CIT::ERROR_CANNOT_WRITE_FILE);
    REQUIRE(r_unwritable.stop_reason == CIT::Optimization_report::STOPPED_BY_ERROR);
    REQUIRE(r_unwritable.message.find(s3.checkpoint_file) != std::string::npos);
  }
}

TEST_CASE("damaged checkpoints and checkpoints of other inputs are refused", "[optimization]") {
  CIT::Demo_pair_options o;
  o.target_faces = 300;
  Pair p;
  CIT::make_demo_pair_genus1(p.a, p.b, p.a_img, p.b_img, o);
  const std::string file = "cit_checkpoint_test_damage.txt";
  Cit first(p.a, p.b);
  REQUIRE(first.initialize(p.a_img, p.b_img) == CIT::OK);
  CIT::Optimization_settings s;
  s.max_steps = 3;
  s.checkpoint_file = file;
  REQUIRE(CIT::optimize(first, s).stop_reason == CIT::Optimization_report::MAX_STEPS);
  std::string saved;
  {
    std::ifstream is(file, std::ios::binary);
    std::ostringstream all;
    all << is.rdbuf();
    saved = all.str();
  }
  REQUIRE(saved.size() > 1000);
  CIT::Optimization_settings resume;
  resume.max_steps = 4;
  resume.resume_file = file;
  auto write = [&](const std::string& bytes) {
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os << bytes;
  };
  // the undamaged checkpoint resumes, on a CIT built from the same images as on a fresh object
  {
    Cit c(p.a, p.b);
    REQUIRE(c.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report r = CIT::optimize(c, resume);
    INFO(r.message);
    REQUIRE(r.stop_reason == CIT::Optimization_report::MAX_STEPS);
    REQUIRE(r.steps == 4);
  }
  Cit c(p.a, p.b);
  auto refused = [&](const std::string& why) {
    const CIT::Optimization_report r = CIT::optimize(c, resume);
    INFO(why << ": " << r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find(file) != std::string::npos);
    return r.message;
  };
  // byte changes all over the file, the text and the binary parts (history, CIT), and
  // truncations: every one is refused (a checksum that a change left intact would have to be
  // resumed to the uninterrupted result, which a change in the state cannot give)
  std::mt19937 rng(7);
  for(int k = 0; k < 300; ++k) {
    std::string damaged = saved;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, saved.size() - 1)(rng);
    if(k % 3 == 2) {
      damaged.resize(at);
    } else {
      const int bit = std::uniform_int_distribution<int>(0, 7)(rng);
      damaged[at] = char(damaged[at] ^ (1 << bit));
      if(k % 3 == 1 && at + 1 < saved.size()) // two neighbouring bytes
        damaged[at + 1] = char(damaged[at + 1] ^ 0x10);
    }
    write(damaged);
    refused("change " + std::to_string(k) + " at byte " + std::to_string(at));
  }
  write(saved + "x");
  refused("a byte appended");
  write("");
  refused("an empty file");
  // a checkpoint of another version
  write("cit-optimizer-checkpoint 7\nvertices 1 2\n");
  REQUIRE(refused("version 7").find("version 7") != std::string::npos);
  write(saved);
  // other optimization settings that change the path
  {
    CIT::Optimization_settings other = resume;
    other.armijo = 1e-4;
    other.history_size = 3;
    Cit d(p.a, p.b);
    REQUIRE(d.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report r = CIT::optimize(d, other);
    INFO(r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find("armijo, history_size") != std::string::npos);
  }
  // settings that do not change the path are free: threads, the checkpoint interval
  {
    CIT::Optimization_settings other = resume;
    other.threads = 2;
    other.checkpoint_interval = 5;
    Cit d(p.a, p.b);
    REQUIRE(d.initialize(p.a_img, p.b_img) == CIT::OK);
    REQUIRE(CIT::optimize(d, other).stop_reason == CIT::Optimization_report::MAX_STEPS);
  }
  // other construction options of the CIT
  {
    CIT::Initialization_options io;
    io.snap_threshold = 0.001;
    Cit d(p.a, p.b);
    REQUIRE(d.initialize(p.a_img, p.b_img, io) == CIT::OK);
    const CIT::Optimization_report r = CIT::optimize(d, resume);
    INFO(r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find("construction options differ (snap_threshold)") != std::string::npos);
  }
  // the separation of coinciding images, which the options line does not hold
  {
    CIT::Initialization_options io;
    io.separate_coinciding_images = false;
    Cit d(p.a, p.b);
    REQUIRE(d.initialize(p.a_img, p.b_img, io) == CIT::OK);
    const CIT::Optimization_report r = CIT::optimize(d, resume);
    INFO(r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find("construction options differ (separate_coinciding_images)") !=
            std::string::npos);
  }
  // other initial images: those after the three steps
  {
    std::array<std::vector<CIT::Surface_point>, 2> moved;
    for(int side = 0; side < 2; ++side)
      for(int i = 0; i < first.triangulation(side).number_of_original_vertices(); ++i)
        moved[side].push_back(first.built_from(side, i));
    Cit d(p.a, p.b);
    REQUIRE(d.initialize_from_points(moved, CIT::Initialization_options()) == CIT::OK);
    const CIT::Optimization_report r = CIT::optimize(d, resume);
    INFO(r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find("initial vertex images differ") != std::string::npos);
  }
  // another mesh with the same vertex counts: one vertex of A moved
  {
    Mesh a2 = p.a;
    const auto v = *vertices(a2).begin();
    const K::Point_3 q = a2.point(v);
    a2.point(v) = K::Point_3(q.x() * 1.01, q.y(), q.z());
    Cit d(a2, p.b);
    const CIT::Optimization_report r = CIT::optimize(d, resume);
    INFO(r.message);
    REQUIRE(r.error == CIT::ERROR_INVALID_CHECKPOINT);
    REQUIRE(r.message.find("the meshes differ") != std::string::npos);
  }
  std::remove(file.c_str());
}

namespace {

// the radial projection of direction x onto a star-shaped mesh around the origin
Loc radial_image(const Mesh& m, const K::Point_3& x) {
  auto det = [](const K::Point_3& p, const K::Point_3& q, const K::Point_3& r) {
    return p.x() * (q.y() * r.z() - q.z() * r.y()) - p.y() * (q.x() * r.z() - q.z() * r.x()) +
           p.z() * (q.x() * r.y() - q.y() * r.x());
  };
  Loc best;
  double best_min = -1e300;
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    const K::Point_3& b0 = m.point(source(h, m));
    const K::Point_3& b1 = m.point(target(h, m));
    const K::Point_3& b2 = m.point(target(next(h, m), m));
    std::array<double, 3> w{{det(x, b1, b2), det(b0, x, b2), det(b0, b1, x)}};
    const double mn = std::min(w[0], std::min(w[1], w[2]));
    if(mn > best_min) {
      best_min = mn;
      const double s = w[0] + w[1] + w[2];
      best = Loc(f, {{std::max(0.0, w[0]) / s, std::max(0.0, w[1]) / s, std::max(0.0, w[2]) / s}});
    }
  }
  return best;
}

} // namespace

TEST_CASE("at convergence the optimizer goes on with energy flips", "[optimization]") {
  // a threshold no step can pass: every step is unsuccessful, so the first convergence comes
  // after two steps (one per mode), the second two steps after the switch
  Pair p;
  make_generated_pair(p, 600);
  CIT::Optimization_settings s;
  s.energy_decrease_threshold = 1e3;
  SECTION("switch on") {
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report r = run_optimizer(cit, s, p);
    REQUIRE(r.stop_reason == CIT::Optimization_report::CONVERGED);
    REQUIRE(r.energy_flips_from_step == 2);
    REQUIRE(r.steps == 4);
    CHECK(r.energy_before_energy_flips == r.rows[2].energy);
    // the final CIT has the energy flips, and rebuilding it from its images with the same
    // options gives it again
    REQUIRE(cit.initialization_options().energy_flip_margin == s.final_energy_flip_margin);
    REQUIRE(cit.statistics().energy_flips > 0);
    std::array<std::vector<Surface_point>, 2> images;
    for(int side = 0; side < 2; ++side)
      for(int i = 0; i < cit.triangulation(side).number_of_original_vertices(); ++i)
        images[side].push_back(cit.built_from(side, i));
    Cit again(p.a, p.b);
    REQUIRE(again.initialize_from_points(images, cit.initialization_options()) == CIT::OK);
    CHECK(again.energy() == cit.energy());
    // the paper's connectivity gives a higher energy for the same images
    Cit paper(p.a, p.b);
    CIT::Initialization_options o = cit.initialization_options();
    o.energy_flip_margin = -1;
    REQUIRE(paper.initialize_from_points(images, o) == CIT::OK);
    CHECK(paper.energy() > cit.energy());
  }
  SECTION("switch off") {
    s.final_energy_flip_margin = -1;
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report r = run_optimizer(cit, s, p);
    REQUIRE(r.stop_reason == CIT::Optimization_report::CONVERGED);
    REQUIRE(r.steps == 2);
    CHECK(!r.stalled); // both steps were taken, each lowering the energy by too little
    REQUIRE(r.energy_flips_from_step == -1);
    REQUIRE(cit.statistics().energy_flips == 0);
  }
  SECTION("resume after the switch") {
    Cit whole(p.a, p.b);
    REQUIRE(whole.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report r_whole = CIT::optimize(whole, s);
    REQUIRE(r_whole.steps == 4);
    const std::string file = "cit_checkpoint_test_flips.txt";
    Cit first(p.a, p.b);
    REQUIRE(first.initialize(p.a_img, p.b_img) == CIT::OK);
    CIT::Optimization_settings s1 = s;
    s1.max_steps = 3;
    s1.checkpoint_file = file;
    REQUIRE(CIT::optimize(first, s1).energy_flips_from_step == 2);
    Cit second(p.a, p.b);
    CIT::Optimization_settings s2 = s;
    s2.resume_file = file;
    const CIT::Optimization_report r_second = CIT::optimize(second, s2);
    INFO(r_second.message);
    std::remove(file.c_str());
    REQUIRE(r_second.stop_reason == CIT::Optimization_report::CONVERGED);
    REQUIRE(r_second.energy_flips_from_step == 2);
    CHECK(r_second.energy_before_energy_flips == r_whole.energy_before_energy_flips);
    REQUIRE(r_second.rows.size() == r_whole.rows.size());
    for(std::size_t k = 0; k < r_whole.rows.size(); ++k)
      REQUIRE(r_second.rows[k].energy == r_whole.rows[k].energy);
    CHECK(second.initialization_options().energy_flip_margin == s.final_energy_flip_margin);
  }
}

TEST_CASE("a run in which neither mode finds a step is reported as stalled", "[optimization]") {
  // a sufficient-decrease factor no trial can meet: the line searches of both modes find no
  // step, and the run converges without a step, stalled
  Pair p;
  make_generated_pair(p, 600);
  CIT::Optimization_settings s;
  s.armijo = 1e12;
  s.max_line_search_trials = 4;
  s.final_energy_flip_margin = -1;
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  const double E0 = cit.energy();
  const CIT::Optimization_report r = run_optimizer(cit, s, p);
  INFO(r.message);
  REQUIRE(r.stop_reason == CIT::Optimization_report::CONVERGED);
  CHECK(r.steps == 0);
  CHECK(r.stalled);
  CHECK(cit.energy() == E0);
}

TEST_CASE("a trial whose CIT builds with a higher energy also moves the images in place",
          "[optimization]") {
  // A trial's CIT rebuilt from scratch can have another connectivity than the current CIT (one
  // reached by moves in place, or by energy flips), with an energy that does not approach the
  // current one as the step shrinks. When the rebuilt energy is not below the current one, the
  // images are moved inside the current CIT too, and the lower of the two is kept.
  CIT::Optimization_settings s;
  s.max_steps = 60;
  for(int genus : {0, 1}) {
    INFO("genus " << genus);
    Pair p;
    make_generated_pair(p, 1500, genus);
    Cit cit(p.a, p.b);
    REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
    const double E0 = cit.energy();
    s.incremental_trials = true;
    const CIT::Optimization_report r = run_optimizer(cit, s, p);
    CHECK(r.in_place_over_rebuilt_trials > 0);
    CHECK(r.in_place_over_rebuilt_trials <= r.incremental_cit_trials);
    CHECK(cit.energy() < E0);
    // as the reference: rebuilt trials only
    s.incremental_trials = false;
    Cit reference(p.a, p.b);
    REQUIRE(reference.initialize(p.a_img, p.b_img) == CIT::OK);
    const CIT::Optimization_report q = run_optimizer(reference, s, p);
    CHECK(q.in_place_over_rebuilt_trials == 0);
    CHECK(q.incremental_cit_trials == 0);
    WARN("genus " << genus << ": " << r.in_place_over_rebuilt_trials << " of "
                  << r.incremental_cit_trials << " trials in place over a rebuilt CIT, energy "
                  << E0 << " -> " << cit.energy() << " in " << r.steps
                  << " steps (rebuilds only: " << reference.energy() << " in " << q.steps << ")");
  }
}

TEST_CASE("two tessellations of a sphere: the energy goes toward 4", "[optimization]") {
  Pair p;
  CIT::make_icosphere(p.a, 2);
  CIT::make_sphere_with_faces(p.b, 300);
  // the generators clear the meshes, property maps included
  p.a_img = p.a.add_property_map<Mesh::Vertex_index, Loc>("v:image").first;
  p.b_img = p.b.add_property_map<Mesh::Vertex_index, Loc>("v:image").first;
  // turn B by an arbitrary rotation so that no vertex of one lies on an edge of the other
  const double c = std::cos(0.3), s = std::sin(0.3), c2 = std::cos(0.7), s2 = std::sin(0.7);
  for(auto v : vertices(p.b)) {
    const K::Point_3 q = p.b.point(v);
    const double x = c * q.x() - s * q.y(), y = s * q.x() + c * q.y(), z = q.z();
    p.b.point(v) = K::Point_3(x, c2 * y - s2 * z, s2 * y + c2 * z);
  }
  // initial map: radial projection composed with a twist about z (angle 0.6 z), far from an
  // isometry; B's vertices get the inverse twist
  auto twist = [](const K::Point_3& q, double k) {
    const double a = k * q.z(), c = std::cos(a), s = std::sin(a);
    return K::Point_3(c * q.x() - s * q.y(), s * q.x() + c * q.y(), q.z());
  };
  for(auto v : vertices(p.a))
    p.a_img[v] = radial_image(p.b, twist(p.a.point(v), 0.6));
  for(auto v : vertices(p.b))
    p.b_img[v] = radial_image(p.a, twist(p.b.point(v), -0.6));
  Cit cit(p.a, p.b);
  REQUIRE(cit.initialize(p.a_img, p.b_img) == CIT::OK);
  const double E0 = cit.energy();
  CIT::Optimization_settings st;
  st.max_steps = 60;
  st.initial_laplacian_weight = 1;
  const CIT::Optimization_report r = run_optimizer(cit, st, p);
  WARN("sphere tessellations: energy " << E0 << " -> " << cit.energy() << " in " << r.steps
                                       << " steps (" << CIT::to_string(r.stop_reason) << ", "
                                       << r.seconds << " s)");
  REQUIRE(cit.energy() < E0);
  REQUIRE(E0 > 4.05);
  REQUIRE(cit.energy() - 4 < 0.1 * (E0 - 4));
}
