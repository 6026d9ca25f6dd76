// The `faults:` block as the scenario loader reads it (sim/scenario_faults.cpp): every key and
// its default. Its bad inputs are files in tests/data/broken/ (tests/cli/check_test.cpp).

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim_fixtures.hpp"

namespace herbert::scenario {
namespace {

ScenarioDef labWith(const std::string& file, const std::string& extra) {
  const std::string path = std::string(HERBERT_BINARY_DIR) + "/" + file;
  std::ofstream out(path);
  out << "name: t\nworld: " << test::sourcePath("worlds/lab.yaml") << "\nrobot: " << test::sourcePath("models/herbert.urdf")
      << "\nstart: {at_m: [0, 0], heading_deg: 0}\nduration_s: 30\n" << extra;
  out.close();
  return loadScenario(path);
}

TEST(FaultsBlock, EveryKeyLoads) {
  const auto def = labWith("faults_all.yaml", R"(faults:
  sensors:
    - {sensor: ir_bottom_03, fault: dead, from_s: 10}
    - {sensor: ir_top_05, fault: stuck_on, from_s: 2, until_s: 8}
    - {sensor: hand_ir_left, fault: stuck_off}
    - {sensor: ir_bottom_08, fault: noisy, false_positive: 0.1, false_negative: 0.2}
    - {sensor: tip_switch_left_front, fault: stuck_closed}
    - {sensor: wrist_switch, fault: stuck_open}
  compass: {offset_deg: -30, from_s: 1}
  wires:
    - {wire: ir_rings, drop: 0.5}
    - {wire: compass, corrupt: 0.1, from_s: 5, until_s: 6}
  boards:
    - {board: avoid, from_s: 20}
  cans:
    - {can: can_1, at_s: 3, toward_deg: 90}
)");
  using sensors::BinaryFaultKind;
  const auto& s = def.faults.sensors.binary;
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].sensor, "ir_bottom_03");
  EXPECT_EQ(s[0].kind, BinaryFaultKind::Dead);
  EXPECT_EQ(s[0].when.from_s, 10.0);
  EXPECT_FALSE(s[0].when.until_s.has_value());
  EXPECT_EQ(s[1].kind, BinaryFaultKind::StuckOn);
  EXPECT_EQ(*s[1].when.until_s, 8.0);
  EXPECT_EQ(s[2].kind, BinaryFaultKind::StuckOff);
  EXPECT_EQ(s[3].kind, BinaryFaultKind::Noisy);
  EXPECT_EQ(s[3].false_positive, 0.1);
  EXPECT_EQ(s[3].false_negative, 0.2);
  EXPECT_EQ(s[4].kind, BinaryFaultKind::StuckOn);   // closed
  EXPECT_EQ(s[5].kind, BinaryFaultKind::StuckOff);  // open
  ASSERT_EQ(def.faults.sensors.compass.size(), 1u);
  EXPECT_DOUBLE_EQ(def.faults.sensors.compass[0].offset_rad, -30 * std::numbers::pi / 180);
  ASSERT_EQ(def.faults.wires.size(), 2u);
  EXPECT_EQ(def.faults.wires[0].drop, 0.5);
  EXPECT_EQ(def.faults.wires[0].corrupt, 0.0);
  EXPECT_EQ(def.faults.wires[1].corrupt, 0.1);
  ASSERT_EQ(def.faults.boards.size(), 1u);
  EXPECT_EQ(def.faults.boards[0].board, "avoid");
  ASSERT_EQ(def.faults.cans.size(), 1u);
  EXPECT_EQ(def.faults.cans[0].at_s, 3.0);
  EXPECT_DOUBLE_EQ(def.faults.cans[0].toward_rad, std::numbers::pi / 2);
  EXPECT_EQ(def.faults.cans[0].line, 21);
}

TEST(FaultsBlock, AbsentMeansNone) {
  EXPECT_TRUE(labWith("faults_none.yaml", "").faults.empty());
  // The untimed sensor_faults of the real robot still load as before.
  const auto old = labWith("faults_old.yaml", "sensor_faults: {dead: [ir_bottom_10, ir_bottom_11], blocked: [ir_top_00]}\n");
  EXPECT_EQ(old.sensor_faults.dead.size(), 2u);
  EXPECT_TRUE(old.faults.empty());
}

/// The line and message of the InputError loading `extra` raises.
std::pair<int, std::string> failure(const std::string& extra) {
  try {
    labWith("faults_bad.yaml", extra);
  } catch (const InputError& e) {
    return {e.line(), e.what()};
  }
  return {0, "accepted"};
}

TEST(FaultsBlock, BadValuesNameTheirLine) {
  // Line 6 is the block's first line (the header writes five).
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: compass, fault: dead}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: ir_top_00, fault: stuck_closed}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: wrist_switch, fault: noisy}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: ir_top_00, fault: noisy}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: ir_top_00, fault: dead, false_positive: 0.1}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  sensors:\n    - {sensor: ir_top_00, fault: dead, from_s: 31}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  compass: {offset_deg: 400}\n").first, 7);
  EXPECT_EQ(failure("faults:\n  wires:\n    - {wire: ir_rings}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  wires:\n    - {wire: ir_rings, drop: -0.1}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  boards:\n    - {board: tails, from_s: 1}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  cans:\n    - {can: can_1}\n").first, 8);
  EXPECT_EQ(failure("faults:\n  typo: []\n").first, 7);
  const auto [line, message] = failure("controller: {kind: script}\nfaults:\n  wires:\n    - {wire: ir_rings, drop: 1}\n");
  EXPECT_EQ(line, 9);  // the list under wires:
  EXPECT_NE(message.find("colony"), std::string::npos) << message;
}

}  // namespace
}  // namespace herbert::scenario
