// The k-epsilon closure's point-implicit sources (src/scene/k_epsilon.cpp) against the two
// homogeneous flows whose k-epsilon solution is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "cpm/scene/k_epsilon.hpp"

using namespace cpm;

namespace {
// Decaying homogeneous turbulence (P = 0): dk/dt = -eps, deps/dt = -C2 eps^2 / k, so
// k(t) = k0 (1 + (C2 - 1) t / tau0)^(-1 / (C2 - 1)), tau0 = k0 / eps0.
double decay_error(double dt) {
  KEpsilonConstants c;
  const double k0 = 1e-4, e0 = 1e-3, T = 1.0;
  double k = k0, e = e0;
  const int n = (int)std::lround(T / dt);
  for (int s = 0; s < n; ++s) k_epsilon_sources(k, e, 0.0, dt, c);
  const double want = k0 * std::pow(1 + (c.c2 - 1) * T * e0 / k0, -1 / (c.c2 - 1));
  return k / want - 1;
}
}  // namespace

TEST(KEpsilon, DecayMatchesClosedFormAtFirstOrder) {
  const double e1 = decay_error(1e-3), e2 = decay_error(5e-4), e3 = decay_error(2.5e-4);
  EXPECT_LT(std::abs(e1), 0.01);
  // First order in dt: the error halves with the step.
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);
  EXPECT_NEAR(e2 / e3, 2.0, 0.1);
}

// Homogeneous shear, du/dy = G (|S| = |w| = G): nu_t = C_mu k^2 / eps while Durbin's bound does
// not act, P = nu_t G^2. eps / (k G) tends to sqrt(C_mu (C1 - 1) / (C2 - 1)), i.e.
// P / eps = (C2 - 1) / (C1 - 1) = 2.09, while k grows exponentially.
TEST(KEpsilon, HomogeneousShearReachesTheEquilibriumRatio) {
  KEpsilonConstants c;
  c.alpha = 0;  // the bound off: the classical model's fixed point
  const double G = 10.0, dt = 1e-4;
  double k = 1e-6, e = 1e-6;
  for (int s = 0; s < 100000; ++s) {
    const double nut = k_epsilon_nut(k, e, G, c);
    k_epsilon_sources(k, e, nut * G * G, dt, c);
  }
  const double nut = k_epsilon_nut(k, e, G, c);
  EXPECT_NEAR(nut * G * G / e, (c.c2 - 1) / (c.c1 - 1), 0.01);
  EXPECT_GT(k, 1e-3);
}

// Durbin's bound: nu_t <= alpha sqrt(2) k / (sqrt(6) |S|) whatever eps.
TEST(KEpsilon, DurbinBoundsTheEddyViscosity) {
  KEpsilonConstants c;
  const double k = 1e-2, S = 1000.0;
  const double bound = c.alpha * std::sqrt(2.0) * k / (std::sqrt(6.0) * S);
  EXPECT_NEAR(k_epsilon_nut(k, 1e-12, S, c), bound, 1e-12);
  EXPECT_NEAR(k_epsilon_nut(k, 1.0, 0.0, c), c.c_mu * k * k, 1e-15);
}

TEST(KEpsilon, SourcesKeepKAndEpsPositive) {
  KEpsilonConstants c;
  double k = 1e-8, e = 10.0;
  for (int s = 0; s < 100; ++s) k_epsilon_sources(k, e, 0.0, 0.1, c);
  EXPECT_GT(k, 0.0);
  EXPECT_GT(e, 0.0);
}
