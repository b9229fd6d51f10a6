// Viscous term nu lap v^k of the predictor (numerics reference, Section 1), by the WLS Laplacian
// at r^k with mirror velocities (no-slip or free-slip per wall). Built only when a scene lists
// `parts: viscosity`; inviscid scenes have no phase, field or halo traffic of it.
// Optional eddy viscosity (`smagorinsky: C_s`, the sub-particle-scale model of particle LES,
// Gotoh et al. 2001, Shao & Gotoh 2005): nu_t,i = (C_s L0)^2 |S_i|, |S| = sqrt(2 S:S) from the
// WLS velocity gradient, and the term is (nu + nu_t,i) lap v_i (the gradient of nu_t is left out).
// Or Prandtl's mixing length (`mixing_length: l` [m]): nu_t,i = l^2 |S_i|, a length of the flow
// rather than of the particles, so the model does not fade as L0 is refined.
// At free-surface particles (and where the second-order fit was refused) the one-sided WLS
// Laplacian can be anti-diffusive, so by default the term is left out there (`free_surface:
// skip`). `free_surface: mps` gives them the MPS Laplacian instead (Koshizuka & Oka 1996),
// lap v_i = 2 d / (lambda n0) sum_j w(r_ij) (v_j - v_i), w = r_e / r - 1, n0 and lambda of the
// ideal lattice: diffusive for any neighbourhood (every coefficient >= 0, their sum at most
// 2 d / lambda, inside the explicit limit), and with the lattice n0 a truncated neighbourhood
// leaves the missing side's flux out, i.e. a stress-free surface. Their eddy viscosity comes from
// the first-order WLS gradient. Without it a breaking crest's surface layer keeps its speed
// while the closure damps the water under it.
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/operators/particle_ops.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Viscosity : public Part {
 public:
  Viscosity(Config& cfg, const PartContext&) {
    nu_ = cfg.require_double("nu", 0.0, 10.0);
    cs_ = cfg.get_double("smagorinsky", 0.0, 0.0, 0.5);
    lm_ = cfg.get_double("mixing_length", 0.0, 0.0, 10.0);
    if (cs_ > 0 && lm_ > 0) cfg.fail("mixing_length", "give either smagorinsky or mixing_length, not both");
    surface_mps_ = cfg.get_string("free_surface", "skip", {"skip", "mps"}) == "mps";
  }
  const char* name() const override { return "viscosity"; }
  unsigned setup(Simulation& sim) override {
    phase_ = register_phase("viscosity");
    const Real L0 = sim.params().L0, re = sim.params().re;
    mps_coef_ = 2.0 * kDim / lattice_moment(L0, re, 2);  // 2 d / (lambda n0), lambda n0 = sum r^2 w
    return kForce | kTimeStep;
  }
  void add_force(Simulation& sim, std::vector<Real>& acc) override {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    compute_geometry(ps, nl, sim.walls().planes(), sim.params().re, st_);
    compute_wls(nl, sim.params().wls, st_);
    const Real* v = ps.real(ps.vel);
    // Free-surface flags of the last evaluation (r* of the previous step), from the particle
    // field: it moves with the particles through rebuilds and checkpoints.
    const std::int64_t* surf = ps.integer(sim.h_surface);
    Real img[kDim];
    const Real l2 = lm_ > 0 ? lm_ * lm_ : cs_ * cs_ * sim.params().L0 * sim.params().L0;
    const bool eddy = l2 > 0;
    nut_local_max_ = 0;
    const Real re = sim.params().re;
    for (int i = 0; i < ps.n_local(); ++i) {
      // An explicit diffusion step is stable only with a diffusive stencil (sum of c_ij > 0).
      // One-sided second-order Laplacians at the free surface can be anti-diffusive; there, and
      // where the fit was refused, the WLS Laplacian is not used: the term is left out (`skip`,
      // the free-surface shear stress is negligible for laminar water waves) or taken by the
      // MPS form (`mps`).
      bool mps = st_.fallback[i] || surf[i];
      if (mps && !surface_mps_) continue;
      if (!mps) {
        Real csum = 0;
        for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) csum += st_.valid[e] ? st_.lap[e] : 0.0;
        if (!(csum > 0)) {
          if (!surface_mps_) continue;
          mps = true;
        }
      }
      // The first-order gradient where the second-order one is not used (st_.grad holds it
      // already at refused fits).
      const std::vector<Real>& grad = mps ? st_.grad1 : st_.grad;
      Real lap[kDim] = {}, g[kDim][kDim] = {};
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        if (!st_.valid[e]) continue;
        const Real* vj = &v[(size_t)nl.index[e] * kDim];
        if (nl.mask[e]) {
          sim.walls().image_velocity(nl.mask[e], vj, img);
          vj = img;
        }
        const Real c = mps ? mps_coef_ * pnd_kernel(st_.r[e], re) : st_.lap[e];
        for (int k = 0; k < kDim; ++k) {
          const Real dv = vj[k] - v[(size_t)i * kDim + k];
          lap[k] += c * dv;
          if (eddy)
            for (int d = 0; d < kDim; ++d) g[k][d] += grad[(size_t)e * kDim + d] * dv;  // dv_k/dx_d
        }
      }
      Real nu = nu_;
      if (eddy) {
        Real ss = 0;  // 2 S:S with S = (g + g^T) / 2
        for (int c = 0; c < kDim; ++c)
          for (int d = 0; d < kDim; ++d) ss += 0.5 * (g[c][d] + g[d][c]) * (g[c][d] + g[d][c]);
        const Real nut = l2 * std::sqrt(ss);
        nut_local_max_ = std::max(nut_local_max_, nut);
        nu += nut;
      }
      for (int d = 0; d < kDim; ++d) acc[(size_t)i * kDim + d] += nu * lap[d];
    }
  }
  // Explicit viscous limit dt <= L0^2 / (4 (nu + nu_t,max)), nu_t,max of the last step's force
  // (0 before the first one); said once when it binds. Collective with the eddy viscosity.
  Real max_dt(Simulation& sim) override {
    Real nut = 0;
    if (cs_ > 0 || lm_ > 0) {
      MPI_Allreduce(&nut_local_max_, &nut, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
      nut_run_max_ = std::max(nut_run_max_, nut);
    }
    if (nu_ + nut <= 0) return std::numeric_limits<Real>::infinity();
    Real lim = 0.25 * sim.params().L0 * sim.params().L0 / (nu_ + nut);
    Real want = sim.params().fixed_dt ? sim.params().dt : sim.params().dt_max;
    if (lim < want && !warned_) {
      log_info("cpm: warning: the explicit viscous limit L0^2/(4 (nu + nu_t)) = %.3e s binds: dt reduced from %.3e s", lim, want);
      warned_ = true;
    }
    return lim;
  }
  void finish(Simulation&, Json& out) override {
    out.set("nu", nu_);
    if (cs_ > 0 || lm_ > 0) {
      if (cs_ > 0) out.set("smagorinsky", cs_);
      if (lm_ > 0) out.set("mixing_length", lm_);
      out.set("free_surface", surface_mps_ ? "mps" : "skip");
      out.set("nu_t_max", nut_run_max_);  // largest eddy viscosity of the run [m^2/s] (steps of this run)
    }
  }

 private:
  Real nu_ = 0, cs_ = 0, lm_ = 0, nut_local_max_ = 0, nut_run_max_ = 0, mps_coef_ = 0;
  bool surface_mps_ = false;
  PhaseId phase_ = 0;
  Stencils st_;
  bool warned_ = false;
};

std::unique_ptr<Part> make_viscosity(Config& c, const PartContext& x) { return std::make_unique<Viscosity>(c, x); }

}  // namespace cpm
