// The collision kernel (operators/particle_collision.hpp): a full hit turns the normal relative
// velocity v_r into -e v_r and leaves the tangential part alone; separating pairs, pairs beyond
// the contact distance, mirror images and fixed particles are left out. With a contact time the
// impulse per second on a pair kept approaching (the flume's persistent contacts, whose v_r the
// projection restores every step) does not depend on the step, where the per-step form doubles
// it when the step is halved; and an isolated impact converges, at first order in dt, to the
// dashpot's exp(-(1 + e) t / contact_time).
#include <gtest/gtest.h>

#include <cmath>

#include "cpm/operators/particle_collision.hpp"

using namespace cpm;

namespace {
const Real L0 = 0.005, kLimit = 0.6 * L0;

// Two fluid particles, each the other's neighbour; pair offset along a unit direction n.
struct Pair {
  std::vector<Real> x, v;
  std::vector<std::int64_t> kind{(int)Kind::Fluid, (int)Kind::Fluid};
  NeighborList nl;
  Pair(Real sep, Real nx, Real ny) {
    x = {0, 0, sep * nx, sep * ny};
    v = {0, 0, 0, 0};
    nl.offset = {0, 1, 2};
    nl.index = {1, 0};
    nl.mask = {0, 0};
    nl.cutoff = 3 * L0;
  }
  // v_r = (v_1 - v_0) . r_hat
  Real vr() const {
    Real r[2] = {x[2] - x[0], x[3] - x[1]}, rn = std::hypot(r[0], r[1]);
    return ((v[2] - v[0]) * r[0] + (v[3] - v[1]) * r[1]) / rn;
  }
  long hit(Real e, Real fraction) {
    std::vector<Real> dv;
    long n = collision_impulses(x.data(), v.data(), kind.data(), nl, kLimit, e, fraction, dv);
    for (size_t k = 0; k < v.size(); ++k) v[k] += dv[k];
    return n;
  }
};
}  // namespace

TEST(Collision, FullHitRestitution) {
  for (Real e : {0.0, 0.2, 1.0}) {
    const Real c = std::cos(0.3), s = std::sin(0.3);
    Pair p(0.5 * L0, c, s);
    // approaching at 0.4 m/s along the line of centres, plus a tangential 0.1 m/s on particle 1
    p.v = {0.2 * c, 0.2 * s, -0.2 * c - 0.1 * s, -0.2 * s + 0.1 * c};
    const Real vr0 = p.vr();
    ASSERT_NEAR(vr0, -0.4, 1e-12);
    const Real t0 = -(p.v[2] - p.v[0]) * s + (p.v[3] - p.v[1]) * c;
    EXPECT_EQ(p.hit(e, 1.0), 2);
    EXPECT_NEAR(p.vr(), -e * vr0, 1e-12);
    EXPECT_NEAR(-(p.v[2] - p.v[0]) * s + (p.v[3] - p.v[1]) * c, t0, 1e-12);
    EXPECT_NEAR(p.v[0] + p.v[2], 0.2 * c - 0.2 * c - 0.1 * s, 1e-12);  // momentum kept
  }
}

TEST(Collision, LeftOut) {
  {  // separating
    Pair p(0.5 * L0, 1, 0);
    p.v = {-0.1, 0, 0.1, 0};
    EXPECT_EQ(p.hit(0.2, 1.0), 0);
    EXPECT_EQ(p.v[0], -0.1);
  }
  {  // beyond the contact distance
    Pair p(0.61 * L0, 1, 0);
    p.v = {0.1, 0, -0.1, 0};
    EXPECT_EQ(p.hit(0.2, 1.0), 0);
    EXPECT_EQ(p.v[0], 0.1);
  }
  {  // a mirror image
    Pair p(0.5 * L0, 1, 0);
    p.v = {0.1, 0, -0.1, 0};
    p.nl.mask = {1, 1};
    EXPECT_EQ(p.hit(0.2, 1.0), 0);
  }
  {  // a fixed particle
    Pair p(0.5 * L0, 1, 0);
    p.v = {0.1, 0, -0.1, 0};
    p.kind[1] = (int)Kind::Fixed;
    EXPECT_EQ(p.hit(0.2, 1.0), 0);
    EXPECT_EQ(p.v[0], 0.1);
  }
}

TEST(Collision, Fraction) {
  EXPECT_EQ(collision_fraction(1e-3, 0), 1.0);
  EXPECT_DOUBLE_EQ(collision_fraction(1e-3, 2e-3), 0.5);
  EXPECT_EQ(collision_fraction(2e-3, 1e-3), 1.0);
}

// A pair whose approach the flow restores every step (v_r = -w before each collision): the
// impulse per second.
static Real impulse_rate(Real dt, Real tau, Real e, Real T) {
  Real sum = 0;
  const int n = (int)std::lround(T / dt);
  for (int k = 0; k < n; ++k) {
    Pair p(0.5 * L0, 1, 0);
    p.v = {0.05, 0, -0.05, 0};
    p.hit(e, collision_fraction(dt, tau));
    sum += std::fabs(p.v[0] - 0.05);
  }
  return sum / T;
}

TEST(Collision, RateDoesNotDependOnStep) {
  const Real tau = 1e-3, T = 0.1;
  const Real r1 = impulse_rate(tau / 2, tau, 0.2, T), r2 = impulse_rate(tau / 4, tau, 0.2, T);
  EXPECT_NEAR(r2 / r1, 1.0, 1e-9);
  // dashpot: each particle gets (1 + e)/2 w / tau per second
  EXPECT_NEAR(r1, 0.5 * 1.2 * 0.1 / tau, 1e-9 * r1);
  // the per-step form doubles with the step halved
  const Real s1 = impulse_rate(tau / 2, 0, 0.2, T), s2 = impulse_rate(tau / 4, 0, 0.2, T);
  EXPECT_NEAR(s2 / s1, 2.0, 1e-9);
}

// An isolated impact: v_r(t = tau) against exp(-(1 + e)), error halving with the step.
static Real impact_error(Real dt, Real tau, Real e) {
  Pair p(0.5 * L0, 1, 0);
  p.v = {0.1, 0, -0.1, 0};
  const int n = (int)std::lround(tau / dt);
  for (int k = 0; k < n; ++k) p.hit(e, collision_fraction(dt, tau));
  return std::fabs(p.vr() / -0.2 - std::exp(-(1 + e)));
}

TEST(Collision, ImpactConvergesToDashpot) {
  const Real tau = 1e-3, e = 0.2;
  const Real e1 = impact_error(tau / 50, tau, e), e2 = impact_error(tau / 100, tau, e);
  EXPECT_LT(e2, 0.01);
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);
}
