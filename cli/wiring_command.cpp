#include "cli/wiring_command.hpp"

#include <iostream>

#include "cli/exit_status.hpp"
#include "controller/compiled_wiring.hpp"
#include "controller/herbert_wiring.hpp"
#include "controller/wiring_print.hpp"

namespace herbert::cli {

CLI::App* addWiringCommand(CLI::App& app, WiringOptions& options) {
  CLI::App* wiring =
      app.add_subcommand("wiring", "Print the colony's levels, boards, modules and arbitration");
  wiring->add_flag("--dot", options.dot, "Graphviz DOT instead of text");
  return wiring;
}

int printWiring(const WiringOptions& options) {
  const controller::CompiledWiring wiring = controller::compile(controller::herbertWiring());
  std::cout << (options.dot ? controller::wiringDot(wiring) : controller::wiringText(wiring));
  return kExitRan;
}

}  // namespace herbert::cli
