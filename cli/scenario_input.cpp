#include "cli/scenario_input.hpp"

#include <iostream>

#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_faults.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {

scenario::ScenarioDef loadScenarioAndItsFiles(const std::string& scenario_file) {
  scenario::ScenarioDef def = scenario::loadScenario(scenario_file);
  scenario::checkFaultsAgainstWorld(def, world::loadWorld(def.world_file));
  robot::loadRobot(def.robot_file);
  return def;
}

std::optional<scenario::ScenarioDef> loadScenarioOrSayWhy(const std::string& scenario_file) {
  try {
    return loadScenarioAndItsFiles(scenario_file);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return std::nullopt;
  }
}

}  // namespace herbert::cli
