// The CPM two-step projection (numerics reference, Section 1; Ren et al. 2019, Eqs. 3-10):
//   v* = v^k + dt (nu lap v^k + g),  r* = r^k + dt v*
//   lap p = rho0 div v* / dt + gamma rho0 (n0 - n*) / (n0 dt^2)   (mixed source, Section 1 (c))
//   v^{k+1} = v* - dt grad p / rho0,  r^{k+1} = r^k + (v^k + v^{k+1}) dt / 2
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

// A failed step (NaN, solver divergence, a particle too fast or out of the box) is retried up
// to params.retries times from the state at its start with half the step each time; after that
// the failure stands (collective: every rank fails or retries together), and the simulation is
// put back to the start of the failed step, so that the caller can write that last good state as
// a checkpoint to continue from (src/app/main.cpp). The copy costs a few ms per step against the
// step's seconds at flume sizes.
void Simulation::step() {
  ParticleStore backup = ps_;
  backup.resize_ghost(0);
  const std::vector<double> budget = budget_;
  const double t_start = t_;
  const long step_start = step_;
  const Real dt_start = dt_;
  const StepStats stats_start = stats_;
  auto restore = [&] {
    ps_ = backup;
    budget_ = budget;
    t_ = t_start;
    step_ = step_start;
    dt_ = dt_start;
    stats_ = stats_start;
    force_partition_ = true;  // the particle order of the backup needs a fresh rebuild
  };
  for (int attempt = 0;; ++attempt) {
    try {
      last_attempt_ = attempt >= p_.retries;
      step_once();
      dt_limit_ = 0;
      return;
    } catch (const RunFailure& e) {
      const Real failed_dt = dt_;
      restore();
      if (attempt >= std::max(0, p_.retries)) {
        restored_after_failure_ = failed_ = true;
        throw;
      }
      dt_limit_ = 0.5 * failed_dt;
      ++dt_reductions_;
      log_info("cpm: step %ld failed (%s); retrying with dt = %.3e s", step_ + 1, e.what(), dt_limit_);
    }
  }
}

