// SPDX-License-Identifier: GPL-3.0-or-later
// The per-face symmetric Dirichlet kernel (internal/symmetric_dirichlet.h): agreement with the
// layout formula of Cit_core::face_energy, derived identities, derivatives against finite
// differences and against nested forward-mode AD (Eigen's unsupported AutoDiff, used here only as
// an oracle), and the PSD projection.
#include <CGAL/Compatible_intrinsic_triangulations/internal/symmetric_dirichlet.h>
#include <CGAL/Compatible_intrinsic_triangulations/internal/triangulation.h>

#include <unsupported/Eigen/AutoDiff>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

namespace CITI = CGAL::Compatible_intrinsic_triangulations::internal;
typedef std::array<double, 3> Lengths;
typedef std::array<Eigen::Vector2d, 3> Triangle;
typedef std::array<CITI::Corner_parametrization, 3> Corners;
typedef Eigen::Matrix<double, 6, 1> Vector6;
typedef Eigen::Matrix<double, 6, 6> Matrix6;

/// the energy as Cit_core::face_energy computes it from the lengths (area scales 1): both
/// triangles laid out with corner 0 at the origin and corner 1 on the x-axis, J = D_B D_A^-1
double layout_energy(const Lengths& la, const Lengths& lb) {
  const CITI::Vec2 pa = CITI::third_corner(la[0], la[1], la[2]);
  const CITI::Vec2 pb = CITI::third_corner(lb[0], lb[1], lb[2]);
  const double areaA = 0.5 * la[0] * pa.y, areaB = 0.5 * lb[0] * pb.y;
  const double inv00 = 1 / la[0], inv01 = -pa.x / (la[0] * pa.y), inv11 = 1 / pa.y;
  const double j00 = lb[0] * inv00, j01 = lb[0] * inv01 + pb.x * inv11, j11 = pb.y * inv11;
  const double J2 = j00 * j00 + j01 * j01 + j11 * j11;
  const double detJ = j00 * j11;
  return areaB * J2 + areaA * J2 / (detJ * detJ);
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double log_uniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

/// applies a random rotation, scale (in [0.1, 10]), translation and cyclic relabeling
Triangle random_motion(std::mt19937& rng, const Triangle& t, bool rescale = true) {
  const double angle = uniform(rng, 0, 2 * CITI::pi);
  const double k = rescale ? log_uniform(rng, 0.1, 10) : 1.0;
  const Eigen::Matrix2d R = k * Eigen::Rotation2Dd(angle).toRotationMatrix();
  const Eigen::Vector2d shift(uniform(rng, -5, 5), uniform(rng, -5, 5));
  const int first = std::uniform_int_distribution<int>(0, 2)(rng);
  Triangle r;
  for(int c = 0; c < 3; ++c)
    r[c] = R * t[(c + first) % 3] + shift;
  return r;
}

/// a counterclockwise triangle (0,0), (1,0), (x,y) moved randomly, with x in [-1.5, 2.5] and y
/// log-uniform in [min_height, max_height]: small heights give needles (x outside [0,1]) and
/// flat caps (x inside), both with a tiny and an obtuse angle
Triangle random_triangle(std::mt19937& rng, double min_height, double max_height) {
  Triangle t;
  t[0] = Eigen::Vector2d(0, 0);
  t[1] = Eigen::Vector2d(1, 0);
  t[2] = Eigen::Vector2d(uniform(rng, -1.5, 2.5), log_uniform(rng, min_height, max_height));
  return random_motion(rng, t);
}

Lengths squared_lengths(const Triangle& t) {
  Lengths s;
  for(int i = 0; i < 3; ++i)
    s[i] = (t[(i + 1) % 3] - t[i]).squaredNorm();
  return s;
}

double signed_area(const Triangle& t) {
  const Eigen::Vector2d u = t[1] - t[0], v = t[2] - t[0];
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

/// the smallest height of a triangle
double min_height(const Triangle& t) {
  const Lengths s = squared_lengths(t);
  return 2 * std::abs(signed_area(t)) / std::sqrt((std::max)({s[0], s[1], s[2]}));
}

/// moves every corner by a random vector of length at most `size`
void jitter(std::mt19937& rng, Triangle& t, double size) {
  for(Eigen::Vector2d& p : t)
    p += size * Eigen::Vector2d(uniform(rng, -1, 1), uniform(rng, -1, 1)) / std::sqrt(2.0);
}

/// the largest absolute entry of x - y divided by the largest absolute entry of y
template <class A, class B>
double relative_error(const A& x, const B& y) {
  return (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff();
}

// ------------------------------------------------------------------ corner parametrizations

enum Corner_kind { FIXED, VARIABLE_ON_A, VARIABLE_ON_B, VARIABLE_ON_BOTH };

/// the Jacobian of a barycentric parametrization in a random triangle of size `scale`
Eigen::Matrix2d random_jacobian(std::mt19937& rng, double scale) {
  const Triangle q = random_triangle(rng, 0.3, 1.5);
  Eigen::Matrix2d J;
  J.col(0) = q[0] - q[2];
  J.col(1) = q[1] - q[2];
  return (scale / J.norm()) * J;
}

struct Face
{
  Corners a, b;
};

Face make_face(std::mt19937& rng,
               const Triangle& ta,
               const Triangle& tb,
               const std::array<Corner_kind, 3>& kinds) {
  Face f;
  const double sa = std::sqrt(squared_lengths(ta)[0]), sb = std::sqrt(squared_lengths(tb)[0]);
  for(int c = 0; c < 3; ++c) {
    f.a[c].position = ta[c];
    f.b[c].position = tb[c];
    f.a[c].jacobian.setZero();
    f.b[c].jacobian.setZero();
    if(kinds[c] == VARIABLE_ON_A || kinds[c] == VARIABLE_ON_BOTH)
      f.a[c].jacobian = random_jacobian(rng, sa);
    if(kinds[c] == VARIABLE_ON_B || kinds[c] == VARIABLE_ON_BOTH)
      f.b[c].jacobian = random_jacobian(rng, sb);
  }
  return f;
}

std::array<Corner_kind, 3> random_kinds(std::mt19937& rng) {
  std::array<Corner_kind, 3> k;
  for(int c = 0; c < 3; ++c)
    k[c] = Corner_kind(std::uniform_int_distribution<int>(0, 3)(rng));
  return k;
}

/// the face with every corner moved by its Jacobian times the variables x
Face displaced(const Face& f, const Vector6& x) {
  Face g = f;
  for(int c = 0; c < 3; ++c) {
    const Eigen::Vector2d dx = x.segment<2>(2 * c);
    g.a[c].position += f.a[c].jacobian * dx;
    g.b[c].position += f.b[c].jacobian * dx;
  }
  return g;
}

/// a step for central differences in the corner variables: it moves no corner by more than
/// 3e-3 of the smallest triangle height
double corner_step(const Face& f) {
  double height = std::numeric_limits<double>::max(), jac = 0;
  for(const Corners* p : {&f.a, &f.b}) {
    Triangle t;
    for(int c = 0; c < 3; ++c) {
      t[c] = (*p)[c].position;
      jac = (std::max)(jac, (*p)[c].jacobian.norm());
    }
    height = (std::min)(height, min_height(t));
  }
  return 3e-3 * height / jac;
}

// ------------------------------------------------------------------ AD oracles

typedef Eigen::AutoDiffScalar<Vector6> AD1;
typedef Eigen::Matrix<AD1, 6, 1> AD1_vector;
typedef Eigen::AutoDiffScalar<AD1_vector> AD2;

/// the six variables of a second-order forward-mode evaluation, all at `x`
std::array<AD2, 6> seed(const Vector6& x) {
  std::array<AD2, 6> v;
  for(int i = 0; i < 6; ++i) {
    v[i].value() = AD1(x[i], 6, i);
    v[i].derivatives().resize(6);
    for(int k = 0; k < 6; ++k)
      v[i].derivatives()[k] = AD1(k == i ? 1.0 : 0.0, Vector6::Zero());
  }
  return v;
}

CITI::Face_energy_derivatives extract(const AD2& e) {
  CITI::Face_energy_derivatives d;
  d.value = e.value().value();
  for(int i = 0; i < 6; ++i) {
    d.gradient[i] = e.value().derivatives()[i];
    for(int j = 0; j < 6; ++j)
      d.hessian(i, j) = e.derivatives()[i].derivatives()[j];
  }
  return d;
}

/// the energy from the corner positions (2x2 matrices D_X = [x1 - x0, x2 - x0], signed areas,
/// J = D_B D_A^-1), independent of the squared-length form; counterclockwise triangles
template <class T>
T positions_energy(const std::array<std::array<T, 2>, 3>& pa,
                   const std::array<std::array<T, 2>, 3>& pb) {
  const T a00 = pa[1][0] - pa[0][0], a01 = pa[2][0] - pa[0][0];
  const T a10 = pa[1][1] - pa[0][1], a11 = pa[2][1] - pa[0][1];
  const T b00 = pb[1][0] - pb[0][0], b01 = pb[2][0] - pb[0][0];
  const T b10 = pb[1][1] - pb[0][1], b11 = pb[2][1] - pb[0][1];
  const T detA = a00 * a11 - a01 * a10, detB = b00 * b11 - b01 * b10;
  // J = D_B D_A^-1, D_A^-1 = [[a11, -a01], [-a10, a00]] / detA
  const T j00 = (b00 * a11 - b01 * a10) / detA, j01 = (b01 * a00 - b00 * a01) / detA;
  const T j10 = (b10 * a11 - b11 * a10) / detA, j11 = (b11 * a00 - b10 * a01) / detA;
  // K = J^-1 = D_A D_B^-1
  const T k00 = (a00 * b11 - a01 * b10) / detB, k01 = (a01 * b00 - a00 * b01) / detB;
  const T k10 = (a10 * b11 - a11 * b10) / detB, k11 = (a11 * b00 - a10 * b01) / detB;
  const T J2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
  const T K2 = k00 * k00 + k01 * k01 + k10 * k10 + k11 * k11;
  return (detB * J2 + detA * K2) / 2;
}

/// the oracle for symmetric_dirichlet_derivatives: nested AD of positions_energy
CITI::Face_energy_derivatives ad_corner_derivatives(const Face& f) {
  const std::array<AD2, 6> x = seed(Vector6::Zero());
  std::array<std::array<AD2, 2>, 3> pa, pb;
  for(int c = 0; c < 3; ++c)
    for(int r = 0; r < 2; ++r) {
      pa[c][r] = f.a[c].jacobian(r, 0) * x[2 * c] + f.a[c].jacobian(r, 1) * x[2 * c + 1] +
                 f.a[c].position[r];
      pb[c][r] = f.b[c].jacobian(r, 0) * x[2 * c] + f.b[c].jacobian(r, 1) * x[2 * c + 1] +
                 f.b[c].position[r];
    }
  return extract(positions_energy(pa, pb));
}

/// the oracle for the squared-length derivatives: nested AD of the plain identity
/// E = gamma / 2 (sqrt(beta) / alpha + sqrt(alpha) / beta) with Heron's formula as written
CITI::Face_energy_derivatives ad_squared_length_derivatives(const Lengths& a2, const Lengths& b2) {
  Vector6 x0;
  x0 << a2[0], a2[1], a2[2], b2[0], b2[1], b2[2];
  const std::array<AD2, 6> x = seed(x0);
  const AD2 sa = x[0] + x[1] + x[2], sb = x[3] + x[4] + x[5];
  const AD2 alpha = sa * sa - 2 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const AD2 beta = sb * sb - 2 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
  const AD2 gamma = sa * sb - 2 * (x[0] * x[3] + x[1] * x[4] + x[2] * x[5]);
  return extract(gamma * (sqrt(beta) / alpha + sqrt(alpha) / beta) / 2);
}

// ------------------------------------------------------------------ finite differences

/// fourth-order central differences of the value (gradient) and of the analytic gradient
/// (Hessian): f'(x) ~ (8 (f(x + h) - f(x - h)) - (f(x + 2h) - f(x - 2h))) / (12 h). The
/// high order allows steps large against the rounding noise of a thin triangle's energy.
template <class Function>
CITI::Face_energy_derivatives
central_differences(const Function& derivatives_at, const Vector6& x, const Vector6& step) {
  CITI::Face_energy_derivatives d;
  d.value = derivatives_at(x).value;
  for(int i = 0; i < 6; ++i) {
    if(step[i] == 0) {
      d.gradient[i] = 0;
      d.hessian.col(i).setZero();
      continue;
    }
    std::array<CITI::Face_energy_derivatives, 4> f; // at x - 2h, x - h, x + h, x + 2h
    const std::array<double, 4> offsets = {{-2, -1, 1, 2}};
    for(int k = 0; k < 4; ++k) {
      Vector6 y = x;
      y[i] += offsets[k] * step[i];
      f[k] = derivatives_at(y);
    }
    const double h12 = 12 * step[i];
    d.gradient[i] = (8 * (f[2].value - f[1].value) - (f[3].value - f[0].value)) / h12;
    d.hessian.col(i) =
        (8 * (f[2].gradient - f[1].gradient) - (f[3].gradient - f[0].gradient)) / h12;
  }
  return d;
}

Lengths head(const Vector6& x) { return {{x[0], x[1], x[2]}}; }
Lengths tail(const Vector6& x) { return {{x[3], x[4], x[5]}}; }

} // namespace

// ====================================================================== value

TEST_CASE("energy: agrees with the layout formula of Cit_core::face_energy", "[energy]") {
  std::mt19937 rng(42);
  double worst_regular = 0, worst_thin = 0;
  for(int trial = 0; trial < 1000; ++trial) {
    // 0: regular, 1: obtuse or moderately thin, 2: thin (min angle down to ~1e-4)
    const int shape = trial % 3;
    const double lowest = shape == 0 ? 0.3 : shape == 1 ? 0.03 : 1e-4;
    const Triangle ta = random_triangle(rng, lowest, 1.5);
    Triangle tb;
    switch((trial / 3) % 3) {
    case 0: // unrelated
      tb = random_triangle(rng, lowest, 1.5);
      break;
    case 1: // nearly similar (close to conformal)
      tb = random_motion(rng, ta);
      jitter(rng, tb, 1e-4 * min_height(tb));
      break;
    default: // nearly congruent (close to isometric)
      tb = random_motion(rng, ta, false);
      jitter(rng, tb, 1e-7 * min_height(tb));
    }
    const Lengths sa = squared_lengths(ta), sb = squared_lengths(tb);
    Lengths la, lb, a2, b2;
    for(int i = 0; i < 3; ++i) {
      la[i] = std::sqrt(sa[i]);
      lb[i] = std::sqrt(sb[i]);
      a2[i] = la[i] * la[i]; // sqrt(a2) == la exactly: both functions see the same triangle
      b2[i] = lb[i] * lb[i];
      REQUIRE(std::sqrt(a2[i]) == la[i]);
      REQUIRE(std::sqrt(b2[i]) == lb[i]);
    }
    const double expected = layout_energy(la, lb);
    const double value = CITI::symmetric_dirichlet_from_squared_lengths(a2, b2);
    INFO("trial " << trial << ": " << value << " vs " << expected);
    REQUIRE(std::isfinite(value));
    const double err = std::abs(value - expected) / expected;
    (shape == 2 ? worst_thin : worst_regular) =
        (std::max)(shape == 2 ? worst_thin : worst_regular, err);
  }
  INFO("largest relative differences: regular/obtuse " << worst_regular << ", thin " << worst_thin);
  CHECK(worst_regular < 1e-13);
  CHECK(worst_thin < 1e-13);
}

TEST_CASE("energy: congruent, similar and scaled triangles", "[energy]") {
  // Scale factors are powers of two, so that the scaled squared lengths are exact: a thin
  // triangle's energy is ill-conditioned in its squared lengths (relative condition number up to
  // (length / height)^2), and rounded scalings would test that conditioning, not the formula.
  std::mt19937 rng(42);
  for(int trial = 0; trial < 300; ++trial) {
    const Triangle t = random_triangle(rng, trial % 2 ? 1e-4 : 0.3, 1.5);
    const Lengths a = squared_lengths(t);
    const double area = CITI::area_from_lengths(std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]));
    INFO("trial " << trial);
    // A == B: J = I, E = 2 Area + 2 Area
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(a, a) == Approx(4 * area).epsilon(1e-14));
    // B = k A: |J|^2 = 2 k^2, Area_B = k^2 Area_A, E = Area_A (2 k^4 + 2 / k^2)
    const double k = std::ldexp(1.0, std::uniform_int_distribution<int>(-3, 3)(rng));
    const Lengths b = {{k * k * a[0], k * k * a[1], k * k * a[2]}};
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(a, b) ==
          Approx(area * (2 * std::pow(k, 4) + 2 / (k * k))).epsilon(1e-13));
  }
}

