// The whole sensor set in a trial: scheduled at its rates, deterministic for a seed, calibrated
// by the unit seed, faults and ranges taken from the scenario file.

#include <gtest/gtest.h>

#include <fstream>

#include "sensors/sensor_names.hpp"
#include "sensors/sensor_set.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"
#include "sim_fixtures.hpp"

namespace herbert::sensors {
namespace {

scenario::ScenarioDef officeScenario() { return scenario::loadScenario(test::sourcePath("scenarios/office.yaml")); }

bool sameRings(const body::SensorReadings& a, const body::SensorReadings& b) {
  for (int i = 0; i < body::kBottomRingSize; ++i)
    if (a.ir_bottom.sensors[i].bin != b.ir_bottom.sensors[i].bin) return false;
  for (int i = 0; i < body::kTopRingSize; ++i)
    if (a.ir_top.sensors[i].bin != b.ir_top.sensors[i].bin) return false;
  return true;
}

// Herbert starts 0.78 m south of the west bench in the office: the readings at 1 s (before the
// first striper sweep ends, at 1.07 s, so before anything the colony sees can turn him) are the
// same for the same seed, and carry the time they were taken.
TEST(SensorSet, SameSeedSameReadings) {
  const auto def = officeScenario();
  const auto a = senseAt(def, 1, 1.0), b = senseAt(def, 1, 1.0);
  EXPECT_TRUE(sameRings(a, b));
  EXPECT_EQ(a.compass.heading_counts, b.compass.heading_counts);
  EXPECT_DOUBLE_EQ(a.hand.time_s, 1.0);
  EXPECT_EQ(a.compass.status, body::SensorStatus::Good);
  EXPECT_EQ(a.arm.status, body::SensorStatus::Good);
  // Facing north (heading 90 deg in the world), the compass reads near 0 (within 15 degrees).
  const double h = a.compass.heading_from_north_rad;
  EXPECT_LT(std::min(h, 2 * M_PI - h), 15 * M_PI / 180);
}

// The scenario's faults reach the readings: a dead sensor says so and never fires.
TEST(SensorSet, ScenarioFaultsReachTheReadings) {
  auto def = officeScenario();
  def.sensor_faults.dead = {bottomRingName(0), kFingerBeam};
  def.sensor_faults.blocked = {topRingName(0)};
  const auto r = senseAt(def, 1, 0.5);
  EXPECT_EQ(r.ir_bottom.sensors[0].status, body::SensorStatus::Dead);
  EXPECT_FALSE(r.ir_bottom.sensors[0].detected);
  EXPECT_EQ(r.ir_top.sensors[0].status, body::SensorStatus::Blocked);
  EXPECT_EQ(r.ir_bottom.sensors[1].status, body::SensorStatus::Good);
}

// The bench edge is 0.55 m ahead of the skin at the start: with a very short bottom range
// (1 cm) no bottom sensor fires; with the default some front one is likely to (not asserted:
// it depends on the unit), so only the short one is checked.
TEST(SensorSet, ScenarioRangeOverrideShortensTheRing) {
  auto def = officeScenario();
  def.sensor_ranges.ir_bottom_m = 0.01;
  const auto r = senseAt(def, 1, 0.5);
  for (const auto& s : r.ir_bottom.sensors) EXPECT_FALSE(s.detected);
}

// The sensors only read the world: the trial's trace digest does not change with the unit or
// the faults.
TEST(SensorSet, SensorsDoNotChangeTheTrace) {
  auto def = officeScenario();
  def.duration_s = 3.0;
  def.success.clear();
  const auto plain = runTrial(def, 1);
  def.unit_seed = 99;
  def.sensor_faults.dead = {bottomRingName(3)};
  EXPECT_EQ(runTrial(def, 1).trace_digest, plain.trace_digest);
}

std::string writeScenario(const std::string& name, const std::string& extra) {
  const std::string path = std::string(HERBERT_BINARY_DIR) + "/" + name;
  std::ofstream out(path);
  out << "name: t\nworld: " << test::sourcePath("worlds/lab.yaml") << "\nrobot: " << test::sourcePath("models/herbert.urdf")
      << "\nstart: {at_m: [0, 0], heading_deg: 0}\nduration_s: 5\n" << extra;
  return path;
}

TEST(SensorSet, ScenarioKeysLoadAndBadOnesNameTheLine) {
  const auto ok = scenario::loadScenario(writeScenario(
      "sensors_ok.yaml", "unit_seed: 7\nsensor_faults: {dead: [ir_bottom_10, ir_bottom_11], blocked: [ir_top_00]}\n"
                         "sensors: {ir_bottom_range_m: 0.5}\n"));
  EXPECT_EQ(ok.unit_seed, 7u);
  EXPECT_EQ(ok.sensor_faults.dead.size(), 2u);
  EXPECT_EQ(ok.sensor_faults.blocked.count("ir_top_00"), 1u);
  EXPECT_DOUBLE_EQ(*ok.sensor_ranges.ir_bottom_m, 0.5);
  try {
    scenario::loadScenario(writeScenario("sensors_bad.yaml", "sensor_faults:\n  dead: [ir_bottom_16]\n"));
    FAIL() << "an unknown sensor name was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("ir_bottom_16"), std::string::npos);
  }
}

}  // namespace
}  // namespace herbert::sensors