void Simulation::step_once() {
  const double t0 = wall_time();
  stats_ = StepStats{};
  walls_.set_time(t_);
  for (auto* part : hook_pre_) part->pre_step(*this);
  walls_.set_time(t_);
  walls_.begin_step();
  choose_dt();
  if (force_partition_) {
    force_partition_ = false;
    rebuild(false, true);
  } else if (need_rebuild()) {
    rebuild(false);
  } else {
    ScopedPhase ph(ph_halo_);
    halo_.update(ps_, {ps_.pos, ps_.vel}, {}, comm_);
  }
  const int n = ps_.n_local();
  {
    ScopedPhase ph(ph_predict_);
    Real* x = ps_.real(ps_.pos);
    Real* v = ps_.real(ps_.vel);
    Real* vs = ps_.real(h_vstar);
    pos_old_.assign(x, x + (size_t)n * kDim);
    vel_old_.assign(v, v + (size_t)n * kDim);
    acc_.assign((size_t)n * kDim, 0.0);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < kDim; ++d) acc_[(size_t)i * kDim + d] = p_.gravity[d];
    for (auto* part : hook_force_) part->add_force(*this, acc_);
    const std::int64_t* kind = ps_.integer(ps_.kind);
    for (int i = 0; i < n; ++i) {
      if (kind[i] != (int)Kind::Fluid) {
        // A fixed particle's v* is dt g, like a mirror's: still water then has div v* = 0.
        for (int d = 0; d < kDim; ++d) vs[(size_t)i * kDim + d] = dt_ * p_.gravity[d];
        continue;
      }
      for (int d = 0; d < kDim; ++d) {
        size_t k = (size_t)i * kDim + d;
        vs[k] = v[k] + dt_ * acc_[k];
        x[k] += dt_ * vs[k];
      }
    }
  }
  walls_.set_time(t_ + dt_);
  {
    ScopedPhase ph(ph_halo_);
    halo_.update(ps_, {ps_.pos, h_vstar}, {}, comm_);
  }
  evaluate_at_current_positions();
  {
    ScopedPhase ph(ph_halo_);
    halo_.update(ps_, {}, {h_surface}, comm_);
  }
  flag_surface_sheets();
  solve_pressure();
  {
    ScopedPhase ph(ph_halo_);
    if (h_qcorr >= 0)
      halo_.update(ps_, {h_pressure, h_qcorr}, {}, comm_);
    else
      halo_.update(ps_, {h_pressure}, {}, comm_);
  }
  correct_and_move();
  const Real mass = p_.rho * std::pow(p_.L0, kDim);
  for (size_t q = 0; q < shift_.size(); ++q) budget_[0] -= mass * p_.gravity[q % kDim] * shift_[q];
  for (size_t k = 0; k < hook_post_pos_.size(); ++k) {
    const double e0 = fluid_energy_local();
    hook_post_pos_[k]->post_position(*this);
    budget_[1 + k] += fluid_energy_local() - e0;
  }
  {
    long pushes = 0;
    wall_energy_step_.assign(walls_.size(), 0.0);
    int crossed = walls_.enforce(n, ps_.real(ps_.pos), ps_.real(ps_.vel), p_.wall_min_distance, pushes,
                                 wall_energy_step_.data(), mass, &p_.gravity);
    const size_t first_wall = budget_.size() - wall_energy_step_.size();
    for (size_t w = 0; w < wall_energy_step_.size(); ++w) budget_[first_wall + w] += wall_energy_step_[w];
    long loc[2] = {crossed, pushes}, glob[2];
    MPI_Allreduce(loc, glob, 2, MPI_LONG, MPI_SUM, comm_);
    stats_.wall_crossings = glob[0];
    stats_.wall_pushes = glob[1];
    // A particle that got through a wall in one step means the step was too long: with
    // time.retries the step is redone at half the step (the last attempt keeps the push-back).
    if (glob[0] > 0 && p_.retries > 0 && !last_attempt_) {
      throw RunFailure(std::to_string(glob[0]) + " particle(s) crossed a wall");
    }
    crossings_total_ += glob[0];
  }
  if (step_ + 1 == p_.inject_nan_step && ps_.n_local() > 0 && ps_.integer(ps_.gid)[0] >= 0) {
    int rank;
    MPI_Comm_rank(comm_, &rank);
    if (rank == 0) ps_.real(ps_.vel)[0] = std::numeric_limits<Real>::quiet_NaN();
  }
  check_health();
  t_ += dt_;
  ++step_;
  ksp_total_ += stats_.solve.iterations;
  seconds_stepping_ += wall_time() - t0;
  for (auto* part : hook_post_) part->post_step(*this);
}

// Pairs of a fixed particle and a particle behind the face it stands for (Part::hides) leave the
// stencils: the PPE, the gradients, the density measure and the fixed rows see only the fluid on
// their own side of a thin structure. Then a fixed particle more than L0/2 above all the fluid
// left in its stencil is dry (a face above the waterline): it leaves every stencil too, and its
// row gives p = 0. Dry fixed particles in a stencil broke the hydrostatic gradient of the surface
// particle at the contact line (extrapolated, they carried rho g.(x_k - x_j) < 0; at p = 0 the
// particle's one-sided fit saw air pressure beside it): a surface-piercing block pumped the
// contact line and blew up in still water. Mirror images keep their pairs (the structure's image).
void Simulation::hide_fixed_pairs() {
  if (hook_hide_.empty()) return;
  const Real* x = ps_.real(ps_.pos);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  const int fixed = (int)Kind::Fixed;
  const int n = ps_.n_local();
  auto pair_fixed = [&](int i, int e, int j) {
    return !nl_.mask[e] && st_.valid[e] && (kind[i] == fixed) != (kind[j] == fixed);
  };
  for (int i = 0; i < n; ++i)
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      const int j = nl_.index[e];
      if (!pair_fixed(i, e, j)) continue;
      const Real* xf = kind[i] == fixed ? &x[(size_t)i * kDim] : &x[(size_t)j * kDim];
      const Real* xo = kind[i] == fixed ? &x[(size_t)j * kDim] : &x[(size_t)i * kDim];
      for (auto* part : hook_hide_)
        if (part->hides(xf, xo)) {
          st_.valid[e] = 0;
          break;
        }
    }
  std::int64_t* dry = ps_.integer(h_dry_);
  const Real up_wet = -0.5 * p_.L0 * norm(p_.gravity);
  for (int i = 0; i < n; ++i) {
    if (kind[i] != fixed) continue;
    Real up_max = -1e300;  // height (times |g|) of a fluid neighbour over the fixed particle
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      if (!st_.valid[e] || kind[nl_.index[e]] == fixed) continue;
      Real up = 0;
      for (int d = 0; d < kDim; ++d) up -= p_.gravity[d] * st_.dx[(size_t)e * kDim + d];
      up_max = std::max(up_max, up);
    }
    dry[i] = up_max < up_wet;
  }
  {
    ScopedPhase ph(ph_halo_);
    halo_.update(ps_, {}, {h_dry_}, comm_);
  }
  dry = ps_.integer(h_dry_);
  for (int i = 0; i < n; ++i)
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      const int j = nl_.index[e];
      if (pair_fixed(i, e, j) && dry[kind[i] == fixed ? i : j]) st_.valid[e] = 0;
    }
}

