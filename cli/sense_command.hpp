#pragma once
// `herbert sense SCENARIO [--seed N] [--at T]`: what Herbert perceives at simulated time T,
// running the scenario's script up to then, as JSON (keys ir_bottom, ir_top, hand, arm, base,
// compass, and striper: the sweep ending at T and the LOVP chain's report) on stdout.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace herbert::cli {

struct SenseOptions {
  std::string scenario_file;
  std::optional<std::uint64_t> seed;  ///< unset = the scenario's own seed
  double at_s = 0.0;
};

/// Adds the `sense` subcommand to `app`, filling `options` when it parses.
CLI::App* addSenseCommand(CLI::App& app, SenseOptions& options);

/// Loads the scenario, runs it to the time asked and prints the readings; returns the exit status.
int senseScenario(const SenseOptions& options);

}  // namespace herbert::cli
