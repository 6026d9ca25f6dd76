#include "controller/navigation.hpp"

#include <string>

#include "controller/behavior_inputs.hpp"
#include "controller/two_wire.hpp"

namespace herbert::controller::navigation {

namespace {

using body::BaseDrive;
using namespace behavior;
namespace s = sensor;

OutputPortDef translatePort() { return {.name = "translate", .type = ValueType::BaseDrive}; }
OutputPortDef rotatePort() { return {.name = "rotate", .type = ValueType::Rotation}; }

TransferFunction translate(BaseDrive drive) {
  return [drive](const InputPorts&, OutputPorts& out) { out.send("translate", drive); };
}

/// A predicate on the IR map that `read` gives (ring or mergedRing), false without a valid
/// ir_rings packet.
template <class F>
Predicate onMap(F test, std::optional<ir_map::Map> (*read)(const InputPorts&) = ring) {
  return [test, read](const InputPorts& in) {
    const std::optional<ir_map::Map> map = read(in);
    return map && test(*map);
  };
}

// ---- Stall (5.2) ----------------------------------------------------------------------------

/// "The TREK module is the primary source of motion commands since it constantly urges the
/// robot to proceed forward."
ModuleDef trek() {
  return {.name = "TREK",
          .board = "stall",
          .outputs = {translatePort()},
          .transfer = translate(BaseDrive::Increase)};
}

/// "The STUCK module will sense that the base is exerting itself yet the robot is not moving
/// [the stall signal] ... it causes the robot to back up for a while" (kStuckBackup_ns).
ModuleDef stuck() {
  return {.name = "STUCK",
          .board = "stall",
          .inputs = {std::string(s::kStalled)},
          .outputs = {translatePort()},
          .mode = ModeMemoryDef{.initiation = [](const InputPorts& in) { return in.on(s::kStalled); },
                                .monostable_ns = kStuckBackup_ns},
          .transfer = translate(BaseDrive::Decrease)};
}

/// "TWIST, which waits for the robot to start backing up [the rising edge of base_motion =
/// Decrease] then turns it briefly to the right" (kStallTwist_ns).
ModuleDef twistNav() {
  return {.name = "TWIST-NAV",
          .board = "stall",
          .inputs = {std::string(s::kBaseMotion)},
          .outputs = {rotatePort()},
          .mode = ModeMemoryDef{.initiation =
                                    [](const InputPorts& in) {
                                      return in.get<BaseDrive>(s::kBaseMotion) == BaseDrive::Decrease;
                                    },
                                .monostable_ns = kStallTwist_ns,
                                .trigger = Trigger::RisingEdge},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("rotate", kTurnRight); }};
}

// ---- Avoid (5.2) ----------------------------------------------------------------------------

/// BLOCK: "the robot cannot pass through an aperture less than 3 IR readings wide. Thus, if either
/// of the forward two sensor positions is blocked, or both of the adjacent sensors are blocked,
/// BLOCK stops the robot."
ModuleDef block() {
  return {.name = "BLOCK",
          .board = "avoid",
          .inputs = {std::string(s::kIrRings)},
          .outputs = {translatePort()},
          .applicable = onMap(ir_map::blocked),
          .transfer = translate(BaseDrive::Hold)};
}

/// VEER: "when VEER notices that there is an obstacle in the front quadrant [the front 4
/// sensors], it swivels the robot toward the nearest freespace" (ir_map::veer's space table).
ModuleDef veer() {
  return {.name = "VEER",
          .board = "avoid",
          .inputs = {std::string(s::kIrRings)},
          .outputs = {rotatePort()},
          .applicable = onMap([](ir_map::Map map) { return ir_map::anyWithin(map, ir_map::kFrontQuadrant); }),
          .transfer = [](const InputPorts& in, OutputPorts& out) {
            out.send("rotate", ir_map::veer(*ring(in)));
          }};
}

// ---- Thigmo (5.2) ---------------------------------------------------------------------------

/// "The LIMBO behavior stops the robot if its infrared sensors detect no objects in the front
/// half of the robot's space."
ModuleDef limbo() {
  return {.name = "LIMBO",
          .board = "thigmo",
          .inputs = {std::string(s::kIrRings)},
          .outputs = {translatePort()},
          .applicable = onMap([](ir_map::Map map) { return !ir_map::anyWithin(map, ir_map::kFrontHalf); }, mergedRing),
          .transfer = translate(BaseDrive::Hold)};
}

/// "RETRACE backs the robot up for a while [kRetrace_ns] if it ever enters an open zone": the
/// rising edge of an empty map.
ModuleDef retrace() {
  return {.name = "RETRACE",
          .board = "thigmo",
          .inputs = {std::string(s::kIrRings)},
          .outputs = {translatePort()},
          .mode = ModeMemoryDef{.initiation = onMap([](ir_map::Map map) { return map == 0; }, mergedRing),
                                .monostable_ns = kRetrace_ns,
                                .trigger = Trigger::RisingEdge},
          .transfer = translate(BaseDrive::Decrease)};
}

/// HUG "turns toward the closest object sensed" by the back 10 sensors, and "only generates
/// commands when there is no object in the front portion of the robot's space" (the front 6).
ModuleDef hug() {
  return {.name = "HUG",
          .board = "thigmo",
          .inputs = {std::string(s::kIrRings)},
          .outputs = {rotatePort()},
          .applicable = onMap([](ir_map::Map map) { return !ir_map::anyWithin(map, ir_map::kFrontPortion) && ir_map::hug(map); }, mergedRing),
          .transfer = [](const InputPorts& in, OutputPorts& out) {
            out.send("rotate", *ir_map::hug(*mergedRing(in)));
          }};
}

// ---- Strategic (5.3) ------------------------------------------------------------------------

/// At a door, on the way home, and off the home heading by more than `tolerance` counts.
Predicate homewardAtDoorOffBy(int tolerance) {
  return [tolerance](const InputPorts& in) {
    const std::optional<int> off = offBy(in, kHomeHeading);
    return atDoor(in) && homeward(in) && off && *off > tolerance;
  };
}

/// "ORIENT ... causes the robot to attempt to align itself with the home vector as it passes
/// through a door"; active at a door on the way home (the fingers closed) while the heading is
/// more than kOrientDeadband off south.
ModuleDef orient() {
  return {.name = "ORIENT",
          .board = "strategic",
          .inputs = {std::string(s::kIrRings), std::string(s::kCompass), std::string(s::kFingerSeparation)},
          .outputs = {rotatePort()},
          .applicable = homewardAtDoorOffBy(kOrientDeadband),
          .transfer = [](const InputPorts& in, OutputPorts& out) {
            const int error = headingError(*in.get<Heading>(s::kCompass), kHomeHeading);
            out.send("rotate", error > 0 ? kTurnRight : kTurnLeft);
          }};
}

/// "BALK prevents the robot from moving unless it is roughly in line with the home vector"
/// (+/-30 degrees), at a door on the way home.
ModuleDef balk() {
  return {.name = "BALK",
          .board = "strategic",
          .inputs = {std::string(s::kIrRings), std::string(s::kCompass), std::string(s::kFingerSeparation)},
          .outputs = {translatePort()},
          .applicable = homewardAtDoorOffBy(kBalkTolerance),
          .transfer = translate(BaseDrive::Hold)};
}

/// LOST: "every time the robot approaches a door the LOST behavior checks whether the robot has
/// come from the direction of home" (heading within +/-55 degrees of north, away from home).
/// "If the robot has approached a door from the wrong direction, the LOST module forces the hand
/// to close for a length of time" (kLostHold_ns), which "prompts TAIL to turn the robot around,
/// and enables ORIENT and BALK"; "at each door on the way home, the monostable inside LOST is
/// reset [retriggered] and the hand remains closed". A robot "approaches" a door while it
/// advances (base_motion): halted by LIMBO at home, within sight of the home door's jambs, it
/// approaches none, so once the hold has run out DEPOSIT can open the hand (5.3).
ModuleDef lost() {
  return {.name = "LOST",
          .board = "strategic",
          .inputs = {std::string(s::kIrRings), std::string(s::kCompass), std::string(s::kBaseMotion)},
          .outputs = {{.name = "fingers", .type = ValueType::Fingers}},
          .mode = ModeMemoryDef{.initiation =
                                    [](const InputPorts& in) {
                                      const std::optional<int> off =
                                          offBy(in, kHomeHeading + kCompassCounts / 2);
                                      return atDoor(in) && in.get<BaseDrive>(s::kBaseMotion) == BaseDrive::Increase &&
                                             off && *off > kLostTolerance;
                                    },
                                .monostable_ns = kLostHold_ns},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("fingers", kFingersClose); }};
}

}  // namespace

std::vector<ModuleDef> stallModules() { return {trek(), stuck(), twistNav()}; }
std::vector<ModuleDef> avoidModules() { return {block(), veer()}; }
std::vector<ModuleDef> thigmoModules() { return {limbo(), retrace(), hug()}; }
std::vector<ModuleDef> strategicModules() { return {orient(), balk(), lost()}; }

}  // namespace herbert::controller::navigation
