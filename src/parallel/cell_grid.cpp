#include "cpm/parallel/cell_grid.hpp"

#include <cmath>

namespace cpm {

CellGrid::CellGrid(const Vec& lo_, const Vec& hi_, Real min_cell) : lo(lo_), hi(hi_), h(min_cell) {
  for (int d = 0; d < kDim; ++d) n[d] = std::max(1, (int)std::floor((hi[d] - lo[d]) / min_cell));
  // Stretch nothing: cells stay square with edge h >= min_cell; the box grows to fit.
  for (int d = 0; d < kDim; ++d) {
    if (n[d] * h < hi[d] - lo[d]) ++n[d];
    hi[d] = lo[d] + n[d] * h;
  }
}

int CellGrid::cell_of(const Real* x) const {
  std::array<int, kDim> c;
  for (int d = 0; d < kDim; ++d) {
    if (!(x[d] >= lo[d] && x[d] < hi[d])) return -1;
    c[d] = std::min(n[d] - 1, (int)((x[d] - lo[d]) / h));
  }
  return index(c);
}

std::array<int, kDim> CellGrid::coords(int cell) const {
  std::array<int, kDim> c;
  for (int d = 0; d < kDim; ++d) {
    c[d] = cell % n[d];
    cell /= n[d];
  }
  return c;
}

int CellGrid::index(const std::array<int, kDim>& c) const {
  int idx = 0, stride = 1;
  for (int d = 0; d < kDim; ++d) {
    idx += c[d] * stride;
    stride *= n[d];
  }
  return idx;
}

void CellGrid::neighbours(int cell, std::vector<int>& out) const {
  out.clear();
  auto c = coords(cell);
  static_assert(kDim == 2 || kDim == 3, "cell stencil for 2D and 3D");
  int zlo = (kDim == 3) ? -1 : 0, zhi = (kDim == 3) ? 1 : 0;
  for (int dz = zlo; dz <= zhi; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        std::array<int, kDim> q = c;
        q[0] += dx;
        q[1] += dy;
        if constexpr (kDim == 3) q[2] += dz;
        bool in = true;
        for (int d = 0; d < kDim; ++d) in = in && q[d] >= 0 && q[d] < n[d];
        if (in) out.push_back(index(q));
      }
}

}  // namespace cpm
