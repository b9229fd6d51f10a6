// Particle shifting (Xu et al. 2009; numerics reference, Section 10):
//   dr_i = beta rbar_i^2 U_max dt sum_j r_ij / |r_ij|^3,  r_ij = r_i - r_j,
// mirrors included (they keep particles off the walls), the component along the free-surface
// normal removed on surface particles (Lind et al. 2012) and, with surface_band: tangential,
// on the interior particles within r_e of them (along the direction to their surface
// neighbours: their truncated neighbourhood pushes them into the surface layer at every step,
// which flattened the crest of a travelling solitary wave), the shift capped at max_shift L0,
// and the velocity carried along by a Taylor step v' = v + (grad v) dr. U_max is the run's
// largest speed (`global`) or the particle's own (`local`), floored there by strain_length times
// its strain rate (stagnation points) and by min_speed.
#include <algorithm>
#include <cmath>

#include "cpm/core/timer.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Shifting : public Part {
 public:
  Shifting(Config& cfg, const PartContext&) {
    beta_ = cfg.get_double("beta", 0.04, 0.0, 1.0);
    max_shift_ = cfg.get_double("max_shift", 0.2, 0.0, 1.0);
    correct_ = cfg.get_bool("correct_velocity", true);
    // Floor of the speed scale U: with U = U_max alone, water at rest gets no shifting, and a
    // disordered start (perturbed lattice) can pair particles up undisturbed.
    min_speed_ = cfg.get_double("min_speed", 0.0, 0.0, 100.0);
    // The speed scale U: `global` (Xu et al. 2009: U_max of the whole run's last step) or
    // `local` (the particle's own speed, as in Lind et al. 2012's Fickian form), so that water
    // the wave has not reached is not shifted at the wave's speed.
    local_speed_ = cfg.get_string("speed", "global", {"global", "local"}) == "local";
    // With `local`: the speed scale is also at least strain_length * gamma, gamma the particle's
    // largest deviatoric strain rate. A lattice is distorted by strain, not by speed: the water
    // that stagnates against a structure's face (speed ~ 0, strain large) is squeezed out of
    // order while its own speed leaves it unshifted; water at rest (no strain) is still left
    // alone. A length, not a multiple of L0: with beta / L0 fixed the shift then undoes a
    // given strain at the same rate at every resolution.
    strain_length_ = cfg.get_double("strain_length", 0.0, 0.0, 10.0);
    if (strain_length_ > 0 && !local_speed_)
      cfg.fail("strain_length", "applies only with speed: local (the global scale is |v|max everywhere)");
    // Interior particles with a free-surface neighbour (the band within r_e of the surface):
    // `tangential` removes the shift's component along the direction to their surface
    // neighbours, as on the surface particles themselves. Their neighbourhood is truncated on
    // that side, so the raw shift pushes them towards the surface at every step.
    band_tangential_ = cfg.get_string("surface_band", "free", {"free", "tangential"}) == "tangential";
    // Free-surface particles themselves: `tangential` (Lind et al. 2012: the shift's component
    // along the surface normal removed) or `none` (not shifted at all).
    surface_none_ = cfg.get_string("surface", "tangential", {"tangential", "none"}) == "none";
  }
  const char* name() const override { return "shifting"; }
  unsigned setup(Simulation&) override {
    phase_ = register_phase("shifting");
    return kPostPosition;
  }
  void post_position(Simulation& sim) override {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const Stencils& st = sim.stencils();
    const int n = ps.n_local();
    Real umax = std::max<Real>(sim.last_stats().vmax, min_speed_);
    const Real L0 = sim.params().L0, dt = sim.dt();
    Real* x = ps.real(ps.pos);
    Real* v = ps.real(ps.vel);
    const std::int64_t* kind = ps.integer(ps.kind);
    const std::int64_t* sflag = ps.integer(sim.h_surface);  // owned and ghosts (halo-updated)
    const auto& surf = sim.surface();
    const auto& nrm = sim.surface_normal();
    if (correct_ || strain_length_ > 0) sim.halo().update(ps, {ps.vel}, {}, sim.comm());
    std::vector<Real> shift((size_t)n * kDim, 0.0), vnew(v, v + (size_t)n * kDim);
    for (int i = 0; i < n; ++i) {
      // Splash particles (second-order fit refused) are left alone: their few, close neighbours
      // would give large shifts and a meaningless velocity gradient.
      if (kind[i] != (int)Kind::Fluid || st.fallback[i] || (surface_none_ && surf[i])) continue;
      Real sum[kDim] = {}, rbar = 0;
      int m = 0;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        if (!st.valid[e]) continue;
        Real r = st.r[e];
        rbar += r;
        ++m;
        for (int d = 0; d < kDim; ++d) sum[d] -= st.dx[(size_t)e * kDim + d] / (r * r * r);
      }
      if (m == 0) continue;
      rbar /= m;
      // grad v (g[c][d] = d v_c / d x_d) from the WLS gradient weights, mirrors imaged.
      Real g[kDim][kDim] = {};
      // (needed for the Taylor correction, interior particles only, and for the strain floor)
      if (strain_length_ > 0 || (correct_ && !surf[i])) velocity_gradient(sim, i, v, g);
      Real u = umax;
      if (local_speed_) {
        Real v2 = 0;
        for (int d = 0; d < kDim; ++d) v2 += v[(size_t)i * kDim + d] * v[(size_t)i * kDim + d];
        u = std::max<Real>(std::sqrt(v2), min_speed_);
        if (strain_length_ > 0) u = std::max<Real>(u, strain_length_ * max_strain_rate(g));
      }
      Real dr[kDim];
      for (int d = 0; d < kDim; ++d) dr[d] = beta_ * rbar * rbar * u * dt * sum[d];
      Real band_n[kDim] = {};
      const Real* n_i = nullptr;
      if (surf[i]) {
        n_i = &nrm[(size_t)i * kDim];
      } else if (band_tangential_) {
        Real len2 = 0;
        for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e)
          if (st.valid[e] && !nl.mask[e] && sflag[nl.index[e]])
            for (int d = 0; d < kDim; ++d) band_n[d] += st.dx[(size_t)e * kDim + d];
        for (int d = 0; d < kDim; ++d) len2 += band_n[d] * band_n[d];
        if (len2 > 0) {
          for (int d = 0; d < kDim; ++d) band_n[d] /= std::sqrt(len2);
          n_i = band_n;
        }
      }
      if (n_i) {
        Real dn = 0;
        for (int d = 0; d < kDim; ++d) dn += dr[d] * n_i[d];
        for (int d = 0; d < kDim; ++d) dr[d] -= dn * n_i[d];
      }
      Real len = 0;
      for (int d = 0; d < kDim; ++d) len += dr[d] * dr[d];
      len = std::sqrt(len);
      if (len > max_shift_ * L0)
        for (int d = 0; d < kDim; ++d) dr[d] *= max_shift_ * L0 / len;
      for (int d = 0; d < kDim; ++d) shift[(size_t)i * kDim + d] = dr[d];
      // Taylor correction of the velocity, interior particles only: at the surface one-sided
      // gradients across a splash would inject momentum.
      if (!correct_ || surf[i]) continue;
      for (int c = 0; c < kDim; ++c)
        for (int d = 0; d < kDim; ++d) vnew[(size_t)i * kDim + c] += g[c][d] * dr[d];
    }
    for (size_t q = 0; q < shift.size(); ++q) {
      x[q] += shift[q];
      v[q] = vnew[q];
    }
  }
  void finish(Simulation&, Json& out) override {
    out.set("beta", beta_);
    out.set("speed", local_speed_ ? "local" : "global");
    if (strain_length_ > 0) out.set("strain_length", strain_length_);
    out.set("surface_band", band_tangential_ ? "tangential" : "free");
    out.set("surface", surface_none_ ? "none" : "tangential");
  }

 private:
  // g[c][d] = sum over valid neighbours of a_e,d (v_j,c - v_i,c): the WLS first derivatives.
  static void velocity_gradient(Simulation& sim, int i, const Real* v, Real (&g)[kDim][kDim]) {
    const NeighborList& nl = sim.neighbors();
    const Stencils& st = sim.stencils();
    Real img[kDim];
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      if (!st.valid[e]) continue;
      const Real* vj = sim.walls().neighbor_velocity(nl.mask[e], &v[(size_t)nl.index[e] * kDim], img);
      for (int c = 0; c < kDim; ++c)
        for (int d = 0; d < kDim; ++d) g[c][d] += st.grad[(size_t)e * kDim + d] * (vj[c] - v[(size_t)i * kDim + c]);
    }
  }
  // The largest eigenvalue magnitude of the deviatoric rate of strain (2D): for pure shear
  // u = s y it is s / 2, for the stagnation flow (a x, -a y) it is a.
  static Real max_strain_rate(const Real (&g)[kDim][kDim]) {
    static_assert(kDim == 2, "deviatoric strain written for 2D");
    const Real a = 0.5 * (g[0][0] - g[1][1]), b = 0.5 * (g[0][1] + g[1][0]);
    return std::sqrt(a * a + b * b);
  }

  Real beta_ = 0.04, max_shift_ = 0.2, min_speed_ = 0, strain_length_ = 0;
  bool correct_ = true, local_speed_ = false, band_tangential_ = false, surface_none_ = false;
  PhaseId phase_ = 0;
};

std::unique_ptr<Part> make_shifting(Config& c, const PartContext& x) { return std::make_unique<Shifting>(c, x); }

}  // namespace cpm
