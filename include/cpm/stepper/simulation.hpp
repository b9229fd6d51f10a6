#pragma once
#include <mpi.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cpm/bc/walls.hpp"
#include "cpm/operators/enclosed_voids.hpp"
#include "cpm/operators/particle_ops.hpp"
#include "cpm/parallel/halo.hpp"
#include "cpm/ppe/linear_system.hpp"
#include "cpm/stepper/part.hpp"

namespace cpm {

// Numerical parameters of the projection step (each an input key, see docs/input.md).
struct StepParams {
  Real L0 = 0;              // initial particle spacing [m]
  Real rho = 1000;          // density [kg/m^3]
  Vec gravity{};            // [m/s^2]
  Real re = 0;              // influence radius [m]
  Real skin = 0;            // Verlet skin [m]
  Real arc_radius = 0;      // arc-method circle radius [m]
  Real arc_min_gap = 0;     // arc method: open arcs up to this wide [rad] do not make a surface particle
  Real arc_wall_skin = 0;   // arc method: circle points closer than this to a wall [m] are covered
  Real ppe_diagonal_shift = 0;  // relative shift of fluid PPE diagonals (0: none)
  // Gather the pressure system onto rank 0 in particle-id order and solve it there: the run is
  // then the same to the last bit at every rank count (cpm.ppe_gather; verification, not speed).
  bool ppe_gather = false;
  Real surface_pnd_ratio = 0;  // also surface where n_i < ratio n0 (0: arc method only)
  Real surface_max_gap = 0;    // also surface where the neighbours leave an angular gap above this [rad] (0: off; input default 90 deg)
  // Also surface where more than this fraction of the valid neighbourhood (mirrors included) is
  // free surface by the tests above: a particle left inside a sheet of surface particles (0: off).
  Real surface_neighbor_fraction = 0;
  WlsOptions wls;
  enum class Source { Pnd, Divergence, Mixed } source = Source::Mixed;
  Real gamma = 0.05;        // weight of the density term in the mixed source (fraction per step)
  // When > 0, the density term relaxes the deficit over this physical time instead [s]: the
  // fraction per step is min(1, dt / density_relaxation_time), so its rate does not change with dt.
  Real density_relaxation_time = 0;
  // Where the PND term acts: Position (default) solves it as a second right-hand side q of the
  // same matrix and moves the particles by -dt^2 grad q / rho without touching their velocity;
  // Pressure adds it to the pressure source (the classical mixed source), so it also kicks the
  // velocities, which heats a disordered particle set (docs/stability.md).
  enum class PndTerm { Position, Pressure } pnd_term = PndTerm::Position;
  // Apply the PND term also to interior particles with a free-surface neighbour (whose PND is
  // short of n0 because the surface truncates their neighbourhood, not because they are sparse).
  bool pnd_source_near_surface = false;
  // The density measure of the density term (and of the pure PND source): the PND n/n0 with
  // the MPS kernel (the paper's), or the Voronoi cell L0^2/A (deformation-exact, unbiased).
  enum class DensityMeasure { Pnd, Voronoi } density_measure = DensityMeasure::Voronoi;
  bool clamp_negative_pressure = true;
  // Find and count the holes inside the water that reach neither the atmosphere nor a wall
  // (EnclosedVoids; cpm.enclosed_voids: report). Their rims stay free surface with p = 0.
  bool find_enclosed_voids = false;
  // cpm.enclosed_voids: interior: the rims are solved as interior particles instead.
  bool enclosed_voids_interior = false;
  Real enclosed_void_max_area = 1.0;  // [L0^2] the largest void core solved as interior
  bool first_order_surface_gradient = true;
  Real wall_min_distance = 0;  // [m]
  // Time step: fixed dt, or Courant-limited min(dt_max, courant * L0 / v_max).
  bool fixed_dt = true;
  Real dt = 0, dt_max = 0, courant = 0.25;
  Real t_end = 0;
  long max_steps = -1;
  Real repartition_imbalance = 1.25;
  Real max_speed = 0;  // [m/s]; a faster particle stops the run (0: no limit)
  int retries = 0;     // a failed step is retried this often with half the step
  long inject_nan_step = -1;  // test aid: a NaN velocity is put on one particle at this step
};

struct StepStats {
  SolveInfo solve;
  long n_surface = 0;    // global
  long n_fallback = 0;   // global, WLS fallbacks this step
  long n_enclosed = 0;   // global: surface particles on the rim of an enclosed void (cpm.enclosed_voids)
  long void_cells = 0;   // global: enclosed-void cells of the occupancy grid (cpm.enclosed_voids)
  long wall_crossings = 0, wall_pushes = 0;
  Real vmax = 0;
  Real volume_error = 0;
  bool rebuilt = false;
};

// What a checkpoint restores besides the particles.
struct RestartInfo {
  double time = 0, dt = 0, vmax = 0;
  long step = 0, ksp_total = 0;
  std::map<std::string, PartState> parts;
};

// Owns the particles, the decomposition, the neighbour lists, the walls, the PPE and the parts,
// and advances the CPM two-step projection (numerics reference, Section 1).
class Simulation {
 public:
  Simulation(MPI_Comm comm, const StepParams& p);
  ~Simulation();

