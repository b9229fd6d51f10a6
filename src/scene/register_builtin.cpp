#include "cpm/scene/parts.hpp"

namespace cpm {

const std::vector<PartEntry>& builtin_parts() {
  static const std::vector<PartEntry> list = {
      {"viscosity", make_viscosity},
      {"shifting", make_shifting},
      {"surge_front", make_surge_front},
      {"hydrostatic_check", make_hydrostatic_check},
  };
  return list;
}

}  // namespace cpm
