// Piston wavemaker (Goring 1978): moves the named wall along its normal, so the mirror axis moves
// with the paddle and its velocity and acceleration enter the mirror velocities and the Neumann
// pressure condition (bc/walls.hpp).
// It also measures what it puts in: the pressure force on the paddle per unit width,
// F = int p dy over the wetted face (p by WLS at points half a spacing in front of the face,
// every L0/2 up the face; dry points count 0), and the work W = int F U dt (trapezoidal rule on
// the samples), written to wavemaker.csv and to summary.json (results.wavemaker). p = 0 sits on
// the surface particles, whose cells reach L0/2 higher (the gauges add the same L0/2), so the
// face's pressure is the particles' plus rho |g| L0/2: in still water of depth h = N L0 the sum
// is then rho g h^2 / 2 exactly; the particles' own pressure gives rho g (h - L0/2)^2 / 2, and the
// work came out short of the energy by about L0/h. The paddle also gives energy to the particles
// it pushes back to cpm.wall_min_distance (their kinetic plus potential energy change, every
// step): push_work. The energy budget of the run is then E(t) - E(0) = W(t) + push_work(t) - losses.
#include <cmath>
#include <cstdio>

#include "cpm/core/error.hpp"
#include "cpm/core/series_file.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/core/log.hpp"
#include "cpm/scene/goring.hpp"
#include "cpm/operators/point_sampler.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Wavemaker : public Part {
 public:
  Wavemaker(Config& cfg, const PartContext& ctx) : path_(ctx.run.output_dir + "/wavemaker.csv") {
    wall_ = cfg.require_string("wall");
    cfg_file_ = cfg.file();
    key_ = cfg.full_key("wall");
    h_ = cfg.require_double("depth", 1e-4, 100.0);
    H_ = cfg.require_double("height", 1e-5, 100.0);
    if (H_ / h_ > 0.8) cfg.fail("height", "H/h must be at most 0.8 (the largest solitary wave is H/h = 0.83)");
    t0_ = cfg.get_double("start_time", 0.0, 0.0, 1e6);
    profile_ = cfg.get_string("profile", "kdv", {"kdv", "rayleigh"});
    interval_ = cfg.get_double("force_interval", 0.002, 0.0, 1e3);
  }
  const char* name() const override { return "wavemaker"; }
  unsigned setup(Simulation& sim) override {
    int w = -1;
    for (int i = 0; i < sim.walls().size(); ++i)
      if (sim.walls().spec(i).name == wall_) w = i;
    if (w < 0) throw InputError(cfg_file_, key_, "no wall named '" + wall_ + "' in walls");
    paddle_ = std::make_shared<GoringPaddle>(h_, H_, norm(sim.params().gravity), t0_, profile_ == "rayleigh");
    sim.walls().set_motion(w, paddle_);
    wall_index_ = w;
    phase_ = register_phase("wavemaker");
    MPI_Comm_rank(sim.comm(), &rank_);
    if (rank_ == 0)
      f_.open(path_, "# paddle: displacement [m] and velocity [m/s] along its normal, pressure force [N/m], its work [J/m] and the push-back energy [J/m]\n"
                     "time,displacement,velocity,force,work,push_work\n", sim.restart_time());
    log_info("cpm: wavemaker on wall '%s': Goring solitary wave (%s profile) h = %g m, H = %g m: stroke %.4f m, "
             "duration %.4f s from t = %g s, celerity %.4f m/s",
             wall_.c_str(), profile_ == "rayleigh" ? "Rayleigh" : "KdV", h_, H_, paddle_->stroke(),
             paddle_->duration(), t0_, paddle_->celerity());
    return kPostStep;
  }
  void save_state(Simulation&, PartState& s) const override {
    s["work"] = {work_, last_t_, last_power_, next_};
    s["push_work"] = {push_work_};
    s["peak_force"] = {peak_force_};
  }
  void restore_state(Simulation&, const PartState& s) override {
    auto it = s.find("work");
    if (it == s.end() || it->second.size() != 4) return;
    work_ = it->second[0];
    last_t_ = it->second[1];
    last_power_ = it->second[2];
    next_ = it->second[3];
    auto pw = s.find("push_work");
    if (pw != s.end() && pw->second.size() == 1) push_work_ = pw->second[0];
    auto pf = s.find("peak_force");
    if (pf != s.end() && pf->second.size() == 1) peak_force_ = pf->second[0];
  }
  void post_step(Simulation& sim) override {
    Real disp, vel, acc;
    paddle_->state(sim.time(), disp, vel, acc);
    push_work_ += sim.last_wall_push_energy(wall_index_);
    // Before the first step there is no pressure field yet (p = 0): the first sample, and the
    // start of the work integral, is after step 1 (the paddle has barely moved by then).
    if (sim.step_count() == 0 || sim.time() + 1e-12 < next_) return;
    next_ = interval_ > 0 ? interval_ * (std::floor(sim.time() / interval_ + 1e-9) + 1) : sim.time();
    ScopedPhase ph(phase_);
    const Real F = paddle_force(sim);
    const double P = F * vel;
    if (last_t_ >= 0) work_ += 0.5 * (P + last_power_) * (sim.time() - last_t_);
    last_t_ = sim.time();
    last_power_ = P;
    peak_force_ = std::max(peak_force_, (double)F);
    if (rank_ == 0 && f_) {
      std::fprintf(f_.get(), "%.9f,%.6e,%.6e,%.6e,%.6e,%.6e\n", sim.time(), disp, vel, F, work_, push_work_);
      f_.flush();
    }
  }
  void finish(Simulation&, Json& out) override {
    out.set("work", work_);
    out.set("push_work", push_work_);
    out.set("peak_force", peak_force_);
    out.set("depth", h_);
    out.set("height", H_);
    out.set("stroke", paddle_->stroke());
    out.set("duration", paddle_->duration());
    out.set("celerity", paddle_->celerity());
    out.set("wave_number", paddle_->k());
  }

 private:
  // Collective. Pressure force per unit width on the paddle face.
  Real paddle_force(Simulation& sim) {
    const MirrorPlane& pl = sim.walls().planes().plane(wall_index_);
    const Real L0 = sim.params().L0, dy = 0.5 * L0;
    // Points along the face (the normal turned by 90 degrees, pointing up), from the wall's point
    // (on the bed) up to h + 2H.
    const Vec n = pl.normal;
    const Vec tng{-n[1], n[0]};
    const Real sgn = tng[1] >= 0 ? 1 : -1;
    std::vector<Vec> pts;
    for (Real s = 0.5 * dy; s < h_ + 2 * H_; s += dy) {
      Vec q;
      for (int d = 0; d < kDim; ++d) q[d] = pl.point[d] + 0.5 * L0 * n[d] + sgn * s * tng[d];
      pts.push_back(q);
    }
    ParticleStore& ps = sim.particles();
    sim.halo().update(ps, {ps.pos, sim.h_pressure}, {}, sim.comm());
    sampler_.bin(ps, sim.grid());
    const std::vector<double> pv = sample_at_points(sim, sampler_, pts, ps.real(sim.h_pressure), 1, 0.75 * L0);
    const double offset = sim.params().rho * norm(sim.params().gravity) * 0.5 * L0;
    double F = 0;
    for (double v : pv)
      if (!std::isnan(v)) F += std::max(v + offset, 0.0) * dy;
    return F;
  }

  std::string path_;
  int wall_index_ = -1, rank_ = 0;
  Real interval_ = 0.002;
  double next_ = 0, work_ = 0, last_t_ = -1, last_power_ = 0, peak_force_ = 0, push_work_ = 0;
  SeriesFile f_;
  PointSampler sampler_;
  PhaseId phase_ = 0;
  std::string wall_, cfg_file_, key_, profile_;
  Real h_ = 0, H_ = 0, t0_ = 0;
  std::shared_ptr<GoringPaddle> paddle_;
};

std::unique_ptr<Part> make_wavemaker(Config& c, const PartContext& x) { return std::make_unique<Wavemaker>(c, x); }

}  // namespace cpm
