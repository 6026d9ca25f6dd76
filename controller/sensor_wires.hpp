#pragma once
// The controller's sensor input wires, as Herbert's boards saw them (report 3.2, 3.5, 4.2, 5.1):
// each wire's name, value type, rate and which of the report's sensors it stands for, so that an
// adapter from the simulator's body::SensorReadings can post them. Every wire is declared here
// once; the levels read them by these names.
//
// The adapter posts one packet per sensor sample. A packet counts until the next one or until it
// is older than the wire's staleness (a little over two sample periods), so a sensor that stops
// reporting reads as "no data", which every behavior treats as "nothing sensed".

#include <array>
#include <string_view>

#include "controller/time.hpp"
#include "controller/value.hpp"
#include "controller/wiring.hpp"

namespace herbert::controller::sensor {

/// One sensor wire.
struct SensorWire {
  std::string_view name;
  ValueType type = ValueType::Bool;
  double rate_hz = 0.0;  ///< the report's update rate ("chosen" in stands_for where it gives none)
  TimeNs stale_ns = 0;   ///< the wire's staleness
  std::string_view stands_for;
};

// ---- names ----------------------------------------------------------------------------------
inline constexpr std::string_view kFingerBeam = "finger_beam";
inline constexpr std::string_view kTipSwitch = "tip_switch";
inline constexpr std::string_view kWristSwitch = "wrist_switch";
inline constexpr std::string_view kIrLeft = "hand_ir_left";
inline constexpr std::string_view kIrRight = "hand_ir_right";
inline constexpr std::string_view kForceLo = "force_lo";
inline constexpr std::string_view kForceHi = "force_hi";
inline constexpr std::string_view kAbsForceHi = "abs_force_hi";
inline constexpr std::string_view kHandPosition = "hand_position";
inline constexpr std::string_view kFingerSeparation = "finger_separation";
inline constexpr std::string_view kArmStill = "arm_still";
inline constexpr std::string_view kIrRings = "ir_rings";
inline constexpr std::string_view kStalled = "stalled";
inline constexpr std::string_view kBaseMotion = "base_motion";
inline constexpr std::string_view kBaseTurn = "base_turn";
inline constexpr std::string_view kCompass = "compass";
inline constexpr std::string_view kCanSighting = "can_sighting";

// ---- rates ----------------------------------------------------------------------------------
/// "All of which are updated at a rate of 9.8 Hz" (3.2).
inline constexpr double kHandRate_hz = 9.8;
inline constexpr TimeNs kHandStale_ns = milliseconds(250);
/// The arm mutant's outputs at 14.3 Hz (3.1).
inline constexpr double kMutantRate_hz = 14.3;
inline constexpr TimeNs kMutantStale_ns = milliseconds(150);
/// The motion predicate "is updated every 5 seconds or so" (3.5): true if the hand moved less
/// than 1/2" over the last interval.
inline constexpr TimeNs kMotionInterval_ns = milliseconds(5000);
inline constexpr double kMotionThreshold_m = 0.5 * 0.0254;
inline constexpr TimeNs kMotionStale_ns = milliseconds(6000);
/// The body IR rings, the stall signal, the base's motion and the compass: the report gives no
/// rates (the compass "takes about a tenth of a second to settle", 5.1). Chosen 10 Hz, a board's
/// packet rate.
inline constexpr double kBodyRate_hz = 10.0;
inline constexpr TimeNs kBodyStale_ns = milliseconds(250);
/// The LOVP report, "about one range image per second" (4.1: a full sweep takes 1.1 s). Its
/// packet is news: it counts for 250 ms (chosen, two or three board runs), so that a module can
/// act once per scan; modules that need "recently" keep their own monostables.
inline constexpr double kLovpRate_hz = 1.0 / 1.1;
inline constexpr TimeNs kLovpStale_ns = milliseconds(250);

/// Every sensor wire, with what it stands for.
inline constexpr std::array<SensorWire, 17> kSensorWires = {{
    {kFingerBeam, ValueType::Bool, kHandRate_hz, kHandStale_ns,
     "3.2: the IR beam across the back edge of the fingers, about 1\" up from the tips, is broken "
     "(body::HandReading::finger_beam_broken)"},
    {kTipSwitch, ValueType::Bool, kHandRate_hz, kHandStale_ns,
     "3.2: any of the 4 fingertip switches (about 5 oz each), ORed (HandReading::tip_switch_any)"},
    {kWristSwitch, ValueType::Bool, kHandRate_hz, kHandStale_ns,
     "3.2: the finger assembly rocked back on its front pivot, over 3 oz-in or a significant "
     "upward force on the tips (HandReading::wrist_switch)"},
    {kIrLeft, ValueType::Bool, kHandRate_hz, kHandStale_ns,
     "3.2: the crossed proximity IR at the hand's left edge, angled 45 deg inward (so it sees to "
     "the right) and 30 deg down, thresholded at 4\" (HandReading::crossed_ir_left)"},
    {kIrRight, ValueType::Bool, kHandRate_hz, kHandStale_ns,
     "3.2: the crossed IR at the hand's right edge, which sees to the left "
     "(HandReading::crossed_ir_right)"},
    {kForceLo, ValueType::Bool, kMutantRate_hz, kMutantStale_ns,
     "3.3, figure 3-7: FORCE-LO, the fingers push apart noticeably (ArmReading::force.force_lo)"},
    {kForceHi, ValueType::Bool, kMutantRate_hz, kMutantStale_ns,
     "3.3, figure 3-7: FORCE-HI, the fingers squeeze noticeably (ArmReading::force.force_hi)"},
    {kAbsForceHi, ValueType::Bool, kMutantRate_hz, kMutantStale_ns,
     "3.3, figure 3-7: ABS-FORCE-HI, either sign dangerously high (ArmReading::force.abs_force_hi)"},
    {kHandPosition, ValueType::HandPosition, kMutantRate_hz, kMutantStale_ns,
     "3.1, 3.5: the mutant's hand x-z from the joint angles (ArmReadout::hand_x_m, hand_z_m); the "
     "8 position predicates of figure 3-11 are computed from it (arm_space.hpp)"},
    {kFingerSeparation, ValueType::Length, kMutantRate_hz, kMutantStale_ns,
     "3.1, 5.3: finger separation from the finger servo (ArmReadout::finger_separation_m)"},
    {kArmStill, ValueType::Bool, 1.0 / 5.0, kMotionStale_ns,
     "3.5: the motion predicate, posted every 5 s: the hand moved less than 1/2\" since the last "
     "posting (from successive hand x-z)"},
    {kIrRings, ValueType::IrRings, kBodyRate_hz, kBodyStale_ns,
     "5.1: the outermost threshold bit of the 16 bottom and 14 top body IRs (IrSensorReading::"
     "detected; a dead or blocked sensor posts 0); rate chosen"},
    {kStalled, ValueType::Bool, kBodyRate_hz, kBodyStale_ns,
     "5.1: the base exerts itself yet does not move (BaseReadout::stalled); rate chosen"},
    {kBaseMotion, ValueType::BaseDrive, kBodyRate_hz, kBodyStale_ns,
     "3.6, 4.3: the base's translation from its wheel encoder: Increase = advancing, Decrease = "
     "backing up, Hold = still (sign of the odometer's change over one period, 1 cm deadband: "
     "chosen); rate chosen"},
    {kBaseTurn, ValueType::BaseDrive, kBodyRate_hz, kBodyStale_ns,
     "4.3: the base's rotation from its steering encoder: Increase = turning left, Decrease = "
     "right, Hold = still (sign of the encoder's change over one period, 1 degree deadband: "
     "chosen); rate chosen"},
    {kCompass, ValueType::Heading, kBodyRate_hz, kBodyStale_ns,
     "5.1: the flux-gate compass, 256 counts clockwise from perceived north "
     "(CompassReading::heading_counts); rate chosen"},
    {kCanSighting, ValueType::CanSighting, kLovpRate_hz, kLovpStale_ns,
     "4.2: the LOVP chain's report once per range image: no can, or the chosen can's bottom x, "
     "y and mean raw disparity"},
}};

/// The SensorDef of wire `name`. Throws std::invalid_argument for a name not in kSensorWires.
SensorDef sensorDef(std::string_view name);

/// Declares every wire of kSensorWires in `wiring`.
void addSensors(WiringDef& wiring);

}  // namespace herbert::controller::sensor
