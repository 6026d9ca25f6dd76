#pragma once
// A WiringDef checked and resolved once ("compile once, then step"): every name turned into an
// id, every wire given its type, staleness and single writer, and the arbitration nodes sorted so
// that each comes after the nodes feeding it. A Colony steps it; the printers draw it.

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "controller/ids.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller {

/// What writes a wire.
enum class WriterKind : std::uint8_t { Sensor, Module, Node };

struct CompiledWire {
  std::string name{};
  ValueType type = ValueType::Bool;
  TimeNs stale_ns = kCommandStale_ns;  ///< node outputs: the longest staleness of their inputs
  WriterKind writer = WriterKind::Sensor;
  std::size_t writer_index = 0;  ///< into WiringDef::sensors, ::modules or CompiledWiring::nodes
};

struct CompiledModule {
  BoardId board{};
  std::vector<WireId> inputs{};   ///< as ModuleDef::inputs
  std::vector<WireId> outputs{};  ///< as ModuleDef::outputs
};

struct CompiledBoard {
  LevelId level{};
  std::vector<ModuleId> modules{};  ///< in declaration order
};

enum class NodeKind : std::uint8_t { Suppressor, Inhibitor, Split };

struct CompiledNode {
  NodeKind kind = NodeKind::Suppressor;
  std::size_t def_index = 0;      ///< into WiringDef::suppressors, ::inhibitors or ::splits
  std::vector<WireId> inputs{};   ///< suppressor, inhibitor: {inferior, dominant}; split: {bundle}
  std::vector<WireId> outputs{};  ///< suppressor, inhibitor: {output}; split: {first, second}
  TimeNs hold_ns = 0;             ///< suppressor, inhibitor
};

struct CompiledDrive {
  Resource resource = Resource::Translate;
  std::vector<WireId> wires{};
};

struct CompiledWiring {
  WiringDef def;
  std::vector<CompiledWire> wires{};
  std::vector<CompiledModule> modules{};  ///< per WiringDef::modules
  std::vector<CompiledBoard> boards{};    ///< per WiringDef::boards
  std::vector<CompiledNode> nodes{};      ///< sorted: every node after the nodes that feed it
  std::vector<CompiledDrive> drives{};    ///< per WiringDef::drives

  std::optional<WireId> findWire(std::string_view name) const;
  std::optional<ModuleId> findModule(std::string_view name) const;
  std::optional<BoardId> findBoard(std::string_view name) const;
  std::optional<LevelId> findLevel(std::string_view name) const;
};

/// Checks `def` and resolves it. Throws std::invalid_argument naming the wiring, the declaration
/// and what is wrong: a duplicate or empty name, an unknown board, level or wire, a wire with two
/// writers, mismatched value types, a drive of the wrong shape, a loop of nodes, a bad time.
CompiledWiring compile(WiringDef def);

}  // namespace herbert::controller
