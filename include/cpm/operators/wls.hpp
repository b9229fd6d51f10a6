#pragma once
#include <string>
#include <vector>

#include "cpm/bc/walls.hpp"
#include "cpm/neighbor/neighbor_list.hpp"

namespace cpm {

// Weighted least squares on the second-order Taylor series (numerics reference, Section 2;
// Ren et al. 2019, Eqs. 11-12). For particle i and neighbours j within r_e:
//   M_i = sum_j w_j^2 P_j P_j^T,   D = M_i^-1 sum_j w_j^2 P_j (f_j - f_i)
// with P_j = [h, k, h^2/2, hk, k^2/2] of offsets scaled by L0. Every derivative is a stencil on
// differences: df/dx|_i = sum_j a_ij (f_j - f_i), lap f|_i = sum_j c_ij (f_j - f_i).
enum class Weight { One, Quadratic, Lsmps, Mps };
Weight parse_weight(const std::string& s);  // "one", "quadratic", "lsmps", "mps"
Real weight_value(Weight w, Real r, Real re);

// Number of unknowns of the second-order Taylor basis in kDim dimensions (5 in 2D, 9 in 3D).
constexpr int kTaylor = kDim == 2 ? 5 : 9;

struct WlsOptions {
  Real re = 0;       // influence radius
  Real scale = 0;    // offset scaling (L0)
  Weight weight = Weight::Quadratic;
  Real max_condition = 1e10;  // above this the second-order fit is refused (fallback)
  Real max_condition_first = 1e4;  // the same for the first-order (fallback) gradient
  int min_neighbors = kTaylor;
};

// Per-entry geometry and stencil coefficients for the owned particles of a neighbour list, at
// the current positions. Entries at distance >= r_e have zero coefficients and valid = 0.
struct Stencils {
  std::vector<Real> dx;     // n_entries * kDim : x_j' - x_i (j' the neighbour or its image)
  std::vector<Real> r;      // n_entries
  std::vector<char> valid;  // r < r_e
  std::vector<Real> grad;   // n_entries * kDim : second-order gradient a_ij
  std::vector<Real> lap;    // n_entries        : Laplacian c_ij
  std::vector<Real> grad1;  // n_entries * kDim : first-order gradient (surface particles)
  std::vector<char> fallback;  // per particle: second-order fit refused (too few / degenerate)
  std::vector<int> n_valid;    // per particle: neighbours within r_e
  long n_fallback = 0;
};

// Not collective. Fills geometry (positions of owned, ghosts and images) for all entries.
void compute_geometry(const ParticleStore& ps, const NeighborList& nl, const MirrorPlanes& planes,
                      Real re, Stencils& st);
// Not collective. Fills the WLS coefficients from the geometry.
void compute_wls(const NeighborList& nl, const WlsOptions& opt, Stencils& st);

// Solves the SPD system A x = b (n x n, row-major) by Cholesky in place. Returns false if A is
// not numerically positive definite; cond_estimate gets (max pivot / min pivot)^2.
bool cholesky_solve(int n, Real* A, Real* b, int nrhs, Real& cond_estimate);

}  // namespace cpm
