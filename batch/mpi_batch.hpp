#pragma once
// `mpirun -np K herbert batch ...`: rank 0 holds the database and hands trials out, one at a time,
// to ranks 1..K-1 as they ask; each of those runs its trial in a local worker process (so a crash
// or a wall-clock kill is recorded as on one machine) and sends the record back. The rows are
// the same as a local batch's. MPI is initialised only when mpirun started this process.

#include <optional>
#include <vector>

#include "batch/batch_runner.hpp"

namespace herbert::batch {

/// True when Open MPI's mpirun started this process (it sets OMPI_COMM_WORLD_SIZE).
bool launchedByMpirun();

/// Runs the batch over the MPI ranks. On rank 0 returns every row of the database; on the
/// others nullopt. A ResultsDbError from rank 0's prepareBatch stops every rank and is rethrown
/// on rank 0. With one rank, rank 0 runs the trials itself in plan.jobs workers.
std::optional<std::vector<TrialRecord>> runOverMpi(const BatchPlan& plan, const scenario::ScenarioDef& def);

}  // namespace herbert::batch
