#pragma once
// One trial of a batch as the batch records it: the trial's result, or why its worker gave none,
// and the wall time it took. It travels as one JSON line (worker pipe, MPI message) and is stored
// as one row of results.sqlite.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/trial.hpp"

namespace herbert::batch {

/// Outcomes a batch adds to the trial's own (success, failure, timeout, physics_error).
inline constexpr const char* kOutcomeCrashed = "crashed";       ///< the worker died, or the trial threw
inline constexpr const char* kOutcomeWallLimit = "wall_limit";  ///< killed past the wall-clock limit

/// Seed of trial k of a batch: the scenario's seed plus k (mod 2^64), so trial 0 is the trial
/// `herbert run` runs and `herbert run --seed S` repeats any row. mix64 inside sim/random.hpp
/// makes neighbouring seeds' streams independent.
constexpr std::uint64_t trialSeed(std::uint64_t scenario_seed, std::int64_t k) {
  return scenario_seed + static_cast<std::uint64_t>(k);
}

struct TrialTask {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
};

struct TrialRecord {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  std::string outcome;  ///< toString(Outcome), kOutcomeCrashed or kOutcomeWallLimit
  std::string reason;
  double sim_time_s = 0.0;
  std::int64_t steps = 0;
  std::string trace_digest;  ///< "" when the trial gave no result
  std::vector<Measure> measures;
  double wall_time_s = 0.0;  ///< stored apart: it is the only field that depends on the machine

  bool succeeded() const { return outcome == "success"; }
};

TrialRecord recordOf(const TrialTask& task, const TrialResult& result);
/// A trial that gave no result, with the reason why.
TrialRecord unfinished(const TrialTask& task, const char* outcome, std::string reason);

/// One line of JSON without a newline; fromJsonLine throws std::runtime_error on a malformed line.
std::string toJsonLine(const TrialRecord& record);
TrialRecord fromJsonLine(const std::string& line);

}  // namespace herbert::batch
