#pragma once
#include <vector>

#include "cpm/core/types.hpp"
#include "cpm/operators/wls.hpp"
#include "cpm/particles/particle_store.hpp"

namespace cpm {

class Config;
class Json;
class Simulation;

// The standard k-epsilon model (Launder & Spalding 1974) with its standard constants, as the
// eddy viscosity of parts.viscosity (`k_epsilon:`): a closure with no constant of the flow to
// choose, unlike Prandtl's mixing length l. Per fluid particle (Lagrangian, so D/Dt is d/dt):
//   dk/dt   = div((nu + nu_t / sigma_k) grad k)   + P_k - eps
//   deps/dt = div((nu + nu_t / sigma_e) grad eps) + (eps / k) (C1 P_k - C2 eps)
//   nu_t = C_mu k T,  T = min(k / eps, alpha / (sqrt(6) C_mu |S|/sqrt(2)))
// P_k = nu_t |S| |w| (Kato & Launder 1993): zero in irrotational flow, where the classical
// nu_t |S|^2 makes turbulence in the strain under a wave that does not break (the remedy that
// session 45's `rate: vorticity` applies to the mixing length). T is Durbin's (1996) realizable
// time scale, alpha = 0.6: it bounds nu_t where the strain rate is large and k / eps lags it
// (a stagnation point, the particle-scale strain noise of a corner). Constants C_mu 0.09,
// C1 1.44, C2 1.92, sigma_k 1.0, sigma_e 1.3. `realizability: none` leaves the bound out (alpha = 0).
// Diffusion by the MPS Laplacian among fluid particles (every coefficient >= 0, so explicit
// diffusion is monotone while dt sum_j c_ij D_ij <= 1; where that sum would exceed 1/2 the
// particle's diffusion is scaled down to 1/2 and counted), with the pair diffusivity the mean of
// the two particles'. Mirrors, fixed particles and the lattice n0 of a truncated neighbourhood
// add no flux: zero-gradient k and eps on walls, structures and the free surface (Lin & Liu 1998
// take the same at the free surface). Sources point-implicit, which keeps k and eps positive:
//   k'   = (k + dt P_k) / (1 + dt eps / k),  eps' = (eps + dt C1 (eps / k) P_k) / (1 + dt C2 eps / k).
// Seeding: k = k_init, eps = C_mu k_init^2 / nut_init at every fluid particle of the first step
// (fields still zero); from a checkpoint the fields are restored.
struct KEpsilonConstants {
  Real c_mu = 0.09, c1 = 1.44, c2 = 1.92, sigma_k = 1.0, sigma_e = 1.3, alpha = 0.6;
  Real k_min = 1e-12, eps_min = 1e-14;  // floors [m^2/s^2], [m^2/s^3]
};

// nu_t = C_mu k T with Durbin's bound (S = sqrt(2 S:S) [1/s]).
Real k_epsilon_nut(Real k, Real eps, Real S, const KEpsilonConstants& c);
// One point-implicit source step of dt with production P [m^2/s^3] (k and eps updated in place).
void k_epsilon_sources(Real& k, Real& eps, Real P, Real dt, const KEpsilonConstants& c);

class KEpsilon {
 public:
  explicit KEpsilon(Config& cfg);  // the keys of `k_epsilon:`
  void setup(Simulation& sim);     // registers the fields tke and dissipation (halo)
  // Collective. Seeds unseeded fluid particles and refreshes the ghosts' k and eps.
  void begin_step(Simulation& sim);
  // nu_t of owned particle i at strain rate S [1/s] (after begin_step, before the store changes);
  // records S |w| for the production.
  Real nut(int i, Real S, Real W);
  // Collective. Advances the owned fluid particles' k and eps over dt. nut_field: every
  // particle's eddy viscosity of this step (owned; the ghosts' are refreshed here), st: the
  // viscosity's geometry of this step, mps_coef: 2 d / (lambda n0).
  void advance(Simulation& sim, Real dt, Real nu, ParticleStore::Handle nut_field, const Stencils& st, Real mps_coef);
  void finish(Simulation& sim, Json& out);
  const KEpsilonConstants& constants() const { return c_; }

 private:
  KEpsilonConstants c_;
  Real k_init_ = 0, nut_init_ = 0;
  ParticleStore::Handle h_k_ = -1, h_e_ = -1;
  const Real* k_ = nullptr;  // the fields of this step (begin_step)
  const Real* e_ = nullptr;
  std::vector<Real> prod_;  // S |w| of this step's owned particles (0 where not computed)
  long limited_ = 0;        // particle-steps whose diffusion was scaled down for monotonicity
  Real k_max_ = 0;
};

}  // namespace cpm
