#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cpm/config/config.hpp"
#include "cpm/scene/scene.hpp"
#include "cpm/stepper/part.hpp"

#include <mpi.h>

namespace cpm {

// Context a part's factory may read while the scene is being built.
struct PartContext {
  const StepParams& params;
  const RunSettings& run;
  std::string input_dir;  // folder of the YAML file: relative paths are taken from here
  MPI_Comm comm = MPI_COMM_WORLD;  // the run's communicator (files a part reads: read_shared_text)
};

using PartFactory = std::function<std::unique_ptr<Part>(Config&, const PartContext&)>;

struct PartEntry {
  std::string name;
  PartFactory make;
};

// The one explicit list of part kinds a scene may name under `parts:` (register_builtin.cpp).
const std::vector<PartEntry>& builtin_parts();

}  // namespace cpm