TEST_CASE("energy: symmetries and homogeneity", "[energy]") {
  std::mt19937 rng(42);
  for(int trial = 0; trial < 300; ++trial) {
    const Lengths a = squared_lengths(random_triangle(rng, 1e-3, 1.5));
    const Lengths b = squared_lengths(random_triangle(rng, 1e-3, 1.5));
    const double E = CITI::symmetric_dirichlet_from_squared_lengths(a, b);
    INFO("trial " << trial);
    // swapping the sides: Area_A |J^-1|^2 + Area_B |J|^2
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(b, a) == Approx(E).epsilon(1e-13));
    // relabeling the corners of both triangles alike: cyclic shift and reversal
    const Lengths ca = {{a[1], a[2], a[0]}}, cb = {{b[1], b[2], b[0]}};
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(ca, cb) == Approx(E).epsilon(1e-13));
    const Lengths ra = {{a[2], a[1], a[0]}}, rb = {{b[2], b[1], b[0]}};
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(ra, rb) == Approx(E).epsilon(1e-13));
    // scaling both triangles by k (squared lengths by k^2, a power of 4) scales E by k^2
    const double k2 = std::ldexp(1.0, 2 * std::uniform_int_distribution<int>(-5, 5)(rng));
    const Lengths sa = {{k2 * a[0], k2 * a[1], k2 * a[2]}},
                  sb = {{k2 * b[0], k2 * b[1], k2 * b[2]}};
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(sa, sb) == Approx(k2 * E).epsilon(1e-14));
    // E >= (s^3 + t^3) / (2 s t), s = 4 Area_A, t = 4 Area_B
    const double s = std::sqrt(CITI::sixteen_squared_area_from_squared_lengths(a));
    const double t = std::sqrt(CITI::sixteen_squared_area_from_squared_lengths(b));
    CHECK(E >= (s * s * s + t * t * t) / (2 * s * t) * (1 - 1e-14));
  }
  // scaling B alone by sqrt(r): |J|^2 -> r |J|^2, Area_B -> r Area_B, |J^-1|^2 -> |J^-1|^2 / r,
  // so E(r) = r^2 X + Y / r with X = Area_B |J|^2 and Y = Area_A |J^-1|^2. X and Y from E(1)
  // and E(2) predict E(r) (well-shaped triangles: r is not a power of two)
  for(int trial = 0; trial < 300; ++trial) {
    const Lengths a = squared_lengths(random_triangle(rng, 0.3, 1.5));
    const Lengths b = squared_lengths(random_triangle(rng, 0.3, 1.5));
    auto E = [&](double r) {
      return CITI::symmetric_dirichlet_from_squared_lengths(a, {{r * b[0], r * b[1], r * b[2]}});
    };
    const double E1 = E(1), E2 = E(2);
    const double X = (E2 - E1 / 2) / 3.5, Y = E1 - X;
    const double r = log_uniform(rng, 0.3, 3);
    INFO("trial " << trial << ", r = " << r);
    CHECK(E(r) == Approx(r * r * X + Y / r).epsilon(1e-12));
  }
}

