#include "controller/arm_levels.hpp"

#include <string>

#include "controller/behavior_inputs.hpp"

namespace herbert::controller::arm {

namespace {

using body::ArmDirection;
using namespace behavior;
namespace s = sensor;

OutputPortDef armPort() { return {.name = "arm", .type = ValueType::ArmDirection}; }

/// A transfer function that always sends `direction`: "when active, the associated module
/// continuously generates this command" (3.4).
TransferFunction move(ArmDirection direction) {
  return [direction](const InputPorts&, OutputPorts& out) { out.send("arm", direction); };
}

/// The module `name` on `board` reading `inputs`, with `transfer` on its "arm" port.
ModuleDef armModule(std::string name, std::string board, std::vector<std::string> inputs,
                    TransferFunction transfer) {
  return {.name = std::move(name),
          .board = std::move(board),
          .inputs = std::move(inputs),
          .outputs = {armPort()},
          .transfer = std::move(transfer)};
}

// ---- Local (3.4) ----------------------------------------------------------------------------

/// "Normally, the EGYPT module freezes the arm in whatever awkward angular configuration it
/// happens to be in at the time": the zero velocity default.
ModuleDef egypt() { return armModule("EGYPT", "local", {}, move(ArmDirection::Stop)); }

/// "When only one of the two IR sensors is active, this module briefly drives the hand backward
/// and down": the rising edge of a one-sided pattern starts a kBackPulse_ns monostable.
ModuleDef back() {
  ModuleDef m = armModule("BACK", "local", {std::string(s::kIrLeft), std::string(s::kIrRight)},
                          move(ArmDirection::InDown));
  m.mode =
      ModeMemoryDef{.initiation = oneIrOnly, .monostable_ns = kBackPulse_ns, .trigger = Trigger::RisingEdge};
  return m;
}

/// "If the IR sensors have seen something recently, EXTEND drives the arm straight forward";
/// its triggering condition is OVER's (both IRs), and its monostable moves the hand "a distance
/// equivalent to the farthest sensor range" (kExtendMonostable_ns).
ModuleDef extend() {
  ModuleDef m = armModule("EXTEND", "local", {std::string(s::kIrLeft), std::string(s::kIrRight)},
                          move(ArmDirection::Out));
  m.mode = ModeMemoryDef{.initiation = bothIrs, .monostable_ns = kExtendMonostable_ns};
  return m;
}

/// "When both of the front IRs simultaneously detect something, OVER raises the hand to clear
/// the hurdle."
ModuleDef over() {
  ModuleDef m =
      armModule("OVER", "local", {std::string(s::kIrLeft), std::string(s::kIrRight)}, move(ArmDirection::Up));
  m.applicable = bothIrs;
  return m;
}

/// "If the module sees either a rising or falling (for the deposit phase) edge [of the finger
/// beam] it locks the arm in the current configuration for several seconds" (kStopFreeze_ns).
ModuleDef stop() {
  ModuleDef m = armModule("STOP", "local", {std::string(s::kFingerBeam)}, move(ArmDirection::Stop));
  m.mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.on(s::kFingerBeam); },
                         .monostable_ns = kStopFreeze_ns,
                         .trigger = Trigger::AnyEdge};
  return m;
}

// ---- Skim (3.4) -----------------------------------------------------------------------------

/// Beyond the inner edge of the workspace, where the Skim level explores (chosen: the report
/// gives DESCEND no applicability; without one it would drive the parked hand into the floor
/// before ENGARDE deploys it, and fight HOIST's retraction past the inner edge).
bool pastInnerEdge(const InputPorts& in) {
  const std::optional<arm_space::Predicates> p = space(in);
  return p && !p->behind_space;
}

/// "DESCEND ... simply drives the hand straight down in order to find a surface to explore."
ModuleDef descend() {
  ModuleDef m = armModule("DESCEND", "skim", {std::string(s::kHandPosition)}, move(ArmDirection::Down));
  m.applicable = pastInnerEdge;
  return m;
}

/// "If the robot is already grasping an object ... DIAGONAL gives the hand a slight bit of
/// forward velocity in addition to the primary downward component", matched to the workspace's
/// diagonal, so the wrist rolls and the can is put down instead of spiked.
ModuleDef diagonal() {
  ModuleDef m = armModule("DIAGONAL", "skim", {std::string(s::kFingerBeam), std::string(s::kHandPosition)},
                          move(ArmDirection::DownSlightlyOut));
  m.applicable = [](const InputPorts& in) { return in.on(s::kFingerBeam) && pastInnerEdge(in); };
  return m;
}

