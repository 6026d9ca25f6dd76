#include "sim/trial_loop.hpp"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sensors/workspace_calibration.hpp"
#include "sim/can_knock.hpp"
#include "sim/scenario_faults.hpp"
#include "sim/start_clearance.hpp"
#include "sim/trial.hpp"

namespace herbert {
namespace {

/// Gives the heap's free pages back to the system once the trial is built. Building it frees
/// much more than it keeps (assimp's 16 MB buffer per mesh import, the striper's first renders
/// and shader compiles), and glibc, having seen blocks that big come and go, keeps what is freed
/// resident: 11 MB of a trial process's peak. Only here, since a trim costs the allocations
/// after it their page faults.
void returnFreedHeap() { malloc_trim(0); }

}  // namespace

TrialLoop::TrialLoop(const scenario::ScenarioDef& scenario, std::uint64_t seed, Striper striper, Stages stages)
    : scenario_(scenario),
      world_(world::loadWorld(scenario.world_file)),
      robot_(robot::loadRobot(scenario.robot_file)),
      placements_(stream(seed, "placements")),
      sim_(world_, robot_, drawClearStart(scenario, world_, robot_, placements_), scenario.physics_rate_hz, placements_),
      clock_(sim_.step_s()),
      sensors_(sensors::sensorSetFor(scenario), sim_, scenario.unit_seed, stream(seed, "sensor_noise"),
               stream(seed, "fault_sensors")),
      stages_(stages) {
  scenario::checkFaultsAgainstWorld(scenario, world_);
  const auto& cans = sim_.world().cans();
  for (const auto& knock : scenario.faults.cans) {
    const auto can = std::find_if(cans.begin(), cans.end(), [&](const auto& c) { return c.name == knock.can; });
    knocks_.emplace_back(knock, static_cast<std::size_t>(can - cans.begin()));
  }
  std::stable_sort(knocks_.begin(), knocks_.end(), [](const auto& a, const auto& b) { return a.first.at_s < b.first.at_s; });
  sensors_.schedule(clock_);
  const bool colony = scenario.controller.kind == scenario::ControllerKind::Colony;
  if (colony || striper == Striper::Always) striper_ = std::make_unique<sensors::LightStriper>(sim_, robot_);
  if (colony)
    brain_.emplace(scenario.controller, stream(seed, "board_clocks"), sensors::calibrateWorkspace(sim_, *striper_),
                   scenario.faults, stream(seed, "fault_wires"));
  // A colony that cannot act on what the striper sees (Seek switched off) does without its
  // sweeps, which are most of a tick's cost, and without the OpenGL context they render in
  // (its calibration is geometry alone); its outcome is the same.
  deflecting_ = striper_ && (striper == Striper::Always || (brain_ && brain_->readsCanSightings()));
  if (deflecting_) striper_->openContext();
  returnFreedHeap();
}

std::optional<std::string> TrialLoop::step() {
  const bool controller = stages_ >= Stages::Controller;
  if (!replay_.empty()) {
    commands_ = replay_[std::min(static_cast<std::size_t>(steps_), replay_.size() - 1)];
  } else if (controller && !brain_) {
    playScript(scenario_.script, next_script_step_, sim_, commands_);
  }
  while (next_knock_ < knocks_.size() && knocks_[next_knock_].first.at_s <= sim_.time_s() + 0.5 * sim_.step_s()) {
    const auto& [knock, can] = knocks_[next_knock_++];
    knockOver(sim_.world().cans()[can], knock.toward_rad);
  }
  sim_.step(commands_);
  if (auto bad = sim_.health()) return bad;
  ++steps_;
  if (stages_ >= Stages::Sensors) sensors_.update(clock_, steps_, sim_);  // the world as the step left it
  if (deflecting_ && stages_ == Stages::Everything) {
    while (striper_->nextDeflectionTime() <= sim_.time_s() + 0.5 * sim_.step_s()) {
      const vision::DisparityLine line = striper_->deflect(sim_);
      if (brain_) {
        brain_->striperLine(line);
      } else if (auto report = lovp_.push(line)) {
        last_can_ = std::move(*report);
      }
    }
  }
  if (controller && brain_) {
    body::ActuatorCommands ticked = brain_->tick(sim_.time_s(), sensors_.readings());
    if (replay_.empty()) commands_ = ticked;
  }
  return std::nullopt;
}

void TrialLoop::runTo(double at_s) {
  const auto last_step = static_cast<std::int64_t>(std::llround(at_s / sim_.step_s()));
  while (steps_ < last_step)
    if (auto bad = step()) {
      std::ostringstream when;
      when.precision(3);
      when << std::fixed << sim_.time_s();
      throw std::runtime_error("the simulation diverged: " + *bad + " at t=" + when.str() + " s");
    }
}

const std::optional<vision::CanReport>& TrialLoop::lastCan() const { return brain_ ? brain_->lastCan() : last_can_; }

const std::array<vision::LovpLine, vision::kDeflections>& TrialLoop::lovpLines() const {
  return brain_ ? brain_->lovp().lastLines() : lovp_.lastLines();
}

}  // namespace herbert