TEST_CASE("energy: degenerate triangles give +infinity", "[energy]") {
  const double inf = std::numeric_limits<double>::infinity();
  const Lengths good = {{1, 1, 1}};
  const Lengths collinear = {{1, 4, 1}};  // lengths 1, 2, 1
  const Lengths impossible = {{1, 9, 1}}; // lengths 1, 3, 1
  const Lengths point = {{0, 0, 0}};
  const Lengths negative = {{-1, 1, 1}};
  for(const Lengths& bad : {collinear, impossible, point, negative}) {
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(good, bad) == inf);
    CHECK(CITI::symmetric_dirichlet_from_squared_lengths(bad, good) == inf);
    const CITI::Face_energy_derivatives d =
        CITI::symmetric_dirichlet_derivatives_from_squared_lengths(bad, good);
    CHECK(d.value == inf);
    CHECK(d.gradient.isZero(0));
    CHECK(d.hessian.isZero(0));
  }
  // a collinear layout
  Face f;
  for(int c = 0; c < 3; ++c) {
    f.a[c].position = Eigen::Vector2d(c, 2 * c);
    f.b[c].position = Eigen::Vector2d(c, c * c);
    f.a[c].jacobian = f.b[c].jacobian = Eigen::Matrix2d::Identity();
  }
  const CITI::Face_energy_derivatives d = CITI::symmetric_dirichlet_derivatives(f.a, f.b);
  CHECK(d.value == inf);
  CHECK(d.gradient.isZero(0));
  CHECK(d.hessian.isZero(0));
}

