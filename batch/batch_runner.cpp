#include "batch/batch_runner.hpp"

#include <cstdio>

#include "batch/progress_bar.hpp"
#include "batch/worker_pool.hpp"

namespace herbert::batch {

namespace fs = std::filesystem;

double defaultWallLimitS(const scenario::ScenarioDef& def) {
  constexpr double kWallSecondsPerSimSecond = 10.0;
  constexpr double kLoadAllowanceS = 30.0;
  return kWallSecondsPerSimSecond * def.duration_s + kLoadAllowanceS;
}

PreparedBatch prepareBatch(const BatchPlan& plan, const scenario::ScenarioDef& def) {
  const BatchIdentity wanted = identityOf(def, plan.boards_off);
  fs::create_directories(plan.out_dir);
  const std::string path = (plan.out_dir / "results.sqlite").string();
  PreparedBatch batch{std::make_unique<ResultsDb>(path, ResultsDb::Mode::ReadWrite), {}};
  if (const auto found = batch.db->identity()) {
    if (const auto why = mismatch(wanted, *found)) throw ResultsDbError(path + ": " + *why);
    if (batch.db->shard() != plan.shard)
      throw ResultsDbError(path + ": holds shard " + batch.db->shard().text() + ", not " + plan.shard.text());
    if (!plan.resume)
      throw ResultsDbError(path + ": already holds this batch; pass --resume to go on with it, or choose another --out");
  } else {
    batch.db->setIdentity(wanted, plan.shard);
  }
  const auto done = batch.db->finishedTrials();
  for (std::int64_t k = 0; k < plan.trials; ++k)
    if (plan.shard.holds(k) && !done.contains(k)) batch.pending.push_back({k, trialSeed(def.seed, k)});
  return batch;
}

fs::path tracesDir(const fs::path& out_dir) { return out_dir / "trials"; }

std::vector<std::string> workerArgs(const scenario::ScenarioDef& def, const BatchPlan& plan) {
  std::vector<std::string> args = {"batch-worker", def.file};
  for (const auto& board : plan.boards_off) args.insert(args.end(), {"--board-off", board});
  // Absolute, so the traces land beside the database whatever directory a worker starts in.
  if (plan.keep_traces) args.insert(args.end(), {"--keep-traces", fs::absolute(tracesDir(plan.out_dir)).string()});
  return args;
}

std::vector<TrialRecord> runLocally(PreparedBatch& batch, const BatchPlan& plan, const scenario::ScenarioDef& def) {
  ProgressBar progress(static_cast<std::int64_t>(batch.pending.size()));
  {
    WorkerPool pool(workerArgs(def, plan), plan.jobs, plan.wall_limit_s);
    for (const auto& task : batch.pending) pool.submit(task);
    std::int64_t done = 0, successes = 0;
    while (const auto record = pool.next()) {
      batch.db->insert(*record);
      ++done;
      successes += record->succeeded() ? 1 : 0;
      progress.update(done, successes);
    }
  }
  return batch.db->records();
}

BatchSummary summarize(const std::vector<TrialRecord>& records) {
  BatchSummary summary;
  summary.trials = static_cast<std::int64_t>(records.size());
  for (const auto& r : records) summary.successes += r.succeeded() ? 1 : 0;
  summary.interval = wilsonInterval(summary.successes, summary.trials);
  return summary;
}

std::string summaryLine(const std::string& scenario, const BatchSummary& summary) {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %lld/%lld successes, rate %.3f, Wilson 95%% interval [%.3f, %.3f]", scenario.c_str(),
                static_cast<long long>(summary.successes), static_cast<long long>(summary.trials), summary.interval.rate,
                summary.interval.low, summary.interval.high);
  return text;
}

}  // namespace herbert::batch
