#include "cpm/scene/initial_waves.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

GrimshawSolitary::GrimshawSolitary(Real depth, Real height, Real gravity)
    : h_(depth), eps_(height / depth), g_(gravity) {
  const Real e = eps_;
  alpha_ = std::sqrt(0.75 * e) * (1 - 5 * e / 8 + 71 * e * e / 128);
  c_ = std::sqrt(g_ * h_) * std::sqrt(1 + e - e * e / 20 - 3 * e * e * e / 70);
}

Real GrimshawSolitary::eta(Real X) const {
  const Real a = alpha_ * X / h_, s = 1 / std::cosh(a), q = std::tanh(a), e = eps_;
  const Real s2 = s * s, q2 = q * q;
  return h_ * (e * s2 - 0.75 * e * e * s2 * q2 + e * e * e * (0.625 * s2 * q2 - 101.0 / 80.0 * s2 * s2 * q2));
}

Real GrimshawSolitary::u(Real X, Real y) const {
  const Real a = alpha_ * X / h_, s = 1 / std::cosh(a), e = eps_, Y = y / h_;
  const Real s2 = s * s, s4 = s2 * s2, s6 = s4 * s2, Y2 = Y * Y, Y4 = Y2 * Y2;
  const Real o1 = s2;
  const Real o2 = s2 / 4 - s4 + Y2 * (-1.5 * s2 + 2.25 * s4);
  const Real o3 = -19.0 / 40 * s2 - s4 / 5 + 1.2 * s6 + Y2 * (1.5 * s2 + 3.75 * s4 - 7.5 * s6) +
                  Y4 * (0.375 * s2 - 45.0 / 16 * s4 + 45.0 / 16 * s6);
  return std::sqrt(g_ * h_) * (e * o1 + e * e * o2 + e * e * e * o3);
}

Real GrimshawSolitary::v(Real X, Real y) const {
  if (y <= 0) return 0;
  const int n = 32;  // Simpson intervals (even)
  const Real dx = 1e-4 * h_, dy = y / n;
  Real sum = 0;
  for (int k = 0; k <= n; ++k) {
    const Real yk = k * dy;
    const Real dudx = (u(X + dx, yk) - u(X - dx, yk)) / (2 * dx);
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * dudx;
  }
  return -sum * dy / 3;
}

WaveColumns wave_columns(Real lo, Real hi, Real depth, Real L0, const std::function<Real(Real)>& eta) {
  WaveColumns c;
  Real x = lo;
  for (;;) {
    Real dx = L0, col = depth;
    int ny = 1;
    for (int it = 0; it < 6; ++it) {  // width from the height at the column's centre
      col = depth + eta(x + 0.5 * dx);
      ny = std::max(1, (int)std::lround(col / L0));
      dx = L0 * L0 * ny / col;
    }
    // The last column is the one whose far edge lies nearest hi.
    if (!c.x.empty() && x + dx - hi > hi - x) break;
    c.x.push_back(x + 0.5 * dx);
    c.dx.push_back(dx);
    c.dy.push_back(col / ny);
    c.ny.push_back(ny);
    x += dx;
    if (x >= hi) break;
  }
  const Real s = (hi - lo) / (x - lo);
  for (size_t i = 0; i < c.x.size(); ++i) {
    c.x[i] = lo + (c.x[i] - lo) * s;
    c.dx[i] *= s;
    c.dy[i] = (depth + eta(c.x[i])) / c.ny[i];  // the top at the wave where the column now stands
  }
  return c;
}

Real CosineSurface::k() const { return 2 * M_PI / wavelength; }
Real CosineSurface::omega() const { return std::sqrt(gravity * k() * std::tanh(k() * depth)); }
Real CosineSurface::eta(Real x, Real t) const { return amplitude * std::cos(k() * (x - x0)) * std::sin(omega() * t); }
void CosineSurface::velocity(Real x, Real y, Real& u, Real& v) const {
  const Real kk = k(), aw = amplitude * omega() / std::sinh(kk * depth);
  u = -aw * std::sin(kk * (x - x0)) * std::cosh(kk * y);
  v = aw * std::cos(kk * (x - x0)) * std::sinh(kk * y);
}

}  // namespace cpm
