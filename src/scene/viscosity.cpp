// Viscous term nu lap v^k of the predictor (numerics reference, Section 1), by the WLS Laplacian
// at r^k with mirror velocities (no-slip or free-slip per wall). Built only when a scene lists
// `parts: viscosity`; inviscid scenes have no phase, field or halo traffic of it.
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Viscosity : public Part {
 public:
  Viscosity(Config& cfg, const PartContext&) { nu_ = cfg.require_double("nu", 0.0, 10.0); }
  const char* name() const override { return "viscosity"; }
  unsigned setup(Simulation& sim) override {
    phase_ = register_phase("viscosity");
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
    for (int i = 0; i < ps.n_local(); ++i) {
      // An explicit diffusion step is stable only with a diffusive stencil (sum of c_ij > 0).
      // One-sided second-order Laplacians at the free surface can be anti-diffusive; there, and
      // where the fit was refused, the viscous term is left out (the free-surface shear stress
      // is negligible for water waves).
      if (st_.fallback[i] || surf[i]) continue;
      Real csum = 0;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) csum += st_.valid[e] ? st_.lap[e] : 0.0;
      if (!(csum > 0)) continue;
      Real lap[kDim] = {};
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        if (!st_.valid[e]) continue;
        const Real* vj = &v[(size_t)nl.index[e] * kDim];
        if (nl.mask[e]) {
          sim.walls().image_velocity(nl.mask[e], vj, img);
          vj = img;
        }
        for (int d = 0; d < kDim; ++d) lap[d] += st_.lap[e] * (vj[d] - v[(size_t)i * kDim + d]);
      }
      for (int d = 0; d < kDim; ++d) acc[(size_t)i * kDim + d] += nu_ * lap[d];
    }
  }
  // Explicit viscous limit dt <= L0^2 / (4 nu); said once when it binds.
  Real max_dt(Simulation& sim) override {
    if (nu_ <= 0) return std::numeric_limits<Real>::infinity();
    Real lim = 0.25 * sim.params().L0 * sim.params().L0 / nu_;
    Real want = sim.params().fixed_dt ? sim.params().dt : sim.params().dt_max;
    if (lim < want && !warned_) {
      log_info("cpm: warning: the explicit viscous limit L0^2/(4 nu) = %.3e s binds: dt reduced from %.3e s", lim, want);
      warned_ = true;
    }
    return lim;
  }
  void finish(Simulation&, Json& out) override { out.set("nu", nu_); }

 private:
  Real nu_ = 0;
  PhaseId phase_ = 0;
  Stencils st_;
  bool warned_ = false;
};

std::unique_ptr<Part> make_viscosity(Config& c, const PartContext& x) { return std::make_unique<Viscosity>(c, x); }

}  // namespace cpm
