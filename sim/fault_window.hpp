#pragma once
// When an injected fault acts (a scenario's `faults:` block): from `from_s` on, until `until_s`
// if one is given, on the trial's simulated clock. Plain data, shared by the sensors, the colony
// and the world's events.

#include <optional>

namespace herbert {

struct FaultWindow {
  double from_s = 0.0;
  std::optional<double> until_s;  ///< unset: to the end of the trial
  /// Whether the fault acts at simulated time `t_s`: [from_s, until_s).
  bool covers(double t_s) const { return t_s >= from_s && (!until_s || t_s < *until_s); }
};

}  // namespace herbert
