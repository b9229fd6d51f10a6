// cpm: Consistent Particle Method solver for free-surface flows.
//   cpm FILE.yaml [--output DIR] [PETSc options, e.g. -ppe_ksp_type bcgs -log_view]
#include <petscsys.h>

#include <cstring>
#include <string>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/io/run_output.hpp"
#include "cpm/scene/scene.hpp"

using namespace cpm;

static const char* kUsage =
    "usage: cpm FILE.yaml [--output DIR] [PETSc options such as -ppe_ksp_type gmres -log_view]\n";

int main(int argc, char** argv) {
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  PetscLogDefaultBegin();
  int code = kExitOk;
  std::string file, output;
  bool usage_error = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else if (a == "--help" || a == "-h") {
      usage_error = true;
    } else if (a.size() > 5 && a.substr(a.size() - 5) == ".yaml" && file.empty()) {
      file = a;
    } else if (a.size() > 4 && a.substr(a.size() - 4) == ".yml" && file.empty()) {
      file = a;
    } else if (a[0] == '-') {
      // A PETSc option; its value (if any) follows and is not ours either.
      if (i + 1 < argc && argv[i + 1][0] != '-' && std::string(argv[i + 1]).find(".yaml") == std::string::npos) ++i;
    } else {
      usage_error = true;
    }
  }
  if (file.empty() || usage_error) {
    if (world_rank() == 0) std::fprintf(stderr, "%s", kUsage);
    PetscFinalize();
    return kExitInput;
  }
  const double t0 = wall_time();
  std::unique_ptr<Simulation> sim;
  RunSettings run;
  try {
    Config cfg = load_config(file, PETSC_COMM_WORLD);
    sim = build_scene(cfg, PETSC_COMM_WORLD, output, run);
    write_used_config(cfg, run, PETSC_COMM_WORLD);
    sim->run(run.log_interval);
    write_summary(*sim, run, wall_time() - t0, "completed");
  } catch (const InputError& e) {
    if (world_rank() == 0) std::fprintf(stderr, "cpm: error: %s\n", e.what());
    code = kExitInput;
  } catch (const RunFailure& e) {
    if (world_rank() == 0) std::fprintf(stderr, "cpm: run failed: %s\n", e.what());
    if (sim) write_summary(*sim, run, wall_time() - t0, std::string("failed: ") + e.what());
    code = kExitRunFailure;
  }
  sim.reset();
  PetscFinalize();
  return code;
}
