#pragma once
// The multi-rate scheduler on the simulated clock (design sketch: "the base class owns
// timing"). Each task has a period and a phase; the loop asks which tasks are due at the
// current step. Times are computed from integer step counts, never accumulated, so that
// nothing drifts and every run sees the same instants.

#include <cstdint>
#include <string>
#include <vector>

namespace herbert {

class Scheduler {
 public:
  explicit Scheduler(double step_s) : step_s_(step_s) {}

  /// Adds a task that is first due at phase_s and then every period_s. Returns its id.
  int add(std::string name, double period_s, double phase_s = 0.0);
  /// True if the task is due at step `step` (time step * step_s); marks it done for that instant.
  bool due(int task, std::int64_t step);

  double step_s() const { return step_s_; }
  double time(std::int64_t step) const { return static_cast<double>(step) * step_s_; }

 private:
  struct Task {
    std::string name;
    double period_s;
    double phase_s;
    std::int64_t runs = 0;  ///< how many instants have been served
  };
  double step_s_;
  std::vector<Task> tasks_;
};

}  // namespace herbert
