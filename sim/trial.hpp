#pragma once
// One trial: build the world and the robot from a scenario, step the fixed-rate loop until an
// end condition, and say how it ended. Nothing here reads the wall clock; the caller times it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controller/vision/can_report.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"
#include "sim/robot_body.hpp"
#include "sim/scenario_def.hpp"

namespace herbert {

class Simulation;

enum class Outcome { Success, Failure, Timeout, PhysicsError };
std::string_view toString(Outcome outcome);  ///< "success", "failure", "timeout", "physics_error"

/// Names of the columns of every TraceFrame, given once before the first frame.
struct TraceHeader {
  std::vector<std::string> joint_names;  ///< the robot's movable joints, in URDF order
  std::vector<std::string> can_names;
};

/// The recorded state at one recorder tick. Poses are in the world frame, SI units.
struct TraceFrame {
  double time_s = 0.0;
  double base_x_m = 0.0, base_y_m = 0.0, base_yaw_rad = 0.0;
  std::vector<double> joint_positions;       ///< rad or m, as TraceHeader::joint_names
  double hand_x_m = 0.0, hand_y_m = 0.0, hand_z_m = 0.0;  ///< fingertip centre
  double hand_pitch_rad = 0.0;               ///< finger assembly pitch about the arm's lateral axis
  /// Per can: x, y, z of its centre (m) and its tilt from upright (rad).
  std::vector<double> cans;
};

/// Where recorded frames go (a CSV file, memory in tests). The digest does not depend on it.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void begin(const TraceHeader& header) = 0;
  virtual void frame(const TraceFrame& frame) = 0;
};

/// Who drives one actuator resource wire after a controller tick (report 2.2: the winner at the
/// last suppressor).
struct InCharge {
  std::string wire;    ///< the drive wire ("translate", "rotate", "arm", "fingers" or a split half)
  std::string module;  ///< the module whose packet is acted on; "" = none, the default applies
};

/// What the loop knows besides the physics, after one step: for observers (video overlays).
struct LoopView {
  const body::SensorReadings& readings;  ///< the latest sample of every sensor
  const std::vector<InCharge>& in_charge;  ///< empty for a scripted trial
  const std::vector<std::string>& active;  ///< modules whose gate is open; empty for a script
  const std::optional<vision::CanReport>& last_can;  ///< the newest LOVP report, if any sweep ended
};

/// Watches a trial without changing it (a video recorder). Observers must not touch the
/// simulation's state: the trace digest is the same with and without them.
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  /// Once, before the first step, with the simulation as built.
  virtual void begin(const Simulation& sim) = 0;
  /// After every physics step and the sensors and controller tick that followed it.
  virtual void afterStep(const Simulation& sim, const LoopView& view) = 0;
};

/// One row of the who-is-in-charge trace: written whenever a winner or the active set changes,
/// so the state between rows is that of the row before.
struct ControlRow {
  double time_s = 0.0;
  std::vector<InCharge> in_charge;
  std::vector<std::string> active;
};

class ControlSink {
 public:
  virtual ~ControlSink() = default;
  virtual void row(const ControlRow& row) = 0;
};

/// Where a trial's records go; every pointer may be null.
struct TrialHooks {
  TraceSink* trace = nullptr;
  ControlSink* control = nullptr;
  TrialObserver* observer = nullptr;
};

/// One number a scenario measures about a trial (a path spread, a grasp's lift), named with
/// its unit ("lift_m"); `herbert batch` stores them beside the outcome.
struct Measure {
  std::string name;
  double value = 0.0;
};

struct TrialResult {
  std::string scenario;       ///< the scenario's name
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Timeout;
  std::string reason;         ///< a sentence saying why it ended
  double sim_time_s = 0.0;
  std::int64_t steps = 0;
  std::string trace_digest;   ///< 16 hex digits: XXH3-64 of every recorded frame, bit for bit
  std::vector<Measure> measures;  ///< the scenario's measures, in the order it gives them
};

/// The scenario's start pose: fixed, or drawn from its region with the trial's "placements" stream.
robot::PlanarPose drawStart(const scenario::StartPose& start, Rng& placements);
/// Latches every script step that is due at the simulation's current time into `commands`;
/// `next_step` is the index of the first step not yet played.
void playScript(const std::vector<scenario::ScriptStep>& script, std::size_t& next_step, const Simulation& sim,
                body::ActuatorCommands& commands);

/// Runs one trial. Bad input files throw InputError before the first step; a diverging
/// simulation ends as Outcome::PhysicsError, naming the body and the time.
TrialResult runTrial(const scenario::ScenarioDef& scenario, std::uint64_t seed, const TrialHooks& hooks = {});

/// Runs the scenario (its colony or its script) up to simulated time `at_s` (no end conditions
/// are judged), with the sensors sampled at their rates as in runTrial, then samples every
/// sensor at `at_s` and returns the readings. Bad input throws InputError; a diverging simulation std::runtime_error.
body::SensorReadings senseAt(const scenario::ScenarioDef& scenario, std::uint64_t seed, double at_s);

}  // namespace herbert
