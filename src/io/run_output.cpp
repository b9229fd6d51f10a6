#include "cpm/io/run_output.hpp"

#include <fstream>

#include "cpm/core/log.hpp"
#include "cpm/core/series_file.hpp"
#include "cpm/core/timer.hpp"

namespace cpm {

void write_used_config(const Config& cfg, const RunSettings& run, MPI_Comm comm) {
  int rank;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << cfg.used();
  write_file_atomically(run.output_dir + "/used_config.yaml",
                        "# cpm: the configuration of this run, defaults filled in (input: " + run.input_file + ")\n" +
                            em.c_str() + "\n");
}

void write_summary(Simulation& sim, const RunSettings& run, double wall_seconds, const std::string& status) {
  int rank, size;
  MPI_Comm_rank(sim.comm(), &rank);
  MPI_Comm_size(sim.comm(), &size);
  // Rates over the steps of this invocation (a restarted run continues the step count).
  const long n = sim.n_global(), steps = sim.steps_this_run();
  const double step_s = sim.seconds_stepping();
  const double per_step = steps > 0 ? step_s / steps : 0;
  const double us_pps = (steps > 0 && n > 0) ? 1e6 * step_s / ((double)steps * n) : 0;
  auto phases = phase_times(sim.comm());
  double peak = peak_resident_mib(), peak_max = 0, peak_sum = 0;
  MPI_Allreduce(&peak, &peak_max, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
  MPI_Allreduce(&peak, &peak_sum, 1, MPI_DOUBLE, MPI_SUM, sim.comm());
  Json parts;
  for (auto& p : sim.parts()) {
    Json j;
    p->finish(sim, j);
    parts.set(p->name(), j);
  }
  if (rank != 0) return;
  Json js;
  js.set("status", status);
  js.set("input", run.input_file);
  js.set("ranks", size);
  js.set("particles", n);
  js.set("steps", sim.step_count());
  js.set("steps_this_run", steps);
  js.set("time", sim.time());
  js.set("wall_seconds", wall_seconds);
  js.set("seconds_stepping", step_s);
  js.set("seconds_per_step", per_step);
  js.set("us_per_particle_step", us_pps);
  js.set("peak_rss_mib_max", peak_max);
  js.set("peak_rss_mib_total", peak_sum);
  js.set("ksp_iterations_total", sim.total_ksp_iterations());
  js.set("ksp_iterations_mean", sim.step_count() > 0 ? (double)sim.total_ksp_iterations() / sim.step_count() : 0.0);
  js.set("ksp_iterations_this_run", sim.ksp_iterations_this_run());
  js.set("neighbour_rebuilds", sim.n_rebuilds());
  js.set("wall_crossings", sim.total_wall_crossings());
  js.set("wls_fallbacks", sim.total_fallbacks());
  js.set("enclosed_surface_particle_steps", sim.total_enclosed());
  js.set("sheet_surface_particle_steps", sim.total_sheet());
  js.set("dt_reductions", sim.dt_reductions());
  js.set("ksp_failures", sim.ksp_failures());
  js.set("ksp_fallbacks", sim.ksp_fallbacks());
  js.set("parts", sim.part_names());
  js.set("fields", sim.particles().field_names());
  js.set("halo_fields", sim.particles().halo_field_names());
  Json ph;
  std::vector<std::string> names;
  for (auto& p : phases) {
    Json one;
    one.set("seconds_min", p.min);
    one.set("seconds_max", p.max);
    one.set("calls", p.count);
    ph.set(p.name, one);
    names.push_back(p.name);
  }
  js.set("phase_names", names);
  js.set("phases", ph);
  Json opts;
  for (auto& o : sim.ppe_options()) opts.set(o.first, o.second);
  js.set("ppe_options", opts);
  js.set("results", parts);
  write_file_atomically(run.output_dir + "/summary.json", js.str() + "\n");

  std::printf("\n== cpm benchmark ==\nparticles %ld  ranks %d  steps %ld  wall %.3f s\n", n, size, steps, wall_seconds);
  std::printf("seconds per step %.5f  microseconds per particle-step %.3f  KSP iterations/step %.1f\n",
              per_step, us_pps, sim.step_count() > 0 ? (double)sim.total_ksp_iterations() / sim.step_count() : 0.0);
  std::printf("peak memory %.1f MiB on the largest rank, %.1f MiB over all ranks\n", peak_max, peak_sum);
  std::printf("%-14s %10s %10s %7s %8s\n", "phase", "min [s]", "max [s]", "% step", "calls");
  for (auto& p : phases)
    std::printf("%-14s %10.4f %10.4f %7.1f %8ld\n", p.name.c_str(), p.min, p.max,
                step_s > 0 ? 100 * p.max / step_s : 0.0, p.count);
  std::fflush(stdout);
}

}  // namespace cpm
