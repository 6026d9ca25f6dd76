#include "sensors/ir_ring.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sensors/gaussian.hpp"
#include "sim/robot_body.hpp"

namespace herbert::sensors {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// Half-width of a ring sensor's cone (chosen, see bottomRingDef).
constexpr double kRingHalfAngle_rad = 4.0 * kRadPerDeg;
/// Rays are cast to twice the nominal range: a sensor calibrated long (+2.5 sigma of the
/// lognormal spread) still has its target in reach.
constexpr double kRayReachOverNominal = 2.5;

IrRingDef ringDef(const char* prefix, int count, double range_m) {
  IrRingDef def;
  def.prefix = prefix;
  def.count = count;
  def.nominal_range_m = range_m;
  def.beam.half_angle_rad = kRingHalfAngle_rad;
  def.beam.max_range_m = kRayReachOverNominal * range_m;
  return def;
}

std::string frameName(const IrRingDef& def, int index) {
  char text[48];
  std::snprintf(text, sizeof text, "%s_%02d", def.prefix.c_str(), index);
  return text;
}

}  // namespace

IrRingDef bottomRingDef() { return ringDef("ir_bottom", body::kBottomRingSize, 2 * 0.3048); }
IrRingDef topRingDef() { return ringDef("ir_top", body::kTopRingSize, 0.3048); }

IrRingCalibration drawCalibration(const IrRingDef& def, Rng& rng) {
  // Lognormal with coefficient of variation c: sigma^2 = ln(1 + c^2), mu = ln(mean) - sigma^2 / 2.
  const double sigma = std::sqrt(std::log(1.0 + def.range_spread * def.range_spread));
  const double mu = std::log(def.nominal_range_m) - 0.5 * sigma * sigma;
  // A normal draw's mean absolute value is sigma * sqrt(2 / pi).
  const double misalignment_sigma = def.mean_misalignment_rad * std::sqrt(std::numbers::pi / 2.0);
  IrRingCalibration c;
  for (int i = 0; i < def.count; ++i) {
    c.range_m.push_back(std::exp(mu + sigma * gaussian(rng)));
    c.misalignment_rad.push_back(misalignment_sigma * gaussian(rng));
  }
  return c;
}

IrRing::IrRing(IrRingDef def, IrRingCalibration calibration, std::vector<Eigen::Isometry3d> mounts,
               const SensorFaults& faults)
    : def_(std::move(def)), calibration_(std::move(calibration)), mounts_(std::move(mounts)) {
  if (static_cast<int>(mounts_.size()) != def_.count || static_cast<int>(calibration_.range_m.size()) != def_.count)
    throw std::invalid_argument("IrRing: mounts and calibration must have one entry per sensor");
  for (int i = 0; i < def_.count; ++i) {
    const std::string name = frameName(def_, i);
    status_.push_back(faults.dead.count(name)      ? body::SensorStatus::Dead
                      : faults.blocked.count(name) ? body::SensorStatus::Blocked
                                                   : body::SensorStatus::Good);
  }
}

std::vector<Eigen::Isometry3d> IrRing::mountsOf(const robot::RobotBody& body, const IrRingDef& def) {
  const Eigen::Isometry3d base_inverse = body.linkFrame("base_link").inverse();
  std::vector<Eigen::Isometry3d> mounts;
  for (int i = 0; i < def.count; ++i) mounts.push_back(base_inverse * body.linkFrame(frameName(def, i)));
  return mounts;
}

Eigen::Vector3d IrRing::origin(int index, const Eigen::Isometry3d& base) const {
  return base * mounts_[index].translation();
}

Eigen::Vector3d IrRing::axis(int index, const Eigen::Isometry3d& base) const {
  const Eigen::Vector3d mounted = mounts_[index].linear() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d turned = Eigen::AngleAxisd(calibration_.misalignment_rad[index], Eigen::Vector3d::UnitZ()) * mounted;
  return (base.linear() * turned).normalized();
}

body::IrSensorReading IrRing::sampleOne(int index, const btCollisionWorld& world,
                                        const std::vector<world::Material>& materials,
                                        const std::vector<world::LightDef>& lights, const Eigen::Isometry3d& base,
                                        Rng* noise) const {
  body::IrSensorReading r;
  r.status = status_[index];
  if (r.status != body::SensorStatus::Good) return r;
  const IrEcho echo = castIrBeam(world, materials, lights, def_.beam, origin(index, base), axis(index, base));
  double intensity = echo.intensity;
  if (noise) intensity *= std::max(0.0, 1.0 + def_.noise * gaussian(*noise));
  // The outermost threshold: the reference sheet, square on, at this sensor's own range.
  double threshold = kReferenceAlbedo / calibration_.range_m[index];
  while (r.bin < 3 && intensity >= threshold) {
    ++r.bin;
    threshold *= kBinRatio;
  }
  r.detected = r.bin >= 1;
  return r;
}

}  // namespace herbert::sensors