// ====================================================================== derivatives

TEST_CASE("energy: squared-length derivatives", "[energy]") {
  std::mt19937 rng(42);
  double worst_fd_g = 0, worst_fd_h = 0, worst_ad_g = 0, worst_ad_h = 0;
  for(int trial = 0; trial < 300; ++trial) {
    const Lengths a = squared_lengths(random_triangle(rng, 0.05, 1.5));
    const Lengths b = squared_lengths(random_triangle(rng, 0.05, 1.5));
    const CITI::Face_energy_derivatives d =
        CITI::symmetric_dirichlet_derivatives_from_squared_lengths(a, b);
    INFO("trial " << trial);
    REQUIRE(d.value == CITI::symmetric_dirichlet_from_squared_lengths(a, b));
    REQUIRE(d.hessian == d.hessian.transpose());
    Vector6 x;
    x << a[0], a[1], a[2], b[0], b[1], b[2];

    // Euler's theorem for a function homogeneous of degree 1: x . grad = E and H x = 0
    CHECK(x.dot(d.gradient) == Approx(d.value).epsilon(1e-12));
    CHECK((d.hessian * x).cwiseAbs().maxCoeff() <=
          1e-12 * (d.hessian.cwiseAbs() * x.cwiseAbs()).maxCoeff());

    // central differences; a side's 16 Area^2 changes by 2 (M a)_i per unit of a_i, so
    // alpha / max |(M a)_i| is about the distance to a degenerate triangle: steps 1e-3 of it
    const double alpha = CITI::sixteen_squared_area_from_squared_lengths(a);
    const double beta = CITI::sixteen_squared_area_from_squared_lengths(b);
    const Eigen::Matrix3d M = Eigen::Matrix3d::Ones() - 2 * Eigen::Matrix3d::Identity();
    const double da = alpha / (M * x.head<3>()).cwiseAbs().maxCoeff();
    const double db = beta / (M * x.tail<3>()).cwiseAbs().maxCoeff();
    Vector6 step;
    step << Eigen::Vector3d::Constant(1e-3 * da), Eigen::Vector3d::Constant(1e-3 * db);
    const CITI::Face_energy_derivatives fd = central_differences(
        [](const Vector6& y) {
          return CITI::symmetric_dirichlet_derivatives_from_squared_lengths(head(y), tail(y));
        },
        x, step);
    worst_fd_g = (std::max)(worst_fd_g, relative_error(d.gradient, fd.gradient));
    worst_fd_h = (std::max)(worst_fd_h, relative_error(d.hessian, fd.hessian));

    // nested forward-mode AD of the plain identity
    const CITI::Face_energy_derivatives ad = ad_squared_length_derivatives(a, b);
    CHECK(d.value == Approx(ad.value).epsilon(1e-10));
    worst_ad_g = (std::max)(worst_ad_g, relative_error(d.gradient, ad.gradient));
    worst_ad_h = (std::max)(worst_ad_h, relative_error(d.hessian, ad.hessian));
  }
  INFO("finite differences: gradient " << worst_fd_g << ", Hessian " << worst_fd_h);
  INFO("AD: gradient " << worst_ad_g << ", Hessian " << worst_ad_h);
  CHECK(worst_fd_g < 1e-6);
  CHECK(worst_fd_h < 1e-6);
  CHECK(worst_ad_g < 1e-9);
  CHECK(worst_ad_h < 1e-9);
}

