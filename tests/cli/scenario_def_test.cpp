// loadScenario in-process: what a good file compiles to, and the file:line of each kind of
// mistake. The world and robot are empty placeholder files: the loader only checks that they
// exist (the trial and `herbert check` load them).

#include "sim/scenario_def.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/input_error.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert::scenario {
namespace {

using test_support::ScratchDir;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

class LoadScenario : public ::testing::Test {
 protected:
  LoadScenario() {
    dir_.write("world.yaml", "");
    dir_.write("robot.urdf", "");
  }
  /// The lines every scenario needs, followed by `rest`.
  static std::string withHeader(const std::string& rest) {
    return "name: test\n"              // 1
           "world: world.yaml\n"       // 2
           "robot: robot.urdf\n"       // 3
           "start:\n"                  // 4
           "  at_m: [0.5, -0.25]\n"    // 5
           "  heading_deg: 90\n"       // 6
           "duration_s: 10\n" +        // 7
           rest;
  }
  ScenarioDef load(const std::string& text) { return loadScenario(dir_.write("scenario.yaml", text)); }
  /// Loads `text`, expecting an InputError at `line` whose message contains `words`.
  void expectError(const std::string& text, int line, const std::string& words) {
    const std::string file = dir_.write("scenario.yaml", text);
    try {
      loadScenario(file);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  ScratchDir dir_;
};

TEST_F(LoadScenario, MinimalFileTakesTheDefaults) {
  const ScenarioDef def = load(withHeader(""));
  EXPECT_EQ(def.name, "test");
  EXPECT_EQ(def.file, std::filesystem::canonical(dir_ / "scenario.yaml").string());
  EXPECT_EQ(def.world_file, std::filesystem::canonical(dir_ / "world.yaml").string());
  EXPECT_EQ(def.robot_file, std::filesystem::canonical(dir_ / "robot.urdf").string());
  EXPECT_EQ(def.start.at_m, Eigen::Vector2d(0.5, -0.25));
  EXPECT_FALSE(def.start.region_max_m);
  EXPECT_DOUBLE_EQ(def.start.heading_rad, std::numbers::pi / 2);
  EXPECT_FALSE(def.start.heading_max_rad);
  EXPECT_EQ(def.duration_s, 10.0);
  EXPECT_EQ(def.physics_rate_hz, 240.0);
  EXPECT_EQ(def.trace_rate_hz, 20.0);
  EXPECT_EQ(def.seed, 1u);
  EXPECT_TRUE(def.stop_on_success);
  EXPECT_TRUE(def.success.empty());
  EXPECT_TRUE(def.failure.empty());
  EXPECT_TRUE(def.script.empty());
}

TEST_F(LoadScenario, ReadsEveryOptionalSection) {
  const ScenarioDef def = load(withHeader(
      "physics: {rate_hz: 480}\n"
      "trace: {rate_hz: 50}\n"
      "seed: 18446744073709551615\n"
      "stop_on_success: false\n"
      "success:\n"
      "  - can_held: {min_lift_m: 0.02}\n"
      "  - can_in_area: {min_m: [-1, -2], max_m: [1, 2]}\n"
      "  - robot_in_area: {}\n"
      "failure:\n"
      "  - can_fallen: {tilt_deg: 30}\n"));
  EXPECT_EQ(def.physics_rate_hz, 480.0);
  EXPECT_EQ(def.trace_rate_hz, 50.0);
  EXPECT_EQ(def.seed, 18446744073709551615u);
  EXPECT_FALSE(def.stop_on_success);
  ASSERT_EQ(def.success.size(), 3u);
  EXPECT_EQ(std::get<CanHeld>(def.success[0]).min_lift_m, 0.02);
  const auto& in_area = std::get<CanInArea>(def.success[1]);
  EXPECT_EQ(*in_area.min_m, Eigen::Vector2d(-1, -2));
  EXPECT_EQ(*in_area.max_m, Eigen::Vector2d(1, 2));
  const auto& robot_home = std::get<RobotInArea>(def.success[2]);
  EXPECT_FALSE(robot_home.min_m);  // the world's home area
  EXPECT_FALSE(robot_home.max_m);
  ASSERT_EQ(def.failure.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<CanFallen>(def.failure[0]).tilt_rad, 30 * kRadPerDeg);
}

TEST_F(LoadScenario, CriteriaDefaultsComeFromTheHeader) {
  const ScenarioDef def = load(withHeader("success: [can_held: {}]\nfailure: [can_fallen: {}]\n"));
  EXPECT_EQ(std::get<CanHeld>(def.success.at(0)).min_lift_m, CanHeld{}.min_lift_m);
  EXPECT_EQ(std::get<CanFallen>(def.failure.at(0)).tilt_rad, CanFallen{}.tilt_rad);
}

TEST_F(LoadScenario, StartRegionAndHeadingInterval) {
  const ScenarioDef def = load(
      "name: region\nworld: world.yaml\nrobot: robot.urdf\nduration_s: 5\n"
      "start:\n"
      "  region: {min_m: [-1, -1.5], max_m: [1, -0.5]}\n"
      "  heading_deg: [-180, 180]\n");
  EXPECT_EQ(def.start.at_m, Eigen::Vector2d(-1, -1.5));
  ASSERT_TRUE(def.start.region_max_m);
  EXPECT_EQ(*def.start.region_max_m, Eigen::Vector2d(1, -0.5));
  EXPECT_DOUBLE_EQ(def.start.heading_rad, -std::numbers::pi);
  ASSERT_TRUE(def.start.heading_max_rad);
  EXPECT_DOUBLE_EQ(*def.start.heading_max_rad, std::numbers::pi);
}

TEST_F(LoadScenario, ScriptStepsKeepTheirLinesAndOnlyTheCommandsGiven) {
  const ScenarioDef def = load(withHeader(
      "script:\n"                                                             // 8
      "  - {at_s: 0, translate: increase, rotate: decrease}\n"               // 9
      "  - {at_s: 1.5, arm: out_slightly_down, fingers: hold}\n"             // 10
      "  - at_s: 1.5\n"                                                      // 11
      "    fingers: none\n"));
  ASSERT_EQ(def.script.size(), 3u);
  const ScriptStep& a = def.script[0];
  EXPECT_EQ(a.line, 9);
  EXPECT_EQ(a.at_s, 0.0);
  EXPECT_EQ(a.translate, body::BaseDrive::Increase);
  EXPECT_EQ(a.rotate, body::BaseDrive::Decrease);
  EXPECT_FALSE(a.arm);
  EXPECT_FALSE(a.fingers);
  const ScriptStep& b = def.script[1];
  EXPECT_EQ(b.line, 10);
  EXPECT_EQ(b.arm, body::ArmDirection::OutSlightlyDown);
  ASSERT_TRUE(b.fingers);
  EXPECT_TRUE(b.fingers->open && b.fingers->close);  // hold = both wires (3.3)
  const ScriptStep& c = def.script[2];
  EXPECT_EQ(c.line, 11);
  ASSERT_TRUE(c.fingers);
  EXPECT_FALSE(c.fingers->open || c.fingers->close);  // none = neither wire
  EXPECT_FALSE(c.translate);
}

TEST_F(LoadScenario, EveryArmWordNamesItsDirection) {
  const std::vector<std::pair<std::string, body::ArmDirection>> words = {
      {"stop", body::ArmDirection::Stop},          {"up", body::ArmDirection::Up},
      {"down", body::ArmDirection::Down},          {"out", body::ArmDirection::Out},
      {"in", body::ArmDirection::In},              {"out_up", body::ArmDirection::OutUp},
      {"out_down", body::ArmDirection::OutDown},   {"in_up", body::ArmDirection::InUp},
      {"in_down", body::ArmDirection::InDown},     {"out_slightly_down", body::ArmDirection::OutSlightlyDown},
      {"down_slightly_out", body::ArmDirection::DownSlightlyOut},
  };
  ASSERT_EQ(words.size(), static_cast<std::size_t>(body::kArmDirectionCount + 1));
  for (const auto& [word, direction] : words) {
    const ScenarioDef def = load(withHeader("script: [{at_s: 0, arm: " + word + "}]\n"));
    EXPECT_EQ(def.script.at(0).arm, direction) << word;
  }
}

TEST_F(LoadScenario, FingerWordsSetTheWires) {
  const std::vector<std::tuple<std::string, bool, bool>> words = {
      {"open", true, false}, {"close", false, true}, {"hold", true, true}, {"none", false, false}};
  for (const auto& [word, open, close] : words) {
    const ScenarioDef def = load(withHeader("script: [{at_s: 0, fingers: " + word + "}]\n"));
    ASSERT_TRUE(def.script.at(0).fingers) << word;
    EXPECT_EQ(def.script[0].fingers->open, open) << word;
    EXPECT_EQ(def.script[0].fingers->close, close) << word;
  }
}

TEST_F(LoadScenario, EmptyFileHasNoLine) { expectError("", 0, "empty"); }

TEST_F(LoadScenario, TopLevelMustBeAMapping) { expectError("- name: test\n", 1, "mapping"); }

TEST_F(LoadScenario, UnknownTopLevelKey) { expectError(withHeader("colour: red\n"), 8, "unknown key 'colour'"); }

TEST_F(LoadScenario, MissingKeyPointsAtTheMapping) {
  expectError("name: test\nworld: world.yaml\nrobot: robot.urdf\nstart: {at_m: [0, 0], heading_deg: 0}\n", 1,
              "missing required key 'duration_s'");
}

TEST_F(LoadScenario, WorldMustExist) {
  expectError("name: test\nworld: nowhere.yaml\n", 2, "no such file");
}

TEST_F(LoadScenario, NameMustBeOnePathComponent) {
  expectError("name: ../escape\n", 1, "name of letters");
}

TEST_F(LoadScenario, DurationMustBeAPositiveNumber) {
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart: {at_m: [0, 0], heading_deg: 0}\n"
              "duration_s: .nan\n",
              5, "finite number");
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart: {at_m: [0, 0], heading_deg: 0}\n"
              "duration_s: 0\n",
              5, "finite number");
}

TEST_F(LoadScenario, PhysicsRateInRange) {
  expectError(withHeader("physics:\n  rate_hz: 20\n"), 9, ">= 30 and <= 2000");
  expectError(withHeader("physics:\n  rate_hz: -240\n"), 9, ">= 30");
}

TEST_F(LoadScenario, TraceNoFasterThanPhysics) {
  expectError(withHeader("physics: {rate_hz: 100}\ntrace:\n  rate_hz: 200\n"), 10, "<= 100");
}

TEST_F(LoadScenario, StartNeedsExactlyOnePositionForm) {
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart:\n  heading_deg: 0\n", 5, "at_m");
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart:\n  at_m: [0, 0]\n"
              "  region: {min_m: [0, 0], max_m: [1, 1]}\n",
              6, "not both");
}

