#include "controller/hand.hpp"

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

void addHand(WiringDef& w) {
  w.levels.push_back({"Grip"});
  w.levels.push_back({"Cradle"});
  w.boards.push_back({.name = "grip", .level = "Grip"});
  w.boards.push_back({.name = "cradle", .level = "Cradle"});
  for (const char* wire :
       {"finger_beam", "wrist_switch", "tip_switch", "force_lo", "force_hi", "abs_force_hi"}) {
    w.sensors.push_back({.wire = wire, .type = ValueType::Bool, .stale_ns = kSensorStale_ns});
  }
  w.modules.insert(w.modules.end(), {claw(), grab(), deposit(), excess(), crush(), spread()});
  // Figure 3-6, lowest priority first: each module's stream comes into the side of a suppressor.
  w.suppressors.push_back({.output = "hand.grab", .inferior = "CLAW.fingers", .dominant = "GRAB.fingers"});
  w.suppressors.push_back({.output = "hand.deposit", .inferior = "hand.grab", .dominant = "DEPOSIT.fingers"});
  w.suppressors.push_back(
      {.output = "hand.excess", .inferior = "hand.deposit", .dominant = "EXCESS.fingers"});
  w.splits.push_back({.bundle = "hand.excess", .first = "hand.open", .second = "hand.close"});
  w.suppressors.push_back({.output = "fingers.open", .inferior = "hand.open", .dominant = "CRUSH.open"});
  w.suppressors.push_back({.output = "fingers.close", .inferior = "hand.close", .dominant = "SPREAD.close"});
  w.drives.push_back({.resource = Resource::Fingers, .wires = {"fingers.open", "fingers.close"}});
}

WiringDef handWiring() {
  WiringDef w;
  w.name = "hand";
  addHand(w);
  return w;
}

}  // namespace herbert::controller::hand
