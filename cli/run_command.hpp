#pragma once
// `herbert run SCENARIO [--seed N] [--out DIR] [--video FILE.mp4 [--camera NAME]]`: one trial,
// its trace and its result, and if asked a video of it (sim/video_recorder.hpp).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace herbert::cli {

struct RunOptions {
  std::string scenario_file;
  std::optional<std::uint64_t> seed;  ///< unset = the scenario's own seed
  std::string out_dir;                ///< empty = results/<scenario name>
  std::string video_file;             ///< empty = no video
  std::string camera = "overhead";    ///< one of videoCameraNames()
};

/// Adds the `run` subcommand to `app`, filling `options` when it parses.
CLI::App* addRunCommand(CLI::App& app, RunOptions& options);

/// Loads everything, runs the trial and writes DIR/trace.csv, control.csv (who is in charge) and
/// DIR/result.json; returns the
/// exit status. Bad input is reported before anything is written.
int runScenario(const RunOptions& options);

}  // namespace herbert::cli
