#pragma once
// `herbert wiring [--dot]`: prints Herbert's whole colony (controller/herbert_wiring.hpp): its
// levels and boards, sensor wires, modules, arbitration nodes and drives as text, or as a
// Graphviz digraph drawn like the report's figures 3-6, 3-8, 3-13, 4-15 and 5-5.

#include <CLI/CLI.hpp>

namespace herbert::cli {

struct WiringOptions {
  bool dot = false;  ///< Graphviz DOT instead of text
};

/// Adds the `wiring` subcommand to `app`, filling `options` when it parses.
CLI::App* addWiringCommand(CLI::App& app, WiringOptions& options);

/// Prints the wiring on standard output; returns the exit status.
int printWiring(const WiringOptions& options);

}  // namespace herbert::cli
