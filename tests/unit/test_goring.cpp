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
