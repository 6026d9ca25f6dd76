#include "batch/worker_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace herbert::batch {
namespace {

[[noreturn]] void failErrno(const std::string& what) { throw std::system_error(errno, std::generic_category(), what); }

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    const char* name = sigabbrev_np(signal_number);
    return "worker killed by signal " + std::to_string(signal_number) + (name ? std::string(" (SIG") + name + ")" : "");
  }
  if (WIFEXITED(status)) return "worker exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
  return "worker stopped with wait status " + std::to_string(status);
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

WorkerPool::WorkerPool(std::vector<std::string> worker_args, int jobs, double wall_limit_s)
    : worker_args_(std::move(worker_args)), jobs_(std::max(1, jobs)), wall_limit_s_(wall_limit_s) {
  // A worker that dies between two writes must not take the batch down with SIGPIPE; its death
  // is seen as the end of its stdout instead.
  signal(SIGPIPE, SIG_IGN);
}

WorkerPool::~WorkerPool() {
  for (auto& worker : workers_) {
    if (worker.task) kill(worker.pid, SIGKILL);
    reap(worker);
  }
}

WorkerPool::Worker WorkerPool::spawn() const {
  int in_pipe[2], out_pipe[2];
  // Close-on-exec, so no worker inherits another's pipe ends and every worker sees its EOF.
  if (pipe2(in_pipe, O_CLOEXEC) != 0) failErrno("pipe");
  if (pipe2(out_pipe, O_CLOEXEC) != 0) failErrno("pipe");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  std::vector<std::string> args = {"herbert"};
  args.insert(args.end(), worker_args_.begin(), worker_args_.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Worker worker;
  const int rc = posix_spawn(&worker.pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in_pipe[0]);
  close(out_pipe[1]);
  if (rc != 0) {
    close(in_pipe[1]);
    close(out_pipe[0]);
    errno = rc;
    failErrno("posix_spawn /proc/self/exe");
  }
  worker.to_worker = in_pipe[1];
  worker.from_worker = out_pipe[0];
  return worker;
}

void WorkerPool::submit(const TrialTask& task) {
  queue_.push_back(task);
  dispatch();
}

void WorkerPool::hand(Worker& worker, const TrialTask& task) {
  worker.task = task;
  worker.started = std::chrono::steady_clock::now();
  const std::string line = std::to_string(task.index) + " " + std::to_string(task.seed) + "\n";
  // A failed write means the worker is gone; its stdout ends and next() records the crash.
  [[maybe_unused]] const auto written = write(worker.to_worker, line.data(), line.size());
}

void WorkerPool::dispatch() {
  for (auto& worker : workers_) {
    if (queue_.empty()) return;
    if (worker.task) continue;
    hand(worker, queue_.front());
    queue_.pop_front();
  }
  while (!queue_.empty() && static_cast<int>(workers_.size()) < jobs_) {
    workers_.push_back(spawn());
    hand(workers_.back(), queue_.front());
    queue_.pop_front();
  }
}

int WorkerPool::reap(Worker& worker) {
  if (worker.to_worker >= 0) close(worker.to_worker);
  if (worker.from_worker >= 0) close(worker.from_worker);
  worker.to_worker = worker.from_worker = -1;
  int status = 0;
  while (waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::optional<TrialRecord> WorkerPool::next() {
  using Clock = std::chrono::steady_clock;
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<std::size_t> busy;  // index into workers_ per entry of fds
    double wait_s = -1.0;           // until the nearest wall-clock limit; -1 = none running
    const auto now = Clock::now();
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      if (!workers_[i].task) continue;
      fds.push_back({workers_[i].from_worker, POLLIN, 0});
      busy.push_back(i);
      const double left_s = wall_limit_s_ - std::chrono::duration<double>(now - workers_[i].started).count();
      wait_s = wait_s < 0 ? std::max(0.0, left_s) : std::min(wait_s, std::max(0.0, left_s));
    }
    if (busy.empty()) return std::nullopt;
    const int timeout_ms = static_cast<int>(std::ceil(wait_s * 1000.0));
    if (poll(fds.data(), fds.size(), timeout_ms) < 0) {
      if (errno == EINTR) continue;
      failErrno("poll");
    }
    for (std::size_t f = 0; f < fds.size(); ++f) {
      Worker& worker = workers_[busy[f]];
      const double wall_s = std::chrono::duration<double>(Clock::now() - worker.started).count();
      if (fds[f].revents == 0) {
        if (wall_s < wall_limit_s_) continue;
        kill(worker.pid, SIGKILL);
        TrialRecord record = unfinished(*worker.task, kOutcomeWallLimit, "passed the wall-clock limit of " + seconds(wall_limit_s_) + " s");
        record.wall_time_s = wall_s;
        reap(worker);
        workers_.erase(workers_.begin() + static_cast<std::ptrdiff_t>(busy[f]));
        dispatch();
        return record;
      }
      char buffer[4096];
      const ssize_t n = read(worker.from_worker, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        // The worker's stdout ended before its answer: it died.
        TrialRecord record = unfinished(*worker.task, kOutcomeCrashed, describeStatus(reap(worker)));
        record.wall_time_s = wall_s;
        workers_.erase(workers_.begin() + static_cast<std::ptrdiff_t>(busy[f]));
        dispatch();
        return record;
      }
      worker.received.append(buffer, static_cast<std::size_t>(n));
      const auto newline = worker.received.find('\n');
      if (newline == std::string::npos) continue;
      TrialRecord record = fromJsonLine(worker.received.substr(0, newline));
      worker.received.erase(0, newline + 1);
      if (record.index != worker.task->index)
        throw std::runtime_error("worker answered trial " + std::to_string(record.index) + " when asked for " +
                                 std::to_string(worker.task->index));
      record.wall_time_s = wall_s;
      worker.task.reset();
      dispatch();
      return record;
    }
  }
}

}  // namespace herbert::batch
