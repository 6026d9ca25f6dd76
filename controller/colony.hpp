#pragma once
// A colony (report 2.1-2.3): modules hosted on boards, talking only through wires and arbitration
// nodes, stepped on the simulated clock. Each tick:
//   1. the sensor packets given arrive on their wires;
//   2. every board that is due and switched on runs its modules, which all sample their inputs
//      at that instant (so the order of boards and modules within a tick does not matter);
//   3. their packets arrive on their wires and propagate through the nodes, each node after the
//      nodes feeding it;
//   4. each actuator resource takes the latest valid value on its drive wire(s), or its default.
// The trace says who won each resource and which modules are active.

#include <optional>
#include <random>
#include <string_view>
#include <variant>
#include <vector>

#include "controller/board_clock.hpp"
#include "controller/compiled_wiring.hpp"
#include "controller/module.hpp"
#include "controller/nodes.hpp"
#include "controller/packet.hpp"
#include "controller/trace.hpp"
#include "controller/wire.hpp"
#include "controller/wire_noise.hpp"
#include "sim/body_interface.hpp"

namespace herbert::controller {

/// One sensor reading for this tick, on a sensor wire.
struct SensorPacket {
  WireId wire{};
  Value value{};
};

struct TickResult {
  body::ActuatorCommands commands;  ///< defaults where a resource has no valid packet
  Trace trace;
};

class Colony {
 public:
  /// Compiles `wiring` (throws std::invalid_argument, see compile()) and draws each board's clock
  /// from `board_clocks`, two draws per board in declaration order. Every switch starts on.
  /// Neither copyable nor movable: its modules point into its wiring.
  Colony(WiringDef wiring, std::mt19937_64& board_clocks);
  Colony(const Colony&) = delete;
  Colony& operator=(const Colony&) = delete;

  /// Advances to `now_ns` (never earlier than the last tick; throws std::logic_error otherwise).
  /// Throws std::logic_error for a sensor packet on a wire that is not a sensor wire or of the
  /// wrong type, and for a module that misuses its ports.
  TickResult tick(TimeNs now_ns, const std::vector<SensorPacket>& sensors = {});

  /// A board's shutdown switch (2.3). A board that is off emits no packets; switching it off
  /// resets its modules (mode memory, refractory timers), as a processor starts clean.
  void setBoardOn(BoardId board, bool on);
  /// Switches every board of a level of competence, on top of each board's own switch.
  void setLevelOn(LevelId level, bool on);
  /// Whether the board runs: its own switch and its level's are both on.
  bool boardRunning(BoardId board) const;

  /// Cuts (true) or mends (false) a wire; a cut wire delivers nothing.
  void setWireFailed(WireId wire, bool failed);
  /// Puts line noise on a wire (an injected fault): every packet put on it while the noise acts,
  /// a sensor reading, a module's or a node's, may be lost or garbled. A wire may carry several,
  /// applied in the order given; they draw from setNoiseDraws' stream.
  void addWireNoise(WireId wire, const WireNoise& noise);
  void setNoiseDraws(std::mt19937_64 draws) { noise_draws_ = std::move(draws); }

  /// The clock drawn for `board`.
  const BoardClock& clock(BoardId board) const { return clocks_[index(board)]; }

  /// The latest valid packet on `wire` at the last tick's time.
  std::optional<Packet> read(WireId wire) const { return wires_[index(wire)].read(now_ns_); }
  /// The packet that arrived on `wire` at the last tick, if one did.
  const std::optional<Packet>& arrived(WireId wire) const { return arrived_[index(wire)]; }

  const CompiledWiring& wiring() const { return wiring_; }

  /// Ids by name; each throws std::invalid_argument for a name the wiring does not have.
  ModuleId module(std::string_view name) const;
  WireId wire(std::string_view name) const;
  BoardId board(std::string_view name) const;
  LevelId level(std::string_view name) const;
  std::string_view name(ModuleId module) const { return wiring_.def.modules[index(module)].name; }

 private:
  using NodeState = std::variant<SuppressorNode, InhibitorNode, std::monostate>;  ///< monostate: split

  void runModule(ModuleId id, std::vector<std::pair<WireId, Packet>>& sent);
  void deliver(WireId wire, const Packet& packet);
  void propagate(std::size_t node_index);
  void resetStoppedModules();  ///< modules of boards that do not run return to power-on
  body::ActuatorCommands commands() const;
  Trace trace() const;

  CompiledWiring wiring_;
  std::vector<Module> modules_;                 ///< per module; they point into wiring_.def.modules
  std::vector<Wire> wires_;                     ///< per wire
  std::vector<std::optional<Packet>> arrived_;  ///< per wire: the packet delivered this tick
  std::vector<NodeState> nodes_;                ///< per wiring_.nodes
  std::vector<BoardClock> clocks_;              ///< per board
  std::vector<TimeNs> next_run_ns_;             ///< per board
  std::vector<bool> board_on_;                  ///< per board
  std::vector<bool> level_on_;                  ///< per level
  std::vector<std::vector<WireNoise>> noise_;   ///< per wire
  std::mt19937_64 noise_draws_;
  TimeNs now_ns_ = 0;
  bool started_ = false;
};

}  // namespace herbert::controller
