#include "cpm/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <numeric>

namespace cpm {
namespace {

struct Entry {
  std::int64_t gid;
  ImageMask mask;
  int index;
  bool operator<(const Entry& o) const { return gid != o.gid ? gid < o.gid : mask < o.mask; }
};

inline Real dist2(const Real* a, const Real* b) {
  Real s = 0;
  for (int d = 0; d < kDim; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return s;
}

// Candidate j for particle i: j itself (unless j == i) and j's mirrors.
inline void consider(int i, int j, const Real* x, const std::int64_t* gid, const MirrorPlanes& planes,
                     Real cut2, const std::vector<std::vector<ImageMask>>& masks,
                     std::vector<Entry>& row) {
  const Real* xi = &x[(size_t)i * kDim];
  const Real* xj = &x[(size_t)j * kDim];
  if (j != i && dist2(xi, xj) < cut2) row.push_back({gid[j], 0, j});
  Real img[kDim];
  for (ImageMask m : masks[j]) {
    planes.reflect(m, xj, img);
    if (dist2(xi, img) < cut2) row.push_back({gid[j], m, j});
  }
}

void finish_row(std::vector<Entry>& row, NeighborList& out) {
  std::sort(row.begin(), row.end());
  for (auto& e : row) {
    out.index.push_back(e.index);
    out.mask.push_back(e.mask);
  }
  out.offset.push_back((int)out.index.size());
}

void mirror_masks(const ParticleStore& ps, const MirrorPlanes& planes, Real cutoff,
                  std::vector<std::vector<ImageMask>>& masks) {
  const int n = ps.n_total();
  masks.assign(n, {});
  const Real* x = ps.real(ps.pos);
  for (int j = 0; j < n; ++j) planes.candidate_masks(&x[(size_t)j * kDim], cutoff, masks[j]);
}

}  // namespace

void build_neighbor_list(const ParticleStore& ps, const CellGrid& grid, const MirrorPlanes& planes,
                         Real cutoff, NeighborList& out) {
  const int n = ps.n_total(), nl = ps.n_local();
  const Real* x = ps.real(ps.pos);
  const std::int64_t* gid = ps.integer(ps.gid);
  // Counting sort of all particles (owned + ghost) into cells.
  const int nc = grid.n_cells();
  std::vector<int> cell(n), start(nc + 1, 0), order(n);
  for (int j = 0; j < n; ++j) {
    cell[j] = grid.cell_of(&x[(size_t)j * kDim]);
    if (cell[j] >= 0) ++start[cell[j] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int j = 0; j < n; ++j)
    if (cell[j] >= 0) order[fill[cell[j]]++] = j;
  std::vector<std::vector<ImageMask>> masks;
  mirror_masks(ps, planes, cutoff, masks);

  out.cutoff = cutoff;
  out.offset.assign(1, 0);
  out.index.clear();
  out.mask.clear();
  const Real cut2 = cutoff * cutoff;
  std::vector<int> nb;
  std::vector<Entry> row;
  for (int i = 0; i < nl; ++i) {
    row.clear();
    if (cell[i] >= 0) {
      grid.neighbours(cell[i], nb);
      for (int q : nb)
        for (int s = start[q]; s < start[q + 1]; ++s) consider(i, order[s], x, gid, planes, cut2, masks, row);
    }
    finish_row(row, out);
  }
}

void build_neighbor_list_brute(const ParticleStore& ps, const MirrorPlanes& planes, Real cutoff,
                               NeighborList& out) {
  const int n = ps.n_total(), nl = ps.n_local();
  const Real* x = ps.real(ps.pos);
  const std::int64_t* gid = ps.integer(ps.gid);
  std::vector<std::vector<ImageMask>> masks;
  mirror_masks(ps, planes, cutoff, masks);
  out.cutoff = cutoff;
  out.offset.assign(1, 0);
  out.index.clear();
  out.mask.clear();
  std::vector<Entry> row;
  for (int i = 0; i < nl; ++i) {
    row.clear();
    for (int j = 0; j < n; ++j) consider(i, j, x, gid, planes, cutoff * cutoff, masks, row);
    finish_row(row, out);
  }
}

}  // namespace cpm
