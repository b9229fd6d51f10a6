#include "cpm/operators/particle_collision.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

Real collision_fraction(Real dt, Real contact_time) {
  return contact_time > 0 ? std::min<Real>(1, dt / contact_time) : 1;
}

long collision_impulses(const Real* x, const Real* v, const std::int64_t* kind, const NeighborList& nl,
                        Real limit, Real restitution, Real fraction, std::vector<Real>& dv) {
  const int n = nl.n_local();
  dv.assign((size_t)n * kDim, 0.0);
  const Real c = 0.5 * fraction * (1 + restitution);
  long hits = 0;
  for (int i = 0; i < n; ++i) {
    if (kind[i] != (int)Kind::Fluid) continue;
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      const int j = nl.index[e];
      if (nl.mask[e] || kind[j] != (int)Kind::Fluid) continue;
      Real r[kDim], r2 = 0, vr = 0;
      for (int d = 0; d < kDim; ++d) {
        r[d] = x[(size_t)j * kDim + d] - x[(size_t)i * kDim + d];
        r2 += r[d] * r[d];
      }
      if (r2 >= limit * limit || r2 <= 0) continue;
      const Real rn = std::sqrt(r2);
      for (int d = 0; d < kDim; ++d) vr += (v[(size_t)j * kDim + d] - v[(size_t)i * kDim + d]) * r[d] / rn;
      if (vr >= 0) continue;  // already separating
      ++hits;
      for (int d = 0; d < kDim; ++d) dv[(size_t)i * kDim + d] += c * vr * r[d] / rn;
    }
  }
  return hits;
}

}  // namespace cpm
