#pragma once
#include <memory>
#include <string>

#include "cpm/config/config.hpp"
#include "cpm/stepper/part.hpp"

namespace cpm {

// Exit code of a run stopped on purpose (SIGTERM, SIGUSR1, wall-clock limit) after writing a
// checkpoint: the batch job can be resubmitted with --restart.
constexpr int kExitCheckpointed = 5;

// Thrown (collectively) after the stop checkpoint is written.
struct StopRequested {
  std::string checkpoint;
  std::string reason;
};

// Installs the SIGTERM / SIGUSR1 handlers (they only set a flag read once per step).
void install_stop_signals();

// Field output (parallel HDF5 + one XDMF temporal collection) from the `fields:` section, and
// checkpoints from the `checkpoint:` section; each returns nullptr when its section is absent
// (and no wall-clock limit asks for checkpoints). config_text: the input, stored in checkpoints.
std::unique_ptr<Part> make_field_output(Config& cfg, const std::string& output_dir);
std::unique_ptr<Part> make_checkpointer(Config& cfg, const std::string& output_dir,
                                        const std::string& config_text, double wall_limit_override);

}  // namespace cpm
