#pragma once
// The measurements behind `herbert bench`: one TrialLoop stepped with some of its stages, timed on
// the wall clock. Benchmarks may read the wall clock; the simulation never does (design.md).

#include <cstdint>
#include <string_view>
#include <vector>

#include "sim/scenario_def.hpp"
#include "sim/trial_loop.hpp"

namespace herbert::cli {

/// One stage's run: a fresh TrialLoop stepped for the simulated seconds asked.
struct StageRun {
  TrialLoop::Stages stages = TrialLoop::Stages::Everything;
  double build_s = 0.0;       ///< wall time to construct its TrialLoop (not counted below)
  double simulated_s = 0.0;   ///< simulated time stepped
  std::int64_t steps = 0;
  double wall_s = 0.0;        ///< wall time of the stepping
  double cpu_s = 0.0;         ///< the process's CPU time over the stepping (every thread)
  double base_moved_m = 0.0;  ///< how far the base ended from where it started
  robot::PlanarPose end;      ///< where the base ended (every stage of one bench ends alike)
  SolverWork solver;          ///< the constraint solver's work over the stepping
  PhysicsWorldDef physics;    ///< the solver's settings the trial was built with

  double realTimeFactor() const { return wall_s > 0.0 ? simulated_s / wall_s : 0.0; }
  /// Wall milliseconds per simulated second.
  double msPerSimulatedSecond() const { return simulated_s > 0.0 ? 1e3 * wall_s / simulated_s : 0.0; }
  double sweepsPerStep() const { return perStep(solver.sweeps); }
  /// Share of the steps whose solve stopped at the sweep cap short of the tolerance.
  double cappedShare() const { return perStep(solver.capped); }
  double perStep(std::int64_t count) const {
    return solver.steps > 0 ? static_cast<double>(count) / static_cast<double>(solver.steps) : 0.0;
  }
};

/// "physics", "sensors", "controller" or "full".
std::string_view stageName(TrialLoop::Stages stages);

/// The commands the whole trial applies at each of its steps up to `seconds` (untimed): what
/// runStage replays, so that every stage drives the full trial's path.
std::vector<body::ActuatorCommands> recordCommands(const scenario::ScenarioDef& scenario, std::uint64_t seed,
                                                   double seconds);

/// Builds the trial with `stages`, replaying `applied` (TrialLoop::replay), and steps it to
/// `seconds` of simulated time. Throws what the TrialLoop throws (InputError,
/// std::runtime_error if the physics diverges).
StageRun runStage(const scenario::ScenarioDef& scenario, std::uint64_t seed, TrialLoop::Stages stages, double seconds,
                  std::vector<body::ActuatorCommands> applied);

/// Wall time (s) to construct the whole trial's TrialLoop: world build, robot, striper's GL context
/// and its workspace calibration, the colony.
double timeStartUp(const scenario::ScenarioDef& scenario, std::uint64_t seed);

/// The process's peak resident set so far (getrusage ru_maxrss), in MiB.
double peakMemoryMiB();

/// Pins the process (and the threads it starts from now on) to the CPU it is running on; returns
/// that CPU, or -1 if it could not.
int pinToOneCpu();

}  // namespace herbert::cli