  // Set-up (collective). add_particles: each rank passes the particles it generated; they are
  // distributed by the first partition. Then parts are set up and the first rebuild is made.
  void add_part(std::unique_ptr<Part> part);
  void initialize(const CellGrid& grid);
  // Collective. One step; throws RunFailure (on every rank) if it goes wrong.
  void step();
  // Collective. Runs until t_end (or max_steps); log every log_interval steps.
  void run(long log_interval);

  MPI_Comm comm() const { return comm_; }
  ParticleStore& particles() { return ps_; }
  const NeighborList& neighbors() const { return nl_; }
  const Stencils& stencils() const { return st_; }
  Walls& walls() { return walls_; }
  const StepParams& params() const { return p_; }
  const CellGrid& grid() const { return grid_; }
  const Decomposition& decomposition() const { return dec_; }
  Halo& halo() { return halo_; }
  double time() const { return t_; }
  double dt() const { return dt_; }
  long step_count() const { return step_; }
  Real n0() const { return n0_; }
  const StepStats& last_stats() const { return stats_; }
  // Per owned particle, from the last evaluation; indexed by the particle order of that step, so
  // stale after a rebuild (read the free_surface particle field across steps).
  const std::vector<char>& surface() const { return surface_; }
  const std::vector<Real>& surface_normal() const { return normal_; }
  // Per owned particle (same order as surface()): 1 where the arc method's surface particle is on
  // the rim of an enclosed void (cpm.enclosed_voids: report); empty when the finder is not built.
  const std::vector<char>& enclosed() const { return enclosed_; }
  // Per owned particle (same order as surface()): which test put it on the free surface, the
  // first that did: 0 none (interior or fixed), 1 the arc method, 2 a refused second-order WLS
  // fit, 3 the PND ratio (cpm.surface_pnd_ratio), 4 the angular gap (cpm.surface_max_gap),
  // 5 most of its neighbours on the surface (cpm.surface_neighbor_fraction).
  const std::vector<char>& surface_reason() const { return surface_reason_; }
  const std::vector<Real>& pnd() const { return pnd_; }
  // Density deficit of this step's evaluation, per owned particle: A/A0 - 1 with the Voronoi
  // measure, 1 - n/n0 with the PND; empty with the divergence source.
  const std::vector<Real>& density_deficit() const { return dens_; }
  const std::vector<Real>& velocity_old() const { return vel_old_; }
  long n_global() const;
  std::vector<std::string> part_names() const;
  const std::vector<std::unique_ptr<Part>>& parts() const { return parts_; }
  long total_ksp_iterations() const { return ksp_total_; }
  long n_rebuilds() const { return n_rebuilds_; }
  double seconds_stepping() const { return seconds_stepping_; }
  long total_wall_crossings() const { return crossings_total_; }
  long total_fallbacks() const { return fallback_total_; }
  // Particle-steps on which a surface particle was found on the rim of an enclosed void.
  long total_enclosed() const { return enclosed_total_; }
  // Particle-steps put on the surface by cpm.surface_neighbor_fraction.
  long total_sheet() const { return sheet_total_; }
  long dt_reductions() const { return dt_reductions_; }
  // Pressure solves that did not converge (each one fails its step; time.retries may redo it).
  long ksp_failures() const { return ksp_failures_; }
  // Solves that the default solver failed and the fallback solver (ppe_fallback_) converged.
  long ksp_fallbacks() const { return ksp_fallbacks_; }
  // Collective. Energy [J per unit width in 2D] that wall w's push-back (cpm.wall_min_distance)
  // gave the water in the last step (kinetic plus potential of the pushed particles).
  double last_wall_push_energy(int w) const;
  bool failed() const { return failed_; }
  // True after a step failed for good: the simulation is back at the start of that step (its
  // last good state), which a checkpoint written now holds.
  bool at_last_good_state() const { return restored_after_failure_; }
  long steps_this_run() const { return step_ - first_step_; }
  // PPE iterations of this invocation's steps (a restarted run's total includes the checkpoint's).
  long ksp_iterations_this_run() const { return ksp_total_ - first_ksp_total_; }
  // The fraction of the density deficit the mixed source corrects this step (gamma, or
  // dt / density_relaxation_time).
  Real density_fraction() const;
  // Counts a solve the fallback solver rescued, with a log line (what: "pressure", ...).
  void note_fallback(const SolveInfo& info, const char* what);
  // Energy budget: what each change of the particles that is not the projection step itself gave
  // the fluid (kinetic plus potential, J per unit width in 2D), summed over the steps of this
  // run: "density_term" (the position correction of cpm.pnd_term: position), one entry per
  // post-position part (shifting, collision, structures), "wall_push_<wall>" (each wall's push-back,
  // the paddle's included). Collective; the names are fixed after initialize.
  const std::vector<std::string>& energy_budget_names() const { return budget_names_; }
  std::vector<double> energy_budget() const;
  // Kinetic and potential energy of this rank's fluid particles (not collective), and their sum.
  void fluid_energies_local(double& kinetic, double& potential) const;
  double fluid_energy_local() const;

