#pragma once
// `herbert bench [SCENARIO] [--seconds S] [--repeats N] [--seed N] [--json FILE]`: the real-time factor of one
// scenario's trial loop, stage by stage (physics alone, + sensors, + controller, + striper), on
// one core, with its start-up time and peak memory (issue 8, part 1). With `--throughput [--trials N]`
// instead: the scenario's batch in trials per minute at --jobs 1 and 2 (part 3, bench_throughput.hpp).
// A benchmark, not a test: its numbers are the machine's, and nothing checks them.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace herbert::cli {

struct BenchOptions {
  std::string scenario_file = "scenarios/office.yaml";
  double seconds = 20.0;              ///< simulated seconds each stage runs
  std::optional<int> repeats;         ///< runs of each stage (default 3) or batch (default 1); the fastest is reported
  std::optional<std::uint64_t> seed;  ///< unset = the scenario's own seed
  std::string json_file;              ///< empty = no JSON; "-" = JSON on stdout (the table on stderr)
  bool throughput = false;            ///< time the batch at --jobs 1 and 2 instead of the stages
  std::optional<std::int64_t> trials; ///< --throughput: trials per batch (unset = kThroughputTrials)
};

/// Adds the `bench` subcommand to `app`, filling `options` when it parses.
CLI::App* addBenchCommand(CLI::App& app, BenchOptions& options);

/// Measures and reports; returns the exit status.
int benchScenario(const BenchOptions& options);

}  // namespace herbert::cli
