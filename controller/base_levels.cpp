#include "controller/base_levels.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "controller/behavior_inputs.hpp"
#include "controller/two_wire.hpp"

namespace herbert::controller::base {

namespace {

using body::BaseDrive;
using namespace behavior;
namespace s = sensor;

OutputPortDef translatePort() { return {.name = "translate", .type = ValueType::BaseDrive}; }
OutputPortDef rotatePort() { return {.name = "rotate", .type = ValueType::Rotation}; }

// ---- Swivel (3.6) ---------------------------------------------------------------------------

/// FREEZE and LIMP: "two default behaviors ... which prohibit translation and rotation
/// respectively ... continuously generate the appropriate 'don't change' messages".
ModuleDef freeze() {
  return {.name = "FREEZE",
          .board = "swivel",
          .outputs = {translatePort()},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("translate", BaseDrive::Hold); }};
}

ModuleDef limp() {
  return {.name = "LIMP",
          .board = "swivel",
          .outputs = {rotatePort()},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("rotate", kNoRotation); }};
}

/// The hand out of its parking spot (not AT-HOME): POINT's condition, and Swivel's. Swivel turns
/// the base for the extended arm, to centre a can between the fingers (3.6). A parked hand's IRs,
/// 0.86 m up in front of the body, see walls and door jambs as the robot drives; QUENCH, above
/// every navigation behavior, would lock the base's rotation mid-turn, and TWIST would turn it for
/// a jamb. So both are silent while the hand is parked (chosen: the report does not say, and
/// Swivel acts only on a hand out grasping).
bool handOut(const InputPorts& in) {
  const std::optional<arm_space::Predicates> p = space(in);
  return p && !p->at_home;
}

/// TWIST: "its applicability predicate waits until it is sure that it has seen an object on one
/// side only" (delays of kTwistWait_ns), which "gives the BACK module time to stop the forward
/// advance of the hand". BACK draws the hand back out of the IRs' range, so each IR is
/// remembered for kTwistSeen_ns: waiting for an unbroken sighting, TWIST seldom turned after a
/// BACK (5 of the 21 swivel trials at 1.5" turned, 20 with the memory). "We use the rising edge
/// of the recognition predicate to set the module's mode memory monostable", whose time
/// (kTwistMaxTurn_ns) bounds the turn. It drives the base "so that both sensors see the can"
/// (satisfaction: both on): the left IR, which looks right, alone means the can is to the
/// right, turn right; "if ... the can is lost (seen by neither sensor) the robot stops".
ModuleDef twist() {
  const auto leftOnly = [](const InputPorts& in) { return in.timer("left seen") && !in.timer("right seen"); };
  const auto rightOnly = [](const InputPorts& in) { return in.timer("right seen") && !in.timer("left seen"); };
  return {
      .name = "TWIST",
      .board = "swivel",
      .inputs = {std::string(s::kIrLeft), std::string(s::kIrRight), std::string(s::kHandPosition)},
      .outputs = {rotatePort()},
      .applicable = handOut,
      .mode = ModeMemoryDef{.initiation =
                                [](const InputPorts& in) {
                                  return in.timer("left only") || in.timer("right only");
                                },
                            .satisfaction = bothIrs,
                            .monostable_ns = kTwistMaxTurn_ns,
                            .trigger = Trigger::RisingEdge},
      .timers =
          {{.name = "left seen", .kind = TimerKind::Monostable, .input = irLeft, .preset_ns = kTwistSeen_ns},
           {.name = "right seen", .kind = TimerKind::Monostable, .input = irRight, .preset_ns = kTwistSeen_ns},
           {.name = "left only", .kind = TimerKind::Delay, .input = leftOnly, .preset_ns = kTwistWait_ns},
           {.name = "right only", .kind = TimerKind::Delay, .input = rightOnly, .preset_ns = kTwistWait_ns}},
      .transfer = [](const InputPorts& in, OutputPorts& out) {
        if (irLeft(in)) {
          out.send("rotate", kTurnRight);
        } else if (irRight(in)) {
          out.send("rotate", kTurnLeft);
        } else {
          out.send("rotate", kNoRotation);
        }
      }};
}

