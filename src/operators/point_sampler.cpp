#include "cpm/operators/point_sampler.hpp"

#include <cmath>
#include <numeric>

namespace cpm {

void PointSampler::bin(const ParticleStore& ps, const CellGrid& grid) {
  grid_ = &grid;
  const int n = ps.n_total(), nc = grid.n_cells();
  const Real* x = ps.real(ps.pos);
  std::vector<int> cell(n);
  start_.assign(nc + 1, 0);
  for (int j = 0; j < n; ++j) {
    cell[j] = grid.cell_of(&x[(size_t)j * kDim]);
    if (cell[j] >= 0) ++start_[cell[j] + 1];
  }
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  order_.assign(start_[nc], 0);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int j = 0; j < n; ++j)
    if (cell[j] >= 0) order_[fill[cell[j]]++] = j;
}

bool PointSampler::interpolate(const ParticleStore& ps, const Real* xs, Real re, Real scale, Weight wt,
                               const Real* field, int ncomp, Real wet_radius, Real* out) const {
  const int c = grid_->cell_of(xs);
  if (c < 0) return false;
  const Real* x = ps.real(ps.pos);
  const std::int64_t* kind = ps.integer(ps.kind);
  std::vector<int> nb, near;
  grid_->neighbours(c, nb);
  bool wet = false;
  for (int q : nb)
    for (int s = start_[q]; s < start_[q + 1]; ++s) {
      int j = order_[s];
      Real r2 = 0;
      for (int d = 0; d < kDim; ++d) r2 += (x[(size_t)j * kDim + d] - xs[d]) * (x[(size_t)j * kDim + d] - xs[d]);
      if (r2 >= re * re) continue;
      near.push_back(j);
      wet = wet || (kind[j] == (int)Kind::Fluid && r2 < wet_radius * wet_radius);
    }
  if (!wet || near.size() < 3) return false;
  const int T = near.size() >= 8 ? 1 + kTaylor : 1 + kDim;
  std::vector<Real> M(T * T, 0.0), B((size_t)T * ncomp, 0.0), Q(T);
  for (int j : near) {
    Real h[kDim], r = 0;
    for (int d = 0; d < kDim; ++d) {
      h[d] = (x[(size_t)j * kDim + d] - xs[d]) / scale;
      r += h[d] * h[d] * scale * scale;
    }
    Real w = weight_value(wt, std::sqrt(r), re);
    w = w * w;
    Q[0] = 1;
    for (int d = 0; d < kDim; ++d) Q[1 + d] = h[d];
    if (T > 1 + kDim) {
      static_assert(kDim == 2, "second-order sampling basis written for 2D");
      Q[3] = 0.5 * h[0] * h[0];
      Q[4] = h[0] * h[1];
      Q[5] = 0.5 * h[1] * h[1];
    }
    for (int a = 0; a < T; ++a) {
      for (int b = 0; b < T; ++b) M[a * T + b] += w * Q[a] * Q[b];
      for (int k = 0; k < ncomp; ++k) B[(size_t)k * T + a] += w * Q[a] * field[(size_t)j * ncomp + k];
    }
  }
  Real cond;
  if (!cholesky_solve(T, M.data(), B.data(), ncomp, cond) || cond > 1e12) return false;
  for (int k = 0; k < ncomp; ++k) out[k] = B[(size_t)k * T];
  return true;
}

}  // namespace cpm
