#pragma once
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "cpm/core/types.hpp"
#include "cpm/neighbor/mirror_planes.hpp"

namespace cpm {

// Which free-surface particles border only an enclosed void (cpm.enclosed_voids: report).
//
// A single-phase particle model has no air: a particle-free hole that opens inside the water (the
// core of a strong vortex, where the particles are flung outwards) is flagged as free surface by
// the arc method and held at p = 0, the atmosphere's pressure, although nothing connects it to the
// atmosphere. The real pressure there is that of the water around (below it in a vortex core), so
// a p = 0 rim holds the hole open. This finds such holes by connectivity:
//
//  - a background grid of square cells of side L0/2 over the bounding box of the particles, with
//    a margin of four cells all round; a cell is "solid" if its centre lies within 0.8 L0 of a
//    particle (fluid or fixed: a lattice of spacing L0 covers its plane at that radius, a gap of
//    more than 1.6 L0 between two surface particles does not) or behind a mirror wall;
//  - every cell that is not solid and can be reached from the margin through cells that are not
//    solid (4-connected flood fill), or from a cell behind a wall, is "open air"; the rest of the
//    cells that are not solid are enclosed voids (a void against a wall counts as open: water
//    parting from a wall, as at the paddle when it stops, opens a gap that reaches the air along
//    the wall in the flume, though the contact-line particle seals it here; solving its rim as
//    interior blew up the 10 mm flume at the paddle);
//  - a candidate (surface) particle is "enclosed" if a void cell lies within 1.6 L0 of it (0.8 L0
//    plus a cell diagonal: the nearest void cell centre of a rim) and no
//    open-air cell within `reach` (the influence radius) of it.
//
// The occupancy grid is global: each rank marks its owned particles, the bitmaps are OR-reduced,
// and every rank floods the same grid (2D; cells ~ 4 x area / L0^2, one bit each in the
// reduction). Collective.
class EnclosedVoids {
 public:
  // n: owned particles (positions x); candidate[i] != 0: test particle i; enclosed[i] gets 1
  // where it borders only enclosed voids (2 where they are all small, Options::small_area).
  // Returns the global number of enclosed-void cells.
  struct Options {
    double cell = 0.5;        // [L0] side of the occupancy grid's cells
    double small_area = 0.0;  // [L0^2] > 0: a void of at most this area is "small" (enclosed = 2),
                              // also against a wall; a larger one against a wall is open (as with 0)
  };
  long find(MPI_Comm comm, int n, const Real* x, const MirrorPlanes& planes, Real L0, Real reach,
            const std::vector<char>& candidate, std::vector<char>& enclosed, const Options& opt);
  long find(MPI_Comm comm, int n, const Real* x, const MirrorPlanes& planes, Real L0, Real reach,
            const std::vector<char>& candidate, std::vector<char>& enclosed) {
    return find(comm, n, x, planes, L0, reach, candidate, enclosed, Options{});
  }

 private:
  std::vector<std::uint64_t> bits_, glob_;
  std::vector<std::int8_t> state_;  // 0 occupied, 1 void (enclosed), 2 open air, 3 behind a wall
  std::vector<std::int8_t> small_;  // of a void cell (Options::small_area > 0): 1 small void, 2 large
  std::vector<int> stack_;
};

}  // namespace cpm
