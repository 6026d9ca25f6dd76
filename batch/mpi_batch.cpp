#include "batch/mpi_batch.hpp"

#include <mpi.h>

#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>

#include "batch/progress_bar.hpp"
#include "batch/worker_pool.hpp"

namespace herbert::batch {
namespace {

constexpr int kTagRecord = 1;  ///< worker rank -> 0: a record as a JSON line, or "" to ask for work
constexpr int kTagTask = 2;    ///< 0 -> worker rank: {index, seed}
constexpr int kTagStop = 3;    ///< 0 -> worker rank: no more trials

/// MPI_Init for the life of the object, MPI_Finalize after.
class MpiSession {
 public:
  MpiSession() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

/// Receives the next record (or request) from any worker rank; returns its rank.
int receiveRecord(std::string& text) {
  MPI_Status status;
  MPI_Probe(MPI_ANY_SOURCE, kTagRecord, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  text.assign(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagRecord, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return status.MPI_SOURCE;
}

void sendStop(int rank) { MPI_Send(nullptr, 0, MPI_CHAR, rank, kTagStop, MPI_COMM_WORLD); }

/// Rank 0 when prepareBatch failed: every worker rank's first request is answered with a stop.
void stopEveryRank(int size) {
  std::string ignored;
  for (int stopped = 1; stopped < size; ++stopped) sendStop(receiveRecord(ignored));
}

std::vector<TrialRecord> coordinate(PreparedBatch& batch, int size) {
  std::deque<TrialTask> pending(batch.pending.begin(), batch.pending.end());
  ProgressBar progress(static_cast<std::int64_t>(pending.size()));
  std::int64_t done = 0, successes = 0;
  std::string text;
  for (int running = size - 1; running > 0;) {
    const int rank = receiveRecord(text);
    if (!text.empty()) {
      const TrialRecord record = fromJsonLine(text);
      batch.db->insert(record);
      ++done;
      successes += record.succeeded() ? 1 : 0;
      progress.update(done, successes);
    }
    if (pending.empty()) {
      sendStop(rank);
      --running;
      continue;
    }
    const std::uint64_t task[2] = {static_cast<std::uint64_t>(pending.front().index), pending.front().seed};
    pending.pop_front();
    MPI_Send(task, 2, MPI_UINT64_T, rank, kTagTask, MPI_COMM_WORLD);
  }
  return batch.db->records();
}

void serve(const BatchPlan& plan, const scenario::ScenarioDef& def) {
  WorkerPool pool(workerArgs(def, plan), 1, plan.wall_limit_s);
  std::string answer;  // empty: the first message only asks for work
  for (;;) {
    MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_CHAR, 0, kTagRecord, MPI_COMM_WORLD);
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) {
      MPI_Recv(nullptr, 0, MPI_CHAR, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    std::uint64_t task[2];
    MPI_Recv(task, 2, MPI_UINT64_T, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    pool.submit({static_cast<std::int64_t>(task[0]), task[1]});
    answer = toJsonLine(*pool.next());
  }
}

}  // namespace

bool launchedByMpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

std::optional<std::vector<TrialRecord>> runOverMpi(const BatchPlan& plan, const scenario::ScenarioDef& def) {
  MpiSession mpi;
  if (mpi.rank() != 0) {
    serve(plan, def);
    return std::nullopt;
  }
  PreparedBatch batch;
  try {
    batch = prepareBatch(plan, def);
  } catch (...) {
    stopEveryRank(mpi.size());
    throw;
  }
  if (mpi.size() == 1) return runLocally(batch, plan, def);
  try {
    return coordinate(batch, mpi.size());
  } catch (const std::exception& e) {
    // The other ranks wait for rank 0; without it they would wait for ever.
    std::cerr << "herbert: internal error: " << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return std::nullopt;
}

}  // namespace herbert::batch
