#pragma once
// Herbert's whole colony (report 3-5): the 41 behaviors in 13 levels of competence, one board
// per level (the report's 13 behavior slots), and the priority chain of each actuator resource.
// This is the one place the arbitration is declared; `herbert wiring [--dot]` prints it.

#include <string>
#include <vector>

#include "controller/striper_calibration.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller {

/// One actuator resource's suppressor chain: its modules, lowest priority first, all sending on
/// port `port`; the chain's wires are "<prefix>.<module>".
struct PriorityChain {
  Resource resource = Resource::Arm;
  std::string prefix{};
  std::string port{};
  std::vector<std::string> modules{};
};

/// The four chains (fingers, arm, translate, rotate), as herbertWiring() declares them.
std::vector<PriorityChain> herbertChains();

/// The whole colony, named "herbert", with ALIGN's and APPROACH's space tables from `striper`
/// (default: the one measured on models/herbert.urdf).
WiringDef herbertWiring(const StriperCalibration& striper = herbertStriperCalibration());

}  // namespace herbert::controller
