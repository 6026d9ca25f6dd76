#include "sensors/sensor_set.hpp"

#include "sensors/sensor_names.hpp"
#include "sim/scenario_def.hpp"
#include "sim/simulation.hpp"

namespace herbert::sensors {

SensorSetDef sensorSetFor(const scenario::ScenarioDef& scenario) {
  SensorSetDef def;
  def.faults = scenario.sensor_faults;
  def.timed_faults = scenario.faults.sensors;
  const auto& r = scenario.sensor_ranges;
  // A ring's rays reach the same multiple of its range whatever the range is.
  const auto setRange = [](IrRingDef& ring, double range_m) {
    ring.beam.max_range_m *= range_m / ring.nominal_range_m;
    ring.nominal_range_m = range_m;
  };
  if (r.ir_bottom_m) setRange(def.bottom, *r.ir_bottom_m);
  if (r.ir_top_m) setRange(def.top, *r.ir_top_m);
  if (r.hand_ir_m) {
    def.hand.crossed_ir_beam.max_range_m *= *r.hand_ir_m / def.hand.crossed_ir_range_m;
    def.hand.crossed_ir_range_m = *r.hand_ir_m;
  }
  return def;
}

SensorSet::SensorSet(const SensorSetDef& def, const Simulation& sim, std::uint64_t unit_seed, Rng noise,
                     Rng fault_draws)
    : def_(def),
      calibration_(stream(unit_seed, "unit_calibration")),
      bottom_(def.bottom, drawCalibration(def.bottom, calibration_), IrRing::mountsOf(sim.body(), def.bottom),
              def.faults),
      top_(def.top, drawCalibration(def.top, calibration_), IrRing::mountsOf(sim.body(), def.top), def.faults),
      hand_(def.hand, def.faults),
      compass_(def.compass, MagneticField(sim.world().def()), calibration_),
      noise_(std::move(noise)),
      faults_(def.timed_faults, std::move(fault_draws)) {}

void SensorSet::schedule(Scheduler& clock) {
  ring_task_ = clock.add("ir_rings", 1.0 / def_.ring_rate_hz);
  hand_task_ = clock.add("hand_sensors", 1.0 / def_.hand.rate_hz);
  arm_task_ = clock.add("arm_readout", 1.0 / def_.arm.rate_hz);
  base_task_ = clock.add("base_readout", 1.0 / def_.base_rate_hz);
  compass_task_ = clock.add("compass", 1.0 / def_.compass.rate_hz);
}

void SensorSet::update(Scheduler& clock, std::int64_t step, Simulation& sim) {
  // Each group is sampled from the world as the last physics step left it.
  if (clock.due(ring_task_, step)) sampleRings(sim);
  if (clock.due(hand_task_, step)) sampleHand(sim);
  if (clock.due(arm_task_, step)) sampleArm(sim);
  if (clock.due(base_task_, step)) sampleBase(sim);
  if (clock.due(compass_task_, step)) sampleCompass(sim);
}

void SensorSet::sampleAll(Simulation& sim) {
  sampleRings(sim);
  sampleHand(sim);
  sampleArm(sim);
  sampleBase(sim);
  sampleCompass(sim);
}

void SensorSet::sampleRings(Simulation& sim) {
  const auto& world = sim.world().def();
  const Eigen::Isometry3d base = sim.body().linkFrame("base_link");
  const btCollisionWorld& collision = sim.physics().dynamics();
  readings_.ir_bottom =
      bottom_.sample<body::kBottomRingSize>(collision, world.materials, world.lights, base, sim.time_s(), &noise_);
  readings_.ir_top = top_.sample<body::kTopRingSize>(collision, world.materials, world.lights, base, sim.time_s(), &noise_);
  faults_.rings(readings_.ir_bottom, readings_.ir_top);
}

void SensorSet::sampleHand(Simulation& sim) {
  const auto& world = sim.world().def();
  readings_.hand = hand_.sample(sim.physics().dynamics(), world.materials, world.lights, sim.body(), sim.step_s(),
                                sim.time_s(), beam_broken_, &noise_);
  beam_broken_ = readings_.hand.finger_beam_broken;  // the detector's own state, before any injected fault
  faults_.hand(readings_.hand);
}

void SensorSet::sampleArm(const Simulation& sim) {
  if (sim.steps() == 0) return;  // the servos have applied no effort yet: NoData
  readings_.arm = armReading(def_.arm, sim.hardware().armReadout(), sim.time_s(), &noise_);
}

void SensorSet::sampleBase(const Simulation& sim) {
  readings_.base.time_s = sim.time_s();
  readings_.base.status = body::SensorStatus::Good;
  readings_.base.raw = sim.hardware().baseReadout();
}

void SensorSet::sampleCompass(const Simulation& sim) {
  readings_.compass =
      compass_.sample(sim.body().linkFrame(kCompass), sim.time_s(), &noise_, faults_.compassOffset(sim.time_s()));
  const bool dead = def_.faults.dead.count(kCompass) > 0, blocked = def_.faults.blocked.count(kCompass) > 0;
  if (dead || blocked) {
    readings_.compass = {};
    readings_.compass.time_s = sim.time_s();
    readings_.compass.status = dead ? body::SensorStatus::Dead : body::SensorStatus::Blocked;
  }
}

}  // namespace herbert::sensors