TEST_CASE("energy: corner-variable derivatives", "[energy]") {
  std::mt19937 rng(42);
  double worst_fd_g = 0, worst_fd_h = 0, worst_ad_v = 0, worst_ad_g = 0, worst_ad_h = 0;
  int trials = 0;
  auto check_face = [&](const Face& f, const std::array<Corner_kind, 3>& kinds) {
    ++trials;
    const CITI::Face_energy_derivatives d = CITI::symmetric_dirichlet_derivatives(f.a, f.b);
    REQUIRE(std::isfinite(d.value));
    REQUIRE(d.hessian == d.hessian.transpose());
    // fixed corners: exact zeros
    for(int c = 0; c < 3; ++c)
      if(kinds[c] == FIXED) {
        REQUIRE(d.gradient.segment<2>(2 * c).isZero(0));
        REQUIRE(d.hessian.middleRows<2>(2 * c).isZero(0));
        REQUIRE(d.hessian.middleCols<2>(2 * c).isZero(0));
      }
    // the value is the squared-length value
    Triangle ta, tb;
    for(int c = 0; c < 3; ++c) {
      ta[c] = f.a[c].position;
      tb[c] = f.b[c].position;
    }
    REQUIRE(d.value == CITI::symmetric_dirichlet_from_squared_lengths(squared_lengths(ta),
                                                                      squared_lengths(tb)));
    if(d.gradient.isZero(0))
      return; // all corners fixed

    Vector6 step = Vector6::Constant(corner_step(f));
    for(int c = 0; c < 3; ++c)
      if(kinds[c] == FIXED)
        step.segment<2>(2 * c).setZero();
    const CITI::Face_energy_derivatives fd = central_differences(
        [&f](const Vector6& x) {
          const Face g = displaced(f, x);
          return CITI::symmetric_dirichlet_derivatives(g.a, g.b);
        },
        Vector6::Zero(), step);
    worst_fd_g = (std::max)(worst_fd_g, relative_error(d.gradient, fd.gradient));
    worst_fd_h = (std::max)(worst_fd_h, relative_error(d.hessian, fd.hessian));

    const CITI::Face_energy_derivatives ad = ad_corner_derivatives(f);
    worst_ad_v = (std::max)(worst_ad_v, std::abs(d.value - ad.value) / ad.value);
    worst_ad_g = (std::max)(worst_ad_g, relative_error(d.gradient, ad.gradient));
    worst_ad_h = (std::max)(worst_ad_h, relative_error(d.hessian, ad.hessian));
  };

  // every combination of corner kinds, several random faces each
  for(int pattern = 0; pattern < 64; ++pattern) {
    const std::array<Corner_kind, 3> kinds = {
        {Corner_kind(pattern % 4), Corner_kind(pattern / 4 % 4), Corner_kind(pattern / 16)}};
    for(int rep = 0; rep < 4; ++rep) {
      const Triangle ta = random_triangle(rng, 0.05, 1.5), tb = random_triangle(rng, 0.05, 1.5);
      check_face(make_face(rng, ta, tb, kinds), kinds);
    }
  }
  // the reference's situation: every corner variable on exactly one side, nearly isometric
  for(int rep = 0; rep < 200; ++rep) {
    std::array<Corner_kind, 3> kinds = random_kinds(rng);
    for(Corner_kind& k : kinds)
      if(k == VARIABLE_ON_BOTH)
        k = VARIABLE_ON_A;
    const Triangle ta = random_triangle(rng, 0.05, 1.5);
    Triangle tb = random_motion(rng, ta, false);
    jitter(rng, tb, 0.1 * min_height(ta));
    check_face(make_face(rng, ta, tb, kinds), kinds);
  }
  INFO(trials << " faces");
  INFO("finite differences: gradient " << worst_fd_g << ", Hessian " << worst_fd_h);
  INFO("AD: value " << worst_ad_v << ", gradient " << worst_ad_g << ", Hessian " << worst_ad_h);
  CHECK(worst_fd_g < 1e-6);
  CHECK(worst_fd_h < 1e-6);
  CHECK(worst_ad_v < 1e-11); // both evaluations round the thin triangles differently
  CHECK(worst_ad_g < 1e-9);
  CHECK(worst_ad_h < 1e-9);
}

