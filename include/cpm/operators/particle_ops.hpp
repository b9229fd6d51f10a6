#pragma once
#include <vector>

#include "cpm/operators/wls.hpp"

namespace cpm {

// Particle-number density n_i = sum_{j != i, r_ij < r_e} w_n(r_ij) with the MPS kernel
// w_n = r_e / r - 1, mirrors included (numerics reference, Section 1). Not collective.
void compute_pnd(const NeighborList& nl, const Stencils& st, Real re, std::vector<Real>& pnd);
// The MPS kernel w_n(r) = r_e / r - 1 of the PND, the lattice sums and the MPS Laplacian.
inline Real pnd_kernel(Real r, Real re) { return re / r - 1; }
// The interior value on an ideal square (cubic) lattice of spacing L0: the reference n0.
Real lattice_pnd(Real L0, Real re);
// sum_j r_j^power w_n(r_j) over the same lattice (power 0: n0; power 2: lambda n0 of the MPS
// Laplacian, lambda = sum r^2 w / sum w).
Real lattice_moment(Real L0, Real re, int power);

// Density from particle positions by the Voronoi cell: ratio_i = rho_i / rho0 = L0^2 / A_i with
// A_i the area of i's Voronoi cell among its neighbours within r_e (mirrors and fixed particles
// count), clipped to the square |x - x_i| <= r_e. Unlike the PND, it is exact for any affine
// deformation of a lattice and the cells of a disordered set tile the plane, so disorder biases
// it by nothing on average. Meaningful for particles whose neighbourhood is full (not at the
// free surface). 2D. Not collective.
void compute_voronoi_density(const NeighborList& nl, const Stencils& st, Real L0, Real re,
                             std::vector<Real>& ratio);

// Arc method (Dilts 2000; numerics reference, Section 4). Particle i is on the free surface if
// part of its circle of radius s is covered by no neighbour's circle (mirrors count).
// surface[i] = 1/0; normal gets the unit vector through the middle of the largest open arc
// (outward normal estimate), zero for interior particles. An open arc no wider than min_gap
// [rad] does not count: a particle squeezed between two rows can leave slivers of a fraction of
// a degree open, and p = 0 on such an interior particle drains the pressure of the whole column
// around it. With walls, the wall's own skin covers too: the points of the circle closer than
// walls->skin to a wall (the layer the first particle row stands for, where no free surface can
// be while the water touches the wall). Without it a particle in a corner, half a spacing from
// one wall and 0.9 from the other, leaves a 7 deg arc towards the corner open (the corner image
// lies just beyond 2 s) and flips between surface and interior from step to step. Not collective.
struct ArcWalls {
  const MirrorPlanes* planes = nullptr;
  const Real* x = nullptr;  // particle positions (local particles)
  Real skin = 0;            // [m]
};
void detect_free_surface(const NeighborList& nl, const Stencils& st, Real s,
                         std::vector<char>& surface, std::vector<Real>& normal, Real min_gap = 0,
                         const ArcWalls* walls = nullptr);

// Largest angle [rad] between the directions to consecutive neighbours of i within r (mirrors
// and fixed particles count); 2 pi with no neighbour. An interior particle of a (distorted)
// lattice sees no gap much above pi/4; one on a flat surface sees pi. mid (optional): the unit
// vector through the middle of that gap (an outward normal estimate). Not collective.
Real max_angular_gap(const NeighborList& nl, const Stencils& st, int i, Real r, Real* mid = nullptr);

// Divergence of a vector field given per entry (values at the neighbour or image) and at i:
// div_i = sum_j a_ij . (u_j - u_i). Not collective.
Real divergence_at(const NeighborList& nl, const Stencils& st, int i, const Real* u_entry,
                   const Real* u_i);

// Vorticity dv/dx - du/dy (2D) of the owned particles by the WLS gradient stencils, from real
// neighbours only (ghost velocities must be current). Not collective.
void compute_vorticity(const ParticleStore& ps, const NeighborList& nl, const Stencils& st,
                       std::vector<Real>& w);

}  // namespace cpm
