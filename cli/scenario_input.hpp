#pragma once
// The scenario a command is given, checked whole before the command writes anything.

#include <optional>
#include <string>

#include "sim/scenario_def.hpp"

namespace herbert::cli {

/// Loads the scenario and the world and robot files it names. The trial loads those again;
/// loading them here first reports bad input before any result is touched. Throws InputError.
scenario::ScenarioDef loadScenarioAndItsFiles(const std::string& scenario_file);
/// The same, for a command's start: on bad input prints file:line to stderr and returns nullopt
/// (the command exits 2).
std::optional<scenario::ScenarioDef> loadScenarioOrSayWhy(const std::string& scenario_file);

}  // namespace herbert::cli
