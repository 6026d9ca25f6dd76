#pragma once
// `herbert batch SCENARIO [--trials N] [--jobs J] [--out DIR] [--resume] [--min-success P]
// [--shard i/n] [--wall-limit-s S] [--keep-traces]`: many trials in worker processes, their results in
// DIR/results.sqlite and a summary with the Wilson 95% interval (batch/batch_runner.hpp). Under
// mpirun the ranks share the trials (batch/mpi_batch.hpp). Also the hidden `batch-worker`
// subcommand the batch starts its workers with.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario_def.hpp"

namespace herbert::cli {

struct BatchOptions {
  std::string scenario_file;
  std::optional<std::int64_t> trials;  ///< unset = the experiment's trials, else batch::kDefaultTrials
  int jobs = 1;
  std::string out_dir;                 ///< empty = results/<scenario name>/batch
  bool resume = false;
  std::optional<double> min_success;   ///< unset = the experiment's min_rate_for_regression, if any
  std::string shard = "0/1";
  std::optional<double> wall_limit_s;  ///< unset = batch::defaultWallLimitS
  bool keep_traces = false;            ///< DIR/trials/<k>/trace.csv and control.csv for herbert plot-batch
};

struct BatchWorkerOptions {
  std::string scenario_file;
  std::vector<std::string> boards_off;
  std::string traces_dir;  ///< empty = keep no traces
};

CLI::App* addBatchCommand(CLI::App& app, BatchOptions& options);
int runBatchCommand(const BatchOptions& options);

/// Hidden from --help: only the batch starts it.
CLI::App* addBatchWorkerCommand(CLI::App& app, BatchWorkerOptions& options);
int runBatchWorker(const BatchWorkerOptions& options);

}  // namespace herbert::cli
