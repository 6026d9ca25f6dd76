#include "sim/colony_brain.hpp"

#include <algorithm>

#include "controller/herbert_wiring.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert {

ColonyBrain::ColonyBrain(const scenario::ControllerDef& def, std::mt19937_64 board_clocks,
                         const controller::StriperCalibration& striper, const scenario::FaultsDef& faults,
                         std::mt19937_64 fault_wires)
    : colony_(std::make_unique<controller::Colony>(controller::herbertWiring(striper), board_clocks)),
      adapter_(*colony_) {
  for (const auto& name : def.boards_off) colony_->setBoardOn(colony_->board(name), false);
  for (const auto& name : def.levels_off) colony_->setLevelOn(colony_->level(name), false);
  for (const auto& name : def.failed_wires) colony_->setWireFailed(colony_->wire(name), true);
  colony_->setNoiseDraws(std::move(fault_wires));
  for (const auto& f : faults.wires) {
    controller::WireNoise noise{.drop = f.drop, .corrupt = f.corrupt, .from_ns = controller::fromSeconds(f.when.from_s)};
    if (f.when.until_s) noise.until_ns = controller::fromSeconds(*f.when.until_s);
    colony_->addWireNoise(colony_->wire(f.wire), noise);
  }
  for (const auto& f : faults.boards) {
    const controller::BoardId board = colony_->board(f.board);
    auto it = std::find_if(dying_.begin(), dying_.end(), [&](const DyingBoard& d) { return d.board == board; });
    if (it == dying_.end()) {
      const bool off = std::find(def.boards_off.begin(), def.boards_off.end(), f.board) != def.boards_off.end();
      it = dying_.insert(dying_.end(), DyingBoard{board, {}, off, false});
    }
    it->windows.push_back(f.when);
  }
  // Whether the LOVPs' reports matter: a module that may run or a node reads them, or line noise
  // on their wire draws from the stream every noisy wire shares.
  const controller::WireId can = colony_->wire(controller::sensor::kCanSighting);
  const auto reads = [can](const std::vector<controller::WireId>& inputs) {
    return std::find(inputs.begin(), inputs.end(), can) != inputs.end();
  };
  const controller::CompiledWiring& wiring = colony_->wiring();
  reads_can_sightings_ =
      std::any_of(faults.wires.begin(), faults.wires.end(), [&](const auto& f) { return colony_->wire(f.wire) == can; }) ||
      std::any_of(wiring.nodes.begin(), wiring.nodes.end(), [&](const auto& n) { return reads(n.inputs); }) ||
      std::any_of(wiring.modules.begin(), wiring.modules.end(),
                  [&](const auto& m) { return reads(m.inputs) && colony_->boardRunning(m.board); });
  // The resource each drive wire commands; a split bundle's halves say which half.
  for (const auto& drive : colony_->wiring().drives) {
    const std::string resource(controller::toString(drive.resource));
    if (drive.wires.size() == 1) {
      wire_names_.push_back(resource);
      continue;
    }
    const bool fingers = drive.resource == controller::Resource::Fingers;
    wire_names_.push_back(resource + (fingers ? "_open" : "_left"));
    wire_names_.push_back(resource + (fingers ? "_close" : "_right"));
  }
}

void ColonyBrain::striperLine(const vision::DisparityLine& line) {
  if (auto packet = adapter_.striperLine(line)) pending_.push_back(*packet);
}

void ColonyBrain::killBoards(double time_s) {
  for (DyingBoard& d : dying_) {
    const bool dead = std::any_of(d.windows.begin(), d.windows.end(), [&](const FaultWindow& w) { return w.covers(time_s); });
    if (dead == d.dead) continue;
    d.dead = dead;
    colony_->setBoardOn(d.board, !dead && !d.switched_off);  // back on, it starts clean (2.3)
  }
}

body::ActuatorCommands ColonyBrain::tick(double time_s, const body::SensorReadings& readings) {
  killBoards(time_s);
  const controller::TimeNs now_ns = controller::fromSeconds(time_s);
  std::vector<controller::SensorPacket> packets = adapter_.packets(readings, now_ns);
  packets.insert(packets.end(), pending_.begin(), pending_.end());
  pending_.clear();
  controller::TickResult result = colony_->tick(now_ns, packets);
  record(result.trace);
  return result.commands;
}

void ColonyBrain::record(const controller::Trace& trace) {
  // Names are built only when something changed: most ticks run no board.
  changed_ = trace.active != last_.active || trace.winners.size() != last_.winners.size();
  for (std::size_t i = 0; !changed_ && i < trace.winners.size(); ++i)
    changed_ = trace.winners[i].module != last_.winners[i].module;
  last_ = trace;
  if (!changed_) return;
  in_charge_.clear();
  for (std::size_t i = 0; i < trace.winners.size(); ++i) {
    const auto& w = trace.winners[i];
    in_charge_.push_back({wire_names_[i], w.module ? std::string(colony_->name(*w.module)) : std::string()});
  }
  active_.clear();
  for (auto m : trace.active) active_.emplace_back(colony_->name(m));
}

}  // namespace herbert
