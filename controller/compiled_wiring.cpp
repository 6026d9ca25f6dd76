#include "controller/compiled_wiring.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "controller/two_wire.hpp"

namespace herbert::controller {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

template <class Id, class Def, class NameOf>
std::optional<Id> findByName(const std::vector<Def>& defs, std::string_view name, NameOf nameOf) {
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (nameOf(defs[i]) == name) return idOf<Id>(i);
  }
  return std::nullopt;
}

/// Resolves a WiringDef step by step; each step may throw.
class Compiler {
 public:
  explicit Compiler(WiringDef def) { out_.def = std::move(def); }

  CompiledWiring run() {
    const WiringDef& def = out_.def;
    if (!(def.max_clock_skew >= 0.0 && def.max_clock_skew < 1.0))
      fail("max_clock_skew", "must lie in [0, 1)");
    levels();
    boards();
    sensors();
    modules();
    const std::vector<CompiledNode> unsorted = nodes();
    moduleInputs();
    sortNodes(unsorted);
    typeNodeOutputs();
    drives();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::invalid_argument("wiring " + quoted(out_.def.name) + ": " + where + ": " + what);
  }

  void checkName(const std::string& kind, std::size_t i, const std::string& name) const {
    if (name.empty()) fail(kind + " #" + std::to_string(i + 1), "has an empty name");
  }

  WireId addWire(const std::string& where, std::string name, ValueType type, TimeNs stale_ns,
                 WriterKind writer, std::size_t writer_index) {
    if (name.empty()) fail(where, "names an empty wire");
    if (out_.findWire(name)) fail(where, "wire " + quoted(name) + " already has a writer");
    if (stale_ns <= 0) fail(where, "wire " + quoted(name) + " needs a positive staleness time");
    out_.wires.push_back({std::move(name), type, stale_ns, writer, writer_index});
    return idOf<WireId>(out_.wires.size() - 1);
  }

  WireId need(const std::string& where, const std::string& wire) const {
    const std::optional<WireId> id = out_.findWire(wire);
    if (!id) fail(where, "wire " + quoted(wire) + " is written by no sensor, module port or node");
    return *id;
  }

