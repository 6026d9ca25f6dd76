#include "cli/check_command.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "cli/exit_status.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/random.hpp"
#include "sim/scenario_faults.hpp"
#include "sim/start_clearance.hpp"
#include "sim/world_def.hpp"
#include "sim/yaml_reader.hpp"

namespace herbert::cli {
namespace {

/// Scenarios and worlds share an extension; only a scenario names a world to run in.
bool isScenario(const std::string& file) {
  const yaml::Value root = yaml::loadFile(file);
  return root.isMap() && yaml::Map(root).has("world");
}

/// Loads `file` as what its name and content say it is; throws InputError if it is bad.
void checkFile(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".urdf") {
    robot::loadRobot(file);
  } else if (extension == ".yaml" || extension == ".yml") {
    if (isScenario(file)) {
      const scenario::ScenarioDef def = scenario::loadScenario(file);
      const world::WorldDef world = world::loadWorld(def.world_file);
      scenario::checkFaultsAgainstWorld(def, world);
      // The start on clear floor (a drawn one: some draw of its region or list is).
      Rng placements(def.seed);
      drawClearStart(def, world, robot::loadRobot(def.robot_file), placements);
    } else {
      world::loadWorld(file);
    }
  } else {
    throw InputError(file, 0, "expected a robot (.urdf) or a world or scenario (.yaml, .yml)");
  }
}

}  // namespace

CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand("check", "Check robot, world and scenario files without running anything");
  check->add_option("FILE", options.files, "Files to check")->required();
  check->footer(
      "A .urdf file is a robot. A .yaml or .yml file is a scenario if its top-level mapping has a "
      "'world' key (a scenario's world and robot are checked too), and a world otherwise.\n"
      "Prints 'FILE: ok' per good file and 'file:line: message' on stderr per bad one. Exit status: "
      "0 all good, 2 some file bad (or usage), 1 internal error.");
  return check;
}

int checkFiles(const CheckOptions& options) {
  bool bad_input = false, internal_error = false;
  for (const auto& file : options.files) {
    try {
      checkFile(file);
      std::cout << file << ": ok\n";
    } catch (const InputError& e) {
      std::cerr << e.what() << '\n';
      bad_input = true;
    } catch (const std::exception& e) {
      // A loader bug, not the file's fault; the remaining files are still checked.
      std::cerr << file << ": internal error: " << e.what() << '\n';
      internal_error = true;
    }
  }
  if (internal_error) return kExitInternalError;
  return bad_input ? kExitBadInput : kExitRan;
}

}  // namespace herbert::cli
