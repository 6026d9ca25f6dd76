#pragma once
// `herbert batch`: trials 0..N-1 of one scenario (or one shard of them), each in a worker
// process, each committed to DIR/results.sqlite as it finishes; --resume runs only the trials
// the database lacks.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "batch/batch_identity.hpp"
#include "batch/results_db.hpp"
#include "batch/trial_record.hpp"
#include "batch/wilson_interval.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::batch {

/// Trials run without --trials or an experiment `trials`: chosen, enough for a first look.
inline constexpr std::int64_t kDefaultTrials = 10;

struct BatchPlan {
  std::int64_t trials = kDefaultTrials;  ///< the batch is trials 0..trials-1
  int jobs = 1;                          ///< worker processes at once
  std::filesystem::path out_dir;         ///< results.sqlite goes here
  bool resume = false;                   ///< go on with the database's batch instead of refusing it
  Shard shard;                           ///< only the trials k with k mod n == i
  double wall_limit_s = 0.0;             ///< per trial, from handing it out to its answer
  std::vector<std::string> boards_off;   ///< switched off beyond the scenario's own (ablate)
  bool keep_traces = false;              ///< each trial's trace.csv and control.csv in tracesDir()
};

/// Where --keep-traces puts trial k's trace.csv and control.csv: out_dir/trials/<k>/.
std::filesystem::path tracesDir(const std::filesystem::path& out_dir);

/// The default wall-clock limit of one trial: 10 wall seconds per simulated second plus 30 s to
/// load, chosen so a colony trial (about 4x real time) on a machine several times busier than
/// usual is never cut off while a hung one is.
double defaultWallLimitS(const scenario::ScenarioDef& def);

/// The database of a batch, checked against the plan, and the trials it still lacks.
struct PreparedBatch {
  std::unique_ptr<ResultsDb> db;
  std::vector<TrialTask> pending;  ///< by index
};

/// Opens (or creates) out_dir/results.sqlite. Throws ResultsDbError when it holds another batch
/// (another scenario, seed, boards or shard), or any batch without plan.resume.
PreparedBatch prepareBatch(const BatchPlan& plan, const scenario::ScenarioDef& def);

/// The arguments after the executable's name that start a worker for this batch.
std::vector<std::string> workerArgs(const scenario::ScenarioDef& def, const BatchPlan& plan);

/// Runs the pending trials of `batch` in plan.jobs local workers, committing each; returns
/// every row of the database.
std::vector<TrialRecord> runLocally(PreparedBatch& batch, const BatchPlan& plan, const scenario::ScenarioDef& def);

struct BatchSummary {
  std::int64_t trials = 0;
  std::int64_t successes = 0;
  RateInterval interval;
};
BatchSummary summarize(const std::vector<TrialRecord>& records);
/// "smoke: 9/10 successes, rate 0.900, Wilson 95% interval [0.596, 0.982]"
std::string summaryLine(const std::string& scenario, const BatchSummary& summary);

}  // namespace herbert::batch
