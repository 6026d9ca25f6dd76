// The robot's start is drawn clear of the world's solids, and a fixed start inside one is an
// error at the scenario's start line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/start_clearance.hpp"
#include "sim/trial.hpp"
#include "sim/world_def.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

TEST(StartClearance, AFixedStartInsideTheBenchIsAnErrorAtItsLine) {
  const std::string path = test::sourcePath("tests/data/broken/scenario_start_in_bench.yaml");
  const auto scenario = scenario::loadScenario(path);
  try {
    runTrial(scenario, 1);
    FAIL() << "a start inside the bench ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), testing::HasSubstr("puts the robot's body into 'bench_1/"));
  }
}

TEST(StartClearance, DrawnStartsLeaveTheBodyClearOfTheWall) {
  // A region against the lab's east wall (its clear face at x = 2.45 m): only the strip within
  // x <= 2.45 - 9" (the base's radius) leaves the body clear, about a tenth of the region.
  auto scenario = scenario::loadScenario(test::sourcePath("scenarios/random-start.yaml"));
  scenario.start.at_m = {2.2, -0.2};
  scenario.start.region_max_m = Eigen::Vector2d(2.45, 0.2);
  scenario.start.choices_m.clear();
  const world::WorldDef world = world::loadWorld(scenario.world_file);
  const robot::RobotDescription robot = robot::loadRobot(scenario.robot_file);
  Rng placements(7);
  for (int i = 0; i < 50; ++i) {
    const robot::PlanarPose p = drawClearStart(scenario, world, robot, placements);
    EXPECT_LE(p.x_m, 2.45 - 9 * 0.0254 + 1e-6) << "draw " << i;
    EXPECT_GE(p.x_m, 2.2);
  }
}

}  // namespace
}  // namespace herbert
