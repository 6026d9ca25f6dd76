#include "controller/hand.hpp"

#include "controller/sensor_wires.hpp"
#include "controller/two_wire.hpp"

namespace herbert::controller::hand {

namespace {

OutputPortDef fingersPort() { return {.name = "fingers", .type = ValueType::Fingers}; }

/// "The most basic behavior in this level, CLAW, instructs the fingers to stay wherever they
/// happen to be" (3.3).
ModuleDef claw() {
  return {.name = "CLAW",
          .board = "grip",
          .outputs = {fingersPort()},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("fingers", kFingersHold); }};
}

/// "GRAB ... monitoring the light beam at the back of the fingers. If no object is sensed, GRAB
/// instead directs the hand to open in preparation for the next object" (3.3).
ModuleDef grab() {
  return {.name = "GRAB",
          .board = "grip",
          .inputs = {"finger_beam"},
          .outputs = {fingersPort()},
          .applicable = [](const InputPorts& in) { return in.get<bool>("finger_beam").has_value(); },
          .transfer =
              [](const InputPorts& in, OutputPorts& out) {
                out.send("fingers", in.on("finger_beam") ? kFingersClose : kFingersOpen);
              }};
}

/// "DEPOSIT ... forces the hand to open if either the wrist sensor or one of the tip switches is
/// activated", with a monostable that keeps it opening after the stimulus vanishes (3.3).
ModuleDef deposit() {
  return {
      .name = "DEPOSIT",
      .board = "grip",
      .inputs = {"wrist_switch", "tip_switch"},
      .outputs = {fingersPort()},
      .mode =
          ModeMemoryDef{
              .initiation = [](const InputPorts& in) { return in.on("wrist_switch") || in.on("tip_switch"); },
              .monostable_ns = kDepositMonostable_ns},
      .transfer = [](const InputPorts&, OutputPorts& out) { out.send("fingers", kFingersOpen); }};
}

/// "EXCESS takes control when the force reaches a dangerously high level and drives the fingers in
/// a direction which reduce the force", continuing for a while by a monostable (3.3).
ModuleDef excess() {
  return {.name = "EXCESS",
          .board = "cradle",
          .inputs = {"abs_force_hi", "force_hi", "force_lo"},
          .outputs = {fingersPort()},
          .applicable = [](const InputPorts& in) { return in.on("force_hi") || in.on("force_lo"); },
          .mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.on("abs_force_hi"); },
                                .monostable_ns = kExcessMonostable_ns},
          .transfer =
              [](const InputPorts& in, OutputPorts& out) {
                out.send("fingers", in.on("force_hi") ? kFingersOpen : kFingersClose);
              }};
}

/// CRUSH "moderates excessive grasping pressure" by raising the open wire only: closing fingers
/// (01) stay put (11), an open command (10) passes unaltered (3.3). The report's "for a while"
/// before it switches on is not modelled here.
ModuleDef crush() {
  return {.name = "CRUSH",
          .board = "cradle",
          .inputs = {"force_hi"},
          .outputs = {{.name = "open", .type = ValueType::Bool}},
          .applicable = [](const InputPorts& in) { return in.on("force_hi"); },
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("open", true); }};
}

/// SPREAD "regulates the opening force" by raising the close wire only (3.3).
ModuleDef spread() {
  return {.name = "SPREAD",
          .board = "cradle",
          .inputs = {"force_lo"},
          .outputs = {{.name = "close", .type = ValueType::Bool}},
          .applicable = [](const InputPorts& in) { return in.on("force_lo"); },
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("close", true); }};
}

}  // namespace

std::vector<ModuleDef> gripModules() { return {claw(), grab(), deposit()}; }
std::vector<ModuleDef> cradleModules() { return {excess(), crush(), spread()}; }

void addFingerArbitration(WiringDef& w, const std::vector<std::string>& chain) {
  // Figure 3-6, lowest priority first: each module's stream comes into the side of a suppressor.
  const std::string bundle = addSuppressorChain(w, "hand", "fingers", chain);
  w.splits.push_back({.bundle = bundle, .first = "hand.open", .second = "hand.close"});
  w.suppressors.push_back({.output = "fingers.open", .inferior = "hand.open", .dominant = "CRUSH.open"});
  w.suppressors.push_back({.output = "fingers.close", .inferior = "hand.close", .dominant = "SPREAD.close"});
  w.drives.push_back({.resource = Resource::Fingers, .wires = {"fingers.open", "fingers.close"}});
}

WiringDef handWiring() {
  WiringDef w;
  w.name = "hand";
  w.levels = {{"Grip"}, {"Cradle"}};
  w.boards = {{.name = "grip", .level = "Grip"}, {.name = "cradle", .level = "Cradle"}};
  for (std::string_view wire : {sensor::kFingerBeam, sensor::kWristSwitch, sensor::kTipSwitch,
                                sensor::kForceLo, sensor::kForceHi, sensor::kAbsForceHi}) {
    w.sensors.push_back(sensor::sensorDef(wire));
  }
  for (std::vector<ModuleDef> level : {gripModules(), cradleModules()}) {
    w.modules.insert(w.modules.end(), level.begin(), level.end());
  }
  addFingerArbitration(w, {"CLAW", "GRAB", "DEPOSIT", "EXCESS"});
  return w;
}

}  // namespace herbert::controller::hand
