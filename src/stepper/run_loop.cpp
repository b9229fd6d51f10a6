// The run loop: steps until time.end or the step limit, with the step lines and performance.csv.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cpm/core/log.hpp"
#include "cpm/core/series_file.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

// performance.csv: one row per log line (rank 0), over the steps since the previous row, so a
// long run's rate can be followed and a slowdown placed in a phase and against the memory.
namespace {
std::string column_name(std::string n) {
  for (char& c : n)
    if (c == ' ' || c == ',') c = '_';
  return n;
}
}  // namespace

void Simulation::run(long log_interval) {
  const double start = wall_time();
  const long step0 = step_;  // a restart begins at the checkpoint's step
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  // Phases registered later than this (`checkpoint`, at the first checkpoint written) are left out
  // of the rows.
  const std::vector<std::string> names = phase_names();
  SeriesFile perf;
  // A restart without step lines still trims the file's rows after the checkpoint (if it has one).
  const std::string perf_path = out_dir_ + "/performance.csv";
  if (rank == 0 && (log_interval > 0 || (restart_time() >= 0 && std::ifstream(perf_path)))) {
    std::string head = "time,step,wall_seconds,seconds_per_step,ksp_iterations_per_step,rss_mib_max,rss_mib_total,"
                       "peak_rss_mib_max";
    for (auto& n : names) head += "," + column_name(n);
    perf.open(perf_path, head + "\n", restart_time());
  }
  auto phase_max = [&]() {
    std::vector<double> v(names.size(), 0.0);
    const auto pt = phase_times(comm_);  // collective
    for (size_t k = 0; k < names.size() && k < pt.size(); ++k) v[k] = pt[k].max;
    return v;
  };
  std::vector<double> last_phase = log_interval > 0 ? phase_max() : std::vector<double>();
  double last_wall = start;
  long last_step = step_, last_ksp = total_ksp_iterations();
  while ((p_.t_end <= 0 || t_ < p_.t_end - 1e-12 * p_.t_end) && (p_.max_steps < 0 || step_ < p_.max_steps)) {
    step();
    const bool last = t_ >= p_.t_end - 1e-12 * p_.t_end || (p_.max_steps >= 0 && step_ >= p_.max_steps);
    if (log_interval > 0 && (step_ % log_interval == 0 || last)) {
      const double now = wall_time();
      const long steps = std::max<long>(1, step_ - last_step);
      const double per = (now - last_wall) / steps;  // this interval's rate
      const double mean = (now - start) / std::max<long>(1, step_ - step0);
      double remaining = dt_ > 0 ? (p_.t_end - t_) / dt_ : 0;
      if (p_.max_steps >= 0) remaining = std::min(remaining, (double)(p_.max_steps - step_));
      double mem[2] = {resident_mib(), peak_resident_mib()}, mem_max[2] = {0, 0}, mem_sum = 0;
      MPI_Allreduce(mem, mem_max, 2, MPI_DOUBLE, MPI_MAX, comm_);
      MPI_Allreduce(mem, &mem_sum, 1, MPI_DOUBLE, MPI_SUM, comm_);
      const std::vector<double> ph = phase_max();
      log_info("step %6ld  t %.5f  dt %.3e  N %ld  ksp %3d res %.2e  |v|max %.3e  vol.err %.2e  "
               "surf %ld  %.3f s/step (mean %.3f)  %.0f MiB/rank  ETA %.0f s",
               step_, t_, dt_, n_global(), stats_.solve.iterations, stats_.solve.residual, stats_.vmax,
               stats_.volume_error, stats_.n_surface, per, mean, mem_max[0], mean * remaining);
      if (perf) {
        std::fprintf(perf.get(), "%.9f,%ld,%.3f,%.6g,%.4g,%.1f,%.1f,%.1f", t_, step_, now - start, per,
                     (double)(total_ksp_iterations() - last_ksp) / steps, mem_max[0], mem_sum, mem_max[1]);
        for (size_t k = 0; k < ph.size(); ++k) std::fprintf(perf.get(), ",%.6g", (ph[k] - last_phase[k]) / steps);
        std::fputc('\n', perf.get());
        perf.flush();
      }
      last_wall = now;
      last_step = step_;
      last_ksp = total_ksp_iterations();
      last_phase = ph;
    }
  }
}

}  // namespace cpm
