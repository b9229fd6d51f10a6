#pragma once
#include <array>
#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// Uniform background grid of square cells over the domain box. Cells are the unit of
// decomposition (METIS partitions the cell graph) and of neighbour search.
struct CellGrid {
  Vec lo{}, hi{};
  Real h = 0;                  // cell edge, >= cutoff
  std::array<int, kDim> n{};   // cells per direction

  CellGrid() = default;
  CellGrid(const Vec& lo, const Vec& hi, Real min_cell);

  int n_cells() const {
    int c = 1;
    for (int d = 0; d < kDim; ++d) c *= n[d];
    return c;
  }
  // -1 when the position lies outside the box.
  int cell_of(const Real* x) const;
  std::array<int, kDim> coords(int cell) const;
  int index(const std::array<int, kDim>& c) const;
  // The cell and its 3^kDim - 1 neighbours that lie inside the grid.
  void neighbours(int cell, std::vector<int>& out) const;
};

}  // namespace cpm
