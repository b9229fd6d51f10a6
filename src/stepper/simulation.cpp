#include "cpm/stepper/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"

namespace cpm {

Simulation::Simulation(MPI_Comm comm, const StepParams& p) : comm_(comm), p_(p) {
  h_vstar = ps_.add_real("vstar", kDim, true);
  h_pressure = ps_.add_real("pressure", 1, true);
  h_surface = ps_.add_int("free_surface", true);
  h_row = ps_.add_int("ppe_row", true);
  if (p_.pnd_term == StepParams::PndTerm::Position && p_.source == StepParams::Source::Mixed &&
      (p_.gamma > 0 || p_.density_relaxation_time > 0))
    h_qcorr = ps_.add_real("pnd_correction", 1, true);
  ps_.set_halo_real(ps_.vel, true);  // image v* of a ghost source uses its v^k
  if (p_.find_enclosed_voids) voids_ = std::make_unique<EnclosedVoids>();
  ph_migrate_ = register_phase("migrate");
  ph_halo_ = register_phase("halo");
  ph_neigh_ = register_phase("neighbours");
  ph_predict_ = register_phase("predict");
  ph_fs_ = register_phase("free_surface");
  ph_wls_ = register_phase("wls");
  ph_asm_ = register_phase("assembly");
  ph_solve_ = register_phase("solve");
  ph_correct_ = register_phase("correct");
  n0_ = lattice_pnd(p_.L0, p_.re);
}

Simulation::~Simulation() = default;

Real Simulation::density_fraction() const {
  if (p_.density_relaxation_time > 0) return std::min<Real>(1.0, dt_ / p_.density_relaxation_time);
  return p_.gamma;
}

void Simulation::add_part(std::unique_ptr<Part> part) { parts_.push_back(std::move(part)); }

std::vector<std::string> Simulation::part_names() const {
  std::vector<std::string> n;
  for (auto& p : parts_) n.push_back(p->name());
  return n;
}

double Simulation::last_wall_push_energy(int w) const {
  double loc = w >= 0 && w < (int)wall_energy_step_.size() ? wall_energy_step_[w] : 0.0, glob = 0;
  MPI_Allreduce(&loc, &glob, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return glob;
}

void Simulation::fluid_energies_local(double& kinetic, double& potential) const {
  const Real* x = ps_.real(ps_.pos);
  const Real* v = ps_.real(ps_.vel);
  const std::int64_t* kind = ps_.integer(ps_.kind);
  const Real m = p_.rho * std::pow(p_.L0, kDim);
  kinetic = potential = 0;
  for (int i = 0; i < ps_.n_local(); ++i) {
    if (kind[i] != (int)Kind::Fluid) continue;
    for (int d = 0; d < kDim; ++d) {
      const size_t q = (size_t)i * kDim + d;
      kinetic += 0.5 * m * v[q] * v[q];
      potential -= m * p_.gravity[d] * x[q];
    }
  }
}

double Simulation::fluid_energy_local() const {
  double k, p;
  fluid_energies_local(k, p);
  return k + p;
}

std::vector<double> Simulation::energy_budget() const {
  std::vector<double> g(budget_.size(), 0.0);
  MPI_Allreduce(budget_.data(), g.data(), (int)budget_.size(), MPI_DOUBLE, MPI_SUM, comm_);
  return g;
}

long Simulation::n_global() const {
  long n = ps_.n_local(), g = 0;
  MPI_Allreduce(&n, &g, 1, MPI_LONG, MPI_SUM, comm_);
  return g;
}

std::vector<std::pair<std::string, std::string>> Simulation::ppe_options() const {
  return ppe_ ? ppe_->options() : ppe_yaml_;
}

void Simulation::set_restart(const RestartInfo& r) {
  restarting_ = true;
  restart_ = r;
  t_ = r.time;
  dt_ = r.dt;
  step_ = r.step;
  first_step_ = r.step;
  ksp_total_ = r.ksp_total;
  first_ksp_total_ = r.ksp_total;
  stats_.vmax = r.vmax;
}

void Simulation::initialize(const CellGrid& grid) {
  grid_ = grid;
  walls_.set_time(t_);
  for (auto& part : parts_) {
    unsigned hooks = part->setup(*this);
    if (hooks & Part::kPreStep) hook_pre_.push_back(part.get());
    if (hooks & Part::kForce) hook_force_.push_back(part.get());
    if (hooks & Part::kPostPosition) hook_post_pos_.push_back(part.get());
    if (hooks & Part::kPostStep) hook_post_.push_back(part.get());
    if (hooks & Part::kTimeStep) hook_dt_.push_back(part.get());
    if (hooks & Part::kHidesFixed) {
      hook_hide_.push_back(part.get());
      if (h_dry_ < 0) h_dry_ = ps_.add_int("dry_fixed", true);
    }
    if (restarting_) {
      auto it = restart_.parts.find(part->name());
      part->restore_state(*this, it != restart_.parts.end() ? it->second : PartState{});
    }
  }
  budget_names_ = {"density_term"};
  for (auto* part : hook_post_pos_) budget_names_.push_back(part->name());
  // One column per wall: which wall's push-back gives (or takes) the energy.
  for (int w = 0; w < walls_.size(); ++w)
    budget_names_.push_back("wall_push_" + (walls_.spec(w).name.empty() ? std::to_string(w) : walls_.spec(w).name));
  budget_.assign(budget_names_.size(), 0.0);
  walls_.set_time(t_);
  ppe_ = std::make_unique<LinearSystem>(comm_, "ppe_", ppe_yaml_, p_.ppe_gather);
  // First partition from the particles as generated (each rank holds a share).
  std::vector<int> counts(grid_.n_cells(), 0);
  const Real* x = ps_.real(ps_.pos);
  int outside = 0;
  for (int i = 0; i < ps_.n_local(); ++i) {
    int c = grid_.cell_of(&x[(size_t)i * kDim]);
    if (c >= 0) ++counts[c];
    else ++outside;
  }
  if (any_rank(outside > 0, comm_))
    throw InputError("the initial particles do not all lie inside the domain box");
  dec_.partition(grid_, counts, comm_);
  const Real vmax = stats_.vmax;
  rebuild(true);
  stats_.vmax = vmax;  // a restart keeps the last step's figures (particle shifting reads vmax)
  if (!restarting_)
    for (auto* part : hook_post_) part->post_step(*this);
}

void Simulation::assign_rows() {
  // One unknown per particle: fluid particles carry the PPE, fixed (structure) particles the
  // Neumann condition (projection_step.cpp, fixed rows).
  std::int64_t* row = ps_.integer(h_row);
  long n = ps_.n_local();
  long begin = 0;
  MPI_Exscan(&n, &begin, 1, MPI_LONG, MPI_SUM, comm_);
  int rank;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) begin = 0;
  long r = begin;
  for (int i = 0; i < ps_.n_local(); ++i) row[i] = r++;
  n_rows_local_ = (int)n;
}

void Simulation::rebuild(bool first, bool partition) {
  ++n_rebuilds_;
  int size;
  MPI_Comm_size(comm_, &size);
  {
    ScopedPhase ph(ph_migrate_);
    int escaped = migrate(ps_, grid_, dec_, comm_);
    if (any_rank(escaped > 0, comm_)) {
      std::vector<int> bad;
      const Real* x = ps_.real(ps_.pos);
      for (int i = 0; i < ps_.n_local(); ++i)
        if (grid_.cell_of(&x[(size_t)i * kDim]) < 0) bad.push_back(i);
      fail("particles left the domain box", bad);
    }
    if (!first && size > 1) {
      long nl = ps_.n_local(), nmax = 0, nsum = 0;
      MPI_Allreduce(&nl, &nmax, 1, MPI_LONG, MPI_MAX, comm_);
      MPI_Allreduce(&nl, &nsum, 1, MPI_LONG, MPI_SUM, comm_);
      if (partition || (nsum > 0 && (double)nmax * size / nsum > p_.repartition_imbalance)) {
        std::vector<int> counts(grid_.n_cells(), 0);
        const Real* x = ps_.real(ps_.pos);
        for (int i = 0; i < ps_.n_local(); ++i) ++counts[grid_.cell_of(&x[(size_t)i * kDim])];
        dec_.partition(grid_, counts, comm_);
        migrate(ps_, grid_, dec_, comm_);
      }
    }
    // Owned particles in (cell, global id) order: cache-friendly and independent of history.
    const int n = ps_.n_local();
    const Real* x = ps_.real(ps_.pos);
    const std::int64_t* gid = ps_.integer(ps_.gid);
    std::vector<int> cell(n), order(n);
    for (int i = 0; i < n; ++i) cell[i] = grid_.cell_of(&x[(size_t)i * kDim]);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return cell[a] != cell[b] ? cell[a] < cell[b] : gid[a] < gid[b];
    });
    ps_.permute_local(order);
    assign_rows();
  }
  {
    ScopedPhase ph(ph_halo_);
    halo_.build_plan(ps_, grid_, dec_, comm_);
    halo_.exchange_all(ps_, comm_);
  }
  {
    ScopedPhase ph(ph_neigh_);
    build_neighbor_list(ps_, grid_, walls_.planes(), p_.re + p_.skin, nl_);
    const Real* x = ps_.real(ps_.pos);
    pos_build_.assign(x, x + (size_t)ps_.n_local() * kDim);
    wall_disp_build_.resize(walls_.size());
    for (int w = 0; w < walls_.size(); ++w) wall_disp_build_[w] = walls_.displacement(w);
  }
  {
    ScopedPhase ph(ph_asm_);
    build_ppe_pattern();
  }
  stats_.rebuilt = true;
}