TEST_CASE("energy: translation and rotation invariance of the corner gradient", "[energy]") {
  // every corner variable on A with the identity Jacobian: moving all corners alike (or rotating
  // the triangle) leaves E unchanged, so the gradient is orthogonal to those motions and the
  // Hessian maps translations to 0
  std::mt19937 rng(42);
  for(int trial = 0; trial < 100; ++trial) {
    const Triangle ta = random_triangle(rng, 0.05, 1.5), tb = random_triangle(rng, 0.05, 1.5);
    Face f;
    for(int c = 0; c < 3; ++c) {
      f.a[c] = {ta[c], Eigen::Matrix2d::Identity()};
      f.b[c] = {tb[c], Eigen::Matrix2d::Zero()};
    }
    const CITI::Face_energy_derivatives d = CITI::symmetric_dirichlet_derivatives(f.a, f.b);
    const double g = d.gradient.cwiseAbs().maxCoeff(), h = d.hessian.cwiseAbs().maxCoeff();
    Vector6 tx, ty, rot;
    tx << 1, 0, 1, 0, 1, 0;
    ty << 0, 1, 0, 1, 0, 1;
    for(int c = 0; c < 3; ++c)
      rot.segment<2>(2 * c) = Eigen::Vector2d(-ta[c].y(), ta[c].x());
    INFO("trial " << trial);
    CHECK(std::abs(d.gradient.dot(tx)) <= 1e-12 * g);
    CHECK(std::abs(d.gradient.dot(ty)) <= 1e-12 * g);
    CHECK(std::abs(d.gradient.dot(rot)) <= 1e-11 * g * rot.cwiseAbs().maxCoeff());
    CHECK((d.hessian * tx).cwiseAbs().maxCoeff() <= 1e-12 * h);
    CHECK((d.hessian * ty).cwiseAbs().maxCoeff() <= 1e-12 * h);
  }
}