/// QUENCH "watches for the direction of asymmetry to change and ... locks the base in place for
/// a while": "a pair of monostables [remember] whether either IR has been on recently. If both
/// IRs have been on recently (not necessarily at the same time) QUENCH steps in", and it "can only
/// be deactivated by a long interval in which neither IR is active": both monostables expired
/// (the satisfaction predicate).
ModuleDef quench() {
  return {.name = "QUENCH",
          .board = "swivel",
          .inputs = {std::string(s::kIrLeft), std::string(s::kIrRight), std::string(s::kHandPosition)},
          .outputs = {rotatePort()},
          .applicable = handOut,
          .mode = ModeMemoryDef{
              .initiation = [](const InputPorts& in) { return in.timer("left") && in.timer("right"); },
              .satisfaction = [](const InputPorts& in) { return !in.timer("left") && !in.timer("right"); },
              .monostable_ns = kQuenchMax_ns},
          .timers = {{.name = "left", .input = irLeft, .preset_ns = kQuenchRecent_ns},
                     {.name = "right", .input = irRight, .preset_ns = kQuenchRecent_ns}},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("rotate", kNoRotation); }};
}

// ---- Seek (4.3) -----------------------------------------------------------------------------

std::optional<CanSighting> sighting(const InputPorts& in) {
  const std::optional<CanSighting> can = in.get<CanSighting>(s::kCanSighting);
  if (!can || !can->seen) return std::nullopt;
  return can;
}

/// ALIGN: "on each scan of the light stripes, ALIGN ... activates the operator whose region
/// includes the object ... This in turn emits a brief rotation pulse"; "the length of each
/// ballistic rotation is determined by the ALIGN module's monostable" (kAlignPulse_ns). One
/// monostable per operator, fired by the arrival of a report in its region.
ModuleDef align(const StriperCalibration& calibration) {
  const auto in_region = [calibration](RotationWires side) {
    return [side, calibration](const InputPorts& in) {
      const std::optional<CanSighting> can = sighting(in);
      const std::optional<RotationWires> turn = can ? alignTable(*can, calibration) : std::nullopt;
      return turn && turn->left == side.left && turn->right == side.right;
    };
  };
  return {
      .name = "ALIGN",
      .board = "seek",
      .inputs = {std::string(s::kCanSighting)},
      .outputs = {rotatePort()},
      .applicable = [](const InputPorts& in) { return in.timer("left") || in.timer("right"); },
      .timers = {{.name = "left",
                  .input = in_region(kTurnLeft),
                  .preset_ns = kAlignPulse_ns,
                  .trigger = Trigger::RisingEdge},
                 {.name = "right",
                  .input = in_region(kTurnRight),
                  .preset_ns = kAlignPulse_ns,
                  .trigger = Trigger::RisingEdge}},
      .transfer = [](const InputPorts& in,
                     OutputPorts& out) { out.send("rotate", in.timer("left") ? kTurnLeft : kTurnRight); }};
}

/// APPROACH "compares the depth of the selected object against the near and far boundaries of
/// the workspace ... to determine whether to drive the robot forward or back" (approachTable),
/// for kApproachPulse_ns after each report that says so.
ModuleDef approach(const StriperCalibration& calibration) {
  const auto says = [calibration](BaseDrive drive) {
    return [drive, calibration](const InputPorts& in) {
      const std::optional<CanSighting> can = sighting(in);
      return can && approachTable(*can, calibration) == drive;
    };
  };
  return {.name = "APPROACH",
          .board = "seek",
          .inputs = {std::string(s::kCanSighting)},
          .outputs = {translatePort()},
          .applicable = [](const InputPorts& in) { return in.timer("advance") || in.timer("retreat"); },
          .timers = {{.name = "advance",
                      .input = says(BaseDrive::Increase),
                      .preset_ns = kApproachPulse_ns,
                      .trigger = Trigger::RisingEdge},
                     {.name = "retreat",
                      .input = says(BaseDrive::Decrease),
                      .preset_ns = kApproachPulse_ns,
                      .trigger = Trigger::RisingEdge}},
          .transfer =
              [](const InputPorts& in, OutputPorts& out) {
                out.send("translate", in.timer("advance") ? BaseDrive::Increase : BaseDrive::Decrease);
              }};
}