bool Simulation::need_rebuild() {
  const int n = ps_.n_local();
  const Real* x = ps_.real(ps_.pos);
  const Real* v = ps_.real(ps_.vel);
  Real loc[2] = {0, 0};
  for (int i = 0; i < n; ++i) {
    Real d2 = 0, v2 = 0;
    for (int d = 0; d < kDim; ++d) {
      Real h = x[(size_t)i * kDim + d] - pos_build_[(size_t)i * kDim + d];
      d2 += h * h;
      v2 += v[(size_t)i * kDim + d] * v[(size_t)i * kDim + d];
    }
    loc[0] = std::max(loc[0], d2);
    loc[1] = std::max(loc[1], v2);
  }
  Real glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_MAX, comm_);
  Real wall = 0;
  for (int w = 0; w < walls_.size(); ++w)
    wall = std::max(wall, std::fabs(walls_.displacement(w) - wall_disp_build_[w]));
  // Within this step the particles move to r* and r^{k+1}, each less than dt (|v| + dt g).
  Real ahead = 2 * dt_ * (std::sqrt(glob[1]) + dt_ * norm(p_.gravity));
  return std::sqrt(glob[0]) + wall + ahead > 0.5 * p_.skin;
}

void Simulation::build_ppe_pattern() {
  const int n = ps_.n_local();
  const std::int64_t* row = ps_.integer(h_row);
  const std::int64_t* gid = ps_.integer(ps_.gid);
  std::vector<std::int64_t> rows, cols, keys;
  coo_slot_.assign(nl_.n_entries(), -1);
  coo_diag_.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (row[i] < 0) continue;
    coo_diag_[i] = (int)rows.size();
    keys.push_back(gid[i]);
    rows.push_back(row[i]);
    cols.push_back(row[i]);
    for (int e = nl_.offset[i]; e < nl_.offset[i + 1]; ++e) {
      std::int64_t c = row[nl_.index[e]];
      if (c < 0) continue;
      coo_slot_[e] = (int)rows.size();
      rows.push_back(row[i]);
      cols.push_back(c);
    }
  }
  coo_values_.assign(rows.size(), 0.0);
  rhs_.assign(n_rows_local_, 0.0);
  psol_.assign(n_rows_local_, 0.0);
  rhs_q_.assign(n_rows_local_, 0.0);
  qsol_.assign(n_rows_local_, 0.0);
  ppe_->set_row_keys(keys);
  ppe_->set_pattern(n_rows_local_, rows, cols);
}

void Simulation::choose_dt() {
  Real dt;
  if (p_.fixed_dt) {
    dt = p_.dt;
  } else {
    const Real* v = ps_.real(ps_.vel);
    Real vmax2 = 0;
    for (int i = 0; i < ps_.n_local(); ++i) {
      Real s = 0;
      for (int d = 0; d < kDim; ++d) s += v[(size_t)i * kDim + d] * v[(size_t)i * kDim + d];
      vmax2 = std::max(vmax2, s);
    }
    Real g;
    MPI_Allreduce(&vmax2, &g, 1, MPI_DOUBLE, MPI_MAX, comm_);
    Real vmax = std::sqrt(g);
    dt = vmax > 0 ? std::min(p_.dt_max, p_.courant * p_.L0 / vmax) : p_.dt_max;
  }
  for (auto* part : hook_dt_) dt = std::min(dt, part->max_dt(*this));
  if (dt_limit_ > 0) dt = std::min(dt, dt_limit_);
  if (p_.t_end > t_ && t_ + dt > p_.t_end - 1e-12 * p_.t_end) dt = p_.t_end - t_;
  dt_ = dt;
}

}  // namespace cpm
