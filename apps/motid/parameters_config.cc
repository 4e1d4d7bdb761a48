#include "parameters_config.h"

#include <string>

namespace motid::app {

void ReadRegressorParameters(const Config& config, const YAML::Node& node,
                             RegressorOptions* options) {
  config.Keys(node, "parameters", {"friction", "rotor_inertia", "coulomb_velocity"});
  if (const YAML::Node f = node["friction"]) {
    if (!f.IsSequence())
      throw Error(config.Where(f, "parameters.friction") +
                  ": expected a list of viscous, coulomb, offset");
    for (std::size_t i = 0; i < f.size(); ++i) {
      bool RegressorOptions::*term = config.Enum<bool RegressorOptions::*>(
          f[i], "parameters.friction[" + std::to_string(i) + "]",
          {{"viscous", &RegressorOptions::viscous_friction},
           {"coulomb", &RegressorOptions::coulomb_friction},
           {"offset", &RegressorOptions::friction_offset}});
      options->*term = true;
    }
  }
  if (node["rotor_inertia"])
    options->rotor_inertia = config.Bool(node["rotor_inertia"], "parameters.rotor_inertia");
  if (node["coulomb_velocity"])
    options->coulomb_velocity =
        config.Positive(node["coulomb_velocity"], "parameters.coulomb_velocity");
}

}  // namespace motid::app