/// STARE: "if a can has been spotted recently (within the last two scans), this module grabs
/// control of the base's motors to keep it in the same place" (timer "seen"). "If the robot has
/// continually observed something for long time, STARE gets bored and, for a while, disregards
/// all objects sighted": a delay on "seen" (kStareBoredAfter_ns) fires a "bored" monostable
/// (kStareBoredFor_ns) that closes the gate.
ModuleDef stare() {
  return {.name = "STARE",
          .board = "seek",
          .inputs = {std::string(s::kCanSighting)},
          .outputs = {translatePort(), rotatePort()},
          .applicable = [](const InputPorts& in) { return in.timer("seen") && !in.timer("bored"); },
          .timers = {{.name = "seen",
                      .input = [](const InputPorts& in) { return sighting(in).has_value(); },
                      .preset_ns = kStareRecent_ns},
                     {.name = "staring",
                      .kind = TimerKind::Delay,
                      .input = [](const InputPorts& in) { return in.timer("seen"); },
                      .preset_ns = kStareBoredAfter_ns},
                     {.name = "bored",
                      .input = [](const InputPorts& in) { return in.timer("staring"); },
                      .preset_ns = kStareBoredFor_ns}},
          .transfer =
              [](const InputPorts&, OutputPorts& out) {
                out.send("translate", BaseDrive::Hold);
                out.send("rotate", kNoRotation);
              }};
}

/// TAIL "watches for the hand to be in the parked position with the fingers closed. When this
/// first occurs [rising edge], TAIL directs the robot to ballistically turn around to face the
/// opposite direction" (kTailTurn_ns of turning). The report gives no direction: TAIL turns away
/// from the side where the IR rings see more at the turn's start (timer "wall_left"; left when
/// even, chosen), because the parked hand and its can stand out in front of the body, and a turn
/// toward the wall being followed swept them into it. Once per closure: "it is only on the
/// initial closure that the robot turns around" (5.3), so an arm that leaves home and parks
/// again while LOST holds the fingers shut does not turn the robot once more. The
/// "parked_closed" delay latches (its input reads its own last value) from the first
/// parked-closed run until the fingers open.
ModuleDef tail() {
  const auto parkedClosed = [](const InputPorts& in) {
    return where(in, &arm_space::Predicates::at_home) && fingersClosed(in);
  };
  return {.name = "TAIL",
          .board = "seek",
          .inputs = {std::string(s::kHandPosition), std::string(s::kFingerSeparation), std::string(s::kIrRings)},
          .outputs = {rotatePort()},
          .mode = ModeMemoryDef{.initiation =
                                    [parkedClosed](const InputPorts& in) {
                                      return parkedClosed(in) && !in.timer("parked_closed");
                                    },
                                .monostable_ns = kTailTurn_ns,
                                .trigger = Trigger::RisingEdge},
          .timers = {{.name = "parked_closed",
                      .kind = TimerKind::Delay,
                      .input =
                          [parkedClosed](const InputPorts& in) {
                            return fingersClosed(in) && (in.timer("parked_closed") || parkedClosed(in));
                          },
                      .preset_ns = kTailLatch_ns},
                     {.name = "wall_left",
                      .input =
                          [parkedClosed](const InputPorts& in) {
                            const std::optional<ir_map::Map> map = mergedRing(in);
                            return parkedClosed(in) && !in.timer("parked_closed") && map && ir_map::moreOnLeft(*map);
                          },
                      .preset_ns = kTailTurn_ns,
                      .trigger = Trigger::RisingEdge}},
          .transfer = [](const InputPorts& in, OutputPorts& out) {
            out.send("rotate", in.timer("wall_left") ? kTurnRight : kTurnLeft);
          }};
}

// ---- Lock (4.3) -----------------------------------------------------------------------------

