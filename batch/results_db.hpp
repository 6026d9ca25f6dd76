#pragma once
// DIR/results.sqlite: one batch's trials. Tables:
//   meta(key, value)       the batch's identity (batch_identity.hpp) and its shard
//   trials(trial_index, seed, outcome, reason, sim_time_s, steps, trace_digest, measures)
//                          one row per finished trial; measures a JSON array of {name, value};
//                          the same rows whatever the number of workers
//   wall_times(trial_index, wall_time_s)   the only machine-dependent numbers, kept apart
// Each trial is committed on its own (WAL journal), so a killed batch keeps every finished row
// and readers may look while it runs.

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch/batch_identity.hpp"
#include "batch/trial_record.hpp"

struct sqlite3;

namespace herbert::batch {

/// A file that is not a results database, or one that does not fit what was asked: bad input.
class ResultsDbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ResultsDb {
 public:
  enum class Mode { ReadOnly, ReadWrite };
  /// ReadWrite creates the file and its tables if they are missing; ReadOnly needs the file.
  ResultsDb(const std::string& path, Mode mode);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// nullopt for a database no batch has written to yet.
  std::optional<BatchIdentity> identity() const;
  Shard shard() const;  ///< 0/1 unless a sharded batch wrote it
  void setIdentity(const BatchIdentity& identity, const Shard& shard);

  std::set<std::int64_t> finishedTrials() const;
  /// Commits the trial's row and wall time in one transaction; an index already there throws.
  void insert(const TrialRecord& record);
  /// Every row, by trial index, with its wall time.
  std::vector<TrialRecord> records() const;

 private:
  void exec(const std::string& sql);
  std::optional<std::string> meta(const std::string& key) const;

  sqlite3* db_ = nullptr;
};

}  // namespace herbert::batch
