#pragma once
#include <functional>
#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// Initial free surfaces and velocities of a fluid block (numerics reference, Sections 7 and 9).

// Grimshaw's third-order solitary wave in depth h travelling in +x:
//   alpha = sqrt(3 eps / 4) (1 - 5 eps / 8 + 71 eps^2 / 128),  s = sech(alpha X / h), q = tanh(alpha X / h)
//   c = sqrt(g h) sqrt(1 + eps - eps^2 / 20 - 3 eps^3 / 70)
//   eta / h = eps s^2 - 3/4 eps^2 s^2 q^2 + eps^3 (5/8 s^2 q^2 - 101/80 s^4 q^2)
//   u / sqrt(g h): the third-order series in s and Y = y / h; v from continuity,
//   v(x, y) = -int_0^y du/dx dy' (zero on the bed), by Simpson's rule on a central difference.
// X = x - x_crest (the wave at t = 0).
class GrimshawSolitary {
 public:
  GrimshawSolitary(Real depth, Real height, Real gravity);
  Real eta(Real X) const;
  Real u(Real X, Real y) const;
  Real v(Real X, Real y) const;
  Real celerity() const { return c_; }
  // alpha / h: eta falls to ~1 % of H at |X| = 3 / (alpha / h).
  Real decay() const { return alpha_ / h_; }

 private:
  Real h_, eps_, g_, alpha_, c_;
};

// The particle columns of a water block [lo, hi] in x, `depth` deep, whose top is the wave
// depth + eta(x), every particle at the rest area L0^2 (density ratio 1) and every column holding
// exactly its share of the water. Column i (centre x[i], width dx[i]) holds ny[i] =
// round(col / L0) particles spaced dy[i] = col / ny[i] over its water height col = depth +
// eta(x[i]), so its top is the wave's; its width is L0^2 / dy[i], so each particle's cell
// dx[i] dy[i] is L0^2. Marched from lo (a fixed point on each width: the height is read at the
// column's own centre), then scaled in x to end at hi (the scale differs from 1 by at most
// L0 / (2 (hi - lo))) and each dy[i] taken at the column's final centre. A column where the
// wave is below L0 / 2 is narrower than L0 (it holds depth / L0 particles over depth + eta)
// rather than short of the wave's water, which the plain
// lattice of round(col / L0) particles over a width of L0 was: at the solitary ladder's
// H / h = 0.2 it lost 4.1 % of the wave's volume at L0 = 5 mm and 1.8 % at 2.5 mm (the tails
// below L0 / 2), and the density term then pulled the columns down to the particles' volume.
struct WaveColumns {
  std::vector<Real> x, dx, dy;
  std::vector<int> ny;
};
WaveColumns wave_columns(Real lo, Real hi, Real depth, Real L0, const std::function<Real(Real)>& eta);

// Linear standing wave in depth h: eta = a cos(k (x - x0)) sin(w t), k = 2 pi / wavelength,
// w^2 = g k tanh(k h); its velocity at t = 0 (flat surface), y above the bed:
//   u = -a w sin(k (x - x0)) cosh(k y) / sinh(k h),  v = a w cos(k (x - x0)) sinh(k y) / sinh(k h).
struct CosineSurface {
  Real amplitude = 0, wavelength = 1, x0 = 0, depth = 1, gravity = 9.81;
  Real k() const;
  Real omega() const;
  Real eta(Real x, Real t) const;
  void velocity(Real x, Real y, Real& u, Real& v) const;
};

}  // namespace cpm
