#pragma once
// The body interface: the only way commands reach Herbert's hardware and readings leave it.
// Plain structs, no Bullet, no files: the controller (controller/) and scripted scenarios
// both speak it, and it could as well drive a replay or a real robot.
// Units are SI and appear in the field names.

#include <array>
#include <cstdint>

namespace herbert::body {

/// One of the three values a base resource takes (report 3.6: "increase, decrease, or don't
/// change"). For translation Increase drives forward; for rotation Increase turns left
/// (counter-clockwise seen from above). Hold stops that degree of freedom.
enum class BaseDrive : std::int8_t { Decrease = -1, Hold = 0, Increase = 1 };

/// The 10 relative directions of figure 3-10 in the arm's vertical plane (x out from the body,
/// z up), plus Stop. The report's figure is not reproduced in text; the set is read off the
/// behaviors that use it (3.4, 3.5): straight up (OVER, BOUNCE), down (DESCEND), out (EXTEND),
/// in (HOIST), the four diagonals (HOME, ENGARDE, BACK = InDown, UNCRASH = InUp), and the two
/// shallow ones: OutSlightlyDown (SURFACE) and DownSlightlyOut (DIAGONAL).
enum class ArmDirection : std::uint8_t {
  Stop,
  Up,
  Down,
  Out,
  In,
  OutUp,
  OutDown,
  InUp,
  InDown,
  OutSlightlyDown,
  DownSlightlyOut,
};
inline constexpr int kArmDirectionCount = 10;  ///< not counting Stop

/// The finger bundle's two wires (3.3): open only = draw apart, close only = squeeze,
/// both = stay put, neither = don't care (the servo holds its setpoint).
struct FingerWires {
  bool open = false;
  bool close = false;
};

/// Everything the brain can ask of the body in one tick.
struct ActuatorCommands {
  BaseDrive translate = BaseDrive::Hold;
  BaseDrive rotate = BaseDrive::Hold;
  ArmDirection arm = ArmDirection::Stop;  ///< turned into joint rates by the mutant
  FingerWires fingers;
};

/// The arm "mutant" board's outputs (3.1), reported at 14.3 Hz.
struct ArmReadout {
  double hand_x_m = 0.0;  ///< fingertip centre, horizontally out from the body's front edge
  double hand_z_m = 0.0;  ///< fingertip height above the floor
  double finger_separation_m = 0.0;
  double finger_force_n = 0.0;  ///< squeezing force, positive closing (quantized by sensors/)
  double shoulder_error_rad = 0.0;  ///< servo setpoint minus angle
  double elbow_error_rad = 0.0;
  double finger_error_m = 0.0;
};

/// The base's own readings: wheel odometry and the stall signal (5.1).
struct BaseReadout {
  double odometer_m = 0.0;      ///< signed distance driven by the wheels
  double heading_enc_rad = 0.0; ///< steering encoder: accumulated turn of the wheels
  bool stalled = false;         ///< the drive is exerting itself yet the body is not moving
};

// ---- Sensor readings (sensors/, issue 3) ---------------------------------------------------
// Each reading says when it was taken (simulated time) and whether it is to be believed.

/// How far a reading can be trusted (after ArduPilot's range finders, style.md 6).
enum class SensorStatus : std::uint8_t {
  NoData,   ///< never sampled yet
  Good,
  Dead,     ///< the sensor is broken (a scenario fault): its bits stay 0
  Blocked,  ///< something of the robot's own covers it (a scenario fault): its bits stay 0
};

/// One IR proximity sensor of a ring (5.1): the returned intensity passed through 3
/// log-spaced thresholds gives a bin 0..3; `detected` is the outermost threshold (bin >= 1),
/// the only one the controller uses.
struct IrSensorReading {
  SensorStatus status = SensorStatus::NoData;
  std::uint8_t bin = 0;   ///< 0 nothing, 1 far, 2 near, 3 very near
  bool detected = false;  ///< bin >= 1
};

inline constexpr int kBottomRingSize = 16;  ///< 5.1: 16 below the processor panels
inline constexpr int kTopRingSize = 14;     ///< 5.1 (figure 5-3 plots 14 of the top ring)

/// A whole ring, sensor i at index i (ir_bottom_00.., ir_top_00..: counter-clockwise from
/// just left of straight ahead, seen from above).
template <int N>
struct IrRingReading {
  double time_s = 0.0;
  std::array<IrSensorReading, N> sensors{};
};
using BottomRingReading = IrRingReading<kBottomRingSize>;
using TopRingReading = IrRingReading<kTopRingSize>;

/// The hand's sensors, all at 9.8 Hz (3.2, figure 3-4).
struct HandReading {
  double time_s = 0.0;
  SensorStatus status = SensorStatus::NoData;
  bool finger_beam_broken = false;  ///< something between the jaws about 1" up from the tips
  /// Tip switches: left front, left back, right front, right back (about 5 oz, 1.4 N, each).
  std::array<bool, 4> tip_switches{};
  bool tip_switch_any = false;      ///< the four ORed, as the controller uses them
  bool wrist_switch = false;        ///< the finger assembly rocked back on its pivot
  bool crossed_ir_left = false;     ///< the emitter at the hand's left edge sees something
  bool crossed_ir_right = false;
};

/// Coarse regions of the signed finger force (figure 3-7; positive squeezing).
struct FingerForceRegions {
  bool force_hi = false;      ///< squeezing noticeably
  bool force_lo = false;      ///< pushing apart noticeably
  bool abs_force_hi = false;  ///< either sign dangerously high
};

/// The mutant's outputs at 14.3 Hz (3.1): the raw ArmReadout plus the force quantized.
struct ArmReading {
  double time_s = 0.0;
  SensorStatus status = SensorStatus::NoData;
  ArmReadout raw;
  FingerForceRegions force;
};

/// The base's odometry and stall signal, sampled at the base sensor rate.
struct BaseReading {
  double time_s = 0.0;
  SensorStatus status = SensorStatus::NoData;
  BaseReadout raw;
};

/// The flux-gate compass (5.1): the robot's heading clockwise from perceived magnetic north,
/// quantized to its output counts.
struct CompassReading {
  double time_s = 0.0;
  SensorStatus status = SensorStatus::NoData;
  double heading_from_north_rad = 0.0;  ///< 0 facing north, pi/2 facing east; 0..2 pi
  int heading_counts = 0;               ///< the same, as the output word: 0..counts-1
};

/// The latest reading of every sensor.
struct SensorReadings {
  BottomRingReading ir_bottom;
  TopRingReading ir_top;
  HandReading hand;
  ArmReading arm;
  BaseReading base;
  CompassReading compass;
};

}  // namespace herbert::body
