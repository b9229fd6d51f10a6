#pragma once
#include <vector>

#include "cpm/operators/wls.hpp"

namespace cpm {

// Values of particle fields at arbitrary points (velocity sections, pressure probes) by weighted
// least squares on the second-order Taylor series with a constant term,
//   min sum_j w_j^2 (f0 + P_j . D - f_j)^2,
// falling back to first order with fewer than 8 neighbours. Not collective: the caller evaluates
// a point on the rank owning its cell, where owned + ghost particles cover r_e around it.
class PointSampler {
 public:
  // Bins the owned and ghost particles into the grid's cells.
  void bin(const ParticleStore& ps, const CellGrid& grid);
  // Interpolates ncomp components of `field` at x from particles within re. wet_radius: the
  // point counts as wet only with a fluid particle closer than this. Returns false if dry or
  // with fewer than 3 neighbours.
  bool interpolate(const ParticleStore& ps, const Real* x, Real re, Real scale, Weight w,
                   const Real* field, int ncomp, Real wet_radius, Real* out) const;

 private:
  const CellGrid* grid_ = nullptr;
  std::vector<int> start_, order_;
};

}  // namespace cpm
