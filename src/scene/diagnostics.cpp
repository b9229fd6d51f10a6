// Run diagnostics, always on: diagnostics.csv every `output.diagnostics_interval` steps with
// time, energies (per unit width in 2D), volume error, free-surface count and solver figures,
// the smallest particle distance, the signed PND drift of the interior, the step reductions, the
// failed pressure solves, the pressure noise [Pa] (RMS over the interior, see pressure_noise)
// and the signed Voronoi density drift of the interior. On the same lines energy_budget.csv:
// the fluid's energy and what each change of the particles outside the projection step gave it
// (Simulation::energy_budget), summed from the start of the run (restarts continue the sums).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cpm/core/series_file.hpp"
#include "cpm/operators/particle_ops.hpp"

#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Diagnostics : public Part {
 public:
  Diagnostics(Config&, const PartContext& ctx)
      : path_(ctx.run.output_dir + "/diagnostics.csv"), budget_path_(ctx.run.output_dir + "/energy_budget.csv"),
        interval_(ctx.run.diagnostics_interval) {}
  const char* name() const override { return "diagnostics"; }
  unsigned setup(Simulation& sim) override {
    MPI_Comm_rank(sim.comm(), &rank_);
    if (rank_ == 0)
      f_.open(path_, "time,step,dt,kinetic_energy,potential_energy,volume_error,n_surface,"
                     "ksp_iterations,ksp_residual,vmax,wls_fallbacks,wall_crossings,min_distance,pnd_drift,"
                     "dt_reductions,ksp_failures,pressure_noise,density_drift,enclosed_surface,void_cells\n", sim.restart_time());
    return kPostStep;
  }
  void save_state(Simulation& sim, PartState& s) const override {
    const std::vector<double> b = budget(sim);
    for (size_t k = 0; k < b.size(); ++k) s["budget:" + sim.energy_budget_names()[k]] = {b[k]};
  }
  void restore_state(Simulation&, const PartState& s) override { restored_ = s; }
  void post_step(Simulation& sim) override {
    if (sim.step_count() % interval_ != 0) return;
    const ParticleStore& ps = sim.particles();
    double e[2] = {0, 0};
    sim.fluid_energies_local(e[0], e[1]);
    const std::int64_t* kind = ps.integer(ps.kind);
    // Smallest distance between two particles (not images) and the mean n/n0 - 1 of the interior
    // fluid particles, from the neighbour list and PND of this step's evaluation (the particle
    // order is unchanged until the next step's rebuild).
    const NeighborList& nl = sim.neighbors();
    const Stencils& st = sim.stencils();
    const auto& surf = sim.surface();
    const auto& pnd = sim.pnd();
    double rmin = std::numeric_limits<double>::infinity(), drift[4] = {0, 0, 0, 0};
    const int nn = std::min<int>(ps.n_local(), nl.n_local());
    // The Voronoi density (deformation-exact, unbiased by disorder): its signed mean drift over
    // the same particles is the volume drift of the interior.
    // The step's own deficit is reused when it is the Voronoi one (same stencil geometry).
    std::vector<Real> vor;
    const bool have = st.r.size() == (size_t)nl.n_entries() && surf.size() >= (size_t)nn && pnd.size() >= (size_t)nn;
    const bool reuse = sim.params().density_measure == StepParams::DensityMeasure::Voronoi &&
                       sim.density_deficit().size() >= (size_t)nn;
    if (have && !reuse) {
      compute_voronoi_density(nl, st, sim.params().L0, sim.params().re, vor);
      for (Real& r : vor) r = r > 0 ? 1 / r - 1 : 0.0;
    }
    const std::vector<Real>& deficit = reuse ? sim.density_deficit() : vor;
    if (have)
      for (int i = 0; i < nn; ++i) {
        if (kind[i] != (int)Kind::Fluid) continue;
        for (int e2 = nl.offset[i]; e2 < nl.offset[i + 1]; ++e2)
          if (!nl.mask[e2] && st.r[e2] > 0) rmin = std::min(rmin, (double)st.r[e2]);
        if (!surf[i]) {
          drift[0] += pnd[i] / sim.n0() - 1;
          drift[1] += 1;
          drift[2] -= deficit[i];  // 1 - A/A0
        }
      }
    double noise[2] = {0, 0}, gnoise[2];
    if (st.r.size() == (size_t)nl.n_entries() && surf.size() >= (size_t)nn)
      pressure_noise(sim, nn, noise);
    MPI_Reduce(noise, gnoise, 2, MPI_DOUBLE, MPI_SUM, 0, sim.comm());
    double ge[2], grmin, gdrift[4];
    MPI_Reduce(e, ge, 2, MPI_DOUBLE, MPI_SUM, 0, sim.comm());
    MPI_Reduce(&rmin, &grmin, 1, MPI_DOUBLE, MPI_MIN, 0, sim.comm());
    MPI_Reduce(drift, gdrift, 4, MPI_DOUBLE, MPI_SUM, 0, sim.comm());
    write_budget(sim, ge[0] + ge[1]);  // collective; the energy is rank 0's
    if (rank_ != 0 || !f_) return;
    const StepStats& s = sim.last_stats();
    std::fprintf(f_.get(), "%.9g,%ld,%.6g,%.9g,%.9g,%.6g,%ld,%d,%.4g,%.6g,%ld,%ld,%.4g,%.4g,%ld,%ld,%.6g,%.4g,%ld,%ld\n", sim.time(),
                 sim.step_count(), sim.dt(), ge[0], ge[1], s.volume_error, s.n_surface, s.solve.iterations,
                 s.solve.residual, s.vmax, s.n_fallback, s.wall_crossings, grmin / sim.params().L0,
                 gdrift[1] > 0 ? gdrift[0] / gdrift[1] : 0.0, sim.dt_reductions(), sim.ksp_failures(),
                 gnoise[1] > 0 ? std::sqrt(gnoise[0] / gnoise[1]) : 0.0, gdrift[1] > 0 ? gdrift[2] / gdrift[1] : 0.0, s.n_enclosed, s.void_cells);
    f_.flush();
  }

 private:
  // Pressure noise: at each interior fluid particle, p_i minus the value at x_i of the weighted
  // linear least-squares fit through its neighbours' pressures (itself and mirror images left
  // out; weight 1 - (r/r_e)^2). Exact for a linear field (hydrostatics) at any particle layout,
  // so what it measures is the particle-scale (checkerboard) part. Sums of squares and counts.
  static void pressure_noise(Simulation& sim, int nn, double out[2]) {
    const ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const Stencils& st = sim.stencils();
    const auto& surf = sim.surface();
    const Real* p = ps.real(sim.h_pressure);
    const std::int64_t* kind = ps.integer(ps.kind);
    const Real re = sim.params().re, L0 = sim.params().L0;
    for (int i = 0; i < nn; ++i) {
      if (kind[i] != (int)Kind::Fluid || surf[i]) continue;
      Real A[(kDim + 1) * (kDim + 1)] = {}, b[kDim + 1] = {};
      int m = 0;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        const int j = nl.index[e];
        if (nl.mask[e] || j == i || !st.valid[e]) continue;
        const Real r = st.r[e] / re, w = 1 - r * r;
        Real P[kDim + 1] = {1};
        for (int d = 0; d < kDim; ++d) P[d + 1] = st.dx[(size_t)e * kDim + d] / L0;
        for (int a = 0; a <= kDim; ++a) {
          b[a] += w * P[a] * p[j];
          for (int c = 0; c <= kDim; ++c) A[a * (kDim + 1) + c] += w * P[a] * P[c];
        }
        ++m;
      }
      Real cond = 0;
      if (m < 2 * (kDim + 1) || !cholesky_solve(kDim + 1, A, b, 1, cond) || cond > 1e8) continue;
      const double dev = p[i] - b[0];
      out[0] += dev * dev;
      out[1] += 1;
    }
  }

  // Collective. The budget sums of the run, with those of the runs it was restarted from.
  std::vector<double> budget(Simulation& sim) const {
    std::vector<double> b = sim.energy_budget();
    for (size_t k = 0; k < b.size(); ++k) {
      auto it = restored_.find("budget:" + sim.energy_budget_names()[k]);
      if (it != restored_.end() && it->second.size() == 1) b[k] += it->second[0];
    }
    return b;
  }
  void write_budget(Simulation& sim, double ge) {
    const std::vector<double> b = budget(sim);
    if (rank_ != 0) return;
    if (!fb_) {
      std::string head = "# energy [J/m] of the fluid and, summed from t = 0, what each change outside the projection step gave it\ntime,step,energy";
      for (const auto& n : sim.energy_budget_names()) head += "," + n;
      fb_.open(budget_path_, head + "\n", sim.restart_time());
      if (!fb_) return;
    }
    std::fprintf(fb_.get(), "%.9g,%ld,%.9g", sim.time(), sim.step_count(), ge);
    for (double v : b) std::fprintf(fb_.get(), ",%.6e", v);
    std::fprintf(fb_.get(), "\n");
    fb_.flush();
  }

  std::string path_, budget_path_;
  PartState restored_;
  SeriesFile fb_;
  long interval_;
  int rank_ = 0;
  SeriesFile f_;
};

std::unique_ptr<Part> make_diagnostics(Config& c, const PartContext& x) { return std::make_unique<Diagnostics>(c, x); }

}  // namespace cpm
