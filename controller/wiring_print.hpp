#pragma once
// The wiring printed for people (`herbert wiring`) and for Graphviz (`herbert wiring --dot`).
//
// The DOT graph has one cluster per level of competence holding one dashed cluster per board and
// its modules (boxes); suppressor nodes are circles labelled "S" and inhibitors circles labelled
// "I", drawn in the level of the module whose stream dominates them; sensors are plain text,
// bundle splits small diamonds, actuator resources double octagons. Every edge is a wire, labelled
// with its name; a wire into the dominant (side) input of a node is drawn bold.

#include <string>

#include "controller/compiled_wiring.hpp"

namespace herbert::controller {

/// A plain-text listing: levels and boards, sensors, modules, nodes, drives.
std::string wiringText(const CompiledWiring& wiring);

/// A Graphviz digraph of the wiring.
std::string wiringDot(const CompiledWiring& wiring);

}  // namespace herbert::controller