/// "When any of the tactile sensors have been activated, this module directs the hand to go
/// forward and slightly down for a while" (kSurfaceMonostable_ns), after BOUNCE's recoil.
ModuleDef surface() {
  ModuleDef m = armModule("SURFACE", "skim", {std::string(s::kTipSwitch), std::string(s::kWristSwitch)},
                          move(ArmDirection::OutSlightlyDown));
  m.mode = ModeMemoryDef{
      .initiation = [](const InputPorts& in) { return in.on(s::kTipSwitch) || in.on(s::kWristSwitch); },
      .monostable_ns = kSurfaceMonostable_ns};
  return m;
}

/// BOUNCE forces "the hand to recoil if either of the tip switches has been activated", and
/// stays active a short while after (kBounceMonostable_ns: about 1/2" of rise).
ModuleDef bounce() {
  ModuleDef m = armModule("BOUNCE", "skim", {std::string(s::kTipSwitch)}, move(ArmDirection::Up));
  m.mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.on(s::kTipSwitch); },
                         .monostable_ns = kBounceMonostable_ns};
  return m;
}

/// UNCRASH "detects when the hand has run forward into something by looking for situations in
/// which the wrist senses a force but the fingers do not", and makes the hand "simultaneously
/// back away from the obstacle and ... rise"; like BOUNCE it goes on a little after
/// (kUncrashMonostable_ns). A crash begins with the wrist switch closing while the tips feel
/// nothing (timer "closing"), and lasts while that holds (timer "crash", latched by its own last
/// value). When the tips press on a table the wrist closes with them, and the finger assembly,
/// rocked back several degrees, swings onto its stop a moment after the tips have lifted: a
/// wrist still closed then is not the hand running into something.
ModuleDef uncrash() {
  ModuleDef m = armModule("UNCRASH", "skim", {std::string(s::kWristSwitch), std::string(s::kTipSwitch)},
                          move(ArmDirection::InUp));
  const auto crashing = [](const InputPorts& in) {
    return in.on(s::kWristSwitch) && !in.on(s::kTipSwitch) && (in.timer("closing") || in.timer("crash"));
  };
  m.timers = {{.name = "closing",
               .input = [](const InputPorts& in) { return in.on(s::kWristSwitch); },
               .preset_ns = kUncrashOnset_ns,
               .trigger = Trigger::RisingEdge},
              {.name = "crash", .input = crashing, .preset_ns = kUncrashLatch_ns}};
  m.mode = ModeMemoryDef{.initiation = crashing, .monostable_ns = kUncrashMonostable_ns};
  return m;
}

// ---- Park (3.5) -----------------------------------------------------------------------------

/// The diagonal that reduces the hand's offset from home, from ABOVE-HOME and BEYOND-HOME;
/// at home, stay ("holds it at home for the remainder of the allotted time").
ArmDirection towardHome(const arm_space::Predicates& p) {
  if (p.at_home) return ArmDirection::Stop;
  if (p.above_home) return p.beyond_home ? ArmDirection::InDown : ArmDirection::OutDown;
  return p.beyond_home ? ArmDirection::InUp : ArmDirection::OutUp;
}

/// HOME's and HOIST's trigger: the hand "stops at a non-home location" (3.5). A stop is the motion
/// predicate turning true, caught by the timer "stopped" (stoppedTimer): a level would do for a
/// hand that stops, but the predicate is refreshed only every 5 s, and a hand just leaving the
/// AT-HOME square after a long park still reads "still" for up to 5 s; that would pull every
/// deployment back home.
TimerDef stoppedTimer() {
  return {.name = "stopped",
          .input = [](const InputPorts& in) { return in.on(s::kArmStill); },
          .preset_ns = kStopNews_ns,
          .trigger = Trigger::RisingEdge};
}

bool stoppedAwayFromHome(const InputPorts& in) {
  const std::optional<arm_space::Predicates> p = space(in);
  return in.timer("stopped") && p && !p->at_home;
}

