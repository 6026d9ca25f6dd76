#pragma once
// One trial's stepping loop, shared by runTrial, senseAt and the striper's pictures. One tick
// (design.md): apply the latched commands, step the physics, sample the sensors that are due,
// image the striper's deflections that are due, tick the colony (its boards run when their clocks
// say) and latch its commands. The end conditions and the records are runTrial's.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "controller/vision/can_report.hpp"
#include "controller/vision/lovp_chain.hpp"
#include "sensors/sensor_set.hpp"
#include "sensors/striper.hpp"
#include "sim/colony_brain.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/scheduler.hpp"
#include "sim/simulation.hpp"
#include "sim/world_def.hpp"

namespace herbert {

class TrialLoop {
 public:
  /// When the light-striper sweeps: only for the colony's vision, when something in the colony
  /// reads its reports (ColonyBrain::readsCanSightings; a script does not look), or always
  /// (pictures, videos and `herbert sense`: a striper that sees without anyone acting on it).
  enum class Striper { ForTheColony, Always };

  /// How much of the tick step() runs, each stage adding to the one before (`herbert bench`
  /// times them apart; every trial runs Everything). Below Controller the commands stay at their
  /// defaults (the base held, the arm stopped) and a script is not played, unless replayed.
  enum class Stages {
    Physics,     ///< only the physics step
    Sensors,     ///< and the sensors that are due (not the striper)
    Controller,  ///< and the colony's tick or the script (no striper lines)
    Everything,  ///< and the striper's deflections that are due: the whole tick
  };

  /// Loads the world and robot (throws InputError) and builds the trial as runTrial does, whatever
  /// the stages (they choose only what step() runs).
  TrialLoop(const scenario::ScenarioDef& scenario, std::uint64_t seed, Striper striper = Striper::ForTheColony,
            Stages stages = Stages::Everything);

  /// One tick; the health message if the physics went bad.
  std::optional<std::string> step();
  /// Steps until simulated time `at_s`; throws std::runtime_error if the physics diverges.
  void runTo(double at_s);

  /// The commands the next step() applies (latched by the last tick).
  const body::ActuatorCommands& commands() const { return commands_; }
  /// From now on step k applies `applied[k]` (steps counted from the trial's start; the last one
  /// held beyond the end) in place of its own: the colony still ticks at Controller and above, but
  /// its commands, and a script's, are not applied. Recorded from a full trial with commands(),
  /// this drives every stage along that trial's path (a trial is deterministic, and neither the
  /// sensors nor the striper touch the physics), so `herbert bench` times each stage's own cost.
  void replay(std::vector<body::ActuatorCommands> applied) { replay_ = std::move(applied); }

  Simulation& sim() { return sim_; }
  Scheduler& clock() { return clock_; }
  sensors::SensorSet& sensors() { return sensors_; }
  const std::optional<ColonyBrain>& brain() const { return brain_; }
  /// The striper, if the trial has one (it may not sweep: Striper).
  sensors::LightStriper* striper() { return striper_.get(); }
  /// The LOVP chain's report on the last complete sweep, and its lines (figures 4-9 to 4-11).
  const std::optional<vision::CanReport>& lastCan() const;
  const std::array<vision::LovpLine, vision::kDeflections>& lovpLines() const;

 private:
  const scenario::ScenarioDef& scenario_;
  world::WorldDef world_;
  robot::RobotDescription robot_;
  Rng placements_;
  Simulation sim_;
  Scheduler clock_;
  sensors::SensorSet sensors_;
  std::unique_ptr<sensors::LightStriper> striper_;
  bool deflecting_ = false;  ///< whether step() sweeps the striper
  std::optional<ColonyBrain> brain_;
  Stages stages_;
  vision::LovpChain lovp_;  ///< the scripted robot's; the colony's own is in its sensor adapter
  std::optional<vision::CanReport> last_can_;
  body::ActuatorCommands commands_;
  std::vector<body::ActuatorCommands> replay_;  ///< empty: the trial's own commands
  std::size_t next_script_step_ = 0;
  /// The scenario's knocked cans, in time order, each with its index among the world's cans.
  std::vector<std::pair<scenario::CanKnock, std::size_t>> knocks_;
  std::size_t next_knock_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace herbert
