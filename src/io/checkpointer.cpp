// Checkpoints at an interval of simulation time, on SIGTERM / SIGUSR1, and before a wall-clock
// limit; the last `keep` are kept. After writing one, the run re-partitions and rebuilds at the
// next step exactly as a restart from that file does, so a restarted run continues the same
// trajectory to round-off. A stop checkpoint ends the run with exit code 5.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>

#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/io/checkpoint.hpp"
#include "cpm/io/outputs.hpp"

namespace cpm {

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
void on_signal(int sig) { g_stop_signal = sig; }
}  // namespace

void install_stop_signals() {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGUSR1, on_signal);
}

class Checkpointer : public Part {
 public:
  Checkpointer(Config* cfg, const std::string& dir, const std::string& text, double wall_limit)
      : dir_(dir + "/checkpoints"), text_(text), wall_limit_(wall_limit) {
    if (cfg) {
      interval_ = cfg->get_double("interval", 0.0, 0.0, 1e9);
      keep_ = (int)cfg->get_int("keep", 3, 1, 1000);
      double w = cfg->get_double("wall_limit", 0.0, 0.0, 1e9);
      if (wall_limit_ <= 0) wall_limit_ = w;
      margin_ = cfg->get_double("wall_margin", -1.0, -1.0, 1e6);
    }
    start_ = wall_time();
  }
  const char* name() const override { return "checkpoint"; }
  unsigned setup(Simulation& sim) override {
    MPI_Comm_rank(sim.comm(), &rank_);
    if (rank_ == 0) {
      std::filesystem::create_directories(dir_);
      // Checkpoints already there (an earlier part of this run) count towards `keep`.
      std::vector<std::string> old;
      for (auto& e : std::filesystem::directory_iterator(dir_))
        if (e.path().extension() == ".h5") old.push_back(e.path().string());
      std::sort(old.begin(), old.end());
      for (auto& o : old) written_.push_back(o);
    }
    next_ = sim.time() + interval_;
    return kPostStep;
  }
  void save_state(Simulation&, PartState& s) const override { s["next"] = {next_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("next")) next_ = s.at("next").at(0);
  }
  void post_step(Simulation& sim) override {
    // One reduction decides for every rank: a signal on any rank, or rank 0's clock.
    double elapsed = wall_time() - start_;
    int flags[2] = {g_stop_signal != 0, 0};
    if (wall_limit_ > 0 && sim.step_count() > 0) {
      const double per_step = elapsed / std::max<long>(1, steps_here_ + 1);
      // Default margin: 10 % of the limit, at most 60 s (time to write the stop checkpoint and
      // leave before the scheduler's own signal).
      const double margin = margin_ >= 0 ? margin_ : std::min(60.0, 0.1 * wall_limit_);
      flags[1] = elapsed + 2 * per_step + last_write_ + margin > wall_limit_;
    }
    ++steps_here_;
    int g[2];
    MPI_Allreduce(flags, g, 2, MPI_INT, MPI_MAX, sim.comm());
    const bool periodic = interval_ > 0 && sim.time() + 1e-12 >= next_;
    if (!periodic && !g[0] && !g[1]) return;
    if (periodic) next_ = sim.time() + interval_;
    std::string path = write(sim);
    if (g[0] || g[1]) {
      std::string why = g[0] ? "stop signal received" : "wall-clock limit near";
      throw StopRequested{path, why};
    }
  }
  void finish(Simulation&, Json& out) override {
    out.set("written", written_count_);
    out.set("last", last_path_);
  }

 private:
  std::string dir_, text_, last_path_;
  double interval_ = 0, next_ = 0, wall_limit_ = 0, margin_ = -1, start_ = 0, last_write_ = 0;
  int keep_ = 3, rank_ = 0;
  long steps_here_ = 0, written_count_ = 0;
  std::deque<std::string> written_;
  PhaseId phase_ = -1;

  std::string write(Simulation& sim) {
    // Registered at the first write (collective, so every rank has the same phases): a run
    // that writes no checkpoint shows no checkpoint phase.
    if (phase_ < 0) phase_ = register_phase("checkpoint");
    ScopedPhase ph(phase_);
    const double t0 = wall_time();
    char name[64];
    std::snprintf(name, sizeof name, "/checkpoint_%09ld.h5", sim.step_count());
    std::string path = dir_ + name;
    write_checkpoint(sim, path, text_);
    sim.request_repartition();
    last_write_ = wall_time() - t0;
    last_path_ = path;
    ++written_count_;
    if (rank_ == 0) {
      written_.erase(std::remove(written_.begin(), written_.end(), path), written_.end());
      written_.push_back(path);
      while ((int)written_.size() > keep_) {
        std::remove(written_.front().c_str());
        written_.pop_front();
      }
    }
    log_info("cpm: checkpoint %s (t = %.5f s, step %ld, %.2f s)", path.c_str(), sim.time(), sim.step_count(), last_write_);
    return path;
  }
};

std::unique_ptr<Part> make_checkpointer(Config& cfg, const std::string& output_dir, const std::string& config_text,
                                        double wall_limit_override) {
  if (!cfg.has("checkpoint")) {
    cfg.allow("checkpoint");
    // Signals always get a checkpoint; a wall-clock limit from the command line too.
    return std::make_unique<Checkpointer>(nullptr, output_dir, config_text, wall_limit_override);
  }
  Config c = cfg.child("checkpoint");
  auto p = std::make_unique<Checkpointer>(&c, output_dir, config_text, wall_limit_override);
  c.finish();
  return p;
}

}  // namespace cpm
