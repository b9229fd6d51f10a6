#pragma once
#include <mpi.h>

#include <vector>

#include "cpm/parallel/cell_grid.hpp"

namespace cpm {

// Ownership of cells by ranks: METIS k-way partition of the cell adjacency graph, vertex weight
// from particle counts, fixed seed (so a run is reproducible). Every rank holds the whole
// cell -> rank map (fine for 2D flumes; a distributed map is the 3D upgrade path).
class Decomposition {
 public:
  // Collective. counts_local[c] = owned particles of this rank in cell c.
  void partition(const CellGrid& grid, const std::vector<int>& counts_local, MPI_Comm comm);
  int owner(int cell) const { return owner_[cell]; }
  const std::vector<int>& owners() const { return owner_; }
  // Ranks (other than me) that own a cell adjacent to one of mine; symmetric by construction.
  const std::vector<int>& neighbour_ranks() const { return neighbours_; }
  int n_partitions() const { return n_parts_; }

 private:
  std::vector<int> owner_;
  std::vector<int> neighbours_;
  int n_parts_ = 1;
};

}  // namespace cpm
