#pragma once
// The scenario a batch ran, found again from its database (batch/batch_identity.hpp), for the
// commands that draw or re-run its trials: herbert plot-batch and herbert report --html.

#include <filesystem>
#include <vector>

#include "batch/results_db.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::cli {

/// A batch directory read back: what ran and every finished trial.
struct BatchOnDisk {
  std::filesystem::path dir;
  batch::BatchIdentity identity;
  std::vector<batch::TrialRecord> records;  ///< by trial index
};

/// Reads DIR/results.sqlite; throws batch::ResultsDbError when it is missing or holds no batch.
BatchOnDisk readBatch(const std::filesystem::path& dir);

/// The batch's scenario, loaded from the file it was read from and checked to hold the same
/// bytes (so its seeds replay the recorded trials), with the batch's extra boards switched off.
/// Throws InputError when the file is gone, malformed or changed since the batch.
scenario::ScenarioDef batchScenario(const BatchOnDisk& batch);

}  // namespace herbert::cli