// ====================================================================== PSD projection

namespace {

Eigen::VectorXd active_eigenvalues(const Matrix6& H, const std::array<bool, 6>& active) {
  std::vector<int> index;
  for(int i = 0; i < 6; ++i)
    if(active[i])
      index.push_back(i);
  if(index.empty())
    return Eigen::VectorXd();
  Eigen::MatrixXd B(index.size(), index.size());
  for(std::size_t r = 0; r < index.size(); ++r)
    for(std::size_t c = 0; c < index.size(); ++c)
      B(r, c) = H(index[r], index[c]);
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(B).eigenvalues();
}

void check_projection(const Matrix6& H, const std::array<bool, 6>& active) {
  Matrix6 P = H;
  CITI::project_to_positive_semidefinite(P, active);
  for(int i = 0; i < 6; ++i)
    if(!active[i]) {
      REQUIRE(P.row(i).isZero(0));
      REQUIRE(P.col(i).isZero(0));
    }
  REQUIRE(P == P.transpose());
  const Eigen::VectorXd before = active_eigenvalues(H, active);
  if(before.size() == 0) {
    REQUIRE(P.isZero(0));
    return;
  }
  const Eigen::VectorXd after = active_eigenvalues(P, active);
  const double norm = before.cwiseAbs().maxCoeff();
  REQUIRE(after.minCoeff() >= -1e-12 * norm);
  // the spectrum: negative eigenvalues become 1e-10, the others stay (both sorted ascending)
  Eigen::VectorXd expected = before;
  for(Eigen::Index i = 0; i < expected.size(); ++i)
    if(expected[i] < 0)
      expected[i] = 1e-10;
  std::sort(expected.data(), expected.data() + expected.size());
  REQUIRE((after - expected).cwiseAbs().maxCoeff() <= 1e-12 * norm);
  if(before.minCoeff() >= 0) { // already PSD: the active block is untouched
    for(int r = 0; r < 6; ++r)
      for(int c = 0; c < 6; ++c)
        if(active[r] && active[c])
          REQUIRE(P(r, c) == H(r, c));
  }
}

std::array<bool, 6> mask(int bits) {
  std::array<bool, 6> m;
  for(int i = 0; i < 6; ++i)
    m[i] = (bits >> i) & 1;
  return m;
}

} // namespace