TEST_F(LoadScenario, RegionCornersInOrder) {
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart:\n"
              "  region:\n    min_m: [0, 0]\n    max_m: [1, -1]\n",
              7, "max_m at least min_m");
}

TEST_F(LoadScenario, HeadingIntervalInOrder) {
  expectError("name: t\nworld: world.yaml\nrobot: robot.urdf\nstart:\n  at_m: [0, 0]\n  heading_deg: [90, 0]\n",
              6, "lo <= hi");
}

TEST_F(LoadScenario, BadEnumWordListsTheWords) {
  expectError(withHeader("script:\n  - at_s: 0\n    arm: sideways\n"), 10, "out_slightly_down");
  expectError(withHeader("script:\n  - at_s: 0\n    translate: faster\n"), 10, "increase, decrease, hold");
  expectError(withHeader("script:\n  - at_s: 0\n    fingers: squeeze\n"), 10, "open, close, hold, none");
}

TEST_F(LoadScenario, ScriptStepsInTimeOrderWithinTheDuration) {
  expectError(withHeader("script:\n  - {at_s: 2, arm: up}\n  - {at_s: 1, arm: down}\n"), 10, "time order");
  expectError(withHeader("script:\n  - {at_s: 11, arm: up}\n"), 9, "<= 10");
}

