#pragma once
#include <cstdint>
#include <vector>

#include "cpm/core/types.hpp"
#include "cpm/neighbor/neighbor_list.hpp"

namespace cpm {

// The fraction of the full collision impulse one step applies: 1 with contact_time = 0 (the
// impulse in one step, Koshizuka's MPS form), min(1, dt / contact_time) otherwise, so that a pair
// that stays in contact over many steps receives the same impulse per second at any step (the
// dashpot d(v_r)/dt = -(1 + e) v_r / contact_time while it approaches).
Real collision_fraction(Real dt, Real contact_time);

// Not collective. Collision impulses between the fluid particles of the list (owned i, owned or
// ghost j, mirror images left out): a pair closer than `limit` whose normal relative velocity
// v_r = (v_j - v_i) . r_hat is negative (approaching) adds
//   dv_i += fraction (1 + restitution) / 2 v_r r_hat
// to dv (n_local * kDim entries, resized and zeroed here); j receives the opposite from its own
// side, so a full-fraction hit turns v_r into -restitution v_r. Returns the contacts counted (each
// pair once from each side it is owned on).
long collision_impulses(const Real* x, const Real* v, const std::int64_t* kind, const NeighborList& nl,
                        Real limit, Real restitution, Real fraction, std::vector<Real>& dv);

}  // namespace cpm
