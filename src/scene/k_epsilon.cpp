// The standard k-epsilon closure of parts.viscosity (include/cpm/scene/k_epsilon.hpp).
#include "cpm/scene/k_epsilon.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "cpm/config/config.hpp"
#include "cpm/core/json.hpp"
#include "cpm/operators/particle_ops.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

Real k_epsilon_nut(Real k, Real eps, Real S, const KEpsilonConstants& c) {
  Real T = k / std::max(eps, c.eps_min);
  // Durbin: T <= alpha / (sqrt(6) C_mu s), s = sqrt(S_ij S_ij) = S / sqrt(2).
  if (S > 0 && c.alpha > 0) T = std::min(T, c.alpha * std::sqrt(2.0) / (std::sqrt(6.0) * c.c_mu * S));
  return c.c_mu * k * T;
}

void k_epsilon_sources(Real& k, Real& eps, Real P, Real dt, const KEpsilonConstants& c) {
  const Real rate = eps / std::max(k, c.k_min);  // eps / k of the step's start [1/s]
  const Real k1 = (k + dt * P) / (1 + dt * rate);
  const Real e1 = (eps + dt * c.c1 * rate * P) / (1 + dt * c.c2 * rate);
  k = std::max(k1, c.k_min);
  eps = std::max(e1, c.eps_min);
}

KEpsilon::KEpsilon(Config& cfg) {
  k_init_ = cfg.get_double("k_init", 1.0e-6, 1e-12, 1.0);
  nut_init_ = cfg.get_double("nut_init", 1.0e-7, 1e-12, 1.0);
  // Durbin's time-scale bound on (`realizability: durbin`) or off (`none`: the classical model).
  if (cfg.get_string("realizability", "durbin", {"durbin", "none"}) == "none") c_.alpha = 0;
  cfg.finish();
}

void KEpsilon::setup(Simulation& sim) {
  ParticleStore& ps = sim.particles();
  h_k_ = ps.add_real("tke", 1, true);
  h_e_ = ps.add_real("dissipation", 1, true);
}

void KEpsilon::begin_step(Simulation& sim) {
  ParticleStore& ps = sim.particles();
  Real* k = ps.real(h_k_);
  Real* e = ps.real(h_e_);
  const std::int64_t* kind = ps.integer(ps.kind);
  const Real e0 = c_.c_mu * k_init_ * k_init_ / nut_init_;
  for (int i = 0; i < ps.n_local(); ++i)
    if (kind[i] == (int)Kind::Fluid && !(k[i] > 0)) {
      k[i] = k_init_;
      e[i] = e0;
    }
  sim.halo().update(ps, {h_k_, h_e_}, {}, sim.comm());
  k_ = ps.real(h_k_);
  e_ = ps.real(h_e_);
  prod_.assign(ps.n_local(), 0.0);
}

Real KEpsilon::nut(int i, Real S, Real W) {
  prod_[i] = S * W;
  return k_[i] > 0 ? k_epsilon_nut(k_[i], e_[i], S, c_) : 0.0;
}

void KEpsilon::advance(Simulation& sim, Real dt, Real nu, ParticleStore::Handle nut_field, const Stencils& st,
                       Real mps_coef) {
  ParticleStore& ps = sim.particles();
  const NeighborList& nl = sim.neighbors();
  sim.halo().update(ps, {nut_field}, {}, sim.comm());
  const Real* nut = ps.real(nut_field);
  const std::int64_t* kind = ps.integer(ps.kind);
  const Real re = sim.params().re;
  const int n = ps.n_local();
  std::vector<Real> k1(n), e1(n);
  for (int i = 0; i < n; ++i) {
    k1[i] = k_[i];
    e1[i] = e_[i];
    if (kind[i] != (int)Kind::Fluid) continue;
    // Explicit MPS diffusion among fluid neighbours, pair diffusivity the mean of the two.
    Real dk = 0, de = 0, ak = 0, ae = 0;
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      const int j = nl.index[e];
      if (!st.valid[e] || nl.mask[e] || j == i || kind[j] != (int)Kind::Fluid) continue;
      const Real w = mps_coef * pnd_kernel(st.r[e], re);
      const Real nut_ij = 0.5 * (nut[i] + nut[j]);
      const Real ck = w * (nu + nut_ij / c_.sigma_k), ce = w * (nu + nut_ij / c_.sigma_e);
      dk += ck * (k_[j] - k_[i]);
      de += ce * (e_[j] - e_[i]);
      ak += ck;
      ae += ce;
    }
    const Real a = dt * std::max(ak, ae);
    const Real scale = a > 0.5 ? 0.5 / a : 1.0;
    if (a > 0.5) ++limited_;
    k1[i] += scale * dt * dk;
    e1[i] += scale * dt * de;
    // Sources, point-implicit from the diffused values: P = nu_t S |w| (Kato-Launder).
    Real kk = std::max(k1[i], c_.k_min), ee = std::max(e1[i], c_.eps_min);
    k_epsilon_sources(kk, ee, nut[i] * prod_[i], dt, c_);
    k1[i] = kk;
    e1[i] = ee;
    k_max_ = std::max(k_max_, k1[i]);
  }
  Real* k = ps.real(h_k_);
  Real* e = ps.real(h_e_);
  std::copy(k1.begin(), k1.end(), k);
  std::copy(e1.begin(), e1.end(), e);
}

void KEpsilon::finish(Simulation& sim, Json& out) {
  const ParticleStore& ps = sim.particles();
  const std::int64_t* kind = ps.integer(ps.kind);
  const Real* k = ps.real(h_k_);
  const Real* e = ps.real(h_e_);
  double loc[3] = {0, 0, 0}, glob[3];
  for (int i = 0; i < ps.n_local(); ++i)
    if (kind[i] == (int)Kind::Fluid) {
      loc[0] += k[i];
      loc[1] += e[i];
      loc[2] += 1;
    }
  MPI_Allreduce(loc, glob, 3, MPI_DOUBLE, MPI_SUM, sim.comm());
  double kmax = k_max_, lim = (double)limited_, g2[2];
  double l2[2] = {kmax, 0};
  MPI_Allreduce(l2, g2, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
  MPI_Allreduce(&lim, &g2[1], 1, MPI_DOUBLE, MPI_SUM, sim.comm());
  Json j;
  j.set("k_init", k_init_);
  j.set("nut_init", nut_init_);
  j.set("realizability", c_.alpha > 0 ? "durbin" : "none");
  j.set("k_mean", glob[2] > 0 ? glob[0] / glob[2] : 0.0);      // final mean over fluid particles [m^2/s^2]
  j.set("eps_mean", glob[2] > 0 ? glob[1] / glob[2] : 0.0);    // [m^2/s^3]
  j.set("k_max", g2[0]);                                       // largest k of this run's steps
  j.set("diffusion_limited", (long)g2[1]);                     // particle-steps scaled for monotonicity
  out.set("k_epsilon", j);
}

}  // namespace cpm
