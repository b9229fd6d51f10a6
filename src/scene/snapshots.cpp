// Particle snapshots at chosen times inside a window (CSV: x, y, u, v, p, vorticity, free-surface
// flag, kind, which test flagged it, refused WLS fit, neighbour count), for the field plots.
// Vorticity = dv/dx - du/dy by the WLS gradient stencils of the step's last evaluation. Gathered
// to rank 0.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cpm/core/log.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

// 1: free surface; 2: free surface on the rim of an enclosed void (cpm.enclosed_voids: report);
// a small void's rim that `interior` solves as interior is 0.
static int surface_code(const Simulation& sim, int i) {
  if (!sim.surface()[i]) return 0;
  if ((size_t)i < sim.enclosed().size() && sim.enclosed()[i]) return 2;
  return 1;
}

class Snapshots : public Part {
  static constexpr int kCols = 12;  // values per row

 public:
  Snapshots(Config& cfg, const PartContext& ctx) : dir_(ctx.run.output_dir) {
    times_ = cfg.get_double_list("times", {});
    if (times_.empty()) cfg.fail("times", "is required: a list of simulation times [s]");
    std::sort(times_.begin(), times_.end());
    lo_ = cfg.get_vec("window_lo", Vec{-1e30, -1e30});
    hi_ = cfg.get_vec("window_hi", Vec{1e30, 1e30});
  }
  const char* name() const override { return "snapshots"; }
  unsigned setup(Simulation& sim) override { return kPostStep; }
  void save_state(Simulation&, PartState& s) const override { s["next"] = {(double)next_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("next")) next_ = (size_t)s.at("next").at(0);
  }
  void post_step(Simulation& sim) override {
    if (sim.step_count() == 0) return;  // no stencils before the first step
    if (next_ >= times_.size() || sim.time() + 1e-12 < times_[next_]) return;
    const double wanted = times_[next_];
    while (next_ < times_.size() && sim.time() + 1e-12 >= times_[next_]) ++next_;
    ParticleStore& ps = sim.particles();
    sim.halo().update(ps, {ps.vel}, {}, sim.comm());
    const Real* x = ps.real(ps.pos);
    const Real* v = ps.real(ps.vel);
    const Real* p = ps.real(sim.h_pressure);
    std::vector<Real> vort;
    compute_vorticity(ps, sim.neighbors(), sim.stencils(), vort);
    std::vector<double> rows;
    for (int i = 0; i < ps.n_local(); ++i) {
      const Real* xi = &x[(size_t)i * kDim];
      if (xi[0] < lo_[0] || xi[0] > hi_[0] || xi[1] < lo_[1] || xi[1] > hi_[1]) continue;
      rows.insert(rows.end(), {xi[0], xi[1], v[(size_t)i * kDim], v[(size_t)i * kDim + 1], p[i], vort[i],
                               (double)surface_code(sim, i), (double)ps.integer(ps.kind)[i],
                               (double)sim.surface_reason()[i], (double)sim.stencils().fallback[i],
                               (double)sim.stencils().n_valid[i], sim.pnd()[i] / sim.n0()});
    }
    int rank, size;
    MPI_Comm_rank(sim.comm(), &rank);
    MPI_Comm_size(sim.comm(), &size);
    int n = (int)rows.size();
    std::vector<int> counts(size), disp(size + 1, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, sim.comm());
    for (int r = 0; r < size; ++r) disp[r + 1] = disp[r] + counts[r];
    std::vector<double> all(rank == 0 ? disp[size] : 0);
    MPI_Gatherv(rows.data(), n, MPI_DOUBLE, all.data(), counts.data(), disp.data(), MPI_DOUBLE, 0, sim.comm());
    if (rank != 0) return;
    char name[64];
    std::snprintf(name, sizeof name, "/snapshot_t%.3f.csv", wanted);
    std::string path = dir_ + name, tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) return;
    std::fprintf(f,
                 "# particles at t = %.6f s (asked for %.3f s)\n"
                 "x,y,u,v,p,vorticity,free_surface,kind,surface_reason,refused_fit,neighbours,pnd_ratio\n",
                 sim.time(), wanted);
    for (size_t k = 0; k + kCols - 1 < all.size(); k += kCols)
      std::fprintf(f, "%.6e,%.6e,%.5e,%.5e,%.5e,%.5e,%d,%d,%d,%d,%d,%.5f\n", all[k], all[k + 1], all[k + 2], all[k + 3],
                   all[k + 4], all[k + 5], (int)all[k + 6], (int)all[k + 7], (int)all[k + 8], (int)all[k + 9],
                   (int)all[k + 10], all[k + 11]);
    std::fclose(f);
    std::rename(tmp.c_str(), path.c_str());
  }

 private:
  std::string dir_;
  std::vector<double> times_;
  size_t next_ = 0;
  Vec lo_, hi_;
};

std::unique_ptr<Part> make_snapshots(Config& c, const PartContext& x) { return std::make_unique<Snapshots>(c, x); }

}  // namespace cpm
