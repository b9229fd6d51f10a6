#pragma once
#include <string>

#include "cpm/config/config.hpp"
#include "cpm/scene/scene.hpp"

namespace cpm {

// Collective. Writes DIR/used_config.yaml (the input with every default filled in).
void write_used_config(const Config& cfg, const RunSettings& run, MPI_Comm comm);

// Collective. Prints the benchmark block (particles, steps, s/step, us per particle-step, the
// per-phase breakdown, min/max over ranks) and writes DIR/summary.json with the same figures and
// each part's own results.
void write_summary(Simulation& sim, const RunSettings& run, double wall_seconds, const std::string& status);

}  // namespace cpm
