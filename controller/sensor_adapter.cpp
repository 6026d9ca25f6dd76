#include "controller/sensor_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controller/sensor_wires.hpp"

namespace herbert::controller {

namespace {

/// A sample newer than the last one posted (and remembers it).
bool fresh(body::SensorStatus status, double time_s, double& last_s) {
  if (status == body::SensorStatus::NoData || time_s <= last_s) return false;
  last_s = time_s;
  return true;
}

template <int N>
std::uint16_t bits(const body::IrRingReading<N>& ring) {
  std::uint16_t out = 0;
  for (int i = 0; i < N; ++i)
    if (ring.sensors[static_cast<std::size_t>(i)].detected) out = static_cast<std::uint16_t>(out | (1u << i));
  return out;
}

/// The sign of an encoder's change since `last` (which it then updates): Hold within `deadband`
/// and on the first reading.
body::BaseDrive change(double reading, std::optional<double>& last, double deadband) {
  body::BaseDrive sign = body::BaseDrive::Hold;
  if (last) {
    if (reading - *last > deadband) sign = body::BaseDrive::Increase;
    if (reading - *last < -deadband) sign = body::BaseDrive::Decrease;
  }
  last = reading;
  return sign;
}

std::uint8_t byte(int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

}  // namespace

SensorAdapter::SensorAdapter(const Colony& c)
    : w_{c.wire(sensor::kFingerBeam),   c.wire(sensor::kTipSwitch),     c.wire(sensor::kWristSwitch),
         c.wire(sensor::kIrLeft),       c.wire(sensor::kIrRight),       c.wire(sensor::kForceLo),
         c.wire(sensor::kForceHi),      c.wire(sensor::kAbsForceHi),    c.wire(sensor::kHandPosition),
         c.wire(sensor::kFingerSeparation), c.wire(sensor::kArmStill),  c.wire(sensor::kIrRings),
         c.wire(sensor::kStalled),      c.wire(sensor::kBaseMotion),    c.wire(sensor::kBaseTurn),
         c.wire(sensor::kCompass),
         c.wire(sensor::kCanSighting)} {}

std::vector<SensorPacket> SensorAdapter::packets(const body::SensorReadings& r, TimeNs now_ns) {
  std::vector<SensorPacket> out;
  if (fresh(r.hand.status, r.hand.time_s, hand_s_)) hand(r.hand, out);
  if (fresh(r.arm.status, r.arm.time_s, arm_s_)) arm(r.arm, now_ns, out);
  // Both rings are scanned together (sensors/sensor_set.hpp); a ring whose every sensor is
  // dead still posts, with its bits 0.
  if (r.ir_bottom.time_s > rings_s_ && r.ir_bottom.sensors[0].status != body::SensorStatus::NoData) {
    rings_s_ = r.ir_bottom.time_s;
    rings(r, out);
  }
  if (fresh(r.base.status, r.base.time_s, base_s_)) base(r.base, out);
  if (fresh(r.compass.status, r.compass.time_s, compass_s_)) {
    const double turns = r.compass.heading_from_north_rad / (2 * std::numbers::pi);
    out.push_back({w_.compass, Heading{static_cast<std::uint8_t>(std::lround(turns * 256) & 0xff)}});
  }
  return out;
}

void SensorAdapter::hand(const body::HandReading& r, std::vector<SensorPacket>& out) {
  out.push_back({w_.finger_beam, r.finger_beam_broken});
  out.push_back({w_.tip_switch, r.tip_switch_any});
  out.push_back({w_.wrist_switch, r.wrist_switch});
  out.push_back({w_.ir_left, r.crossed_ir_left});
  out.push_back({w_.ir_right, r.crossed_ir_right});
}

void SensorAdapter::arm(const body::ArmReading& r, TimeNs now_ns, std::vector<SensorPacket>& out) {
  const HandPosition at{r.raw.hand_x_m, r.raw.hand_z_m};
  out.push_back({w_.force_lo, r.force.force_lo});
  out.push_back({w_.force_hi, r.force.force_hi});
  out.push_back({w_.abs_force_hi, r.force.abs_force_hi});
  out.push_back({w_.hand_position, at});
  out.push_back({w_.finger_separation, Length{r.raw.finger_separation_m}});
  // The motion predicate (3.5): every interval, whether the hand moved less than 1/2" since the
  // interval began. The first interval starts with the first arm sample.
  if (!still_from_) {
    still_from_ = at;
    next_still_ns_ = now_ns + sensor::kMotionInterval_ns;
  } else if (now_ns >= next_still_ns_) {
    const double moved_m = std::hypot(at.x_m - still_from_->x_m, at.z_m - still_from_->z_m);
    out.push_back({w_.arm_still, moved_m < sensor::kMotionThreshold_m});
    still_from_ = at;
    next_still_ns_ += sensor::kMotionInterval_ns;
  }
}

void SensorAdapter::rings(const body::SensorReadings& r, std::vector<SensorPacket>& out) {
  out.push_back({w_.ir_rings, IrRings{bits(r.ir_bottom), bits(r.ir_top)}});
}

void SensorAdapter::base(const body::BaseReading& r, std::vector<SensorPacket>& out) {
  out.push_back({w_.stalled, r.raw.stalled});
  out.push_back({w_.base_motion, change(r.raw.odometer_m, last_odometer_m_, kBaseMotionDeadband_m)});
  out.push_back({w_.base_turn, change(r.raw.heading_enc_rad, last_heading_enc_rad_, kBaseTurnDeadband_rad)});
}

std::optional<SensorPacket> SensorAdapter::striperLine(const vision::DisparityLine& line) {
  std::optional<vision::CanReport> report = lovp_.push(line);
  if (!report) return std::nullopt;
  last_can_ = std::move(*report);
  return SensorPacket{w_.can_sighting, toSighting(*last_can_)};
}

CanSighting toSighting(const vision::CanReport& report) {
  if (!report.seen) return {};
  return {.seen = true, .x = byte(report.x), .y = byte(report.y), .disparity = byte(report.disparity)};
}

}  // namespace herbert::controller
