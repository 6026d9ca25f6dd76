#pragma once
// One ring of IR proximity sensors on Herbert's torso (report 5.1, figures 5-1 and 5-3).
//
// Each sensor casts a narrow cone (ir_beam.hpp) along its mount's +x axis turned by its unit's
// radial misalignment. The returned intensity (albedo / m) goes through 3 log-spaced thresholds:
// the outermost is set so that the white reference sheet at the sensor's own range just
// trips it, each further one kBinRatio higher (4 bins: 0 nothing .. 3 very near). Per-unit
// calibration (range spread, misalignment) is drawn once from the unit's seed; per-sample noise
// from the trial's "sensor_noise" stream.

#include <Eigen/Geometry>
#include <numbers>
#include <string>
#include <vector>

#include "sensors/ir_beam.hpp"
#include "sensors/sensor_faults.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"

class btCollisionWorld;

namespace herbert::robot {
class RobotBody;
}

namespace herbert::sensors {

/// Ratio between successive thresholds (chosen: the report says only "logarithmically spaced";
/// a factor 2 puts the bins at the range, half and a quarter of it).
inline constexpr double kBinRatio = 2.0;

struct IrRingDef {
  std::string prefix;          ///< URDF frame prefix: "ir_bottom" or "ir_top"
  int count = 0;
  double nominal_range_m = 0.0;  ///< mean detection range for the white reference sheet
  /// Standard deviation of a unit's sensor ranges over their mean (5.1: "almost 40%").
  double range_spread = 0.4;
  /// Mean absolute radial misalignment (5.1: "on the order of 5 degrees").
  double mean_misalignment_rad = 5.0 * std::numbers::pi / 180.0;
  /// Per-sample multiplicative intensity noise, standard deviation (chosen: 5%).
  double noise = 0.05;
  IrBeamDef beam;
};

/// 5.1: 16 sensors below the processor panels, "about 2 ft"; 14 above, "about 1 ft". Beams
/// 8 degrees wide (chosen: the report says only "narrow" and that neighbours, 22.5 degrees apart,
/// do not overlap).
IrRingDef bottomRingDef();
IrRingDef topRingDef();

/// The unit's calibration of one ring, drawn once per robot unit.
struct IrRingCalibration {
  std::vector<double> range_m;           ///< per sensor, for the white reference sheet
  std::vector<double> misalignment_rad;  ///< per sensor, about the vertical, CCW positive
};

/// Ranges lognormal with the def's spread about its nominal mean; misalignments normal with
/// the def's mean absolute value.
IrRingCalibration drawCalibration(const IrRingDef& def, Rng& unit_calibration);

class IrRing {
 public:
  /// `mounts`: each sensor's frame in the base_link frame (from the URDF, mountsOf below).
  IrRing(IrRingDef def, IrRingCalibration calibration, std::vector<Eigen::Isometry3d> mounts,
         const SensorFaults& faults);

  /// Each sensor's URDF frame relative to base_link, in ring order.
  static std::vector<Eigen::Isometry3d> mountsOf(const robot::RobotBody& body, const IrRingDef& def);

  /// Samples every sensor with the base link at `base` in the world. `noise` may be null (no noise).
  template <int N>
  body::IrRingReading<N> sample(const btCollisionWorld& world, const std::vector<world::Material>& materials,
                                const std::vector<world::LightDef>& lights, const Eigen::Isometry3d& base,
                                double time_s, Rng* noise) const {
    body::IrRingReading<N> reading;
    reading.time_s = time_s;
    for (int i = 0; i < N && i < def_.count; ++i) reading.sensors[i] = sampleOne(i, world, materials, lights, base, noise);
    return reading;
  }

  /// One sensor's reading.
  body::IrSensorReading sampleOne(int index, const btCollisionWorld& world, const std::vector<world::Material>& materials,
                                  const std::vector<world::LightDef>& lights, const Eigen::Isometry3d& base,
                                  Rng* noise) const;
  /// World origin and sensing axis (misalignment included) of sensor `index`.
  Eigen::Vector3d origin(int index, const Eigen::Isometry3d& base) const;
  Eigen::Vector3d axis(int index, const Eigen::Isometry3d& base) const;

  const IrRingDef& def() const { return def_; }
  const IrRingCalibration& calibration() const { return calibration_; }
  const std::vector<Eigen::Isometry3d>& mounts() const { return mounts_; }
  body::SensorStatus status(int index) const { return status_[index]; }

 private:
  IrRingDef def_;
  IrRingCalibration calibration_;
  std::vector<Eigen::Isometry3d> mounts_;
  std::vector<body::SensorStatus> status_;
};

}  // namespace herbert::sensors
