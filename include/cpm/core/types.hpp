#pragma once
#include <array>
#include <cmath>
#include <cstdint>

namespace cpm {

// Spatial dimension. Data structures and operators are written in terms of kDim; 3D needs a
// different Taylor basis (operators/wls.hpp) and cell stencil, not a rewrite.
constexpr int kDim = 2;

using Real = double;
using GlobalId = std::int64_t;
using Vec = std::array<Real, kDim>;

inline Real dot(const Vec& a, const Vec& b) {
  Real s = 0;
  for (int d = 0; d < kDim; ++d) s += a[d] * b[d];
  return s;
}
inline Vec sub(const Vec& a, const Vec& b) {
  Vec r;
  for (int d = 0; d < kDim; ++d) r[d] = a[d] - b[d];
  return r;
}
inline Vec axpy(Real s, const Vec& x, const Vec& y) {  // s*x + y
  Vec r;
  for (int d = 0; d < kDim; ++d) r[d] = s * x[d] + y[d];
  return r;
}
inline Real norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// Particle kinds stored in the "kind" field.
enum class Kind : int { Fluid = 0, Fixed = 1 };

}  // namespace cpm
