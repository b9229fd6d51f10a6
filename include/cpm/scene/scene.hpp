#pragma once
#include <functional>
#include <memory>
#include <string>

#include "cpm/config/config.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

// What a scene file sets up beyond the simulation itself.
struct RunSettings {
  std::string output_dir;
  long log_interval = 50;
  long diagnostics_interval = 10;
  std::string input_file;
};

// What the layers above the scene add: parts of their own (outputs, checkpoints; built after the
// scene's parts, before the particles) and a particle source replacing the lattice (restart).
struct SceneHooks {
  std::function<void(Simulation&, Config&, const RunSettings&)> add_parts;
  std::function<void(Simulation&)> load_particles;
};

// Collective. Reads the whole scene (domain, particles, fluid blocks, walls, physics, time,
// numerics, parts, output), validates it strictly, creates the particles and the parts the scene
// lists, and initialises the simulation. output_override (from --output) wins over output.dir.
std::unique_ptr<Simulation> build_scene(Config& cfg, MPI_Comm comm, const std::string& output_override,
                                        RunSettings& run, long max_steps_override = -1,
                                        const SceneHooks& hooks = {});

}  // namespace cpm
