#pragma once
// A scenario file (scenarios/*.yaml) compiled into plain definitions: which world and robot,
// where the robot starts, how long it runs, what counts as success or failure, and who drives the
// body: Herbert's colony (the default) or a timed script of body-interface commands.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sensors/sensor_faults.hpp"
#include "sim/body_interface.hpp"
#include "sim/fault_def.hpp"

namespace herbert::scenario {

/// The robot's start: fixed, or drawn uniformly from a rectangle, or from a list of positions,
/// and a heading interval (from the trial's "placements" stream).
struct StartPose {
  Eigen::Vector2d at_m{0, 0};             ///< fixed position, or region min when drawn
  std::vector<Eigen::Vector2d> choices_m; ///< non-empty = the position is one of these, drawn
  std::optional<Eigen::Vector2d> region_max_m;  ///< set = position drawn in [at_m, region_max_m]
  double heading_rad = 0.0;               ///< fixed heading, or interval low end when drawn
  std::optional<double> heading_max_rad;  ///< set = heading drawn in [heading_rad, heading_max_rad]
  std::string file;                       ///< the scenario file as named, for messages
  int line = 0;                           ///< where it stands in the file, for messages
};

/// From `at_s` on, the fields that are set replace the latched command.
struct ScriptStep {
  double at_s = 0.0;
  int line = 0;  ///< where it stands in the file, for messages
  std::optional<body::BaseDrive> translate;
  std::optional<body::BaseDrive> rotate;
  std::optional<body::ArmDirection> arm;
  std::optional<body::FingerWires> fingers;
};

/// Some can is off its support by at least `min_lift_m` and lies between the jaws.
struct CanHeld {
  double min_lift_m = 0.05;
};
/// Some can is set down: it stands upright (tilt under 10 degrees) at rest, out of the jaws,
/// with its centre inside the rectangle, or inside the world's home area when no rectangle is
/// given (5.3: "the can set down in the home area"; a can carried over the area does not count).
struct CanInArea {
  std::optional<Eigen::Vector2d> min_m, max_m;
};
/// The robot's centre is inside the rectangle (or the home area when none is given).
struct RobotInArea {
  std::optional<Eigen::Vector2d> min_m, max_m;
};
/// Once the base, having moved, has stood still for `still_s`: some can's centre lies in the
/// arm's grab zone (4.4, figure 4-19: 3" across the arm's plane by 12" along it, centred in the
/// workspace 20" beyond the robot's edge). Judged once, at that first rest: success or failure.
struct CanInGrabZone {
  double still_s = 3.0;  ///< chosen: longer than a striper sweep (1.1 s) plus a base command
};
/// Failure: any can tilts more than this from upright.
struct CanFallen {
  double tilt_rad = 0.7853981633974483;  ///< 45 degrees
};

/// Failure: a robot link touches a fixed part of the world other than the floor (5.4: "no box
/// hit", "never grazes the frame"); the parts named in `except` may be touched (the arm's bench).
struct Collision {
  std::vector<std::string> except;  ///< world objects ("bench_1") or parts ("bench_1/top")
  int line = 0;                      ///< where it stands, for a name the world lacks
};

using SuccessCriterion = std::variant<CanHeld, CanInArea, RobotInArea, CanInGrabZone>;
using FailureCriterion = std::variant<CanFallen, Collision>;

/// Overrides of the sensors' nominal ranges (for the white reference sheet), m; unset = the
/// report's figures (sensors/ir_ring.hpp, sensors/hand_sensors.hpp).
struct SensorRanges {
  std::optional<double> ir_bottom_m, ir_top_m, hand_ir_m;
};

/// Who drives the body: the scenario's timed script, or Herbert's colony (controller/) with
/// some of it switched off (report 2.3: shutdown switches; 3.3: levels of competence).
enum class ControllerKind { Script, Colony };

struct ControllerDef {
  ControllerKind kind = ControllerKind::Colony;
  std::vector<std::string> boards_off;    ///< board names, as `herbert wiring` prints them
  std::vector<std::string> levels_off;    ///< level names
  std::vector<std::string> failed_wires;  ///< wires cut from the start: they deliver nothing
};

/// The report's figure for an experiment: `rate` of `trials` succeeded ("report 3.4, swivel").
struct ReportFigure {
  double rate = 0.0;
  std::int64_t trials = 0;
  std::string source;
};
/// A measured baseline, for experiments the report gives no figure for.
struct Baseline {
  std::int64_t successes = 0;
  std::int64_t trials = 0;
};
/// How a scenario is run as an experiment (`herbert batch`, `herbert report`); all optional.
struct ExperimentDef {
  std::optional<std::int64_t> trials;  ///< the batch size `herbert batch` runs without --trials
  std::optional<ReportFigure> report;  ///< at most one of report and baseline
  std::optional<Baseline> baseline;
  /// `herbert batch` exits 3 below this success rate when no --min-success is given.
  std::optional<double> min_rate_for_regression;
  /// The successful trials' base paths must lie within this of each other (report 5.4, figure
  /// 5-15: "near-identical" paths); `herbert report` measures it from the kept traces.
  std::optional<double> path_spread_m;
};

struct ScenarioDef {
  std::string file;            ///< absolute path it was loaded from
  std::string name;
  std::string world_file;      ///< absolute
  std::string robot_file;      ///< absolute, a URDF
  StartPose start;
  double duration_s = 60.0;
  double physics_rate_hz = 240.0;
  double trace_rate_hz = 20.0;
  std::uint64_t seed = 1;      ///< default seed; `herbert run --seed` overrides it
  bool stop_on_success = true; ///< end the trial as soon as every success criterion holds
  std::vector<SuccessCriterion> success;  ///< all must hold; empty = success if it runs to the end
  std::vector<FailureCriterion> failure;  ///< any ends the trial as a failure
  /// Default: the script when one is given, else the colony.
  ControllerDef controller;
  std::vector<ScriptStep> script;         ///< sorted by at_s; only with ControllerKind::Script
  /// Which robot "unit": its sensors' calibration is drawn from this seed, so trials with
  /// different trial seeds still share one robot (default 1, the one Herbert).
  std::uint64_t unit_seed = 1;
  sensors::SensorFaults sensor_faults;    ///< names checked against sensors/sensor_names.hpp
  /// Injected faults: timed sensor faults, wire noise, dying boards, knocked cans; a knocked
  /// can's name is checked against the world (checkFaultsAgainstWorld, sim/scenario_faults.hpp).
  FaultsDef faults;
  SensorRanges sensor_ranges;
  ExperimentDef experiment;
};

/// Loads and checks a scenario file; the world and robot files it names must exist (the trial
/// and `herbert check` load and check them). Throws InputError (file:line: what was expected).
ScenarioDef loadScenario(const std::string& path);

}  // namespace herbert::scenario