void Simulation::evaluate_at_current_positions() {
  {
    ScopedPhase ph(ph_wls_);
    compute_geometry(ps_, nl_, walls_.planes(), p_.re, st_);
    hide_fixed_pairs();
    compute_wls(nl_, p_.wls, st_);
  }
  ScopedPhase ph(ph_fs_);
  compute_pnd(nl_, st_, p_.re, pnd_);
  // The density deficit (rho0 - rho*) / rho0 of the density term: 1 - n/n0 by the PND, or
  // A/A0 - 1 by the Voronoi cell (linear in the area, so its mean over the particles is the
  // volume change exactly, with no bias from the spread of the cell areas).
  if (p_.source != StepParams::Source::Divergence) {
    if (p_.density_measure == StepParams::DensityMeasure::Voronoi) {
      compute_voronoi_density(nl_, st_, p_.L0, p_.re, dens_);
      for (Real& r : dens_) r = r > 0 ? 1 / r - 1 : 0.0;
    } else {
      dens_.resize(pnd_.size());
      for (size_t i = 0; i < pnd_.size(); ++i) dens_[i] = 1 - pnd_[i] / n0_;
    }
  }
  const ArcWalls arc_walls{&walls_.planes(), ps_.real(ps_.pos), p_.arc_wall_skin};
  detect_free_surface(nl_, st_, p_.arc_radius, surface_, normal_, p_.arc_min_gap, &arc_walls);
  std::int64_t* sf = ps_.integer(h_surface);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  long loc[4] = {0, st_.n_fallback, 0, 0};  // surface, fallbacks, interior, enclosed-void rims
  double vol = 0;
  surface_reason_.assign(ps_.n_local(), 0);
  for (int i = 0; i < ps_.n_local(); ++i) {
    char& why = surface_reason_[i];
    if (surface_[i]) why = 1;
    // A particle whose second-order fit was refused gets p = 0 like a surface particle; fixed
    // particles never do.
    if (st_.fallback[i] && !surface_[i]) surface_[i] = 1, why = 2;
    // Optional second criterion (MPS): a particle much sparser than the lattice is on the surface.
    if (p_.surface_pnd_ratio > 0 && !surface_[i] && pnd_[i] < p_.surface_pnd_ratio * n0_) surface_[i] = 1, why = 3;
    // Third (cpm.surface_max_gap, 90 deg by default): the neighbours within r_e leave a wide
    // angular gap (a one-sided neighbourhood that the arc method calls covered because surface
    // particles crowd it). The gap's middle is the normal; below the threshold it is reset.
    if (p_.surface_max_gap > 0 && !surface_[i] && kind[i] == (int)Kind::Fluid &&
        max_angular_gap(nl_, st_, i, p_.re, &normal_[(size_t)i * kDim]) > p_.surface_max_gap)
      surface_[i] = 1, why = 4;
    else if (p_.surface_max_gap > 0 && !surface_[i])
      normal_[(size_t)i * kDim] = normal_[(size_t)i * kDim + 1] = 0;
    if (kind[i] != (int)Kind::Fluid) surface_[i] = 0, why = 0;
    sf[i] = surface_[i];
    if (kind[i] != (int)Kind::Fluid) continue;
    if (surface_[i]) {
      ++loc[0];
    } else {
      vol += std::fabs(pnd_[i] - n0_) / n0_;
      ++loc[2];
    }
  }
  if (voids_) {
    // cpm.enclosed_voids: report. A hole inside the water that no path of empty space connects
    // to the atmosphere (or to a wall) is no free surface, though the arc method flags its rim and
    // p = 0 holds it open: such rims are found and counted here (snapshots mark them). Solving them
    // as interior particles instead was tried and is not kept (docs/validation.md, session 16).
    const int n = ps_.n_local();
    std::vector<char> cand((size_t)n, 0);
    for (int i = 0; i < n; ++i) cand[i] = surface_[i] && !st_.fallback[i] && kind[i] == (int)Kind::Fluid;
    EnclosedVoids::Options opt;
    if (p_.enclosed_voids_interior) opt.cell = 0.25, opt.small_area = p_.enclosed_void_max_area;
    stats_.void_cells = voids_->find(comm_, n, ps_.real(ps_.pos), walls_.planes(), p_.L0, p_.re, cand, enclosed_, opt);
    for (int i = 0; i < n; ++i) loc[3] += enclosed_[i] != 0;
    // cpm.enclosed_voids: interior. The rim of a small hole (a few particles' size, opened by the
    // disorder of the water beside a structure) is solved as interior: at p = 0 it drained the
    // pressure around it (q down by 200-900 Pa on dozens of particles in the gentle breakwater's
    // lee at 10 mm, session 58). A large hole (a vortex core, the crest's separation bubble) stays
    // at p = 0: solved as interior, its rims' one-sided Laplacian failed (session 16).
    if (p_.enclosed_voids_interior)
      for (int i = 0; i < n; ++i) {
        if (enclosed_[i] != 2) continue;
        surface_[i] = 0;
        sf[i] = 0;
        surface_reason_[i] = 0;
        normal_[(size_t)i * kDim] = normal_[(size_t)i * kDim + 1] = 0;
        --loc[0];
        ++loc[2];
        vol += std::fabs(pnd_[i] - n0_) / n0_;
      }
  }
  long glob[4];
  MPI_Allreduce(loc, glob, 4, MPI_LONG, MPI_SUM, comm_);
  stats_.n_enclosed = glob[3];
  enclosed_total_ += glob[3];
  double gvol = 0;
  MPI_Allreduce(&vol, &gvol, 1, MPI_DOUBLE, MPI_SUM, comm_);
  stats_.n_surface = glob[0];
  stats_.n_fallback = glob[1];
  fallback_total_ += glob[1];
  stats_.volume_error = glob[2] > 0 ? gvol / glob[2] : 0;
}

