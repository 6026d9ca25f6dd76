#pragma once
// Every sensor of one Herbert, sampled on the simulated clock. The scheduler decides when each
// is due (design sketch: "the base class owns timing"); the set only reads the world.
//
// Rates: hand 9.8 Hz (3.2), arm 14.3 Hz (3.1), both given; IR rings, base and compass chosen
// (below). Per-unit calibration comes from the unit's own seed (stream "unit_calibration"),
// drawn in a fixed order: bottom ring, top ring, compass. Noise comes from the trial's
// "sensor_noise" stream, drawn in sampling order.

#include <cstdint>

#include "sensors/arm_sensor.hpp"
#include "sensors/compass.hpp"
#include "sensors/hand_sensors.hpp"
#include "sensors/ir_ring.hpp"
#include "sensors/sensor_fault_injector.hpp"
#include "sensors/sensor_faults.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"
#include "sim/scheduler.hpp"

namespace herbert {
class Simulation;
namespace scenario {
struct ScenarioDef;
}
}  // namespace herbert

namespace herbert::sensors {

struct SensorSetDef {
  IrRingDef bottom = bottomRingDef();
  IrRingDef top = topRingDef();
  /// Both rings are scanned together at this rate (chosen: the report gives none; 20 Hz sees
  /// a 0.25 m/s robot move 12 mm a scan, and costs 210 rays a scan).
  double ring_rate_hz = 20.0;
  HandSensorsDef hand;
  ArmSensorDef arm;
  /// The base's encoders and stall bit (chosen: 10 Hz, the boards' packet rate, 2.3).
  double base_rate_hz = 10.0;
  CompassDef compass;
  SensorFaults faults;
  TimedSensorFaults timed_faults;  ///< the scenario's `faults: sensors` and `faults: compass`
};

/// The scenario's sensor set-up: its faults and range overrides on the report's figures.
SensorSetDef sensorSetFor(const scenario::ScenarioDef& scenario);

class SensorSet {
 public:
  /// Calibrates the unit from `unit_seed`; noise draws from `noise`, the timed faults' from
  /// `fault_draws`. The simulation must be the one later passed to update() and sampleAll().
  SensorSet(const SensorSetDef& def, const Simulation& sim, std::uint64_t unit_seed, Rng noise, Rng fault_draws);

  /// Adds one task per sensor group to the loop's scheduler; call once before the first step.
  void schedule(Scheduler& clock);
  /// Samples the groups due at `step` (call after the physics step that reached it).
  void update(Scheduler& clock, std::int64_t step, Simulation& sim);
  /// Samples everything now, whatever is due (the arm only once the physics has stepped).
  void sampleAll(Simulation& sim);

  const body::SensorReadings& readings() const { return readings_; }
  const IrRing& bottomRing() const { return bottom_; }
  const IrRing& topRing() const { return top_; }
  const HandSensors& hand() const { return hand_; }
  const FluxGateCompass& compass() const { return compass_; }

 private:
  void sampleRings(Simulation& sim);
  void sampleHand(Simulation& sim);
  void sampleArm(const Simulation& sim);
  void sampleBase(const Simulation& sim);
  void sampleCompass(const Simulation& sim);

  SensorSetDef def_;
  Rng calibration_;
  IrRing bottom_, top_;
  HandSensors hand_;
  FluxGateCompass compass_;
  Rng noise_;
  SensorFaultInjector faults_;
  body::SensorReadings readings_;
  bool beam_broken_ = false;  ///< the finger beam's last physical reading (its hysteresis)
  int ring_task_ = -1, hand_task_ = -1, arm_task_ = -1, base_task_ = -1, compass_task_ = -1;
};

}  // namespace herbert::sensors
