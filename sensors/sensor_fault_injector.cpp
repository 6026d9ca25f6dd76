#include "sensors/sensor_fault_injector.hpp"

#include <algorithm>
#include <stdexcept>

#include "sensors/sensor_names.hpp"

namespace herbert::sensors {
namespace {

/// The index of `name` among a ring's sensors, or -1.
int ringIndex(const std::string& name, int count, std::string (*name_of)(int)) {
  for (int i = 0; i < count; ++i)
    if (name_of(i) == name) return i;
  return -1;
}

}  // namespace

SensorFaultInjector::SensorFaultInjector(const TimedSensorFaults& faults, Rng draws)
    : compass_(faults.compass), draws_(std::move(draws)) {
  for (const auto& fault : faults.binary) {
    Target t{fault};
    const std::string& name = fault.sensor;
    const auto found = [&](const std::string& n) { return n == name; };
    if (name == kHandIrLeft) {
      t.where = Where::HandIrLeft;
    } else if (name == kHandIrRight) {
      t.where = Where::HandIrRight;
    } else if (name == kFingerBeam) {
      t.where = Where::FingerBeam;
    } else if (name == kWristSwitch) {
      t.where = Where::WristSwitch;
    } else if (const auto* tip = std::find_if(std::begin(kTipSwitches), std::end(kTipSwitches), found);
               tip != std::end(kTipSwitches)) {
      t.where = Where::TipSwitch;
      t.index = static_cast<int>(tip - std::begin(kTipSwitches));
    } else if (const int b = ringIndex(name, body::kBottomRingSize, bottomRingName); b >= 0) {
      t.where = Where::Bottom;
      t.index = b;
    } else if (const int top = ringIndex(name, body::kTopRingSize, topRingName); top >= 0) {
      t.where = Where::Top;
      t.index = top;
    } else {
      throw std::invalid_argument("no sensor fault can name '" + name + "'");
    }
    targets_.push_back(std::move(t));
  }
}

bool SensorFaultInjector::apply(const BinarySensorFault& fault, bool seen) {
  switch (fault.kind) {
    case BinaryFaultKind::Dead:
    case BinaryFaultKind::StuckOff: return false;
    case BinaryFaultKind::StuckOn: return true;
    case BinaryFaultKind::Noisy: {
      // One draw per sample whatever it sees, so the stream does not depend on the world.
      const double u = uniform(draws_, 0.0, 1.0);
      return seen ? u >= fault.false_negative : u < fault.false_positive;
    }
  }
  return seen;
}

void SensorFaultInjector::ring(const Target& t, body::IrSensorReading& sensor) {
  // A sensor that sensor_faults made dead or blocked stays so; one not yet sampled has nothing.
  if (sensor.status != body::SensorStatus::Good) return;
  if (t.fault.kind == BinaryFaultKind::Dead) {
    sensor = {body::SensorStatus::Dead, 0, false};
    return;
  }
  const bool on = apply(t.fault, sensor.detected);
  if (on == sensor.detected) return;
  sensor.detected = on;
  sensor.bin = on ? std::uint8_t{1} : std::uint8_t{0};  // the outermost threshold, the bit the boards read
}

void SensorFaultInjector::rings(body::BottomRingReading& bottom, body::TopRingReading& top) {
  for (const Target& t : targets_) {
    if (t.where == Where::Bottom && t.fault.when.covers(bottom.time_s)) ring(t, bottom.sensors[t.index]);
    if (t.where == Where::Top && t.fault.when.covers(top.time_s)) ring(t, top.sensors[t.index]);
  }
}

void SensorFaultInjector::hand(body::HandReading& hand) {
  if (hand.status != body::SensorStatus::Good) return;
  for (const Target& t : targets_) {
    if (!t.fault.when.covers(hand.time_s)) continue;
    switch (t.where) {
      case Where::HandIrLeft: hand.crossed_ir_left = apply(t.fault, hand.crossed_ir_left); break;
      case Where::HandIrRight: hand.crossed_ir_right = apply(t.fault, hand.crossed_ir_right); break;
      case Where::FingerBeam: hand.finger_beam_broken = apply(t.fault, hand.finger_beam_broken); break;
      case Where::TipSwitch: hand.tip_switches[t.index] = apply(t.fault, hand.tip_switches[t.index]); break;
      case Where::WristSwitch: hand.wrist_switch = apply(t.fault, hand.wrist_switch); break;
      case Where::Bottom:
      case Where::Top: break;
    }
  }
  hand.tip_switch_any = std::any_of(hand.tip_switches.begin(), hand.tip_switches.end(), [](bool b) { return b; });
}

double SensorFaultInjector::compassOffset(double t_s) const {
  double offset_rad = 0.0;
  for (const auto& c : compass_)
    if (c.when.covers(t_s)) offset_rad += c.offset_rad;
  return offset_rad;
}

}  // namespace herbert::sensors
