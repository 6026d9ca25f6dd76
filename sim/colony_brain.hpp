#pragma once
// Herbert's colony (controller/) driving the simulated body: the stepping loop hands it every
// new sensor sample and striper line, ticks it on the simulated clock and takes its commands.
// Board clocks come from the trial's "board_clocks" stream; the scenario's switches (boards,
// levels, failed wires) are thrown before the first tick. Its injected faults: line noise on
// wires (drawn from the "fault_wires" stream) and boards that die, switched off at each tick
// their window covers.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "controller/colony.hpp"
#include "controller/sensor_adapter.hpp"
#include "controller/striper_calibration.hpp"
#include "sim/body_interface.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"

namespace herbert {

class ColonyBrain {
 public:
  /// `striper`: the space tables measured on this robot's striper. Throws
  /// std::invalid_argument for a switch naming nothing in Herbert's wiring (the scenario loader
  /// has already checked the names).
  ColonyBrain(const scenario::ControllerDef& def, std::mt19937_64 board_clocks,
              const controller::StriperCalibration& striper, const scenario::FaultsDef& faults = {},
              std::mt19937_64 fault_wires = {});

  /// Whether the can reports of the striper's lines can change anything: some module that reads
  /// them is on a board that runs (the scenario's switches; a fault only stops a board for a
  /// while), or their wire carries noise. Otherwise striperLine() may go uncalled.
  bool readsCanSightings() const { return reads_can_sightings_; }
  /// One striper line, as the striper images it; its can report goes out with the next tick.
  void striperLine(const vision::DisparityLine& line);
  /// Advances the colony to `time_s` with every reading sampled since the last tick.
  body::ActuatorCommands tick(double time_s, const body::SensorReadings& readings);

  /// Who drives each resource wire ("translate", "rotate", "arm", "fingers_open",
  /// "fingers_close"; a split rotation: "rotate_left", "rotate_right") and which modules are
  /// active, as of the last tick.
  const std::vector<InCharge>& inCharge() const { return in_charge_; }
  const std::vector<std::string>& active() const { return active_; }
  /// Whether the last tick changed inCharge() or active().
  bool changed() const { return changed_; }
  const std::optional<vision::CanReport>& lastCan() const { return adapter_.lastCan(); }
  const vision::LovpChain& lovp() const { return adapter_.lovp(); }

  const controller::Colony& colony() const { return *colony_; }

 private:
  void record(const controller::Trace& trace);
  /// Switches the dying boards off (and back on) as their windows say at `time_s`.
  void killBoards(double time_s);

  /// A board with faults: dead while any of its windows covers the time.
  struct DyingBoard {
    controller::BoardId board{};
    std::vector<FaultWindow> windows;
    bool switched_off = false;  ///< by the scenario's boards_off as well
    bool dead = false;
  };

  std::unique_ptr<controller::Colony> colony_;
  controller::SensorAdapter adapter_;
  std::vector<controller::SensorPacket> pending_;  ///< striper reports waiting for the tick
  std::vector<DyingBoard> dying_;
  std::vector<std::string> wire_names_;  ///< per drive wire, in trace order
  controller::Trace last_;
  std::vector<InCharge> in_charge_;
  std::vector<std::string> active_;
  bool changed_ = false;
  bool reads_can_sightings_ = true;
};

}  // namespace herbert
