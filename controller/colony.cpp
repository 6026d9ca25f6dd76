#include "controller/colony.hpp"

#include <stdexcept>
#include <string>

#include "controller/two_wire.hpp"

namespace herbert::controller {

namespace {

template <class Id>
Id found(const std::optional<Id>& id, std::string_view kind, std::string_view name,
         const CompiledWiring& wiring) {
  if (!id) {
    throw std::invalid_argument("wiring '" + wiring.def.name + "' has no " + std::string(kind) + " '" +
                                std::string(name) + "'");
  }
  return *id;
}

}  // namespace

Colony::Colony(WiringDef wiring, std::mt19937_64& board_clocks) : wiring_(compile(std::move(wiring))) {
  const WiringDef& def = wiring_.def;
  modules_.reserve(def.modules.size());
  for (const ModuleDef& module : def.modules) modules_.emplace_back(module);
  for (const CompiledWire& wire : wiring_.wires) wires_.emplace_back(wire.stale_ns);
  arrived_.resize(wiring_.wires.size());
  noise_.resize(wiring_.wires.size());
  for (const CompiledNode& node : wiring_.nodes) {
    switch (node.kind) {
      case NodeKind::Suppressor: nodes_.emplace_back(SuppressorNode(node.hold_ns)); break;
      case NodeKind::Inhibitor: nodes_.emplace_back(InhibitorNode(node.hold_ns)); break;
      case NodeKind::Split: nodes_.emplace_back(std::monostate{}); break;
    }
  }
  for (const BoardDef& board : def.boards) {
    clocks_.push_back(drawBoardClock(board.nominal_period_ns, def.max_clock_skew, board_clocks));
    next_run_ns_.push_back(clocks_.back().phase_ns);
  }
  board_on_.assign(def.boards.size(), true);
  level_on_.assign(def.levels.size(), true);
}

TickResult Colony::tick(TimeNs now_ns, const std::vector<SensorPacket>& sensors) {
  if (started_ && now_ns < now_ns_) {
    throw std::logic_error("colony tick at " + std::to_string(now_ns) + " ns, before the last tick at " +
                           std::to_string(now_ns_) + " ns");
  }
  started_ = true;
  now_ns_ = now_ns;
  for (std::optional<Packet>& a : arrived_) a.reset();

  for (const SensorPacket& reading : sensors) {
    const CompiledWire& wire = wiring_.wires.at(index(reading.wire));
    if (wire.writer != WriterKind::Sensor)
      throw std::logic_error("wire '" + wire.name + "' is not a sensor wire");
    if (typeOf(reading.value) != wire.type) {
      throw std::logic_error("sensor wire '" + wire.name + "' carries " + std::string(toString(wire.type)) +
                             ", given a " + std::string(toString(typeOf(reading.value))));
    }
    deliver(reading.wire, Packet{reading.value, now_ns, std::nullopt});
  }

  std::vector<std::pair<WireId, Packet>> sent;
  for (std::size_t b = 0; b < clocks_.size(); ++b) {
    if (now_ns < next_run_ns_[b]) continue;
    next_run_ns_[b] = nextRun(clocks_[b], now_ns + 1);
    if (!boardRunning(idOf<BoardId>(b))) continue;
    for (ModuleId m : wiring_.boards[b].modules) runModule(m, sent);
  }
  for (const auto& [wire, packet] : sent) deliver(wire, packet);
  for (std::size_t n = 0; n < nodes_.size(); ++n) propagate(n);

  return {commands(), trace()};
}

void Colony::runModule(ModuleId id, std::vector<std::pair<WireId, Packet>>& sent) {
  const ModuleDef& def = wiring_.def.modules[index(id)];
  const CompiledModule& compiled = wiring_.modules[index(id)];
  std::vector<std::optional<Value>> values;
  values.reserve(compiled.inputs.size());
  for (WireId w : compiled.inputs) {
    const std::optional<Packet> packet = wires_[index(w)].read(now_ns_);
    values.push_back(packet ? std::optional<Value>(packet->value) : std::nullopt);
  }
  const InputPorts in(def.name, def.inputs, std::move(values));
  OutputPorts out(def.name, def.outputs);
  if (!modules_[index(id)].run(now_ns_, in, out)) return;
  for (std::size_t p = 0; p < compiled.outputs.size(); ++p) {
    if (out.sent()[p]) sent.emplace_back(compiled.outputs[p], Packet{*out.sent()[p], now_ns_, id});
  }
}

void Colony::deliver(WireId wire, const Packet& packet) {
  const std::size_t w = index(wire);
  Packet carried = packet;
  for (const WireNoise& noise : noise_[w]) {
    if (!noise.covers(now_ns_)) continue;
    std::optional<Value> value = passThrough(noise, carried.value, noise_draws_);
    if (!value) return;
    carried.value = *value;
  }
  if (wires_[w].deliver(carried)) arrived_[w] = carried;
}

void Colony::propagate(std::size_t node_index) {
  const CompiledNode& node = wiring_.nodes[node_index];
  std::optional<Packet> out;
  if (auto* s = std::get_if<SuppressorNode>(&nodes_[node_index])) {
    out = s->step(now_ns_, arrived_[index(node.inputs[0])], arrived_[index(node.inputs[1])]);
  } else if (auto* i = std::get_if<InhibitorNode>(&nodes_[node_index])) {
    out = i->step(now_ns_, arrived_[index(node.inputs[0])], arrived_[index(node.inputs[1])]);
  } else if (const std::optional<Packet>& bundle = arrived_[index(node.inputs[0])]) {
    const auto [first, second] = splitBundle(bundle->value);
    deliver(node.outputs[0], Packet{first, bundle->sent_ns, bundle->sender});
    deliver(node.outputs[1], Packet{second, bundle->sent_ns, bundle->sender});
  }
  if (out) deliver(node.outputs[0], *out);
}

body::ActuatorCommands Colony::commands() const {
  body::ActuatorCommands commands;
  const auto value = [&](WireId w) -> std::optional<Value> {
    const std::optional<Packet> packet = read(w);
    return packet ? std::optional<Value>(packet->value) : std::nullopt;
  };
  const auto bit = [&](WireId w) {
    const std::optional<Value> v = value(w);
    return v && std::get<bool>(*v);
  };
  for (const CompiledDrive& drive : wiring_.drives) {
    const bool pair = drive.wires.size() == 2;
    switch (drive.resource) {
      case Resource::Translate:
        if (const auto v = value(drive.wires[0])) commands.translate = std::get<body::BaseDrive>(*v);
        break;
      case Resource::Arm:
        if (const auto v = value(drive.wires[0])) commands.arm = std::get<body::ArmDirection>(*v);
        break;
      case Resource::Fingers:
        if (pair) {
          commands.fingers = {.open = bit(drive.wires[0]), .close = bit(drive.wires[1])};
        } else if (const auto v = value(drive.wires[0])) {
          commands.fingers = std::get<body::FingerWires>(*v);
        }
        break;
      case Resource::Rotate: {
        RotationWires wires;
        if (pair) {
          wires = {.left = bit(drive.wires[0]), .right = bit(drive.wires[1])};
        } else if (const auto v = value(drive.wires[0])) {
          wires = std::get<RotationWires>(*v);
        }
        commands.rotate = rotationDrive(wires).value_or(body::BaseDrive::Hold);
        break;
      }
    }
  }
  return commands;
}

Trace Colony::trace() const {
  Trace trace;
  trace.time_ns = now_ns_;
  for (const CompiledDrive& drive : wiring_.drives) {
    for (WireId w : drive.wires) {
      const std::optional<Packet> packet = read(w);
      trace.winners.push_back({drive.resource, w, packet ? packet->sender : std::nullopt});
    }
  }
  for (std::size_t m = 0; m < modules_.size(); ++m) {
    if (modules_[m].active()) trace.active.push_back(idOf<ModuleId>(m));
  }
  return trace;
}

void Colony::setBoardOn(BoardId board, bool on) {
  board_on_.at(index(board)) = on;
  resetStoppedModules();
}

void Colony::setLevelOn(LevelId level, bool on) {
  level_on_.at(index(level)) = on;
  resetStoppedModules();
}

bool Colony::boardRunning(BoardId board) const {
  return board_on_.at(index(board)) && level_on_[index(wiring_.boards[index(board)].level)];
}

void Colony::resetStoppedModules() {
  for (std::size_t b = 0; b < wiring_.boards.size(); ++b) {
    if (boardRunning(idOf<BoardId>(b))) continue;
    for (ModuleId m : wiring_.boards[b].modules) modules_[index(m)].reset();
  }
}

void Colony::setWireFailed(WireId wire, bool failed) { wires_.at(index(wire)).setFailed(failed); }

void Colony::addWireNoise(WireId wire, const WireNoise& noise) { noise_.at(index(wire)).push_back(noise); }

ModuleId Colony::module(std::string_view name) const {
  return found(wiring_.findModule(name), "module", name, wiring_);
}
WireId Colony::wire(std::string_view name) const {
  return found(wiring_.findWire(name), "wire", name, wiring_);
}
BoardId Colony::board(std::string_view name) const {
  return found(wiring_.findBoard(name), "board", name, wiring_);
}
LevelId Colony::level(std::string_view name) const {
  return found(wiring_.findLevel(name), "level", name, wiring_);
}

}  // namespace herbert::controller
