#pragma once
// Up to J worker processes running trials. Each worker is `herbert batch-worker ...`
// (trial_worker.hpp) started with posix_spawn from this very executable; it reads "index seed"
// lines on its stdin and answers each with one JSON line (trial_record.hpp) on its stdout. A
// worker that dies (a signal, an exit without an answer) or runs one trial past the wall-clock
// limit (then it is killed) yields a `crashed` or `wall_limit` record, and a fresh worker takes
// the next trial. The pool reads the wall clock; the trials never do.

#include <sys/types.h>

#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "batch/trial_record.hpp"

namespace herbert::batch {

class WorkerPool {
 public:
  /// `worker_args` follow the executable's name: {"batch-worker", SCENARIO, ...}.
  WorkerPool(std::vector<std::string> worker_args, int jobs, double wall_limit_s);
  /// Closes every worker's stdin, so each exits once its trial is done, and reaps them; a
  /// worker still running a trial is killed.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void submit(const TrialTask& task);
  /// Blocks until some trial has finished and returns it, wall time measured here; nullopt
  /// when no trial is queued or running.
  std::optional<TrialRecord> next();

 private:
  struct Worker {
    pid_t pid = -1;
    int to_worker = -1;    ///< its stdin
    int from_worker = -1;  ///< its stdout
    std::string received;  ///< bytes of an answer not yet ended by a newline
    std::optional<TrialTask> task;
    std::chrono::steady_clock::time_point started;
  };

  Worker spawn() const;
  void hand(Worker& worker, const TrialTask& task);
  /// Gives queued tasks to idle workers, starting workers up to the pool's size.
  void dispatch();
  /// Closes the worker's pipes and waits for it to exit; its wait status.
  static int reap(Worker& worker);

  std::vector<std::string> worker_args_;
  int jobs_;
  double wall_limit_s_;
  std::deque<TrialTask> queue_;
  std::vector<Worker> workers_;
};

}  // namespace herbert::batch