// cpm.surface_neighbor_fraction: an interior fluid particle most of whose neighbourhood is free
// surface (a sheet or jet one or two particles thick, or a particle left among falsely flagged
// ones inside the water) gets p = 0 too. Unflagged, it is the only unknown among Dirichlet rows:
// its pressure is its source over its diagonal, and the one-sided gradient -p_i sum_j a_ij
// accelerates it into its neighbours (a jet particle landing behind the breakwater went from 2.1
// to 4.8 m/s in 10 ms at 10 mm; docs/validation.md, session 30). One pass on the flags of the tests
// above (it does not spread), then the ghosts' flags are refreshed.
void Simulation::flag_surface_sheets() {
  if (p_.surface_neighbor_fraction <= 0) return;
  const int n = ps_.n_local();
  std::int64_t* sf = ps_.integer(h_surface);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  std::vector<int> add;
  for (int i = 0; i < n; ++i) {
    if (sf[i] || kind[i] != (int)Kind::Fluid) continue;
    int m = 0, s = 0;
    Real c[kDim] = {};
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      if (!st_.valid[e]) continue;
      ++m;
      s += sf[nl_.index[e]] && kind[nl_.index[e]] == (int)Kind::Fluid;
      for (int d = 0; d < kDim; ++d) c[d] += st_.dx[(size_t)e * kDim + d];
    }
    if (m == 0 || s <= p_.surface_neighbor_fraction * m) continue;
    add.push_back(i);
    // The normal points away from the neighbours' centroid (zero if they are balanced).
    Real len = 0;
    for (int d = 0; d < kDim; ++d) len += c[d] * c[d];
    len = std::sqrt(len);
    for (int d = 0; d < kDim; ++d) normal_[(size_t)i * kDim + d] = len > 0 ? -c[d] / len : 0.0;
  }
  for (int i : add) sf[i] = surface_[i] = 1, surface_reason_[i] = 5;
  long loc = (long)add.size(), glob = 0;
  MPI_Allreduce(&loc, &glob, 1, MPI_LONG, MPI_SUM, comm_);
  stats_.n_surface += glob;
  sheet_total_ += glob;
  if (glob == 0) return;  // collective: every rank skips the refresh together
  ScopedPhase ph(ph_halo_);
  halo_.update(ps_, {}, {h_surface}, comm_);
}

