// WLS Taylor stencils: exact to round-off on every quadratic (regular and perturbed lattices,
// also one-sided near the edges and with mirror images), and the expected order on a smooth field.
#include <gtest/gtest.h>

#include <cmath>

#include "cpm/operators/wls.hpp"
#include "cpm/parallel/cell_grid.hpp"
#include "test_util.hpp"

using namespace cpm;

namespace {

struct Fixture {
  ParticleStore ps;
  MirrorPlanes planes;
  NeighborList nl;
  Stencils st;
  WlsOptions opt;
};

void build(Fixture& s, int nx, int ny, double L0, double perturb, Weight w, bool bed_mirror) {
  test::fill_lattice(s.ps, nx, ny, L0, perturb);
  if (bed_mirror) s.planes.add({Vec{0, 0}, Vec{0, 1}});
  const double re = 2.1 * L0;
  CellGrid grid(Vec{-0.5 * L0, -0.5 * L0}, Vec{(nx + 1) * L0, (ny + 1) * L0}, re);
  build_neighbor_list(s.ps, grid, s.planes, re, s.nl);
  s.opt.re = re;
  s.opt.scale = L0;
  s.opt.weight = w;
  compute_geometry(s.ps, s.nl, s.planes, re, s.st);
  compute_wls(s.nl, s.opt, s.st);
}

// f = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2
struct Quad {
  double c[6];
  double f(double x, double y) const { return c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y; }
  double fx(double x, double y) const { return c[1] + 2 * c[3] * x + c[4] * y; }
  double fy(double x, double y) const { return c[2] + c[4] * x + 2 * c[5] * y; }
  double lap() const { return 2 * c[3] + 2 * c[5]; }
};

// Mirror images take the value of the quadratic at the image position (a test of the stencils,
// not of a boundary condition).
void check_exact(Fixture& s, const Quad& q, double tol_rel) {
  const Real* x = s.ps.real(s.ps.pos);
  int checked = 0;
  for (int i = 0; i < s.nl.n_local(); ++i) {
    if (s.st.fallback[i]) continue;
    ++checked;
    double xi = x[2 * i], yi = x[2 * i + 1], fi = q.f(xi, yi);
    double gx = 0, gy = 0, l = 0;
    for (int e = s.nl.offset[i]; e < s.nl.offset[i + 1]; ++e) {
      if (!s.st.valid[e]) continue;
      double xj = xi + s.st.dx[2 * e], yj = yi + s.st.dx[2 * e + 1];
      double df = q.f(xj, yj) - fi;
      gx += s.st.grad[2 * e] * df;
      gy += s.st.grad[2 * e + 1] * df;
      l += s.st.lap[e] * df;
    }
    double sg = std::fabs(q.fx(xi, yi)) + std::fabs(q.fy(xi, yi)) + 1;
    EXPECT_NEAR(gx, q.fx(xi, yi), tol_rel * sg) << "particle " << i;
    EXPECT_NEAR(gy, q.fy(xi, yi), tol_rel * sg) << "particle " << i;
    EXPECT_NEAR(l, q.lap(), tol_rel * (std::fabs(q.lap()) + 1) * 10) << "particle " << i;
  }
  EXPECT_GT(checked, s.nl.n_local() * 9 / 10);
}

const Quad kQuads[] = {{{1, 0, 0, 0, 0, 0}}, {{0, 1, 0, 0, 0, 0}}, {{0, 0, 1, 0, 0, 0}},
                       {{0, 0, 0, 1, 0, 0}}, {{0, 0, 0, 0, 1, 0}}, {{0, 0, 0, 0, 0, 1}},
                       {{0.3, -1.2, 2.5, 3.1, -0.7, 1.9}}};

}  // namespace

class WlsExact : public ::testing::TestWithParam<std::tuple<double, Weight, bool>> {};

