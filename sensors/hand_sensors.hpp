#pragma once
// The sensors on Herbert's hand, all read at 9.8 Hz (report 3.2, figure 3-4):
//   finger beam   an IR beam across the back edge of the jaws about 1" above the tips, broken
//                 by anything between them (a ray along the finger_beam frame's +x, jaw to jaw);
//   tip switches  two per fingertip, 3/8" across, about 5 oz (1.4 N) to close: the normal force
//                 of Bullet's contact points near each switch;
//   wrist switch  the finger assembly rocks back on its sprung front-edge pivot (wrist_pivot)
//                 at a backward torque over 3 oz-in (0.021 N m; sim/herbert_hardware.cpp holds
//                 the spring), or under an upward push on the tips: it closes at a small
//                 deflection of that joint;
//   crossed IRs   two thresholded proximity sensors at the leading edge, 45 degrees in and
//                 30 degrees down (hand_ir_left/right frames), tuned down to about 4" (0.10 m);
//                 can tops are specular (figure 3-5).

#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <vector>

#include "sensors/ir_beam.hpp"
#include "sensors/sensor_faults.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"

class btCollisionWorld;
class btDispatcher;

namespace herbert::robot {
class RobotBody;
}

namespace herbert::sensors {

struct HandSensorsDef {
  double rate_hz = 9.8;                        ///< 3.2
  double tip_trip_force_n = 5.0 * 0.278;       ///< 3.2: "about 5 ounces" (1.39 N)
  /// Contacts within this distance of a switch's centre press it (chosen: a 3/8" switch under
  /// the corner of a 2" x 1/2" fingertip).
  double tip_reach_m = 0.015;
  /// The wrist switch closes once the pivot has rocked this far off its stop (chosen: 0.35
  /// degree, half as much again as the damped pivot wanders at rest or with the arm at full
  /// speed; against the 0.5 N m/rad spring and the assembly's own weight that travel costs
  /// 0.004 N m beyond the 0.021 N m at which the pivot lifts off, 3.2).
  double wrist_trip_rad = 0.35 * std::numbers::pi / 180.0;
  /// Crossed IRs: range for the white reference sheet square on (3.2: "tuned down to 4 inches").
  double crossed_ir_range_m = 4.0 * 0.0254;
  double crossed_ir_noise = 0.05;             ///< per-sample intensity noise (chosen: 5%)
  /// Crossed IR cone: 6 degrees half-width ("a tight cone", chosen); its specular lobe is broad
  /// (chosen: 60 degrees), because "the whole curved outer surface [of a can] contributes to
  /// the reflected signal" (3.2): a can's side, met 30 degrees off square by the tilted beam,
  /// is seen out to 85 mm, while its top, 60 degrees off square, only within 40 mm.
  IrBeamDef crossed_ir_beam{0.105, 0.3, 1.05, 0.26, 4.0};
  /// The finger beam stops this short of each jaw's face (chosen: the emitter and detector
  /// sit in the jaws' rubber tubes).
  double finger_beam_inset_m = 0.003;
  /// The beam's detector has hysteresis (chosen: 2 mm; the report gives no circuit): once
  /// broken, the beam reads clear only when nothing lies within this distance of it. STOP
  /// freezes the hand as the beam breaks, so a grasped can's near side sits at the beam, a
  /// millimetre or two inside it; without this, the simulated grip's sub-millimetre creep (a
  /// degree of rocking) let it read clear in mid-carry and GRAB open the hand.
  double finger_beam_hysteresis_m = 0.002;
};

/// Fingertip heights above the table of figure 3-5's three panels (chosen: the report gives
/// none, only that the side fields "cross over the centerline when the hand is about 1 inch
/// off the surface of the table", 3.6): 1/4" and 1", where they overlap on the centreline,
/// and 2", this hand's crossover (models/tools/herbert_dims.py says why it is not 1").
inline constexpr std::array<double, 3> kFigure3_5Heights_m{0.25 * 0.0254, 1.0 * 0.0254, 2.0 * 0.0254};

/// The crossed IRs alone, for placing a hand anywhere (tests, figure 3-5's picture).
class CrossedIr {
 public:
  CrossedIr(const HandSensorsDef& def, const SensorFaults& faults);
  /// Whether the sensor with world frame `frame` (+x its axis) sees something.
  bool detects(const btCollisionWorld& world, const std::vector<world::Material>& materials,
               const std::vector<world::LightDef>& lights, const Eigen::Isometry3d& frame, bool left, Rng* noise) const;

 private:
  HandSensorsDef def_;
  bool left_ok_, right_ok_;
};

class HandSensors {
 public:
  HandSensors(const HandSensorsDef& def, const SensorFaults& faults);

  /// Reads every hand sensor of `body` at `time_s`; `dt_s` is the physics step the contact
  /// impulses were applied over; `beam_was_broken` is the beam's last physical reading (before
  /// any injected fault). `noise` may be null.
  body::HandReading sample(btCollisionWorld& world, const std::vector<world::Material>& materials,
                           const std::vector<world::LightDef>& lights, const robot::RobotBody& body, double dt_s,
                           double time_s, bool beam_was_broken, Rng* noise) const;

  /// Normal force (N) pressing each tip switch, in HandReading::tip_switches order.
  std::array<double, 4> tipForces(btCollisionWorld& world, const robot::RobotBody& body, double dt_s) const;
  bool tipClosed(double force_n) const { return force_n >= def_.tip_trip_force_n; }
  bool wristClosed(double pivot_rad) const { return pivot_rad >= def_.wrist_trip_rad; }
  /// Whether anything of the world lies across the beam between the jaws; or, if it was broken
  /// at the last reading, within the hysteresis distance of it.
  bool fingerBeamBroken(btCollisionWorld& world, const robot::RobotBody& body, bool was_broken = false) const;

  const HandSensorsDef& def() const { return def_; }

 private:
  HandSensorsDef def_;
  CrossedIr crossed_;
  bool beam_ok_;
  std::array<bool, 4> tip_ok_;
};

}  // namespace herbert::sensors