static std::string fallback_text(const SolveInfo& info) {
  return info.fallback ? " with the fallback solver, after " + info.failed_reason_text + " with the default one" : "";
}

void Simulation::note_fallback(const SolveInfo& info, const char* what) {
  if (!info.fallback || !info.converged()) return;
  ++ksp_fallbacks_;
  log_info("cpm: step %ld: the %s solve failed (%s); the fallback solver (ppe_fallback_, BoomerAMG strong "
           "threshold 0.5) converged, %d iterations in all", step_ + 1, what, info.failed_reason_text.c_str(),
           info.iterations);
}

void Simulation::solve_pressure() {
  const int n = ps_.n_local();
  const Real* x = ps_.real(ps_.pos);
  const Real* v = ps_.real(ps_.vel);
  const Real* vs = ps_.real(h_vstar);
  Real* p = ps_.real(h_pressure);
  const std::int64_t* sf = ps_.integer(h_surface);
  const std::int64_t* row = ps_.integer(h_row);
  const Real rho = p_.rho, dt = dt_;
  const Real div_w = p_.source == StepParams::Source::Pnd ? 0.0 : rho / dt;
  const Real pnd_w = p_.source == StepParams::Source::Divergence
                         ? 0.0
                         : (p_.source == StepParams::Source::Pnd ? 1.0 : density_fraction()) * rho / (dt * dt);
  {
    ScopedPhase ph(ph_asm_);
    std::fill(coo_values_.begin(), coo_values_.end(), 0.0);
    Real img[kDim];
    // Local row index k of owned fluid particle i: rows are contiguous in particle order.
    const std::int64_t* kind = ps_.integer(ps_.kind);
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (row[i] < 0) continue;
      const int kk = k++;
      if (kind[i] != (int)Kind::Fluid) {
        rhs_q_[kk] = 0.0;
        fixed_row(i, kk);
        continue;
      }
      rhs_q_[kk] = 0.0;
      if (sf[i]) {
        coo_values_[coo_diag_[i]] = 1.0;
        rhs_[kk] = 0.0;
        continue;
      }
      Real div = 0, sum_c = 0, b = 0;
      bool near_surface = false;
      const Real* vsi = &vs[(size_t)i * kDim];
      for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
        if (!st_.valid[e]) continue;
        const int j = nl_.index[e];
        const Real* uj = &vs[(size_t)j * kDim];
        if (nl_.mask[e]) {
          walls_.image_vstar(nl_.mask[e], &v[(size_t)j * kDim], p_.gravity, dt, img);
          uj = img;
        }
        for (int d = 0; d < kDim; ++d) div += st_.grad[(size_t)e * kDim + d] * (uj[d] - vsi[d]);
        const Real c = st_.lap[e];
        sum_c += c;
        if (nl_.mask[e]) b -= c * walls_.image_pressure_offset(nl_.mask[e], &x[(size_t)j * kDim], rho, p_.gravity);
        if (coo_slot_[e] >= 0 && !sf[j]) coo_values_[coo_slot_[e]] -= c;
        near_surface = near_surface || (sf[j] && kind[j] == (int)Kind::Fluid);
      }
      // The PND term restores the density of particles with a full neighbourhood only: next to
      // the surface, n < n0 is the truncated neighbourhood, and "restoring" it pumps energy into
      // a moving surface (a solitary wave grew by 23 % over 10 h at h/L0 = 10; docs/stability.md).
      const bool pnd_here = !near_surface || p_.pnd_source_near_surface;
      const Real dn = pnd_w != 0 ? dens_[i] : 0.0;
      const Real pnd_b = pnd_here ? pnd_w * dn : 0.0;
      if (h_qcorr >= 0)
        rhs_q_[kk] = -pnd_b;
      else
        b += pnd_b;
      b += div_w * div;
      // Negated so that the diagonal is positive (what BoomerAMG expects). The optional shift
      // makes a fluid pocket without any free-surface particle (pure Neumann, singular) solvable.
      coo_values_[coo_diag_[i]] += sum_c * (1 + p_.ppe_diagonal_shift);
      rhs_[kk] = -b;
    }
    ppe_->set_values(coo_values_, rhs_);
  }
  {
    ScopedPhase ph(ph_solve_);
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (row[i] >= 0) psol_[k++] = p[i];
    stats_.solve = ppe_->solve(psol_);
  }
  note_fallback(stats_.solve, "pressure");
  if (!stats_.solve.converged()) {
    // The failed system itself, for `cpm_ppe_replay` (try other -ppe_ solver options on it).
    const std::string where = dump_failed_ppe();
    ++ksp_failures_;
    fail("pressure solver did not converge (KSP reason " + stats_.solve.reason_text + ", " +
             std::to_string(stats_.solve.iterations) + " iterations" + fallback_text(stats_.solve) + "; " +
             where + ")", {});
  }
  int k = 0;
  for (int i = 0; i < n; ++i) {
    if (row[i] < 0) continue;
    Real val = psol_[k++];
    if (sf[i]) val = 0;
    if (p_.clamp_negative_pressure && val < 0) val = 0;
    p[i] = val;
  }
  if (h_qcorr < 0) return;
  // The PND term as a second right-hand side of the same matrix (the preconditioner is reused):
  // q = 0 on the surface, homogeneous Neumann on walls and structures.
  Real* q = ps_.real(h_qcorr);
  {
    ScopedPhase ph(ph_solve_);
    ppe_->set_rhs(rhs_q_);
    k = 0;
    for (int i = 0; i < n; ++i)
      if (row[i] >= 0) qsol_[k++] = q[i];
    const SolveInfo qi = ppe_->solve(qsol_);
    note_fallback(qi, "density-correction");
    stats_.solve.iterations += qi.iterations;
    if (!qi.converged()) {
      const std::string where = dump_failed_ppe();
      ++ksp_failures_;
      fail("density-correction solve did not converge (KSP reason " + qi.reason_text + ", " +
               std::to_string(qi.iterations) + " iterations" + fallback_text(qi) + "; " + where + ")", {});
    }
  }
  k = 0;
  for (int i = 0; i < n; ++i) {
    if (row[i] < 0) continue;
    const Real val = qsol_[k++];
    q[i] = sf[i] ? 0 : val;
  }
}

