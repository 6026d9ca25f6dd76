#pragma once
// `herbert bench-peer [SCENARIO] [--seconds S] [--repeats N] [--seed N] [--json FILE]`: the
// scenario's scene stepped in Bullet (the simulator's engine) and in MuJoCo (its strongest
// peer, Debian's libmujoco) in one process on one core, each with one ray per ring IR per step,
// and the ratio of their speeds (issue 8, part 2). A benchmark, not a test: nothing checks its
// numbers. A command of its own, not a `herbert bench` option: it times another engine, not
// the trial's stages, and it is built only where MuJoCo is installed.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace herbert::cli {

struct BenchPeerOptions {
  std::string scenario_file = "scenarios/office.yaml";
  double seconds = 20.0;              ///< simulated seconds each run steps
  int repeats = 3;                    ///< runs of each engine, alternating; the fastest is reported
  std::optional<std::uint64_t> seed;  ///< unset = the scenario's own seed
  std::string json_file;              ///< empty = no JSON; "-" = JSON on stdout (the table on stderr)
};

CLI::App* addBenchPeerCommand(CLI::App& app, BenchPeerOptions& options);
int benchPeer(const BenchPeerOptions& options);

}  // namespace herbert::cli