TEST_F(LoadScenario, ScriptStepMustCommandSomething) {
  expectError(withHeader("script:\n  - at_s: 1\n"), 9, "at least one of");
}

TEST_F(LoadScenario, OneCriterionPerItem) {
  expectError(withHeader("success:\n  - can_held: {}\n    robot_in_area: {}\n"), 10, "one criterion per list item");
  expectError(withHeader("success:\n  - can_dropped: {}\n"), 9, "unknown key 'can_dropped'");
  expectError(withHeader("failure:\n  - {}\n"), 9, "expected one of: can_fallen");
}

TEST_F(LoadScenario, AreaNeedsBothCornersOrNeither) {
  expectError(withHeader("success:\n  - can_in_area:\n      min_m: [0, 0]\n"), 10, "both min_m and max_m");
}

TEST_F(LoadScenario, TiltInRange) {
  expectError(withHeader("failure:\n  - can_fallen: {tilt_deg: 0}\n"), 9, "finite number");
}

TEST_F(LoadScenario, SeedIsAWholeNumber) {
  expectError(withHeader("seed: -3\n"), 8, "whole number");
  expectError(withHeader("seed: 1.5\n"), 8, "whole number");
}

TEST_F(LoadScenario, KeyWithoutValue) { expectError(withHeader("seed: ~\n"), 8, "has no value"); }