// Row of a fixed (structure) particle k: its pressure extrapolated from the fluid around it
// with the hydrostatic Neumann condition dp/dn = rho g.n (Ren et al. 2019):
//   p_k = sum_j w_j (p_j + rho g.(x_k - x_j)) / sum_j w_j     over fluid neighbours j (and images)
// With no fluid near (or a dry one, hide_fixed_pairs: all its pairs are left out), p_k = 0.
void Simulation::fixed_row(int i, int kk) {
  const Real* x = ps_.real(ps_.pos);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  const std::int64_t* sf = ps_.integer(h_surface);
  Real wsum = 0;
  for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e)
    if (st_.valid[e] && kind[nl_.index[e]] == (int)Kind::Fluid) wsum += weight_value(p_.wls.weight, st_.r[e], p_.re);
  coo_values_[coo_diag_[i]] = 1.0;
  rhs_[kk] = 0.0;
  if (wsum <= 0) return;
  Real b = 0;
  for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
    const int j = nl_.index[e];
    if (!st_.valid[e] || kind[j] != (int)Kind::Fluid) continue;
    const Real w = weight_value(p_.wls.weight, st_.r[e], p_.re) / wsum;
    Real gdx = 0;  // g.(x_k - x_j'), x_j' - x_k = dx
    for (int d = 0; d < kDim; ++d) gdx -= p_.gravity[d] * st_.dx[(size_t)e * kDim + d];
    b += w * p_.rho * gdx;
    if (nl_.mask[e]) b += w * walls_.image_pressure_offset(nl_.mask[e], &x[(size_t)j * kDim], p_.rho, p_.gravity);
    if (coo_slot_[e] >= 0 && !sf[j]) coo_values_[coo_slot_[e]] -= w;
  }
  rhs_[kk] = b;
}

