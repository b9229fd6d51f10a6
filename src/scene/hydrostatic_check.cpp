// Still-water check (numerics reference, Section 9): interior pressure against
// rho g (y_top - y), where y_top is the mean height of the upward-facing free-surface particles
// (the top row, where p = 0 is imposed), and the largest speed, both made non-dimensional with
// rho g h and sqrt(g h). Also the error against rho g (depth - y), the physical still-water level.
#include <cmath>

#include "cpm/core/log.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class HydrostaticCheck : public Part {
 public:
  HydrostaticCheck(Config& cfg, const PartContext&) {
    depth_ = cfg.require_double("depth", 1e-6, 1e4);
    settle_ = cfg.get_double("settle_time", 0.0, 0.0, 1e6);
  }
  const char* name() const override { return "hydrostatic_check"; }
  unsigned setup(Simulation&) override { return kPostStep; }
  void save_state(Simulation&, PartState& s) const override { s["vmax_after"] = {vmax_after_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("vmax_after")) vmax_after_ = s.at("vmax_after").at(0);
  }
  void post_step(Simulation& sim) override {
    if (sim.step_count() == 0 || sim.time() < settle_) return;
    vmax_after_ = std::max(vmax_after_, (double)sim.last_stats().vmax);
  }
  void finish(Simulation& sim, Json& out) override {
    const ParticleStore& ps = sim.particles();
    const Real* x = ps.real(ps.pos);
    const Real* p = ps.real(sim.h_pressure);
    const auto& surf = sim.surface();
    const auto& nrm = sim.surface_normal();
    // No step in this invocation (a restart at the end time): no free-surface flags to use.
    int have = surf.size() >= (size_t)ps.n_local() && nrm.size() >= (size_t)ps.n_local() * kDim, all = 0;
    MPI_Allreduce(&have, &all, 1, MPI_INT, MPI_MIN, sim.comm());
    if (!all) {
      log_info("cpm: hydrostatic check: skipped (no step in this invocation, so no free-surface flags)");
      return;
    }
    const Real g = norm(sim.params().gravity), rho = sim.params().rho;
    double top[2] = {0, 0};
    for (int i = 0; i < ps.n_local(); ++i)
      if (surf[i] && nrm[(size_t)i * kDim + 1] > 0.7) {
        top[0] += x[(size_t)i * kDim + 1];
        top[1] += 1;
      }
    double gtop[2];
    MPI_Allreduce(top, gtop, 2, MPI_DOUBLE, MPI_SUM, sim.comm());
    const double y_top = gtop[1] > 0 ? gtop[0] / gtop[1] : 0;
    double acc[4] = {0, 0, 0, 0};  // sum err^2, count, max |err|, sum err^2 against the depth
    const std::int64_t* kind = ps.integer(ps.kind);
    for (int i = 0; i < ps.n_local(); ++i) {
      if (surf[i] || kind[i] != (int)Kind::Fluid) continue;
      double e = p[i] - rho * g * (y_top - x[(size_t)i * kDim + 1]);
      acc[0] += e * e;
      acc[1] += 1;
      acc[2] = std::max(acc[2], std::fabs(e));
      const double ed = p[i] - rho * g * (depth_ - x[(size_t)i * kDim + 1]);
      acc[3] += ed * ed;
    }
    double gs[2], gmax, gd;
    MPI_Allreduce(acc, gs, 2, MPI_DOUBLE, MPI_SUM, sim.comm());
    MPI_Allreduce(&acc[3], &gd, 1, MPI_DOUBLE, MPI_SUM, sim.comm());
    MPI_Allreduce(&acc[2], &gmax, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
    const double scale = rho * g * depth_, vs = std::sqrt(g * depth_);
    const double l2 = gs[1] > 0 ? std::sqrt(gs[0] / gs[1]) / scale : NAN;
    out.set("y_top", y_top);
    out.set("pressure_l2_error", l2);
    out.set("pressure_max_error", gmax / scale);
    // Against the still-water level itself (y = depth): includes the half spacing between the
    // top particle row, where p = 0 is imposed, and the surface it stands for, so it is first
    // order in L0 whatever the solver does (numerics reference, Section 11).
    out.set("pressure_l2_error_depth", gs[1] > 0 ? std::sqrt(gd / gs[1]) / scale : NAN);
    out.set("vmax_end", sim.last_stats().vmax / vs);
    out.set("vmax_after_settle", vmax_after_ / vs);
    log_info("cpm: hydrostatic check: interior pressure L2 error %.3e rho g h (max %.3e), "
             "|v|max at end %.3e sqrt(gh), after %.2f s %.3e sqrt(gh)",
             l2, gmax / scale, sim.last_stats().vmax / vs, settle_, vmax_after_ / vs);
  }

 private:
  Real depth_ = 0, settle_ = 0;
  double vmax_after_ = 0;
};

std::unique_ptr<Part> make_hydrostatic_check(Config& c, const PartContext& x) {
  return std::make_unique<HydrostaticCheck>(c, x);
}

}  // namespace cpm
