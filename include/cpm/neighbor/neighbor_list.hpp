#pragma once
#include <cstdint>
#include <vector>

#include "cpm/neighbor/mirror_planes.hpp"
#include "cpm/parallel/cell_grid.hpp"
#include "cpm/particles/particle_store.hpp"

namespace cpm {

// Verlet neighbour list of the owned particles over owned, ghost and mirror particles, built
// with a cell list at cutoff = r_e + skin and reused until some particle has moved more than
// skin / 2. Entry (j, mask): source particle j (owned or ghost), mirrored across the planes in
// mask (0 = the particle itself). The particle's own mirrors appear as (i, mask != 0). Entries of
// each particle are sorted by (global id, mask), so sums run in the same order at any rank count.
struct NeighborList {
  std::vector<int> offset;  // n_local + 1
  std::vector<int> index;
  std::vector<ImageMask> mask;
  Real cutoff = 0;

  int n_local() const { return (int)offset.size() - 1; }
  int count(int i) const { return offset[i + 1] - offset[i]; }
  long n_entries() const { return (long)index.size(); }
};

// Not collective. Builds the list from the store's current positions (owned + ghosts).
void build_neighbor_list(const ParticleStore& ps, const CellGrid& grid, const MirrorPlanes& planes,
                         Real cutoff, NeighborList& out);

// Not collective. O(N^2) reference (tests only): same entries, same order.
void build_neighbor_list_brute(const ParticleStore& ps, const MirrorPlanes& planes, Real cutoff,
                               NeighborList& out);

}  // namespace cpm
