#pragma once
#include <string>

#include "cpm/stepper/simulation.hpp"

namespace cpm {

// Checkpoints: the full state in one HDF5 file -- every particle field of the owned particles
// (global datasets "particles_<field>"), time, step, dt, the last step's figures, each part's own
// state ("part_<part>__<key>"), and the configuration text. Collective.
void write_checkpoint(Simulation& sim, const std::string& path, const std::string& config_text);

// Collective. Reads a checkpoint into an empty particle store (each rank a contiguous share of
// the rows; the first partition sends them to their owners) and returns the rest of the state.
// Every field the scene registered must be in the file. Throws InputError naming the file.
RestartInfo read_checkpoint(const std::string& path, ParticleStore& ps, MPI_Comm comm);

}  // namespace cpm
