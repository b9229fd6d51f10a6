#include "cpm/operators/enclosed_voids.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

long EnclosedVoids::find(MPI_Comm comm, int n, const Real* x, const MirrorPlanes& planes, Real L0,
                         Real reach, const std::vector<char>& candidate, std::vector<char>& enclosed,
                         const Options& opt) {
  static_assert(kDim == 2, "EnclosedVoids is 2D");
  enclosed.assign((size_t)n, 0);
  // Bounding box of all particles.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], (double)x[(size_t)i * 2 + d]);
      hi[d] = std::max(hi[d], (double)x[(size_t)i * 2 + d]);
    }
  double buf[4] = {-lo[0], -lo[1], hi[0], hi[1]}, gbuf[4];
  MPI_Allreduce(buf, gbuf, 4, MPI_DOUBLE, MPI_MAX, comm);
  if (gbuf[2] < -gbuf[0]) return 0;  // no particles anywhere
  const double c = opt.cell * L0, r_occ = 0.8 * L0, r_near = 1.6 * L0;
  const int margin = 4;
  const double x0 = -gbuf[0] - margin * c, y0 = -gbuf[1] - margin * c;
  const int nx = (int)std::ceil((gbuf[2] + margin * c - x0) / c) + 1;
  const int ny = (int)std::ceil((gbuf[3] + margin * c - y0) / c) + 1;
  const size_t ncell = (size_t)nx * ny, nword = (ncell + 63) / 64;
  bits_.assign(nword, 0);
  auto cell_x = [&](int ix) { return x0 + (ix + 0.5) * c; };
  auto cell_y = [&](int iy) { return y0 + (iy + 0.5) * c; };
  const int span = (int)std::ceil(r_occ / c) + 1;
  for (int i = 0; i < n; ++i) {
    const double px = x[(size_t)i * 2], py = x[(size_t)i * 2 + 1];
    const int cx = (int)std::floor((px - x0) / c), cy = (int)std::floor((py - y0) / c);
    for (int iy = std::max(0, cy - span); iy <= std::min(ny - 1, cy + span); ++iy)
      for (int ix = std::max(0, cx - span); ix <= std::min(nx - 1, cx + span); ++ix) {
        const double dx = cell_x(ix) - px, dy = cell_y(iy) - py;
        if (dx * dx + dy * dy > r_occ * r_occ) continue;
        const size_t k = (size_t)iy * nx + ix;
        bits_[k >> 6] |= std::uint64_t(1) << (k & 63);
      }
  }
  glob_.resize(nword);
  MPI_Allreduce(bits_.data(), glob_.data(), (int)nword, MPI_UINT64_T, MPI_BOR, comm);
  // Solid: occupied (0), or behind a wall (3; every rank decides the same from the same planes).
  state_.assign(ncell, 1);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const size_t k = (size_t)iy * nx + ix;
      bool solid = (glob_[k >> 6] >> (k & 63)) & 1;
      const Real pc[2] = {cell_x(ix), cell_y(iy)};
      if (solid) {
        state_[k] = 0;
        continue;
      }
      for (int b = 0; b < planes.size(); ++b)
        if (planes.distance(b, pc) < 0) state_[k] = 3;
    }
  // Flood the open air from the margin (the outermost ring of cells).
  stack_.clear();
  auto seed = [&](int ix, int iy) {
    const size_t k = (size_t)iy * nx + ix;
    if (state_[k] == 1) {
      state_[k] = 2;
      stack_.push_back((int)k);
    }
  };
  auto seed_around = [&](int ix, int iy) {  // the four edge neighbours
    if (ix > 0) seed(ix - 1, iy);
    if (ix < nx - 1) seed(ix + 1, iy);
    if (iy > 0) seed(ix, iy - 1);
    if (iy < ny - 1) seed(ix, iy + 1);
  };
  for (int ix = 0; ix < nx; ++ix) {
    seed(ix, 0);
    seed(ix, ny - 1);
  }
  for (int iy = 0; iy < ny; ++iy) {
    seed(0, iy);
    seed(nx - 1, iy);
  }
  auto flood = [&] {
    while (!stack_.empty()) {
      const int k = stack_.back();
      stack_.pop_back();
      seed_around(k % nx, k / nx);
    }
  };
  const double small_cells = opt.small_area * L0 * L0 / (c * c);
  // A void against a wall counts as open: water parting from a wall (the paddle at the end of its
  // stroke) opens a gap that reaches the air along the wall, however the contact line seals it here.
  // With opt.small_area > 0 only a void larger than that does: a hole of a few particles' size
  // opened by disorder beside the bed is a hole in the water, not a gap along the wall.
  if (small_cells <= 0) {
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix)
        if (state_[(size_t)iy * nx + ix] == 3) seed_around(ix, iy);
  }
  flood();
  // The voids left, each labelled by its 4-connected component (small_: at most small_cells).
  small_.assign(ncell, 0);
  if (small_cells > 0) {
    std::vector<int> comp;
    for (size_t k0 = 0; k0 < ncell; ++k0) {
      if (state_[k0] != 1 || small_[k0]) continue;
      comp.clear();
      comp.push_back((int)k0);
      small_[k0] = 1;
      bool wall = false;
      for (size_t q = 0; q < comp.size(); ++q) {
        const int k = comp[q], ix = k % nx, iy = k / nx;
        const int nb[4][2] = {{ix - 1, iy}, {ix + 1, iy}, {ix, iy - 1}, {ix, iy + 1}};
        for (auto& b : nb) {
          if (b[0] < 0 || b[0] >= nx || b[1] < 0 || b[1] >= ny) continue;
          const size_t kb = (size_t)b[1] * nx + b[0];
          if (state_[kb] == 3) wall = true;
          if (state_[kb] == 1 && !small_[kb]) {
            small_[kb] = 1;
            comp.push_back((int)kb);
          }
        }
      }
      const bool small = (double)comp.size() <= small_cells;
      for (int k : comp) small_[k] = small ? 1 : 2;
      if (wall && !small) {  // a large void against a wall: open, as without small_area
        for (int k : comp) seed(k % nx, k / nx);
        flood();
      }
    }
  }
  long voids = 0;
  for (size_t k = 0; k < ncell; ++k) voids += state_[k] == 1;
  if (voids == 0) return 0;
  const int reach_span = (int)std::ceil(reach / c) + 1;
  for (int i = 0; i < n; ++i) {
    if (!candidate[(size_t)i]) continue;
    const double px = x[(size_t)i * 2], py = x[(size_t)i * 2 + 1];
    const int cx = (int)std::floor((px - x0) / c), cy = (int)std::floor((py - y0) / c);
    bool near_void = false, open = false, near_large = false;
    for (int iy = std::max(0, cy - reach_span); iy <= std::min(ny - 1, cy + reach_span) && !open; ++iy)
      for (int ix = std::max(0, cx - reach_span); ix <= std::min(nx - 1, cx + reach_span); ++ix) {
        const int s = state_[(size_t)iy * nx + ix];
        if (s == 0 || s == 3) continue;
        const double dx = cell_x(ix) - px, dy = cell_y(iy) - py, r2 = dx * dx + dy * dy;
        if (s == 2 && r2 <= reach * reach) {
          open = true;
          break;
        }
        if (s == 1 && r2 <= r_near * r_near) {
          near_void = true;
          near_large = near_large || small_[(size_t)iy * nx + ix] != 1;
        }
      }
    enclosed[(size_t)i] = near_void && !open ? (near_large ? 1 : 2) : 0;
  }
  return voids;
}

}  // namespace cpm
