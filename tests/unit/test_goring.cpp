// Goring piston: the published figures for h = 0.14 m, H = 0.07 m, and velocity and acceleration
// against numerical derivatives of the displacement.
#include <gtest/gtest.h>

#include "cpm/scene/goring.hpp"

using namespace cpm;

TEST(Goring, PaperFigures) {
  GoringPaddle p(0.14, 0.07, 9.81, 0.0);
  EXPECT_NEAR(p.k(), 4.374, 5e-4);
  EXPECT_NEAR(p.celerity(), 1.4353, 5e-4);
  EXPECT_NEAR(p.stroke(), 0.2286, 5e-4);
  EXPECT_NEAR(p.duration(), 1.370, 5e-4);
  double vmax = 0, d, v, a;
  for (double t = 0; t < 1.4; t += 1e-4) {
    p.state(t, d, v, a);
    vmax = std::max(vmax, v);
  }
  EXPECT_NEAR(vmax, 0.478, 1e-3);
  p.state(2.0, d, v, a);
  EXPECT_NEAR(d, p.stroke(), 1e-12);
  EXPECT_EQ(v, 0.0);
}

TEST(Goring, DerivativesMatchFiniteDifferences) {
  for (bool rayleigh : {false, true}) {
    GoringPaddle p(0.14, 0.07, 9.81, 0.3, rayleigh);
    const double e = 1e-6;
    for (double t = 0.35; t < 0.3 + p.duration() - 0.05; t += 0.01) {
      double dm, vm, am, d0, v0, a0, dp, vp, ap;
      p.state(t - e, dm, vm, am);
      p.state(t, d0, v0, a0);
      p.state(t + e, dp, vp, ap);
      EXPECT_NEAR(v0, (dp - dm) / (2 * e), 1e-6) << "t = " << t;
      EXPECT_NEAR(a0, (vp - vm) / (2 * e), 1e-6 * std::max(1.0, std::fabs(a0))) << "t = " << t;
    }
    double d, v, a;
    p.state(0.2, d, v, a);
    EXPECT_EQ(d, 0.0);
  }
}

// Rayleigh's profile: k = sqrt(3H / (4h^2 (h + H))) = 3.571 1/m, so stroke and duration are
// sqrt(1 + H/h) = 1.2247 times Goring's (0.2800 m), and the peak velocity is the same c H/(h + H).
TEST(Goring, RayleighProfile) {
  GoringPaddle g(0.14, 0.07, 9.81, 0.0), r(0.14, 0.07, 9.81, 0.0, true);
  EXPECT_NEAR(r.k(), 3.5714, 1e-3);
  EXPECT_NEAR(r.stroke() / g.stroke(), std::sqrt(1.5), 1e-12);
  EXPECT_NEAR(r.stroke(), 0.2800, 1e-3);
  double vmax = 0, d, v, a;
  for (double t = 0; t < r.duration(); t += 1e-4) {
    r.state(t, d, v, a);
    vmax = std::max(vmax, v);
  }
  EXPECT_NEAR(vmax, r.celerity() * 0.07 / 0.21, 1e-4);
}

// Grimshaw's third-order solitary wave (initial condition of fluid[].initial: solitary): crest
// height, symmetry, the kinematic flux Q(X) = int_0^{h+eta} u dy = c eta that a wave of permanent
// form must carry (independent of how u was written down), and v from continuity.
#include "cpm/scene/initial_waves.hpp"

TEST(Grimshaw, CrestSymmetryAndFlux) {
  const double h = 0.1, g = 9.81;
  for (double H : {0.02, 0.05}) {
    GrimshawSolitary w(h, H, g);
    EXPECT_NEAR(w.eta(0.0), H, 1e-12);
    EXPECT_NEAR(w.eta(0.3), w.eta(-0.3), 1e-14);
    EXPECT_LT(w.eta(3 / w.decay()), 0.02 * H);
    const double eps = H / h;
    EXPECT_NEAR(w.celerity(), std::sqrt(g * h * (1 + eps - eps * eps / 20 - 3 * eps * eps * eps / 70)), 1e-12);
    for (double X : {0.0, 0.5 / w.decay(), 1.0 / w.decay(), 2.0 / w.decay()}) {
      const double top = h + w.eta(X);
      double Q = 0;
      const int n = 400;
      for (int k = 0; k <= n; ++k) Q += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * w.u(X, k * top / n);
      Q *= top / n / 3;
      // Third-order theory: the flux matches c eta to O(eps^4) of c h.
      EXPECT_NEAR(Q, w.celerity() * w.eta(X), 2 * std::pow(eps, 4) * w.celerity() * h) << "H " << H << " X " << X;
    }
  }
}

