#pragma once
// The body interface: the only way commands reach Herbert's hardware and readings leave it.
// Plain structs, no Bullet, no files: the controller (controller/) and scripted scenarios
// both speak it, and it could as well drive a replay or a real robot.
// Units are SI and appear in the field names.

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

}  // namespace herbert::body
