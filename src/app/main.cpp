// cpm: Consistent Particle Method solver for free-surface flows.
//   cpm FILE.yaml [--output DIR] [--max-steps N] [--restart CHECKPOINT] [--wall-limit S]
//       [PETSc options, e.g. -ppe_ksp_type bcgs -log_view]
#include <petscsys.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/io/checkpoint.hpp"
#include "cpm/io/outputs.hpp"
#include "cpm/io/run_output.hpp"
#include "cpm/scene/scene.hpp"

using namespace cpm;

static const char* kUsage =
    "usage: cpm FILE.yaml [--output DIR] [--max-steps N] [PETSc options such as -ppe_ksp_type gmres -log_view]\n"
    "  --output DIR     write results to DIR (overrides output.dir of the YAML file)\n"
    "  --max-steps N    stop after N steps (overrides time.max_steps)\n"
    "  --restart FILE   continue from a checkpoint (any number of ranks)\n"
    "  --wall-limit S   checkpoint and stop (exit 5) before S seconds of wall time\n";

// Collective, after a step failed for good (the simulation is back at its start): that last
// good state as a checkpoint in the output folder, so that the user can continue from it (with a
// shorter step, say, or other options). Returns what to tell the user. A name of its own per
// step: nothing an earlier failure wrote is overwritten, and the checkpointer's `keep` never
// removes it (it is outside checkpoints/).
static std::string write_failure_checkpoint(Simulation& sim, const std::string& dir, const std::string& text) {
  char name[64];
  std::snprintf(name, sizeof name, "/failure_checkpoint_%09ld.h5", sim.step_count());
  const std::string path = dir + name;
  int ok = rank0_can_create(path, PETSC_COMM_WORLD);
  if (ok) {
    try {
      write_checkpoint(sim, path, text);
    } catch (const std::exception& e) {
      log_info("cpm: the restart checkpoint %s: %s", path.c_str(), e.what());
      ok = 0;
    }
  }
  int all = 0;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, PETSC_COMM_WORLD);
  if (!all) return "the restart checkpoint could not be written to " + path;
  char when[64];
  std::snprintf(when, sizeof when, " (t = %.6g s, step %ld)", sim.time(), sim.step_count());
  return "continue from that state with --restart " + path + when;
}