TEST(Grimshaw, VerticalVelocityFromContinuity) {
  GrimshawSolitary w(0.1, 0.03, 9.81);
  const double X = 0.8 / w.decay(), y = 0.07, e = 1e-4;
  EXPECT_EQ(w.v(X, 0.0), 0.0);
  EXPECT_NEAR(w.v(X, y), -w.v(-X, y), 1e-12);
  EXPECT_GT(w.v(X, y), 0.0);  // water rises ahead of the crest (X > 0: the wave moves in +x)
  const double div = (w.u(X + e, y) - w.u(X - e, y)) / (2 * e) + (w.v(X, y + e) - w.v(X, y - e)) / (2 * e);
  EXPECT_NEAR(div, 0.0, 1e-6);
}

// The particle columns of a block whose top is Grimshaw's wave (fluid[].initial: solitary):
// contiguous from lo to hi, every cell at the rest area L0^2, every column topped by the wave and
// holding the water over it, so the block holds the wave's volume to half a cell; the plain
// lattice (round(height / L0) particles per column of width L0) falls short by the tails below
// L0 / 2 (4 % of the wave at L0 = 5 mm), which this test measures too so that it can fail.
TEST(Grimshaw, WaveColumnsHoldTheWave) {
  const double h = 0.1, H = 0.02, lo = 0.0, hi = 3.0, x0 = 1.0;
  GrimshawSolitary w(h, H, 9.81);
  auto eta = [&](double x) { return w.eta(x - x0); };
  double wave = 0;  // the wave's volume per unit width
  const int n = 300000;
  for (int k = 0; k < n; ++k) wave += eta(lo + (k + 0.5) * (hi - lo) / n) * (hi - lo) / n;
  for (double L0 : {0.02, 0.01, 0.005, 0.0025}) {
    WaveColumns c = wave_columns(lo, hi, h, L0, eta);
    ASSERT_GT(c.x.size(), 10u);
    EXPECT_NEAR(c.x.front() - 0.5 * c.dx.front(), lo, 1e-12);
    EXPECT_NEAR(c.x.back() + 0.5 * c.dx.back(), hi, 1e-12);
    double held = 0, plain = 0, cells = 0;
    for (size_t i = 0; i < c.x.size(); ++i) {
      if (i > 0) EXPECT_NEAR(c.x[i - 1] + 0.5 * c.dx[i - 1], c.x[i] - 0.5 * c.dx[i], 1e-12);
      EXPECT_NEAR(c.dx[i] * c.dy[i], L0 * L0, L0 * L0 * L0 / (hi - lo)) << "L0 " << L0 << " column " << i;
      EXPECT_NEAR(c.ny[i] * c.dy[i], h + eta(c.x[i]), 1e-12);
      EXPECT_EQ(c.ny[i], (int)std::lround((h + eta(c.x[i])) / L0));
      held += c.ny[i] * L0 * L0;
      cells += c.ny[i] * c.dx[i] * c.dy[i];
    }
    const int nx = (int)std::lround((hi - lo) / L0);
    for (int i = 0; i < nx; ++i) plain += std::lround((h + eta(lo + (i + 0.5) * L0)) / L0) * L0 * L0;
    // The cells cover the water (the midpoint rule on each column), and the particles' rest
    // volume differs from it by the scale to [lo, hi]: at most half a still-water column.
    EXPECT_NEAR(cells - h * (hi - lo), wave, 1e-4 * wave) << "L0 " << L0;
    EXPECT_NEAR(held - h * (hi - lo), wave, 0.5 * h * L0) << "L0 " << L0;
    EXPECT_LT(plain - h * (hi - lo), wave - 0.01 * wave) << "L0 " << L0;  // the plain lattice's loss
  }
}
