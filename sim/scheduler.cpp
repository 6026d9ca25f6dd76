#include "sim/scheduler.hpp"

#include <stdexcept>

namespace herbert {

int Scheduler::add(std::string name, double period_s, double phase_s) {
  if (!(period_s > 0.0) || phase_s < 0.0) throw std::invalid_argument("scheduler: period must be > 0, phase >= 0");
  tasks_.push_back({std::move(name), period_s, phase_s});
  return static_cast<int>(tasks_.size()) - 1;
}

bool Scheduler::due(int task, std::int64_t step) {
  Task& t = tasks_[task];
  // Due at the first step whose time reaches the next instant; half a step of slack absorbs
  // rounding. A period shorter than the step runs once per step (it cannot run faster).
  const double next_s = t.phase_s + static_cast<double>(t.runs) * t.period_s;
  if (time(step) + 0.5 * step_s_ < next_s) return false;
  while (t.phase_s + static_cast<double>(t.runs) * t.period_s <= time(step) + 0.5 * step_s_) ++t.runs;
  return true;
}

}  // namespace herbert
