#include "cli/batch_command.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>

#include "batch/batch_runner.hpp"
#include "batch/mpi_batch.hpp"
#include "batch/trial_worker.hpp"
#include "cli/exit_status.hpp"
#include "cli/scenario_input.hpp"
#include "sim/input_error.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;

/// "i/n" with 0 <= i < n; nullopt otherwise.
std::optional<batch::Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  batch::Shard shard;
  const char* end = text.data() + text.size();
  const auto [i_end, i_ec] = std::from_chars(text.data(), text.data() + slash, shard.index);
  const auto [n_end, n_ec] = std::from_chars(text.data() + slash + 1, end, shard.count);
  const bool ok = i_ec == std::errc() && n_ec == std::errc() && i_end == text.data() + slash && n_end == end &&
                  shard.count >= 1 && shard.index >= 0 && shard.index < shard.count;
  return ok ? std::optional(shard) : std::nullopt;
}

}  // namespace

CLI::App* addBatchCommand(CLI::App& app, BatchOptions& options) {
  CLI::App* batch = app.add_subcommand("batch", "Run many trials of a scenario in worker processes; results in DIR/results.sqlite");
  batch->add_option("SCENARIO", options.scenario_file, "Scenario file (scenarios/*.yaml)")->required();
  batch->add_option("--trials", options.trials, "Trials 0..N-1 (default: the scenario's experiment trials, else 10)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}));
  batch->add_option("--jobs", options.jobs, "Worker processes at once (default 1)")->check(CLI::Range(1, 1024));
  batch->add_option("--out", options.out_dir, "Results directory (default: results/<scenario name>/batch)");
  batch->add_flag("--resume", options.resume, "Go on with the batch already in DIR: run only the trials it lacks");
  batch->add_option("--min-success", options.min_success, "Exit 3 when the success rate is below P (0..1)")
      ->check(CLI::Range(0.0, 1.0));
  batch->add_option("--shard", options.shard, "Run only trials k with k mod n == i (one database per shard; herbert merge joins them)")
      ->check(CLI::Validator([](const std::string& text) { return parseShard(text) ? std::string() : "expected i/n with 0 <= i < n, got '" + text + "'"; }, "i/n"));
  batch->add_option("--wall-limit-s", options.wall_limit_s,
                    "Wall-clock seconds a trial may take before its worker is killed (default 10 per simulated second + 30)")
      ->check(CLI::PositiveNumber);
  batch->add_flag("--keep-traces", options.keep_traces,
                  "Keep each trial's trace.csv and control.csv in DIR/trials/<k>/ (what herbert plot-batch and report --html draw)");
  batch->footer(
      "Trial k runs seed S + k (S the scenario's seed): `herbert run SCENARIO --seed S+k` repeats it. Under mpirun, rank 0 "
      "writes the database and ranks 1.. run the trials, one at a time each (--jobs applies without mpirun). Exit status: 0 the batch ran, 2 bad input or usage (or DIR "
      "holds another batch, or this one without --resume), 3 the rate is below --min-success, 1 internal error.");
  return batch;
}

int runBatchCommand(const BatchOptions& options) {
  const auto def = loadScenarioOrSayWhy(options.scenario_file);
  if (!def) return kExitBadInput;
  batch::BatchPlan plan;
  plan.trials = options.trials.value_or(def->experiment.trials.value_or(batch::kDefaultTrials));
  plan.jobs = options.jobs;
  plan.out_dir = options.out_dir.empty() ? fs::path("results") / def->name / "batch" : fs::path(options.out_dir);
  plan.resume = options.resume;
  plan.shard = *parseShard(options.shard);
  plan.wall_limit_s = options.wall_limit_s.value_or(batch::defaultWallLimitS(*def));
  plan.keep_traces = options.keep_traces;

  std::vector<batch::TrialRecord> records;
  try {
    if (batch::launchedByMpirun()) {
      auto gathered = batch::runOverMpi(plan, *def);
      if (!gathered) return kExitRan;  // a rank other than 0: rank 0 reports
      records = std::move(*gathered);
    } else {
      batch::PreparedBatch prepared = batch::prepareBatch(plan, *def);
      records = batch::runLocally(prepared, plan, *def);
    }
  } catch (const batch::ResultsDbError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const fs::filesystem_error& e) {
    // An --out that cannot be made is the user's to fix, like an unwritable `herbert run --video`.
    std::cerr << plan.out_dir.string() << ": cannot be written: " << e.code().message() << '\n';
    return kExitBadInput;
  }
  const batch::BatchSummary summary = batch::summarize(records);
  std::cout << batch::summaryLine(def->name, summary) << " -> " << (plan.out_dir / "results.sqlite").string() << '\n';
  const std::optional<double> min_success = options.min_success ? options.min_success : def->experiment.min_rate_for_regression;
  if (min_success && summary.interval.rate < *min_success) {
    std::cerr << def->name << ": success rate " << summary.interval.rate << " is below the minimum " << *min_success << '\n';
    return kExitBelowMinSuccess;
  }
  return kExitRan;
}

CLI::App* addBatchWorkerCommand(CLI::App& app, BatchWorkerOptions& options) {
  CLI::App* worker = app.add_subcommand("batch-worker", "A worker process of `herbert batch`");
  worker->group("");  // hidden: users start batches, batches start workers
  worker->add_option("SCENARIO", options.scenario_file)->required();
  worker->add_option("--board-off", options.boards_off, "A board switched off beyond the scenario's own (herbert ablate)");
  worker->add_option("--keep-traces", options.traces_dir, "Write trial k's trace.csv and control.csv into DIR/<k>/");
  return worker;
}

int runBatchWorker(const BatchWorkerOptions& options) {
  scenario::ScenarioDef def;
  try {
    def = scenario::loadScenario(options.scenario_file);
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  def.controller.boards_off.insert(def.controller.boards_off.end(), options.boards_off.begin(), options.boards_off.end());
  return batch::serveTrials(def, options.traces_dir);
}

}  // namespace herbert::cli
