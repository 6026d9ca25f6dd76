#pragma once
// The serial lines from Herbert's sensors to his boards: turns the body's readings
// (body::SensorReadings) into packets on the sensor wires of sensor_wires.hpp, one packet per new
// sample, and runs the striper's disparity lines through the LOVP chain (4.2) so that its
// report arrives on `can_sighting` once per sweep.
//
// Three wires are computed here from successive samples, as the mutant and base boards did: the
// arm's motion predicate (3.5), the base's direction of motion (3.6) and of turning (4.3).

#include <numbers>
#include <optional>
#include <vector>

#include "controller/colony.hpp"
#include "controller/vision/can_report.hpp"
#include "controller/vision/disparity_line.hpp"
#include "controller/vision/lovp_chain.hpp"
#include "sim/body_interface.hpp"

namespace herbert::controller {

/// base_motion's deadband: an odometer change smaller than this over one base sample reads as
/// standing still (chosen, sensor_wires.hpp).
inline constexpr double kBaseMotionDeadband_m = 0.01;
/// base_turn's deadband: a steering encoder change smaller than this over one base sample reads
/// as not turning (chosen, sensor_wires.hpp; ALIGN's shortest pulse turns about 4.5 degrees).
inline constexpr double kBaseTurnDeadband_rad = std::numbers::pi / 180.0;

class SensorAdapter {
 public:
  /// Resolves the sensor wires by name in `colony`'s wiring (throws std::invalid_argument if
  /// one is missing).
  explicit SensorAdapter(const Colony& colony);

  /// One packet for every reading sampled since the last call (a reading with status NoData
  /// sends nothing), stamped `now_ns`.
  std::vector<SensorPacket> packets(const body::SensorReadings& readings, TimeNs now_ns);

  /// One striper line for the LOVP chain; the sweep's last line returns the can_sighting packet.
  std::optional<SensorPacket> striperLine(const vision::DisparityLine& line);
  /// The newest LOVP report, if a sweep has ended.
  const std::optional<vision::CanReport>& lastCan() const { return last_can_; }
  /// The chain itself, for pictures of its last sweep.
  const vision::LovpChain& lovp() const { return lovp_; }

 private:
  struct Wires {
    WireId finger_beam, tip_switch, wrist_switch, ir_left, ir_right;
    WireId force_lo, force_hi, abs_force_hi, hand_position, finger_separation, arm_still;
    WireId ir_rings, stalled, base_motion, base_turn, compass, can_sighting;
  };
  void hand(const body::HandReading& r, std::vector<SensorPacket>& out);
  void arm(const body::ArmReading& r, TimeNs now_ns, std::vector<SensorPacket>& out);
  void rings(const body::SensorReadings& r, std::vector<SensorPacket>& out);
  void base(const body::BaseReading& r, std::vector<SensorPacket>& out);

  Wires w_;
  double hand_s_ = -1, arm_s_ = -1, rings_s_ = -1, base_s_ = -1, compass_s_ = -1;  ///< last posted sample times
  std::optional<double> last_odometer_m_, last_heading_enc_rad_;
  std::optional<HandPosition> still_from_;  ///< the hand where the last motion interval began
  TimeNs next_still_ns_ = 0;
  vision::LovpChain lovp_;
  std::optional<vision::CanReport> last_can_;
};

/// `report` as the can_sighting wire carries it.
CanSighting toSighting(const vision::CanReport& report);

}  // namespace herbert::controller