/// ENGARDE "controls the deployment of the arm after it has been parked awhile": a delay on
/// IN-YARD (kEngardeParked_ns) sets its mode memory. It goes "diagonally upward until it achieves
/// sufficient height [ABOVE-SPACE] and then ... straight outward", and "only stops when it
/// reaches the further of the two inner workspace boundaries" (IN-SPACE: its applicability).
/// "The module has a short refractory period", so DESCEND crossing back over the boundary
/// does not bring it straight back.
ModuleDef engarde() {
  ModuleDef m = armModule(
      "ENGARDE", "park", {std::string(s::kHandPosition)}, [](const InputPorts& in, OutputPorts& out) {
        out.send("arm",
                 where(in, &arm_space::Predicates::above_space) ? ArmDirection::Out : ArmDirection::OutUp);
      });
  m.timers = {{.name = "parked",
               .kind = TimerKind::Delay,
               .input = [](const InputPorts& in) { return where(in, &arm_space::Predicates::in_yard); },
               .preset_ns = kEngardeParked_ns}};
  m.applicable = [](const InputPorts& in) {
    const std::optional<arm_space::Predicates> p = space(in);
    return p && !p->in_space;
  };
  m.mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.timer("parked"); },
                         .monostable_ns = kEngardeDeploy_ns};
  m.refractory_ns = kEngardeRefractory_ns;
  return m;
}

/// HOME triggers "whenever the hand stops at a non-home location" (the motion predicate), moves
/// "on one of the four main diagonals to reduce its relative offset from home", and gives up after
/// "about a minute". Quirk kept: "we did not incorporate a satisfaction clause", so the monostable
/// is never reset early and a hand that arrives holds at home for the rest of the minute. One stop
/// is one try: a hand stuck away from home is abandoned after the minute.
ModuleDef home() {
  ModuleDef m = armModule("HOME", "park", {std::string(s::kArmStill), std::string(s::kHandPosition)},
                          [](const InputPorts& in, OutputPorts& out) {
                            const std::optional<arm_space::Predicates> p = space(in);
                            out.send("arm", p ? towardHome(*p) : ArmDirection::Stop);
                          });
  m.timers = {stoppedTimer()};
  m.mode = ModeMemoryDef{
      .initiation = stoppedAwayFromHome, .monostable_ns = kHomeTimeout_ns, .trigger = Trigger::RisingEdge};
  return m;
}

// ---- Path (3.5) -----------------------------------------------------------------------------

/// HOIST "is activated by essentially the same environmental conditions as HOME", and "first
/// lifts the can almost to the top of the workspace [ABOVE-SPACE] ..., then brings it straight
/// back to the innermost edge" (BEHIND-SPACE). "Once the hand leaves the workspace HOIST no
/// longer generates any outputs and allows HOME to finish."
ModuleDef hoist() {
  ModuleDef m = armModule(
      "HOIST", "path", {std::string(s::kArmStill), std::string(s::kHandPosition)},
      [](const InputPorts& in, OutputPorts& out) {
        out.send("arm", where(in, &arm_space::Predicates::above_space) ? ArmDirection::In : ArmDirection::Up);
      });
  m.applicable = [](const InputPorts& in) {
    const std::optional<arm_space::Predicates> p = space(in);
    return p && !p->behind_space && !p->beyond_space;
  };
  m.timers = {stoppedTimer()};
  m.mode = ModeMemoryDef{
      .initiation = stoppedAwayFromHome, .monostable_ns = kHomeTimeout_ns, .trigger = Trigger::RisingEdge};
  return m;
}

/// EDGE "stops the hand (and hence causes retraction) whenever the hand goes beyond the far edge
/// of the inscribed rectangular workspace", which also keeps the elbow up.
ModuleDef edge() {
  ModuleDef m = armModule("EDGE", "path", {std::string(s::kHandPosition)}, move(ArmDirection::Stop));
  m.applicable = [](const InputPorts& in) { return where(in, &arm_space::Predicates::beyond_space); };
  return m;
}

}  // namespace

std::vector<ModuleDef> localModules() { return {egypt(), back(), extend(), over(), stop()}; }
std::vector<ModuleDef> skimModules() { return {descend(), diagonal(), surface(), bounce(), uncrash()}; }
std::vector<ModuleDef> parkModules() { return {engarde(), home()}; }
std::vector<ModuleDef> pathModules() { return {hoist(), edge()}; }

}  // namespace herbert::controller::arm
