// Viscous term nu lap v^k of the predictor (numerics reference, Section 1), by the WLS Laplacian
// at r^k with mirror velocities (no-slip or free-slip per wall). Built only when a scene lists
// `parts: viscosity`; inviscid scenes have no phase, field or halo traffic of it.
// Optional eddy viscosity (`smagorinsky: C_s`, the sub-particle-scale model of particle LES,
// Gotoh et al. 2001, Shao & Gotoh 2005): nu_t,i = (C_s L0)^2 |S_i|, |S| = sqrt(2 S:S) from the
// WLS velocity gradient, and the term is (nu + nu_t,i) lap v_i (the gradient of nu_t is left out:
// adding the rest of div(2 nu_t S), 2 S grad nu_t, explicitly raised the 5 mm flume's K_T from 94.0
// to 99.4 %, with three steps at the seaward toe redone at a smaller step; docs/validation.md, session 48).
// Or Prandtl's mixing length (`mixing_length: l` [m]): nu_t,i = l^2 |S_i|, a length of the flow
// rather than of the particles, so the model does not fade as L0 is refined. With `kappa: K`
// the length is Prandtl's wall law near solid boundaries, l_i = min(l, K d_i) (Escudier's
// mixing length, K = 0.41 von Karman's constant), d_i the distance to the nearest fixed
// (structure) particle or wall: no eddy is larger than its distance to a solid boundary, free-slip
// or not. Without it the particle-scale velocity noise of the water squeezed into the bed-face
// corner in front of a breakwater (|S| ~ 1000 1/s) made nu_t = l^2 |S| reach 0.1-0.3 m^2/s there
// (5 mm flume, l = 0.01 m), the largest of the whole flow. d to a structure is measured to the
// nearest fixed particle's centre (L0/2 inside the block's face), to a wall to its plane. The fixed particles never move: their
// positions are gathered once, onto every rank.
// `rate: vorticity` makes either eddy viscosity of |w| (the vorticity) instead of |S|: the same in
// a shear layer, zero in irrotational flow, where the strain-rate closure damps a wave that does
// not break (Mayer & Madsen 2000 made the same substitution in k-omega for waves).
// Or the standard k-epsilon model (`k_epsilon: {k_init, nut_init}`, include/cpm/scene/k_epsilon.hpp):
// nu_t,i = C_mu k_i T_i from two transported fields, with standard constants only.
// At free-surface particles (and where the second-order fit was refused) the one-sided WLS
// Laplacian can be anti-diffusive, so by default the term is left out there (`free_surface:
// skip`). `free_surface: mps` gives them the MPS Laplacian instead (Koshizuka & Oka 1996),
// lap v_i = 2 d / (lambda n0) sum_j w(r_ij) (v_j - v_i), w = r_e / r - 1, n0 and lambda of the
// ideal lattice: diffusive for any neighbourhood (every coefficient >= 0, their sum at most
// 2 d / lambda, inside the explicit limit), and with the lattice n0 a truncated neighbourhood
// leaves the missing side's flux out, i.e. a stress-free surface. Their eddy viscosity comes from
// the first-order WLS gradient. Without it a breaking crest's surface layer keeps its speed
// while the closure damps the water under it.
// `implicit: true` takes the term by backward Euler, (I - dt nu_i L) v* = v^k + dt a_i, with the
// same Laplacian coefficients (mirror images R v*_j + b of the wall rules), nu_i (with nu_t from
// v^k) and skipped particles (identity rows), one distributed 2-unknowns-per-particle PETSc
// system under the options prefix "visc_" (GMRES with block Jacobi / ILU(0): the matrix is the
// identity plus dt nu L, 8 times cheaper per solve than BoomerAMG on the box vortex at 40 times
// the explicit limit, 13 iterations), its pattern set at each neighbour rebuild. The step then
// owes nothing to the explicit limit L0^2 / (4 nu): the term is returned to the predictor as the
// acceleration (v* - v^k - dt a_i) / dt.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/operators/particle_ops.hpp"
#include "cpm/scene/k_epsilon.hpp"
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
    kappa_ = cfg.get_double("kappa", 0.0, 0.0, 1.0);
    if (kappa_ > 0 && !(lm_ > 0)) cfg.fail("kappa", "needs mixing_length (the wall law limits Prandtl's length)");
    surface_mps_ = cfg.get_string("free_surface", "skip", {"skip", "mps"}) == "mps";
    const std::string rate = cfg.get_string("rate", "strain", {"strain", "vorticity"});
    vorticity_rate_ = rate == "vorticity";
    if (vorticity_rate_ && !(cs_ > 0 || lm_ > 0)) cfg.fail("rate", "needs mixing_length or smagorinsky (the rate of an eddy viscosity)");
    if (cfg.has("k_epsilon")) {
      if (cs_ > 0 || lm_ > 0) cfg.fail("k_epsilon", "give one eddy viscosity: smagorinsky, mixing_length or k_epsilon");
      if (cfg.has("rate")) cfg.fail("rate", "not with k_epsilon (its production is nu_t |S| |w| already)");
      Config kc = cfg.child("k_epsilon");
      ke_ = std::make_unique<KEpsilon>(kc);
    }
    implicit_ = cfg.get_bool("implicit", false);
    rtol_ = cfg.get_double("rtol", 1e-10, 1e-15, 1e-2);
  }
  const char* name() const override { return "viscosity"; }
  unsigned setup(Simulation& sim) override {
    phase_ = register_phase("viscosity");
    stencil_phase_ = register_phase("viscous_stencils");  // its own WLS at r^k, inside "viscosity"
    if (implicit_) {
      solve_phase_ = register_phase("viscous_solve");
      pattern_phase_ = register_phase("viscous_pattern");  // the matrix pattern, at each neighbour rebuild
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", rtol_);
      sys_ = std::make_unique<LinearSystem>(sim.comm(), "visc_", std::vector<std::pair<std::string, std::string>>{
                                                                    {"ksp_rtol", buf}, {"ksp_atol", "1e-14"}, {"pc_type", "bjacobi"}},
                                           sim.params().ppe_gather);
    }
    // Each particle's eddy viscosity of the last step (0 where the term is left out), for the
    // field output (`fields.names: eddy_viscosity`); recomputed every step, so not restored.
    // With k_epsilon the ghosts' eddy viscosity enters the diffusion of k and eps (halo).
    if (cs_ > 0 || lm_ > 0 || ke_) h_nut_ = sim.particles().add_real("eddy_viscosity", 1, (bool)ke_);
    if (ke_) ke_->setup(sim);
    const Real L0 = sim.params().L0, re = sim.params().re;
    mps_coef_ = 2.0 * kDim / lattice_moment(L0, re, 2);  // 2 d / (lambda n0), lambda n0 = sum r^2 w
    return kForce | kTimeStep;
  }
  void add_force(Simulation& sim, std::vector<Real>& acc) override {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    {
      ScopedPhase ps_ph(stencil_phase_);
      compute_geometry(ps, nl, sim.walls().planes(), sim.params().re, st_);
      compute_wls(nl, sim.params().wls, st_);
    }
    const Real* v = ps.real(ps.vel);
    // Free-surface flags of the last evaluation (r* of the previous step), from the particle
    // field: it moves with the particles through rebuilds and checkpoints.
    const std::int64_t* surf = ps.integer(sim.h_surface);
    Real img[kDim];
    const Real l2_flow = lm_ > 0 ? lm_ * lm_ : cs_ * cs_ * sim.params().L0 * sim.params().L0;
    const bool eddy = l2_flow > 0 || ke_;
    if (ke_) ke_->begin_step(sim);
    if (kappa_ > 0 && !fixed_gathered_) gather_fixed(sim);
    const Real* x = ps.real(ps.pos);
    nut_local_max_ = 0;
    Real* nut_field = h_nut_ >= 0 ? ps.real(h_nut_) : nullptr;
    if (nut_field) std::fill(nut_field, nut_field + ps.n_local(), 0.0);
    const Real re = sim.params().re;
    if (implicit_) {
      nu_i_.assign(ps.n_local(), 0.0);
      use_mps_.assign(ps.n_local(), 0);
    }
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
        const Real* vj = sim.walls().neighbor_velocity(nl.mask[e], &v[(size_t)nl.index[e] * kDim], img);
        const Real c = mps ? mps_coef_ * pnd_kernel(st_.r[e], re) : st_.lap[e];
        for (int k = 0; k < kDim; ++k) {
          const Real dv = vj[k] - v[(size_t)i * kDim + k];
          if (!implicit_) lap[k] += c * dv;  // implicit: the solve applies the coefficients
          if (eddy)
            for (int d = 0; d < kDim; ++d) g[k][d] += grad[(size_t)e * kDim + d] * dv;  // dv_k/dx_d
        }
      }
      Real nu = nu_;
      if (eddy) {
        // |S|^2 = 2 S:S with S = (g + g^T) / 2, or (`rate: vorticity`) |w|^2 = 2 W:W with
        // W = (g - g^T) / 2, in 2-D (dv/dx - du/dy)^2. Both are |du/dy| in a shear layer; only
        // the strain rate is non-zero in irrotational flow (a wave outside its boundary layers).
        Real ss = 0, ww = 0;
        for (int c = 0; c < kDim; ++c)
          for (int d = 0; d < kDim; ++d) {
            ss += 0.5 * (g[c][d] + g[d][c]) * (g[c][d] + g[d][c]);
            ww += 0.5 * (g[c][d] - g[d][c]) * (g[c][d] - g[d][c]);
          }
        Real nut;
        if (ke_) {
          nut = ke_->nut(i, std::sqrt(ss), std::sqrt(ww));
        } else {
          const Real l2 = kappa_ > 0 ? wall_length2(sim, &x[(size_t)i * kDim]) : l2_flow;
          nut = l2 * std::sqrt(vorticity_rate_ ? ww : ss);
        }
        nut_local_max_ = std::max(nut_local_max_, nut);
        nut_field[i] = nut;
        nu += nut;
      }
      if (implicit_) {
        nu_i_[i] = nu;
        use_mps_[i] = mps ? 1 : 2;  // 0: term left out
        continue;
      }
      for (int d = 0; d < kDim; ++d) acc[(size_t)i * kDim + d] += nu * lap[d];
    }
    if (implicit_) solve_implicit(sim, acc);
    // k and eps to the step's end, with this step's nu_t and production.
    if (ke_) ke_->advance(sim, sim.dt(), nu_, h_nut_, st_, mps_coef_);
  }
  // Explicit viscous limit dt <= L0^2 / (4 (nu + nu_t,max)), nu_t,max of the last step's force
  // (0 before the first one); said once when it binds. Collective with the eddy viscosity.
  Real max_dt(Simulation& sim) override {
    Real nut = 0;
    if (cs_ > 0 || lm_ > 0 || ke_) {
      MPI_Allreduce(&nut_local_max_, &nut, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
      nut_run_max_ = std::max(nut_run_max_, nut);
    }
    if (nu_ + nut <= 0) return std::numeric_limits<Real>::infinity();
    Real lim = 0.25 * sim.params().L0 * sim.params().L0 / (nu_ + nut);
    if (implicit_) {  // no limit: the smallest explicit limit of the run is reported
      explicit_limit_min_ = std::min(explicit_limit_min_, lim);
      return std::numeric_limits<Real>::infinity();
    }
    Real want = sim.params().fixed_dt ? sim.params().dt : sim.params().dt_max;
    if (lim < want && !warned_) {
      log_info("cpm: warning: the explicit viscous limit L0^2/(4 (nu + nu_t)) = %.3e s binds: dt reduced from %.3e s", lim, want);
      warned_ = true;
    }
    return lim;
  }
  void finish(Simulation& sim, Json& out) override {
    out.set("nu", nu_);
    out.set("implicit", implicit_);
    if (implicit_) {
      out.set("explicit_limit_min", explicit_limit_min_);  // smallest L0^2/(4 (nu + nu_t)) of the run [s]
      out.set("solves", solves_);
      out.set("iterations_mean", solves_ > 0 ? (double)iterations_ / solves_ : 0.0);
    }
    if (ke_) {
      out.set("free_surface", surface_mps_ ? "mps" : "skip");
      out.set("nu_t_max", nut_run_max_);
      ke_->finish(sim, out);
    }
    if (cs_ > 0 || lm_ > 0) {
      if (cs_ > 0) out.set("smagorinsky", cs_);
      if (lm_ > 0) out.set("mixing_length", lm_);
      if (kappa_ > 0) out.set("kappa", kappa_);
      out.set("free_surface", surface_mps_ ? "mps" : "skip");
      out.set("rate", vorticity_rate_ ? "vorticity" : "strain");
      out.set("nu_t_max", nut_run_max_);  // largest eddy viscosity of the run [m^2/s] (steps of this run)
    }
  }

 private:
  // Every fixed particle's position, on every rank (collective; once: they never move).
  void gather_fixed(Simulation& sim) {
    const ParticleStore& ps = sim.particles();
    const std::int64_t* kind = ps.integer(ps.kind);
    const Real* x = ps.real(ps.pos);
    std::vector<Real> mine;
    for (int i = 0; i < ps.n_local(); ++i)
      if (kind[i] == (int)Kind::Fixed) mine.insert(mine.end(), &x[(size_t)i * kDim], &x[(size_t)i * kDim] + kDim);
    int size = 1;
    MPI_Comm_size(sim.comm(), &size);
    int nm = (int)mine.size();
    std::vector<int> counts(size), offs(size + 1, 0);
    MPI_Allgather(&nm, 1, MPI_INT, counts.data(), 1, MPI_INT, sim.comm());
    for (int r = 0; r < size; ++r) offs[r + 1] = offs[r] + counts[r];
    fixed_.resize(offs[size]);
    MPI_Allgatherv(mine.data(), nm, MPI_DOUBLE, fixed_.data(), counts.data(), offs.data(), MPI_DOUBLE, sim.comm());
    for (int d = 0; d < kDim; ++d) {
      box_lo_[d] = std::numeric_limits<Real>::infinity();
      box_hi_[d] = -std::numeric_limits<Real>::infinity();
    }
    for (size_t k = 0; k < fixed_.size(); k += kDim)
      for (int d = 0; d < kDim; ++d) {
        box_lo_[d] = std::min(box_lo_[d], fixed_[k + d]);
        box_hi_[d] = std::max(box_hi_[d], fixed_[k + d]);
      }
    fixed_gathered_ = true;
  }
  // l_i^2 = min(l, kappa d_i)^2, d_i to the nearest fixed particle or wall.
  Real wall_length2(Simulation& sim, const Real* xi) const {
    const Real reach = lm_ / kappa_;  // beyond it the flow's length applies
    Real d = reach;
    const Walls& walls = sim.walls();
    for (int w = 0; w < walls.size(); ++w)
      d = std::min(d, std::max<Real>(0, walls.planes().distance(w, xi)));
    Real out2 = 0;  // squared distance from the fixed particles' bounding box
    for (int k = 0; k < kDim; ++k) {
      const Real e = std::max({box_lo_[k] - xi[k], xi[k] - box_hi_[k], Real(0)});
      out2 += e * e;
    }
    if (!fixed_.empty() && out2 < d * d) {
      Real best = d * d;
      for (size_t k = 0; k < fixed_.size(); k += kDim) {
        Real r2 = 0;
        for (int c = 0; c < kDim; ++c) r2 += (xi[c] - fixed_[k + c]) * (xi[c] - fixed_[k + c]);
        best = std::min(best, r2);
      }
      d = std::sqrt(best);
    }
    const Real l = std::min(lm_, kappa_ * d);
    return l * l;
  }

  Real kappa_ = 0;
  bool vorticity_rate_ = false;  // nu_t from |w| instead of |S| (`rate: vorticity`)
  bool fixed_gathered_ = false;
  std::vector<Real> fixed_;
  Real box_lo_[kDim] = {}, box_hi_[kDim] = {};
  Real nu_ = 0, cs_ = 0, lm_ = 0, nut_local_max_ = 0, nut_run_max_ = 0, mps_coef_ = 0;
  bool surface_mps_ = false, implicit_ = false;
  PhaseId phase_ = 0, solve_phase_ = 0, stencil_phase_ = 0, pattern_phase_ = 0;
  ParticleStore::Handle h_nut_ = -1;
  Real rtol_ = 1e-10, explicit_limit_min_ = std::numeric_limits<Real>::infinity();
  std::unique_ptr<LinearSystem> sys_;
  std::unique_ptr<KEpsilon> ke_;  // the k-epsilon closure (`k_epsilon:`), or none
  long pattern_rebuild_ = -1, solves_ = 0, iterations_ = 0;
  std::vector<Real> nu_i_, values_, rhs_, sol_, base_;  // base: v^k + dt a before the solve
  std::vector<char> use_mps_;
  std::vector<int> slot_, diag_;  // COO slot of each list entry's block, of each diagonal block
  // 1 where an entry's block is a full 2x2 one: a mirror image, whose wall rule may mix the
  // components. The particle itself and real neighbours (R = I) store only their two diagonal
  // terms: half the entries, for the COO set-up at each rebuild and for ILU alike.
  std::vector<char> full_;

  // A mirror image's velocity as R v + b: b the image of the zero velocity, R column by column.
  void mirror_map(Simulation& sim, int mask, Real R[kDim][kDim], Real* b) const {
    Real zero[kDim] = {}, unit[kDim], col[kDim];
    sim.walls().image_velocity(mask, zero, b);
    for (int k = 0; k < kDim; ++k) {
      for (int d = 0; d < kDim; ++d) unit[d] = d == k ? 1.0 : 0.0;
      sim.walls().image_velocity(mask, unit, col);
      for (int d = 0; d < kDim; ++d) R[d][k] = col[d] - b[d];
    }
  }

  // Pattern: one block per particle (unknowns 2 row + d) and per neighbour-list entry that has
  // a row (owned, ghost, own mirror), whatever this step's valid flags and surface flags.
  void build_pattern(Simulation& sim) {
    ScopedPhase ph(pattern_phase_);
    const ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const std::int64_t* row = ps.integer(sim.h_row);
    const int n = ps.n_local();
    std::vector<std::int64_t> rows, cols;
    slot_.assign(nl.n_entries(), -1);
    full_.assign(nl.n_entries(), 0);
    diag_.assign(n, -1);
    auto block = [&](std::int64_t r, std::int64_t c, bool full) {
      int s0 = (int)rows.size();
      for (int a = 0; a < kDim; ++a)
        for (int b = 0; b < kDim; ++b) {
          if (!full && a != b) continue;
          rows.push_back(kDim * r + a);
          cols.push_back(kDim * c + b);
        }
      return s0;
    };
    for (int i = 0; i < n; ++i) {
      diag_[i] = block(row[i], row[i], false);
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        const std::int64_t c = row[nl.index[e]];
        if (c < 0) continue;
        full_[e] = nl.mask[e] != 0;
        slot_[e] = block(row[i], c, full_[e]);
      }
    }
    values_.assign(rows.size(), 0.0);
    rhs_.assign((size_t)n * kDim, 0.0);
    sol_.assign((size_t)n * kDim, 0.0);
    base_.assign((size_t)n * kDim, 0.0);
    // cpm.ppe_gather: this system is gathered onto rank 0 like the PPE (its rows keyed by the
    // particles' global ids), so that with the closure too the run is the same at every rank count
    // (block Jacobi / ILU(0) depends on the partition).
    const std::int64_t* gid = ps.integer(ps.gid);
    std::vector<std::int64_t> keys((size_t)n * kDim);
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < kDim; ++a) keys[(size_t)i * kDim + a] = kDim * gid[i] + a;
    sys_->set_row_keys(keys);
    sys_->set_pattern(n * kDim, rows, cols);
    pattern_rebuild_ = sim.n_rebuilds();
  }

  // Backward Euler on the viscous term; adds (v* - v^k - dt a) / dt to acc. Collective.
  void solve_implicit(Simulation& sim, std::vector<Real>& acc) {
    const ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const int n = ps.n_local();
    if (pattern_rebuild_ != sim.n_rebuilds() || slot_.size() != (size_t)nl.n_entries() || diag_.size() != (size_t)n)
      build_pattern(sim);
    const Real* v = ps.real(ps.vel);
    const std::int64_t* kind = ps.integer(ps.kind);
    const Real dt = sim.dt(), re = sim.params().re;
    std::fill(values_.begin(), values_.end(), 0.0);
    Real b[kDim];
    for (int i = 0; i < n; ++i) {
      Real* rhs = &rhs_[(size_t)i * kDim];
      const bool fluid = kind[i] == (int)Kind::Fluid;
      for (int d = 0; d < kDim; ++d) {
        rhs[d] = v[(size_t)i * kDim + d] + (fluid ? dt * acc[(size_t)i * kDim + d] : 0.0);
        values_[diag_[i] + d] = 1.0;
        sol_[(size_t)i * kDim + d] = base_[(size_t)i * kDim + d] = rhs[d];
      }
      if (!fluid || !use_mps_[i]) continue;
      const bool mps = use_mps_[i] == 1;
      const Real nu_dt = nu_i_[i] * dt;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        if (!st_.valid[e]) continue;
        const Real c = nu_dt * (mps ? mps_coef_ * pnd_kernel(st_.r[e], re) : st_.lap[e]);
        for (int d = 0; d < kDim; ++d) values_[diag_[i] + d] += c;
        // Neighbour value R v*_j + b: the identity for the particle itself, the wall rule's
        // affine map for a mirror image.
        Real R[kDim][kDim] = {};
        if (nl.mask[e]) {
          mirror_map(sim, nl.mask[e], R, b);
          for (int d = 0; d < kDim; ++d) rhs[d] += c * b[d];
        } else {
          for (int d = 0; d < kDim; ++d) R[d][d] = 1.0;
        }
        if (slot_[e] < 0) throw std::logic_error("viscosity: a neighbour without a row");
        if (full_[e]) {
          for (int a = 0; a < kDim; ++a)
            for (int k = 0; k < kDim; ++k) values_[slot_[e] + a * kDim + k] -= c * R[a][k];
        } else {
          for (int a = 0; a < kDim; ++a) values_[slot_[e] + a] -= c * R[a][a];
        }
      }
    }
    sys_->set_values(values_, rhs_);
    SolveInfo info;
    {
      ScopedPhase ph(solve_phase_);
      info = sys_->solve(sol_);
    }
    ++solves_;
    iterations_ += info.iterations;
    if (!info.converged())
      throw RunFailure("the implicit viscous solve did not converge (" + info.reason_text + " after " +
                       std::to_string(info.iterations) + " iterations, residual " + std::to_string(info.residual) + ")");
    for (int i = 0; i < n; ++i) {
      if (kind[i] != (int)Kind::Fluid || !use_mps_[i]) continue;
      for (int d = 0; d < kDim; ++d) {
        const size_t k = (size_t)i * kDim + d;
        acc[k] += (sol_[k] - base_[k]) / dt;
      }
    }
  }
  Stencils st_;
  bool warned_ = false;
};

std::unique_ptr<Part> make_viscosity(Config& c, const PartContext& x) { return std::make_unique<Viscosity>(c, x); }

}  // namespace cpm