void Simulation::correct_and_move() {
  ScopedPhase ph(ph_correct_);
  const int n = ps_.n_local();
  Real* x = ps_.real(ps_.pos);
  Real* v = ps_.real(ps_.vel);
  const Real* vs = ps_.real(h_vstar);
  const Real* p = ps_.real(h_pressure);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  const Real rho = p_.rho;
  Real vmax = 0;
  const Real* qc = h_qcorr >= 0 ? ps_.real(h_qcorr) : nullptr;
  shift_.assign(qc ? (size_t)n * kDim : 0, 0.0);
  for (int i = 0; i < n; ++i) {
    if (kind[i] != (int)Kind::Fluid) continue;
    const bool first = surface_[i] && p_.first_order_surface_gradient;
    const std::vector<Real>& a = first ? st_.grad1 : st_.grad;
    Real gp[kDim] = {};
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      if (!st_.valid[e]) continue;
      const int j = nl_.index[e];
      Real pj = p[j];
      if (nl_.mask[e]) pj += walls_.image_pressure_offset(nl_.mask[e], &x[(size_t)j * kDim], rho, p_.gravity);
      for (int d = 0; d < kDim; ++d) gp[d] += a[(size_t)e * kDim + d] * (pj - p[i]);
    }
    Real v2 = 0;
    for (int d = 0; d < kDim; ++d) {
      size_t q = (size_t)i * kDim + d;
      v[q] = vs[q] - dt_ * gp[d] / rho;
      v2 += v[q] * v[q];
    }
    vmax = std::max(vmax, v2);
    if (qc) {
      // Density correction of the position only: -dt^2 grad q / rho (same gradient stencil).
      Real gq[kDim] = {};
      for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
        if (!st_.valid[e]) continue;
        const Real dq = qc[nl_.index[e]] - qc[i];
        for (int d = 0; d < kDim; ++d) gq[d] += a[(size_t)e * kDim + d] * dq;
      }
      for (int d = 0; d < kDim; ++d) shift_[(size_t)i * kDim + d] = -dt_ * dt_ * gq[d] / rho;
    }
  }
  // Positions after all gradients are taken (the loop above reads x of neighbours at r*).
  for (int i = 0; i < n; ++i) {
    if (kind[i] != (int)Kind::Fluid) continue;
    for (int d = 0; d < kDim; ++d) {
      size_t q = (size_t)i * kDim + d;
      x[q] = pos_old_[q] + 0.5 * dt_ * (vel_old_[q] + v[q]) + (qc ? shift_[q] : 0.0);
    }
  }
  Real g;
  MPI_Allreduce(&vmax, &g, 1, MPI_DOUBLE, MPI_MAX, comm_);
  stats_.vmax = std::sqrt(g);
}

void Simulation::check_health() {
  const int n = ps_.n_local();
  const Real* x = ps_.real(ps_.pos);
  const Real* v = ps_.real(ps_.vel);
  const Real* p = ps_.real(h_pressure);
  std::vector<int> bad;
  std::string what;
  for (int i = 0; i < n; ++i) {
    bool ok = std::isfinite(p[i]);
    for (int d = 0; d < kDim; ++d) ok = ok && std::isfinite(x[(size_t)i * kDim + d]) && std::isfinite(v[(size_t)i * kDim + d]);
    if (!ok) bad.push_back(i);
  }
  if (any_rank(!bad.empty(), comm_)) fail("NaN or Inf in position, velocity or pressure", bad);
  if (p_.max_speed > 0) {
    for (int i = 0; i < n; ++i) {
      Real v2 = 0;
      for (int d = 0; d < kDim; ++d) v2 += v[(size_t)i * kDim + d] * v[(size_t)i * kDim + d];
      if (v2 > p_.max_speed * p_.max_speed) bad.push_back(i);
    }
    if (any_rank(!bad.empty(), comm_)) fail("particle speed above cpm.max_speed", bad);
  }
  for (int i = 0; i < n; ++i)
    if (grid_.cell_of(&x[(size_t)i * kDim]) < 0) bad.push_back(i);
  if (any_rank(!bad.empty(), comm_)) fail("particles left the domain box", bad);
}