TEST_P(WlsExact, QuadraticsToRoundOff) {
  auto [perturb, w, mirror] = GetParam();
  Fixture s;
  build(s, 16, 12, 0.01, perturb, w, mirror);
  for (const Quad& q : kQuads) check_exact(s, q, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Lattices, WlsExact,
                         ::testing::Combine(::testing::Values(0.0, 0.1, 0.3),
                                            ::testing::Values(Weight::One, Weight::Quadratic, Weight::Lsmps, Weight::Mps),
                                            ::testing::Values(false, true)));

// The first-order gradient (used at the free surface and where the second-order fit is refused)
// is exact on linear fields, also one-sided at the lattice's edges; where the second-order fit
// is refused, grad holds it.
TEST_P(WlsExact, FirstOrderGradientExactOnLinears) {
  auto [perturb, w, mirror] = GetParam();
  Fixture s;
  build(s, 16, 12, 0.01, perturb, w, mirror);
  const Real* x = s.ps.real(s.ps.pos);
  const double a = -1.7, b = 2.3;
  int checked = 0;
  for (int i = 0; i < s.nl.n_local(); ++i) {
    double gx = 0, gy = 0, hx = 0, hy = 0;
    int nv = 0;
    for (int e = s.nl.offset[i]; e < s.nl.offset[i + 1]; ++e) {
      if (!s.st.valid[e]) continue;
      ++nv;
      const double df = a * s.st.dx[2 * e] + b * s.st.dx[2 * e + 1];
      gx += s.st.grad1[2 * e] * df;
      gy += s.st.grad1[2 * e + 1] * df;
      hx += s.st.grad[2 * e] * df;
      hy += s.st.grad[2 * e + 1] * df;
    }
    if (nv < 3) continue;
    ++checked;
    EXPECT_NEAR(gx, a, 1e-9 * 5) << "particle " << i;
    EXPECT_NEAR(gy, b, 1e-9 * 5) << "particle " << i;
    if (s.st.fallback[i]) {
      EXPECT_NEAR(hx, a, 1e-9 * 5) << "particle " << i;
      EXPECT_NEAR(hy, b, 1e-9 * 5) << "particle " << i;
    }
  }
  EXPECT_EQ(checked, s.nl.n_local());
}

// Observed order of the gradient (perturbed lattice) and Laplacian (regular lattice) on
// f = sin(2x) cos(3y) over interior particles.
static double error_at(int n, double perturb, bool laplacian) {
  Fixture s;
  const double L0 = 1.0 / n;
  build(s, n, n, L0, perturb, Weight::Quadratic, false);
  const Real* x = s.ps.real(s.ps.pos);
  auto f = [](double a, double b) { return std::sin(2 * a) * std::cos(3 * b); };
  double err = 0;
  int m = 0;
  for (int i = 0; i < s.nl.n_local(); ++i) {
    double xi = x[2 * i], yi = x[2 * i + 1];
    if (xi < 0.2 || xi > 0.8 || yi < 0.2 || yi > 0.8) continue;
    double gx = 0, l = 0, fi = f(xi, yi);
    for (int e = s.nl.offset[i]; e < s.nl.offset[i + 1]; ++e) {
      if (!s.st.valid[e]) continue;
      double df = f(xi + s.st.dx[2 * e], yi + s.st.dx[2 * e + 1]) - fi;
      gx += s.st.grad[2 * e] * df;
      l += s.st.lap[e] * df;
    }
    double ex = laplacian ? -13 * fi : 2 * std::cos(2 * xi) * std::cos(3 * yi);
    double v = laplacian ? l : gx;
    err += (v - ex) * (v - ex);
    ++m;
  }
  return std::sqrt(err / m);
}

TEST(WlsConvergence, GradientSecondOrderOnPerturbedLattice) {
  double e1 = error_at(20, 0.2, false), e2 = error_at(40, 0.2, false), e3 = error_at(80, 0.2, false);
  double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
  std::printf("gradient errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, o1, o2);
  EXPECT_GT(o2, 1.8);
  EXPECT_GT(o1, 1.7);
}

TEST(WlsConvergence, LaplacianSecondOrderOnRegularLattice) {
  double e1 = error_at(20, 0.0, true), e2 = error_at(40, 0.0, true), e3 = error_at(80, 0.0, true);
  double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
  std::printf("laplacian errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, o1, o2);
  EXPECT_GT(o2, 1.8);
}

TEST(WlsFallback, TooFewNeighboursIsFlaggedNotNaN) {
  Fixture s;
  s.ps.resize_local(3);
  double pts[6] = {0, 0, 0.01, 0, 0, 0.01};
  for (int k = 0; k < 6; ++k) s.ps.real(s.ps.pos)[k] = pts[k];
  for (int k = 0; k < 3; ++k) s.ps.integer(s.ps.gid)[k] = k;
  CellGrid grid(Vec{-0.05, -0.05}, Vec{0.05, 0.05}, 0.021);
  build_neighbor_list(s.ps, grid, s.planes, 0.021, s.nl);
  s.opt.re = 0.021;
  s.opt.scale = 0.01;
  compute_geometry(s.ps, s.nl, s.planes, 0.021, s.st);
  compute_wls(s.nl, s.opt, s.st);
  EXPECT_EQ(s.st.n_fallback, 3);
  for (double g : s.st.grad) EXPECT_TRUE(std::isfinite(g));
  for (double l : s.st.lap) EXPECT_EQ(l, 0.0);
}
