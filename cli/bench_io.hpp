#pragma once
// What every bench command (bench, bench --throughput, bench-peer) checks before it measures
// (the scenario with its world and robot, and the --json file, opened at once so that a path
// that cannot be written is reported before minutes of measuring) and how it hands in its figures.

#include <memory>
#include <optional>
#include <string>

#include "sim/atomic_file.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::cli {

struct BenchInputs {
  scenario::ScenarioDef def;
  std::unique_ptr<AtomicFile> json_file;  ///< null for no --json or --json - (stdout)
};

/// On bad input prints file:line (or the unwritable path) to stderr and returns nullopt: the
/// command exits 2.
std::optional<BenchInputs> openBenchInputs(const std::string& scenario_file, const std::string& json_file);

/// The table on stdout and the JSON into the --json file; with `--json -` the JSON on stdout and
/// the table on stderr.
void writeBenchResults(BenchInputs& inputs, const std::string& json_option, const std::string& table,
                       const std::string& json);

}  // namespace herbert::cli