Real Simulation::lap_diag(int i) const {
  if (i >= nl_.n_local() || st_.lap.size() != (size_t)nl_.n_entries()) return 0;
  Real s = 0;
  for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) s += st_.valid[e] ? st_.lap[e] : 0.0;
  return s * p_.L0 * p_.L0;
}

std::string Simulation::dump_failed_ppe() {
  const std::string path = out_dir_ + "/failed_ppe.petsc";
  // Rank 0 writes the binary file (PETSc's open would fail on rank 0 only).
  if (!rank0_can_create(path, comm_)) return "the system could not be written to " + path;
  ppe_->dump(path);
  return "system in " + path;
}

void Simulation::fail(const std::string& what, const std::vector<int>& bad_local) {
  // Collective: every rank arrives here together (decided by a reduction).
  int rank;
  MPI_Comm_rank(comm_, &rank);
  long nbad = (long)bad_local.size(), nbad_g = 0;
  MPI_Allreduce(&nbad, &nbad_g, 1, MPI_LONG, MPI_SUM, comm_);
  // Last good state: the start of this step (pos_old_, vel_old_) where it was saved.
  const int n = ps_.n_local();
  const bool have_old = pos_old_.size() == (size_t)n * kDim && vel_old_.size() == (size_t)n * kDim;
  std::ostringstream name;
  name << out_dir_ << "/failure_state.rank" << rank << ".csv";
  std::ofstream out(name.str());
  if (out) {
    out << "# cpm failure dump: " << what << " in step " << step_ + 1 << " (from t = " << t_
        << " s); x, u: state at the start of that step, p: its pressure\n";
    out << "global_id,x,y,u,v,p,pnd_ratio,free_surface,lap_diag,bad\n";
    const Real* x = have_old ? pos_old_.data() : ps_.real(ps_.pos);
    const Real* v = have_old ? vel_old_.data() : ps_.real(ps_.vel);
    const Real* p = ps_.real(h_pressure);
    const std::int64_t* gid = ps_.integer(ps_.gid);
    std::vector<char> isbad(n, 0);
    for (int i : bad_local) isbad[i] = 1;
    for (int i = 0; i < n; ++i)
      out << gid[i] << "," << x[(size_t)i * kDim] << "," << x[(size_t)i * kDim + 1] << ","
          << v[(size_t)i * kDim] << "," << v[(size_t)i * kDim + 1] << "," << p[i] << ","
          << (i < (int)pnd_.size() ? pnd_[i] / n0_ : 0.0) << "," << (i < (int)surface_.size() ? (int)surface_[i] : 0)
          << "," << lap_diag(i) << "," << (int)isbad[i] << "\n";
  }
  std::ostringstream msg;
  msg << what << " in step " << step_ + 1 << " (from t = " << t_ << " s)";
  if (nbad_g > 0) {
    msg << "; " << nbad_g << " particle(s) affected";
    if (!bad_local.empty()) {
      const std::int64_t* gid = ps_.integer(ps_.gid);
      const Real* x = ps_.real(ps_.pos);
      int i = bad_local[0];
      msg << " (on rank " << rank << " e.g. id " << gid[i] << " at (" << x[(size_t)i * kDim] << ", "
          << x[(size_t)i * kDim + 1] << "))";
    }
  }
  out.close();
  const bool dumped = !any_rank(!out, comm_);  // a full or unwritable folder: say so, not where
  if (dumped)
    msg << "; last good state in " << out_dir_ << "/failure_state.rank*.csv";
  else
    msg << "; the last good state could not be written to " << out_dir_ << "/failure_state.rank*.csv";
  // Rank 0 may not hold a bad particle: let the lowest rank that does tell its example.
  int who = bad_local.empty() ? 1 << 30 : rank, first = 0;
  MPI_Allreduce(&who, &first, 1, MPI_INT, MPI_MIN, comm_);
  std::string text = msg.str();
  if (first != (1 << 30) && first != 0) {
    long len = (long)text.size();
    MPI_Bcast(&len, 1, MPI_LONG, first, comm_);
    text.resize(len);
    MPI_Bcast(text.data(), (int)len, MPI_CHAR, first, comm_);
  }
  failed_ = true;
  throw RunFailure(text);
}

}  // namespace cpm
