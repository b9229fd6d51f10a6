#pragma once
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

// Collective. Reads the whole scene (domain, particles, fluid blocks, walls, physics, time,
// numerics, parts, output), validates it strictly, creates the particles and the parts the scene
// lists, and initialises the simulation. output_override (from --output) wins over output.dir.
std::unique_ptr<Simulation> build_scene(Config& cfg, MPI_Comm comm, const std::string& output_override,
                                        RunSettings& run, long max_steps_override = -1);

}  // namespace cpm