TEST_F(LoadScenario, ExperimentBlock) {
  const ScenarioDef none = load(withHeader(""));
  EXPECT_FALSE(none.experiment.trials);
  EXPECT_FALSE(none.experiment.report);
  EXPECT_FALSE(none.experiment.baseline);
  const ScenarioDef def = load(withHeader(
      "experiment:\n"
      "  trials: 40\n"
      "  report: {rate: 0.9, trials: 40, source: \"report 3.4, swivel\"}\n"
      "  min_rate_for_regression: 0.8\n"));
  EXPECT_EQ(def.experiment.trials, 40);
  ASSERT_TRUE(def.experiment.report);
  EXPECT_EQ(def.experiment.report->rate, 0.9);
  EXPECT_EQ(def.experiment.report->trials, 40);
  EXPECT_EQ(def.experiment.report->source, "report 3.4, swivel");
  EXPECT_EQ(def.experiment.min_rate_for_regression, 0.8);
  const ScenarioDef measured = load(withHeader("experiment: {baseline: {successes: 17, trials: 20}}\n"));
  ASSERT_TRUE(measured.experiment.baseline);
  EXPECT_EQ(measured.experiment.baseline->successes, 17);
  EXPECT_EQ(measured.experiment.baseline->trials, 20);
}

TEST_F(LoadScenario, ExperimentMistakes) {
  expectError(withHeader("experiment: {trials: 0}\n"), 8, "from 1 to 1000000");
  expectError(withHeader("experiment:\n  report: {rate: 1.5, trials: 40, source: x}\n"), 9, ">= 0 and <= 1");
  expectError(withHeader("experiment:\n  report: {rate: 0.9, trials: 40}\n"), 9, "missing required key 'source'");
  expectError(withHeader("experiment:\n  report: {rate: 0.9, trials: 40, source: x}\n  baseline: {successes: 1, trials: 2}\n"), 10,
              "either report or baseline");
  expectError(withHeader("experiment:\n  baseline: {successes: 3, trials: 2}\n"), 9, "no more than trials");
  expectError(withHeader("experiment: {min_rate_for_regression: -0.1}\n"), 8, ">= 0 and <= 1");
  expectError(withHeader("experiment: {figure: 0.9}\n"), 8, "unknown key 'figure'");
}

}  // namespace
}  // namespace herbert::scenario
