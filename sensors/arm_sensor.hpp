#pragma once
// The arm's readouts at 14.3 Hz (report 3.1): the mutant's hand x-z from the joint angles,
// finger separation, servo errors, and the finger force quantized into the coarse regions of
// figure 3-7 (FORCE-HI squeezing noticeably, FORCE-LO pushing apart noticeably, ABS-FORCE-HI
// either way dangerously; controller/hand.hpp reads the figure the same way).

#include "sim/body_interface.hpp"
#include "sim/random.hpp"

namespace herbert::sensors {

struct ArmSensorDef {
  double rate_hz = 14.3;  ///< 3.1
  /// The servo's 8-bit force has "only 2 or 3 bits above the noise level" (3.3): noise about
  /// an eighth of the 44 N full scale, 5.5 N standard deviation, would be that; chosen smaller
  /// (2 N), since the regions below are what the controller sees and they must be stable.
  double force_noise_n = 2.0;
  double noticeable_force_n = 8.0;  ///< FORCE-HI / FORCE-LO (chosen: a firm grip on a can)
  double dangerous_force_n = 30.0;  ///< ABS-FORCE-HI (chosen: 2/3 of the 44 N the jaws can exert)
};

/// The three regions for a signed finger force (N, positive squeezing).
body::FingerForceRegions forceRegions(const ArmSensorDef& def, double force_n);

/// The reading for a raw readout; `noise` (may be null) jitters the force before quantizing.
body::ArmReading armReading(const ArmSensorDef& def, const body::ArmReadout& raw, double time_s, Rng* noise);

}  // namespace herbert::sensors
