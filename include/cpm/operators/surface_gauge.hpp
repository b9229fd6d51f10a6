#pragma once
#include <mpi.h>

#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// Height of the top of the water at fixed x (wave gauges), from the free-surface particles the
// caller admits (upward-facing, not isolated). For gauge g at x_g: among the admitted particles
// within half_width of x_g in x, the highest one sets y_top; the result is the mean y of those
// within `band` below y_top, weighted 1 - |x - x_g| / half_width. The band leaves out the floor
// of an air void (or a lower layer of an overturned crest) under the top surface, which a plain
// mean would average in; on a single-valued surface with a slope below band / (2 half_width)
// every particle in the window is kept. NaN where no admitted particle lies in the window.
// `points` holds (x, y) pairs of this rank's admitted particles. Collective over comm (two
// reductions of the gauges' size).
void surface_top_heights(const std::vector<Real>& points, const std::vector<Real>& gauge_x, Real half_width,
                         Real band, MPI_Comm comm, std::vector<double>& top);

}  // namespace cpm