  // Handles of the fields the projection uses.
  ParticleStore::Handle h_vstar, h_pressure, h_surface, h_row;
  // The position-correction potential q (only with cpm.pnd_term: position; else -1).
  ParticleStore::Handle h_qcorr = -1;
  ParticleStore::Handle h_dry_ = -1;  // with structures: a fixed particle above the water (hide_fixed_pairs)

  // The PPE options in force (for summary.json).
  std::vector<std::pair<std::string, std::string>> ppe_options() const;
  void set_ppe_options(const std::vector<std::pair<std::string, std::string>>& o) { ppe_yaml_ = o; }
  // Restart: state to continue from (set before initialize); restart_time() is -1 for a fresh run.
  void set_restart(const RestartInfo& r);
  double restart_time() const { return restarting_ ? restart_.time : -1.0; }
  // The next step re-partitions and rebuilds, exactly as a restart from this state would (so a
  // run that wrote a checkpoint continues bit for bit like a run restarted from it).
  void request_repartition() { force_partition_ = true; }
  // Path prefix for failure dumps.
  void set_output_dir(const std::string& d) { out_dir_ = d; }

 private:
  MPI_Comm comm_;
  StepParams p_;
  ParticleStore ps_;
  CellGrid grid_;
  Decomposition dec_;
  Halo halo_;
  NeighborList nl_;
  Stencils st_;
  Walls walls_;
  std::unique_ptr<LinearSystem> ppe_;
  std::vector<std::pair<std::string, std::string>> ppe_yaml_;
  std::vector<std::unique_ptr<Part>> parts_;
  std::vector<Part*> hook_pre_, hook_force_, hook_post_pos_, hook_post_, hook_dt_, hook_hide_;
  std::string out_dir_ = ".";
  bool restarting_ = false, force_partition_ = false;
  RestartInfo restart_;

  double t_ = 0, dt_ = 0;
  long step_ = 0;
  Real n0_ = 0;
  StepStats stats_;
  long ksp_total_ = 0, n_rebuilds_ = 0, crossings_total_ = 0, fallback_total_ = 0, enclosed_total_ = 0, sheet_total_ = 0;
  std::unique_ptr<EnclosedVoids> voids_;  // only with cpm.enclosed_voids: report
  double seconds_stepping_ = 0;
  long dt_reductions_ = 0, first_step_ = 0, first_ksp_total_ = 0, ksp_failures_ = 0, ksp_fallbacks_ = 0;
  bool failed_ = false, restored_after_failure_ = false;
  Real dt_limit_ = 0;  // > 0: cap on the next step (a retry after a failure)
  bool last_attempt_ = true;  // no retry left for the step in progress
  void step_once();

  std::vector<double> wall_energy_step_;
  std::vector<std::string> budget_names_;
  std::vector<double> budget_;  // this rank's share of energy_budget()
  std::vector<Real> dens_;  // density deficit (rho0 - rho*) / rho0 per owned particle (density term)
  std::vector<Real> pos_build_, pos_old_, vel_old_, pnd_, normal_, acc_, shift_;
  std::vector<Real> wall_disp_build_;
  std::vector<char> surface_, enclosed_, surface_reason_;
  std::vector<int> coo_slot_;           // per neighbour entry: slot in COO values, -1 if none
  std::vector<int> coo_diag_;           // per owned fluid particle: diagonal slot
  std::vector<double> coo_values_, rhs_, psol_, rhs_q_, qsol_;
  int n_rows_local_ = 0;

  int ph_migrate_, ph_halo_, ph_neigh_, ph_fs_, ph_wls_, ph_asm_, ph_solve_, ph_correct_,
      ph_predict_;

  void rebuild(bool first, bool partition = false);
  bool need_rebuild();
  void assign_rows();
  void build_ppe_pattern();
  void choose_dt();
  void evaluate_at_current_positions();
  void flag_surface_sheets();
  void hide_fixed_pairs();
  void solve_pressure();
  void fixed_row(int i, int kk);
  // Sum of the Laplacian coefficients of particle i times L0^2 (minus the PPE diagonal).
  Real lap_diag(int i) const;
  void correct_and_move();
  void check_health();
  [[noreturn]] void fail(const std::string& what, const std::vector<int>& bad_local);
  // Writes the failed pressure system to <output>/failed_ppe.petsc (collective) and returns the
  // words for the diagnosis: where it is, or why it could not be written.
  std::string dump_failed_ppe();
};

}  // namespace cpm