  void levels() {
    const auto& levels = out_.def.levels;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      checkName("level", i, levels[i].name);
      if (*out_.findLevel(levels[i].name) != idOf<LevelId>(i))
        fail("level " + quoted(levels[i].name), "is declared twice");
    }
  }

  void boards() {
    for (std::size_t i = 0; i < out_.def.boards.size(); ++i) {
      const BoardDef& board = out_.def.boards[i];
      const std::string where = "board " + quoted(board.name);
      checkName("board", i, board.name);
      if (*out_.findBoard(board.name) != idOf<BoardId>(i)) fail(where, "is declared twice");
      const std::optional<LevelId> level = out_.findLevel(board.level);
      if (!level) fail(where, "names unknown level " + quoted(board.level));
      if (board.nominal_period_ns <= 0) fail(where, "needs a positive nominal period");
      out_.boards.push_back({*level, {}});
    }
  }

  void sensors() {
    for (std::size_t i = 0; i < out_.def.sensors.size(); ++i) {
      const SensorDef& sensor = out_.def.sensors[i];
      addWire("sensor " + quoted(sensor.wire), sensor.wire, sensor.type, sensor.stale_ns, WriterKind::Sensor,
              i);
    }
  }

  void modules() {
    for (std::size_t i = 0; i < out_.def.modules.size(); ++i) {
      const ModuleDef& module = out_.def.modules[i];
      const std::string where = "module " + quoted(module.name);
      checkName("module", i, module.name);
      if (*out_.findModule(module.name) != idOf<ModuleId>(i)) fail(where, "is declared twice");
      const std::optional<BoardId> board = out_.findBoard(module.board);
      if (!board) fail(where, "names unknown board " + quoted(module.board));
      try {
        const Module probe(module);  // the module checks its own predicates and times
      } catch (const std::invalid_argument& e) {
        fail(where, e.what());
      }
      if (module.outputs.empty()) fail(where, "has no output port");
      CompiledModule compiled{*board, {}, {}};
      for (const OutputPortDef& port : module.outputs) {
        if (port.name.empty()) fail(where, "has an output port with an empty name");
        compiled.outputs.push_back(
            addWire(where, module.name + "." + port.name, port.type, port.stale_ns, WriterKind::Module, i));
      }
      out_.modules.push_back(std::move(compiled));
      out_.boards[index(*board)].modules.push_back(idOf<ModuleId>(i));
    }
  }

  /// Creates the nodes in declaration order (suppressors, inhibitors, splits) and their output
  /// wires, typed later; inputs are resolved once every wire exists.
  std::vector<CompiledNode> nodes() {
    const WiringDef& def = out_.def;
    std::vector<CompiledNode> nodes;
    const auto addArbiter = [&](NodeKind kind, std::size_t i, const auto& node, const std::string& where) {
      if (node.hold_ns <= 0) fail(where, "needs a positive hold time");
      const WireId output =
          addWire(where, node.output, ValueType::Bool, kCommandStale_ns, WriterKind::Node, nodes.size());
      nodes.push_back({kind, i, {}, {output}, node.hold_ns});
    };
    for (std::size_t i = 0; i < def.suppressors.size(); ++i) {
      addArbiter(NodeKind::Suppressor, i, def.suppressors[i],
                 "suppressor " + quoted(def.suppressors[i].output));
    }
    for (std::size_t i = 0; i < def.inhibitors.size(); ++i) {
      addArbiter(NodeKind::Inhibitor, i, def.inhibitors[i], "inhibitor " + quoted(def.inhibitors[i].output));
    }
    for (std::size_t i = 0; i < def.splits.size(); ++i) {
      const SplitDef& split = def.splits[i];
      const std::string where = "split of " + quoted(split.bundle);
      const WireId first =
          addWire(where, split.first, ValueType::Bool, kCommandStale_ns, WriterKind::Node, nodes.size());
      const WireId second =
          addWire(where, split.second, ValueType::Bool, kCommandStale_ns, WriterKind::Node, nodes.size());
      nodes.push_back({NodeKind::Split, i, {}, {first, second}, 0});
    }
    for (CompiledNode& node : nodes) {
      const std::string where = nodeName(node);
      switch (node.kind) {
        case NodeKind::Suppressor: {
          const SuppressorDef& s = def.suppressors[node.def_index];
          node.inputs = {need(where, s.inferior), need(where, s.dominant)};
          break;
        }
        case NodeKind::Inhibitor: {
          const InhibitorDef& s = def.inhibitors[node.def_index];
          node.inputs = {need(where, s.inferior), need(where, s.dominant)};
          break;
        }
        case NodeKind::Split: node.inputs = {need(where, def.splits[node.def_index].bundle)}; break;
      }
    }
    return nodes;
  }

  std::string nodeName(const CompiledNode& node) const {
    switch (node.kind) {
      case NodeKind::Suppressor: return "suppressor " + quoted(out_.def.suppressors[node.def_index].output);
      case NodeKind::Inhibitor: return "inhibitor " + quoted(out_.def.inhibitors[node.def_index].output);
      case NodeKind::Split: break;
    }
    return "split of " + quoted(out_.def.splits[node.def_index].bundle);
  }

  void moduleInputs() {
    for (std::size_t i = 0; i < out_.def.modules.size(); ++i) {
      const ModuleDef& module = out_.def.modules[i];
      const std::string where = "module " + quoted(module.name);
      for (const std::string& wire : module.inputs) {
        const WireId id = need(where, wire);
        std::vector<WireId>& inputs = out_.modules[i].inputs;
        if (std::find(inputs.begin(), inputs.end(), id) != inputs.end())
          fail(where, "reads wire " + quoted(wire) + " twice");
        inputs.push_back(id);
      }
    }
  }

  /// Orders the nodes so that each comes after the nodes writing its inputs, keeping declaration
  /// order among independent ones; a loop of nodes is an error.
  void sortNodes(const std::vector<CompiledNode>& unsorted) {
    std::vector<bool> placed(unsorted.size(), false);
    std::vector<std::size_t> new_index(unsorted.size());
    const auto ready = [&](const CompiledNode& node) {
      return std::all_of(node.inputs.begin(), node.inputs.end(), [&](WireId w) {
        const CompiledWire& wire = out_.wires[index(w)];
        return wire.writer != WriterKind::Node || placed[wire.writer_index];
      });
    };
    while (out_.nodes.size() < unsorted.size()) {
      std::size_t next = unsorted.size();
      for (std::size_t u = 0; u < unsorted.size() && next == unsorted.size(); ++u) {
        if (!placed[u] && ready(unsorted[u])) next = u;
      }
      if (next == unsorted.size()) {
        std::string loop;
        for (std::size_t u = 0; u < unsorted.size(); ++u) {
          if (!placed[u]) loop += (loop.empty() ? "" : ", ") + nodeName(unsorted[u]);
        }
        fail("nodes", "form a loop: " + loop);
      }
      placed[next] = true;
      new_index[next] = out_.nodes.size();
      out_.nodes.push_back(unsorted[next]);
    }
    for (CompiledWire& wire : out_.wires) {
      if (wire.writer == WriterKind::Node) wire.writer_index = new_index[wire.writer_index];
    }
  }

  /// Gives node outputs their type and staleness, in sorted order so that inputs are known.
  void typeNodeOutputs() {
    for (const CompiledNode& node : out_.nodes) {
      const std::string where = nodeName(node);
      const CompiledWire& in = out_.wires[index(node.inputs[0])];
      const ValueType in_type = in.type;
      const TimeNs in_stale = in.stale_ns;
      switch (node.kind) {
        case NodeKind::Suppressor: {
          const CompiledWire& dominant = out_.wires[index(node.inputs[1])];
          if (dominant.type != in_type) {
            fail(where, "dominant wire " + quoted(dominant.name) + " carries " +
                            std::string(toString(dominant.type)) + " but inferior wire " + quoted(in.name) +
                            " carries " + std::string(toString(in_type)));
          }
          const TimeNs stale = std::max(in_stale, dominant.stale_ns);
          out_.wires[index(node.outputs[0])].type = in_type;
          out_.wires[index(node.outputs[0])].stale_ns = stale;
          break;
        }
        case NodeKind::Inhibitor:
          out_.wires[index(node.outputs[0])].type = in_type;
          out_.wires[index(node.outputs[0])].stale_ns = in_stale;
          break;
        case NodeKind::Split:
          if (!isBundle(in_type)) {
            fail(where, "wire " + quoted(in.name) + " carries " + std::string(toString(in_type)) +
                            ", not a two-wire bundle (fingers or rotation)");
          }
          for (WireId out : node.outputs) out_.wires[index(out)].stale_ns = in_stale;
          break;
      }
    }
  }

  void drives() {
    std::vector<bool> driven(kResourceCount, false);
    for (const DriveDef& drive : out_.def.drives) {
      const std::string where = "drive of " + std::string(toString(drive.resource));
      if (driven[static_cast<std::size_t>(drive.resource)]) fail(where, "is declared twice");
      driven[static_cast<std::size_t>(drive.resource)] = true;
      CompiledDrive compiled{drive.resource, {}};
      for (const std::string& wire : drive.wires) compiled.wires.push_back(need(where, wire));
      std::vector<ValueType> types;
      for (WireId w : compiled.wires) types.push_back(out_.wires[index(w)].type);
      const auto is = [&](std::initializer_list<ValueType> want) {
        return std::equal(types.begin(), types.end(), want.begin(), want.end());
      };
      bool ok = false;
      switch (drive.resource) {
        case Resource::Translate: ok = is({ValueType::BaseDrive}); break;
        case Resource::Arm: ok = is({ValueType::ArmDirection}); break;
        case Resource::Fingers:
          ok = is({ValueType::Fingers}) || is({ValueType::Bool, ValueType::Bool});
          break;
        case Resource::Rotate:
          ok = is({ValueType::Rotation}) || is({ValueType::Bool, ValueType::Bool});
          break;
      }
      if (!ok) {
        fail(
            where,
            "needs one base_drive wire (translate), one arm_direction wire (arm), one fingers wire or "
            "two bool wires open, close (fingers), one rotation wire or two bool wires left, right (rotate)");
      }
      out_.drives.push_back(std::move(compiled));
    }
  }

  CompiledWiring out_;
};

}  // namespace

std::optional<WireId> CompiledWiring::findWire(std::string_view name) const {
  return findByName<WireId>(wires, name, [](const CompiledWire& w) -> std::string_view { return w.name; });
}
std::optional<ModuleId> CompiledWiring::findModule(std::string_view name) const {
  return findByName<ModuleId>(def.modules, name,
                              [](const ModuleDef& m) -> std::string_view { return m.name; });
}
std::optional<BoardId> CompiledWiring::findBoard(std::string_view name) const {
  return findByName<BoardId>(def.boards, name, [](const BoardDef& b) -> std::string_view { return b.name; });
}
std::optional<LevelId> CompiledWiring::findLevel(std::string_view name) const {
  return findByName<LevelId>(def.levels, name, [](const LevelDef& l) -> std::string_view { return l.name; });
}

CompiledWiring compile(WiringDef def) { return Compiler(std::move(def)).run(); }

}  // namespace herbert::controller
