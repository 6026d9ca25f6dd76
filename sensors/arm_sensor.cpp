#include "sensors/arm_sensor.hpp"

#include <cmath>

#include "sensors/gaussian.hpp"

namespace herbert::sensors {

body::FingerForceRegions forceRegions(const ArmSensorDef& def, double force_n) {
  body::FingerForceRegions r;
  r.force_hi = force_n >= def.noticeable_force_n;
  r.force_lo = force_n <= -def.noticeable_force_n;
  r.abs_force_hi = std::abs(force_n) >= def.dangerous_force_n;
  return r;
}

body::ArmReading armReading(const ArmSensorDef& def, const body::ArmReadout& raw, double time_s, Rng* noise) {
  body::ArmReading r;
  r.time_s = time_s;
  r.status = body::SensorStatus::Good;
  r.raw = raw;
  const double sensed = raw.finger_force_n + (noise ? def.force_noise_n * gaussian(*noise) : 0.0);
  r.force = forceRegions(def, sensed);
  return r;
}

}  // namespace herbert::sensors
