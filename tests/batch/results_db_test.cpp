// results.sqlite in-process: rows read back as written, a repeated trial is refused, and a file
// that is not a results database is bad input.

#include "batch/results_db.hpp"

#include <gtest/gtest.h>

#include "tests/cli/scratch_dir.hpp"

namespace herbert::batch {
namespace {

using test_support::ScratchDir;

BatchIdentity identity() {
  BatchIdentity id;
  id.scenario = "coin";
  id.scenario_file = "/somewhere/coin.yaml";
  id.scenario_digest = "0123456789abcdef";
  id.seed = 18446744073709551615ULL;  // the largest seed survives the TEXT column
  id.boards_off = {"tail"};
  id.experiment.trials = 40;
  id.experiment.report = scenario::ReportFigure{0.9, 40, "report 3.4, swivel"};
  return id;
}

TrialRecord record(std::int64_t index) {
  TrialRecord r;
  r.index = index;
  r.seed = 100 + static_cast<std::uint64_t>(index);
  r.outcome = index == 1 ? kOutcomeCrashed : "success";
  r.reason = index == 1 ? "worker killed by signal 6 (SIGABRT)" : "every success criterion held";
  r.sim_time_s = 0.1 * static_cast<double>(index) + 1.0 / 3.0;  // not exact in decimal
  r.steps = 24 * index;
  r.trace_digest = index == 1 ? "" : "00000000deadbeef";
  r.measures = {{"lift_m", 0.05}, {"spread_m", 1e-17}};
  r.wall_time_s = 0.25;
  return r;
}

void expectSame(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);  // bit for bit: SQLite REAL is a double
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.trace_digest, b.trace_digest);
  ASSERT_EQ(a.measures.size(), b.measures.size());
  for (std::size_t i = 0; i < a.measures.size(); ++i) {
    EXPECT_EQ(a.measures[i].name, b.measures[i].name);
    EXPECT_EQ(a.measures[i].value, b.measures[i].value);
  }
  EXPECT_EQ(a.wall_time_s, b.wall_time_s);
}

TEST(ResultsDb, RowsReadBackAsWrittenInIndexOrder) {
  const ScratchDir dir;
  const std::string path = (dir / "results.sqlite").string();
  {
    ResultsDb db(path, ResultsDb::Mode::ReadWrite);
    EXPECT_FALSE(db.identity());
    db.setIdentity(identity(), Shard{1, 3});
    db.insert(record(2));
    db.insert(record(1));
  }
  const ResultsDb db(path, ResultsDb::Mode::ReadOnly);
  const auto id = db.identity();
  ASSERT_TRUE(id);
  EXPECT_EQ(mismatch(identity(), *id), std::nullopt);
  EXPECT_EQ(id->experiment.report->source, "report 3.4, swivel");
  EXPECT_EQ(db.shard(), (Shard{1, 3}));
  EXPECT_EQ(db.finishedTrials(), (std::set<std::int64_t>{1, 2}));
  const auto rows = db.records();
  ASSERT_EQ(rows.size(), 2u);
  expectSame(rows[0], record(1));
  expectSame(rows[1], record(2));
}

TEST(ResultsDb, ARepeatedTrialIsRefusedAndTheFirstKept) {
  const ScratchDir dir;
  ResultsDb db((dir / "results.sqlite").string(), ResultsDb::Mode::ReadWrite);
  db.setIdentity(identity(), Shard{});
  db.insert(record(0));
  TrialRecord again = record(0);
  again.outcome = "failure";
  EXPECT_THROW(db.insert(again), std::runtime_error);
  ASSERT_EQ(db.records().size(), 1u);
  EXPECT_EQ(db.records()[0].outcome, "success");
}

TEST(ResultsDb, MismatchNamesWhatDiffers) {
  BatchIdentity other = identity();
  other.scenario = "swivel";
  EXPECT_EQ(mismatch(identity(), other), "holds scenario 'swivel', not 'coin'");
  other = identity();
  other.seed = 5;
  EXPECT_EQ(mismatch(identity(), other), "holds seed 5, not 18446744073709551615");
}

TEST(ResultsDb, AFileThatIsNotADatabaseIsBadInput) {
  const ScratchDir dir;
  const std::string path = dir.write("results.sqlite", "name: not a database\n");
  EXPECT_THROW(ResultsDb(path, ResultsDb::Mode::ReadOnly), ResultsDbError);
  EXPECT_THROW(ResultsDb(path, ResultsDb::Mode::ReadWrite), ResultsDbError);
}

}  // namespace
}  // namespace herbert::batch