TEST_CASE("energy: PSD projection", "[energy]") {
  std::mt19937 rng(42);
  SECTION("random symmetric matrices, every active set") {
    for(int bits = 0; bits < 64; ++bits)
      for(int rep = 0; rep < 5; ++rep) {
        Matrix6 R;
        for(int i = 0; i < 36; ++i)
          R.data()[i] = uniform(rng, -1, 1);
        INFO("active set " << bits);
        check_projection(R + R.transpose(), mask(bits));
        check_projection(R * R.transpose(), mask(bits)); // PSD
      }
  }
  SECTION("face Hessians, anchors in the reference's patterns") {
    // one anchor corner (4x4 block, also the middle corner), two anchors (2x2), none (6x6)
    const std::array<int, 7> patterns = {{0x3f, 0x3c, 0x33, 0x0f, 0x03, 0x0c, 0x30}};
    for(int rep = 0; rep < 50; ++rep)
      for(int bits : patterns) {
        std::array<Corner_kind, 3> kinds;
        for(int c = 0; c < 3; ++c)
          kinds[c] = (bits >> (2 * c)) & 1 ? (rep % 2 ? VARIABLE_ON_A : VARIABLE_ON_B) : FIXED;
        const Face f =
            make_face(rng, random_triangle(rng, 0.05, 1.5), random_triangle(rng, 0.05, 1.5), kinds);
        const CITI::Face_energy_derivatives d = CITI::symmetric_dirichlet_derivatives(f.a, f.b);
        INFO("pattern " << bits);
        check_projection(d.hessian, mask(bits));
      }
  }
  SECTION("zero eigenvalues stay zero, negative ones become the replacement") {
    Matrix6 H = Matrix6::Zero();
    H.diagonal() << -1, 0, 2, 3, 0, 5;
    Matrix6 P = H;
    CITI::project_to_positive_semidefinite(P, mask(0x3f));
    Vector6 expected;
    expected << 1e-10, 0, 2, 3, 0, 5;
    CHECK((P.diagonal() - expected).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK(P.isDiagonal(1e-15));
    P = H;
    CITI::project_to_positive_semidefinite(P, mask(0x3f), 0.5);
    CHECK(P(0, 0) == Approx(0.5).epsilon(1e-15));
    // a non-finite block becomes the replacement times the identity
    P = H;
    P(2, 3) = P(3, 2) = std::numeric_limits<double>::quiet_NaN();
    CITI::project_to_positive_semidefinite(P, mask(0x0c));
    Matrix6 expected_nan = Matrix6::Zero();
    expected_nan(2, 2) = expected_nan(3, 3) = 1e-10;
    CHECK(P == expected_nan);
    // all inactive
    P = H;
    CITI::project_to_positive_semidefinite(P, mask(0));
    CHECK(P.isZero(0));
  }
}
