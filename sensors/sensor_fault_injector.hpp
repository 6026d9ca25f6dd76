#pragma once
// Applies a trial's timed sensor faults (timed_sensor_faults.hpp) to each sample as the sensor
// set takes it, at the sample's own time. Its draws (noisy IRs) come from the trial's
// "fault_sensors" stream and only while a noisy fault acts, so a trial without faults samples
// exactly as before.

#include <vector>

#include "sensors/timed_sensor_faults.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"

namespace herbert::sensors {

class SensorFaultInjector {
 public:
  /// Throws std::invalid_argument for a sensor no fault may name (the scenario loader has
  /// already checked them).
  SensorFaultInjector(const TimedSensorFaults& faults, Rng draws);

  void rings(body::BottomRingReading& bottom, body::TopRingReading& top);
  void hand(body::HandReading& hand);
  /// The compass offset acting at `t_s` (the sum of those that do), rad clockwise.
  double compassOffset(double t_s) const;

 private:
  enum class Where { Bottom, Top, HandIrLeft, HandIrRight, FingerBeam, TipSwitch, WristSwitch };
  struct Target {
    BinarySensorFault fault;
    Where where = Where::Bottom;
    int index = 0;  ///< ring sensor or tip switch
  };
  /// What the sensor reads under `fault` when it would read `seen`.
  bool apply(const BinarySensorFault& fault, bool seen);
  void ring(const Target& t, body::IrSensorReading& sensor);

  std::vector<Target> targets_;
  std::vector<CompassOffsetFault> compass_;
  Rng draws_;
};

}  // namespace herbert::sensors