/// TUCK "freezes the arm if the base has advanced or retreated recently" (kTuckRecent_ns after
/// the base_motion wire last said so), because "we do not want the arm to be deployed until the
/// robot has finished aligning itself with the can": while the hand is empty, the base's turns
/// (ALIGN's pulses) count too (base_turn, chosen). Otherwise the arm deploys while ALIGN is still
/// turning toward a can APPROACH ignores for being off the workspace's line, POINT locks the
/// base, and the can is left out of reach. Holding a can (the finger beam broken) there is none
/// to align with, and only advancing or retreating counts, as in the report: at home, where
/// ORIENT and HUG keep turning a base LIMBO holds, "this conflict condition persists
/// indefinitely and eventually releases ... TUCK", and the can is put down (5.3).
ModuleDef tuck() {
  const auto moving = [](const InputPorts& in, std::string_view wire) {
    const std::optional<BaseDrive> motion = in.get<BaseDrive>(wire);
    return motion && *motion != BaseDrive::Hold;
  };
  return {.name = "TUCK",
          .board = "lock",
          .inputs = {std::string(s::kBaseMotion), std::string(s::kBaseTurn), std::string(s::kFingerBeam)},
          .outputs = {{.name = "arm", .type = ValueType::ArmDirection}},
          .mode = ModeMemoryDef{.initiation =
                                    [moving](const InputPorts& in) {
                                      return moving(in, s::kBaseMotion) ||
                                             (moving(in, s::kBaseTurn) && !in.on(s::kFingerBeam));
                                    },
                                .monostable_ns = kTuckRecent_ns},
          .transfer = [](const InputPorts&, OutputPorts& out) { out.send("arm", body::ArmDirection::Stop); }};
}

/// POINT "prohibits any movement of the base unless the robot's hand is at its home location".
ModuleDef point() {
  return {.name = "POINT",
          .board = "lock",
          .inputs = {std::string(s::kHandPosition)},
          .outputs = {translatePort(), rotatePort()},
          .applicable = handOut,
          .transfer =
              [](const InputPorts&, OutputPorts& out) {
                out.send("translate", BaseDrive::Hold);
                out.send("rotate", kNoRotation);
              }};
}

}  // namespace

namespace {
/// The scan line that sees the arm's plane on the can's deflection at the can's disparity: the
/// line through where the posts at the workspace's near and far boundaries show on that
/// deflection, followed to the can's disparity (scan line and disparity both go nearly as one
/// over the depth); the middle deflection's line where the deflection does not see both.
int workspaceLine(const CanSighting& can, const StriperCalibration& calibration) {
  if (can.y >= vision::kDeflections) return calibration.workspace_x;
  const PostSighting& n = calibration.rows[can.y].near_post;
  const PostSighting& f = calibration.rows[can.y].far_post;
  if (n.x < 0 || f.x < 0 || n.disparity == f.disparity) return calibration.workspace_x;
  const double along = static_cast<double>(can.disparity - f.disparity) / (n.disparity - f.disparity);
  return static_cast<int>(std::lround(f.x + along * (n.x - f.x)));
}
}  // namespace

std::optional<RotationWires> alignTable(const CanSighting& can, const StriperCalibration& calibration) {
  if (!can.seen) return std::nullopt;
  const int slice = workspaceLine(can, calibration);
  if (can.x < slice - kAlignDeadZone) return kTurnLeft;
  if (can.x > slice + kAlignDeadZone) return kTurnRight;
  return std::nullopt;
}

std::optional<BaseDrive> approachTable(const CanSighting& can, const StriperCalibration& calibration) {
  if (!can.seen || can.y >= vision::kDeflections || std::abs(can.x - workspaceLine(can, calibration)) > kApproachZone)
    return std::nullopt;
  const WorkspaceRow& row = calibration.rows[can.y];
  if (can.disparity < row.far) return BaseDrive::Increase;
  if (can.disparity > row.near) return BaseDrive::Decrease;
  return std::nullopt;
}

std::vector<ModuleDef> swivelModules() { return {freeze(), limp(), twist(), quench()}; }
std::vector<ModuleDef> seekModules(const StriperCalibration& calibration) {
  return {stare(), align(calibration), approach(calibration), tail()};
}
std::vector<ModuleDef> lockModules() { return {tuck(), point()}; }

}  // namespace herbert::controller::base
