#pragma once
// A scenario's end conditions judged against the simulation: its success criteria (all must
// hold), its failure criteria (any ends the trial), and the measures a batch records per trial.

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"

namespace herbert {


class Judge {
 public:
  Judge(const scenario::ScenarioDef& scenario, const Simulation& sim);

  /// After every physics step: watches what a periodic look would miss (a brief graze).
  void afterStep();
  /// At every judging tick: the reason for failing, if any failure criterion holds.
  std::optional<std::string> failure();
  /// Empty when every success criterion holds; otherwise the first that does not.
  std::optional<std::string> unmet();
  /// What the criteria measured so far (e.g. where the can stood in the grab zone).
  const std::vector<Measure>& measures() const { return measures_; }

 private:
  bool canHeld(const scenario::CanHeld& c) const;
  /// Whether can `i` is between the jaws: its axis near the fingertip centre, its side across
  /// the finger beam's height.
  bool betweenJaws(std::size_t i) const;
  bool canInArea(const scenario::CanInArea& c) const;
  /// Once the base has come to rest: whether a can stood in the grab zone then.
  std::optional<bool> grabZoneAtRest(const scenario::CanInGrabZone& c);
  void measure(const std::string& name, double value);

  const scenario::ScenarioDef& scenario_;
  const Simulation& sim_;
  std::vector<double> start_z_;
  bool watch_collisions_ = false;
  std::optional<std::string> collision_;
  // The base's rest, for can_in_grab_zone: where it last moved, and when.
  double rest_x_m_ = 0, rest_y_m_ = 0, rest_yaw_rad_ = 0, rest_since_s_ = 0;
  bool has_moved_ = false;
  std::optional<bool> zone_verdict_;
  std::vector<Measure> measures_;
};

}  // namespace herbert
