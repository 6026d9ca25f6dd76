#include "controller/wiring_print.hpp"

#include <sstream>
#include <string_view>

namespace herbert::controller {

namespace {

std::string duration(TimeNs ns) {
  std::ostringstream s;
  if (ns % kMillisecond_ns == 0) {
    s << ns / kMillisecond_ns << " ms";
  } else {
    s << static_cast<double>(ns) / static_cast<double>(kMillisecond_ns) << " ms";
  }
  return s.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out.empty() ? "(none)" : out;
}

const std::string& wireName(const CompiledWiring& w, WireId id) { return w.wires[index(id)].name; }

/// A DOT double-quoted string.
std::string q(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string nodeVertex(const CompiledWiring& w, const CompiledNode& node) {
  switch (node.kind) {
    case NodeKind::Suppressor: return "S:" + w.def.suppressors[node.def_index].output;
    case NodeKind::Inhibitor: return "I:" + w.def.inhibitors[node.def_index].output;
    case NodeKind::Split: break;
  }
  return "split:" + w.def.splits[node.def_index].bundle;
}

std::string writerVertex(const CompiledWiring& w, WireId id) {
  const CompiledWire& wire = w.wires[index(id)];
  switch (wire.writer) {
    case WriterKind::Sensor: return "sensor:" + wire.name;
    case WriterKind::Module: return "module:" + w.def.modules[wire.writer_index].name;
    case WriterKind::Node: break;
  }
  return nodeVertex(w, w.nodes[wire.writer_index]);
}

/// The level of the module whose packets reach a node's dominant input, followed back through
/// other nodes; none for a split or a sensor-driven node.
std::optional<LevelId> dominantLevel(const CompiledWiring& w, const CompiledNode& node) {
  if (node.kind == NodeKind::Split) return std::nullopt;
  WireId wire = node.inputs[1];
  for (;;) {
    const CompiledWire& cw = w.wires[index(wire)];
    if (cw.writer == WriterKind::Sensor) return std::nullopt;
    if (cw.writer == WriterKind::Module) return w.boards[index(w.modules[cw.writer_index].board)].level;
    const CompiledNode& feeder = w.nodes[cw.writer_index];
    wire = feeder.kind == NodeKind::Split ? feeder.inputs[0] : feeder.inputs[1];
  }
}

std::string triggerName(Trigger trigger) {
  switch (trigger) {
    case Trigger::Level: return "level-triggered";
    case Trigger::RisingEdge: return "edge-triggered";
    case Trigger::AnyEdge: break;
  }
  return "triggered on either edge";
}

std::string moduleLine(const CompiledWiring& w, std::size_t m) {
  const ModuleDef& def = w.def.modules[m];
  std::vector<std::string> outputs;
  for (std::size_t p = 0; p < def.outputs.size(); ++p) {
    outputs.push_back(wireName(w, w.modules[m].outputs[p]) + " (" +
                      std::string(toString(def.outputs[p].type)) + ")");
  }
  std::string line =
      "  " + def.name + " on " + def.board + ": reads " + join(def.inputs) + "; writes " + join(outputs);
  if (def.applicable) line += "; applicability predicate";
  if (def.mode) {
    line += "; mode memory " + duration(def.mode->monostable_ns) + " " + triggerName(def.mode->trigger) +
            (def.mode->satisfaction ? " with satisfaction" : " without satisfaction");
  }
  for (const TimerDef& timer : def.timers) {
    line += "; timer " + timer.name + " " +
            (timer.kind == TimerKind::Delay
                 ? "delay " + duration(timer.preset_ns)
                 : "monostable " + duration(timer.preset_ns) + " " + triggerName(timer.trigger));
  }
  if (def.refractory_ns > 0) line += "; refractory " + duration(def.refractory_ns);
  return line + "\n";
}

}  // namespace

std::string wiringText(const CompiledWiring& w) {
  const WiringDef& def = w.def;
  std::ostringstream s;
  s << "wiring " << def.name << "\n";
  s << "levels and boards (clock skew up to " << def.max_clock_skew * 100.0 << "%)\n";
  for (std::size_t l = 0; l < def.levels.size(); ++l) {
    s << "  " << def.levels[l].name << "\n";
    for (std::size_t b = 0; b < def.boards.size(); ++b) {
      if (index(w.boards[b].level) != l) continue;
      std::vector<std::string> modules;
      for (ModuleId m : w.boards[b].modules) modules.push_back(def.modules[index(m)].name);
      s << "    board " << def.boards[b].name << " (nominal period "
        << duration(def.boards[b].nominal_period_ns) << "): " << join(modules) << "\n";
    }
  }
  s << "sensors\n";
  for (std::size_t i = 0; i < def.sensors.size(); ++i) {
    s << "  " << def.sensors[i].wire << " (" << toString(def.sensors[i].type) << ", stale after "
      << duration(def.sensors[i].stale_ns) << ")\n";
  }
  s << "modules\n";
  for (std::size_t m = 0; m < def.modules.size(); ++m) s << moduleLine(w, m);
  s << "nodes\n";
  for (const CompiledNode& node : w.nodes) {
    const std::string& out0 = wireName(w, node.outputs[0]);
    switch (node.kind) {
      case NodeKind::Suppressor:
      case NodeKind::Inhibitor:
        s << "  " << (node.kind == NodeKind::Suppressor ? "S " : "I ") << out0 << " = "
          << wireName(w, node.inputs[0])
          << (node.kind == NodeKind::Suppressor ? " suppressed by " : " inhibited by ")
          << wireName(w, node.inputs[1]) << " (hold " << duration(node.hold_ns) << ")\n";
        break;
      case NodeKind::Split:
        s << "  split " << wireName(w, node.inputs[0]) << " into " << out0 << ", "
          << wireName(w, node.outputs[1]) << "\n";
        break;
    }
  }
  s << "drives\n";
  for (const CompiledDrive& drive : w.drives) {
    std::vector<std::string> wires;
    for (WireId id : drive.wires) wires.push_back(wireName(w, id));
    s << "  " << toString(drive.resource) << " <- " << join(wires) << "\n";
  }
  return s.str();
}

std::string wiringDot(const CompiledWiring& w) {
  const WiringDef& def = w.def;
  std::ostringstream s;
  s << "digraph " << q(def.name) << " {\n";
  s << "  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  const auto nodeDecl = [&](const CompiledNode& node, std::string_view indent) {
    std::string attrs;
    switch (node.kind) {
      case NodeKind::Suppressor: attrs = "shape=circle, label=\"S\""; break;
      case NodeKind::Inhibitor: attrs = "shape=circle, label=\"I\""; break;
      case NodeKind::Split: attrs = "shape=diamond, width=0.2, height=0.2, label=\"\""; break;
    }
    s << indent << q(nodeVertex(w, node)) << " [" << attrs << "];\n";
  };
  for (std::size_t l = 0; l < def.levels.size(); ++l) {
    s << "  subgraph " << q("cluster_level_" + def.levels[l].name)
      << " {\n    label=" << q(def.levels[l].name) << ";\n";
    for (std::size_t b = 0; b < def.boards.size(); ++b) {
      if (index(w.boards[b].level) != l) continue;
      s << "    subgraph " << q("cluster_board_" + def.boards[b].name)
        << " {\n      label=" << q("board " + def.boards[b].name) << ";\n      style=dashed;\n";
      for (ModuleId m : w.boards[b].modules) {
        s << "      " << q("module:" + def.modules[index(m)].name)
          << " [shape=box, label=" << q(def.modules[index(m)].name) << "];\n";
      }
      s << "    }\n";
    }
    for (const CompiledNode& node : w.nodes) {
      if (dominantLevel(w, node) == idOf<LevelId>(l)) nodeDecl(node, "    ");
    }
    s << "  }\n";
  }
  for (const CompiledNode& node : w.nodes) {
    if (!dominantLevel(w, node)) nodeDecl(node, "  ");
  }
  for (const SensorDef& sensor : def.sensors) {
    s << "  " << q("sensor:" + sensor.wire) << " [shape=plaintext, label=" << q(sensor.wire) << "];\n";
  }
  for (const CompiledDrive& drive : w.drives) {
    const std::string name(toString(drive.resource));
    s << "  " << q("actuator:" + name) << " [shape=doubleoctagon, label=" << q(name) << "];\n";
  }
  const auto edge = [&](WireId wire, const std::string& to, bool dominant) {
    s << "  " << q(writerVertex(w, wire)) << " -> " << q(to) << " [label=" << q(wireName(w, wire))
      << (dominant ? ", style=bold" : "") << "];\n";
  };
  for (std::size_t m = 0; m < def.modules.size(); ++m) {
    for (WireId wire : w.modules[m].inputs) edge(wire, "module:" + def.modules[m].name, false);
  }
  for (const CompiledNode& node : w.nodes) {
    for (std::size_t i = 0; i < node.inputs.size(); ++i) edge(node.inputs[i], nodeVertex(w, node), i == 1);
  }
  for (const CompiledDrive& drive : w.drives) {
    for (WireId wire : drive.wires) edge(wire, "actuator:" + std::string(toString(drive.resource)), false);
  }
  s << "}\n";
  return s.str();
}

}  // namespace herbert::controller