int main(int argc, char** argv) {
  // Our own arguments are taken out before PETSc reads the rest as its options.
  std::string file, output, restart;
  long max_steps = -1;
  double wall_limit = 0;
  bool usage_error = false;
  std::vector<char*> petsc_args = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--output") {
      if (i + 1 < argc) output = argv[++i];
      else usage_error = true;
    } else if (a == "--restart") {
      if (i + 1 < argc) restart = argv[++i];
      else usage_error = true;
    } else if (a == "--wall-limit") {
      if (i + 1 < argc) wall_limit = std::atof(argv[++i]);
      if (wall_limit <= 0) usage_error = true;
    } else if (a == "--max-steps") {
      if (i + 1 < argc) max_steps = std::atol(argv[++i]);
      if (max_steps <= 0) usage_error = true;
    } else if (a == "--help" || a == "-h") {
      usage_error = true;
    } else if (a.size() > 5 && a.substr(a.size() - 5) == ".yaml" && file.empty()) {
      file = a;
    } else if (a.size() > 4 && a.substr(a.size() - 4) == ".yml" && file.empty()) {
      file = a;
    } else if (a.rfind("--", 0) == 0) {
      usage_error = true;  // a misspelt option of ours, not a PETSc option (those take one dash)
    } else if (a[0] == '-') {
      // A PETSc option; its value (if any) follows.
      petsc_args.push_back(argv[i]);
      std::string next = i + 1 < argc ? argv[i + 1] : "";
      auto is_input = [](const std::string& n) {
        return n.find(".yaml") != std::string::npos || n.find(".yml") != std::string::npos;
      };
      if (!next.empty() && next[0] != '-' && !is_input(next))
        petsc_args.push_back(argv[++i]);
    } else {
      usage_error = true;
    }
  }
  int pargc = (int)petsc_args.size();
  petsc_args.push_back(nullptr);
  char** pargv = petsc_args.data();
  // Open MPI's shared-file-pointer component `sm` guards every MPI_File_open (HDF5 output,
  // checkpoints) with a named POSIX semaphore, /dev/shm/sem.OMPIO_<file basename>. A run killed
  // while it held one leaves it behind at 0, and the next MPI_File_open of a file of that name on
  // the node - the restart after the kill, or another job writing fields_00004.h5 - waits on it
  // for ever (case_stop_and_kill hung so). cpm uses no shared file pointers: leave the component
  // out unless the user has chosen the sharedfp components.
  setenv("OMPI_MCA_sharedfp", "^sm", 0);
  PetscInitialize(&pargc, &pargv, nullptr, nullptr);
  PetscLogDefaultBegin();
  int code = kExitOk;
  if (file.empty() || usage_error) {
    if (world_rank() == 0) std::fprintf(stderr, "%s", kUsage);
    PetscFinalize();
    return kExitInput;
  }
  const double t0 = wall_time();
  std::unique_ptr<Simulation> sim;
  RunSettings run;
  std::string text;
  try {
    Config cfg = load_config(file, PETSC_COMM_WORLD, &text);
    install_stop_signals();
    SceneHooks hooks;
    hooks.add_parts = [&](Simulation& s, Config& c, const RunSettings& r) {
      if (auto p = make_field_output(c, r.output_dir)) s.add_part(std::move(p));
      s.add_part(make_checkpointer(c, r.output_dir, text, wall_limit));
    };
    if (!restart.empty())
      hooks.load_particles = [&](Simulation& s) {
        s.set_restart(read_checkpoint(restart, s.particles(), PETSC_COMM_WORLD));
        log_info("cpm: restart from %s at t = %.6f s, step %ld", restart.c_str(), s.time(), s.step_count());
      };
    sim = build_scene(cfg, PETSC_COMM_WORLD, output, run, max_steps, hooks);
    write_used_config(cfg, run, PETSC_COMM_WORLD);
    sim->run(run.log_interval);
    write_summary(*sim, run, wall_time() - t0, "completed");
  } catch (const InputError& e) {
    if (world_rank() == 0) std::fprintf(stderr, "cpm: error: %s\n", e.what());
    code = kExitInput;
  } catch (const RunFailure& e) {
    std::string what = e.what();
    if (sim && sim->at_last_good_state()) what += "; " + write_failure_checkpoint(*sim, run.output_dir, text);
    if (world_rank() == 0) std::fprintf(stderr, "cpm: run failed: %s\n", what.c_str());
    if (sim) write_summary(*sim, run, wall_time() - t0, "failed: " + what);
    code = kExitRunFailure;
  } catch (const StopRequested& s) {
    // A signal during the set-up stops the run before build_scene has returned: no simulation
    // to summarise then, but the checkpoint of step 0 is written.
    if (world_rank() == 0) {
      if (sim)
        std::fprintf(stderr, "cpm: stopped (%s) at t = %.6f s, step %ld; continue with --restart %s\n",
                     s.reason.c_str(), sim->time(), sim->step_count(), s.checkpoint.c_str());
      else
        std::fprintf(stderr, "cpm: stopped (%s) during the set-up; continue with --restart %s\n", s.reason.c_str(),
                     s.checkpoint.c_str());
    }
    if (sim) write_summary(*sim, run, wall_time() - t0, "stopped: " + s.reason + "; checkpoint " + s.checkpoint);
    code = kExitCheckpointed;
  } catch (const std::exception& e) {
    // An internal error (PETSc, MPI, memory) may have hit one rank only: abort them all.
    std::fprintf(stderr, "cpm: internal error on rank %d: %s\n", world_rank(), e.what());
    MPI_Abort(PETSC_COMM_WORLD, kExitInternal);
  }
  sim.reset();
  PetscFinalize();
  return code;
}
