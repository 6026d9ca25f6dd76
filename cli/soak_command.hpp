#pragma once
// `herbert soak SCENARIO [--sim-hours H] [--seed N] [--out DIR] [--max-growth-mib M]`: trials of
// one scenario back to back in this process until H simulated hours have passed (batch/soak.hpp),
// each written to DIR/soak.csv as it ends, the verdict to DIR/soak.json.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "batch/soak.hpp"

namespace herbert::cli {

struct SoakOptions {
  std::string scenario_file;
  double sim_hours = 1.0;
  std::optional<std::uint64_t> seed;  ///< the first trial's; unset = the scenario's own
  std::string out_dir;                ///< empty = results/<scenario name>/soak
  double max_growth_mib = batch::kDefaultMaxGrowthMiB;
};

CLI::App* addSoakCommand(CLI::App& app, SoakOptions& options);

/// Exit status: 0 the soak passed, 3 it found a physics error, a non-finite value or memory
/// growth, 2 bad input.
int soakCommand(const SoakOptions& options);

}  // namespace herbert::cli
