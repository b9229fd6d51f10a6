// Run diagnostics, always on: diagnostics.csv every `output.diagnostics_interval` steps with
// time, energies (per unit width in 2D), volume error, free-surface count and solver figures.
#include <cstdio>

#include "cpm/core/series_file.hpp"

#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Diagnostics : public Part {
 public:
  Diagnostics(Config&, const PartContext& ctx)
      : path_(ctx.run.output_dir + "/diagnostics.csv"), interval_(ctx.run.diagnostics_interval) {}
  const char* name() const override { return "diagnostics"; }
  unsigned setup(Simulation& sim) override {
    MPI_Comm_rank(sim.comm(), &rank_);
    if (rank_ == 0)
      f_.open(path_, "time,step,dt,kinetic_energy,potential_energy,volume_error,n_surface,"
                     "ksp_iterations,ksp_residual,vmax,wls_fallbacks,wall_crossings\n", sim.restart_time());
    return kPostStep;
  }
  void post_step(Simulation& sim) override {
    if (sim.step_count() % interval_ != 0) return;
    const ParticleStore& ps = sim.particles();
    const Real* x = ps.real(ps.pos);
    const Real* v = ps.real(ps.vel);
    const Real m = sim.params().rho * std::pow(sim.params().L0, kDim);
    double e[2] = {0, 0};
    const std::int64_t* kind = ps.integer(ps.kind);
    for (int i = 0; i < ps.n_local(); ++i) {
      if (kind[i] != (int)Kind::Fluid) continue;
      double v2 = 0, gx = 0;
      for (int d = 0; d < kDim; ++d) {
        v2 += v[(size_t)i * kDim + d] * v[(size_t)i * kDim + d];
        gx += sim.params().gravity[d] * x[(size_t)i * kDim + d];
      }
      e[0] += 0.5 * m * v2;
      e[1] -= m * gx;
    }
    double ge[2];
    MPI_Reduce(e, ge, 2, MPI_DOUBLE, MPI_SUM, 0, sim.comm());
    if (rank_ != 0 || !f_) return;
    const StepStats& s = sim.last_stats();
    std::fprintf(f_.get(), "%.9g,%ld,%.6g,%.9g,%.9g,%.6g,%ld,%d,%.4g,%.6g,%ld,%ld\n", sim.time(),
                 sim.step_count(), sim.dt(), ge[0], ge[1], s.volume_error, s.n_surface, s.solve.iterations,
                 s.solve.residual, s.vmax, s.n_fallback, s.wall_crossings);
    f_.flush();
  }

 private:
  std::string path_;
  long interval_;
  int rank_ = 0;
  SeriesFile f_;
};

std::unique_ptr<Part> make_diagnostics(Config& c, const PartContext& x) { return std::make_unique<Diagnostics>(c, x); }

}  // namespace cpm
