// The MuJoCo scene of `herbert bench-peer` (peer/): what MuJoCo compiles from Herbert's URDF and
// the lab, and that its rangefinders read what the geometry says and what Bullet's rays read.

#include <gtest/gtest.h>

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>

#include "peer/mujoco_scene.hpp"
#include "peer/ring_rays.hpp"
#include "peer/scene_of_trial.hpp"
#include "sensors/sensor_faults.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial_loop.hpp"

namespace herbert {
namespace {

using peer::MujocoScene;

constexpr const char* kLab = "tests/data/bench/lab-south-wall.yaml";
// models/herbert.urdf: 9 moving joints (shoulder, elbow, wrist, wrist_pivot, the four pivots of
// the two parallelograms' rods and brackets, jaw_left, jaw_right); its other 40 joints are fixed
// and MuJoCo fuses their links (sensor frames, tip switches) into their parents.
constexpr int kUrdfMovingJoints = 9;
constexpr int kLabCans = 1;  // worlds/lab.yaml: can_1
// world + base_link + a body per moving joint + one per can.
constexpr int kBodies = 1 + 1 + kUrdfMovingJoints + kLabCans;
// The moving joints, the base's x, y and yaw, a free joint per can.
constexpr int kJoints = kUrdfMovingJoints + 3 + kLabCans;
constexpr int kDofs = kUrdfMovingJoints + 3 + 6 * kLabCans;
// Report 5.1: 16 IRs in the bottom ring, 14 in the top.
constexpr int kRangefinders = 16 + 14;
// Servos on x, y, yaw and on the URDF's driven joints (effort > 0, not mimics): shoulder, elbow,
// jaw_left. Equalities: the two parallelograms' closures and jaw_right mimicking jaw_left.
constexpr int kActuators = 3 + 3;
constexpr int kEqualities = 2 + 1;

constexpr double kRingRadius_m = 0.2286;     // the base's radius (models/herbert_dims.py)
constexpr double kWallFace_m = 2.5 - 0.05;   // lab walls' centre line less half their 0.1 m
constexpr double kStartY_m = -2.0;           // the scenario's start
constexpr double kTolerance_m = 1e-3;

class MujocoSceneTest : public ::testing::Test {
 protected:
  MujocoSceneTest()
      : scenario_(scenario::loadScenario(kLab)),
        loop_(scenario_, scenario_.seed, TrialLoop::Striper::ForTheColony, TrialLoop::Stages::Physics),
        def_(peer::peerSceneOf(loop_, scenario_)) {}

  int rangefinder(const MujocoScene& scene, const std::string& name) const {
    for (int i = 0; i < scene.rangefinders(); ++i)
      if (scene.rangefinderName(i) == name) return i;
    ADD_FAILURE() << "no rangefinder " << name;
    return 0;
  }

  scenario::ScenarioDef scenario_;
  TrialLoop loop_;
  peer::PeerSceneDef def_;
};

TEST_F(MujocoSceneTest, CompilesWithTheUrdfsBodiesJointsAndTheRingsRangefinders) {
  int moving = 0;
  for (const auto& [name, joint] : def_.robot.model->joints_) moving += joint->type != urdf::Joint::FIXED;
  ASSERT_EQ(moving, kUrdfMovingJoints);  // the counts below are stated for this URDF
  const MujocoScene scene(def_);
  const peer::MujocoModelSummary m = scene.summary();
  EXPECT_EQ(m.bodies, kBodies);
  EXPECT_EQ(m.joints, kJoints);
  EXPECT_EQ(m.dofs, kDofs);
  EXPECT_EQ(m.rangefinders, kRangefinders);
  EXPECT_EQ(m.actuators, kActuators);
  EXPECT_EQ(m.equalities, kEqualities);
  EXPECT_DOUBLE_EQ(m.timestep_s, 1.0 / scenario_.physics_rate_hz);
  EXPECT_EQ(scene.warnings(), "");
}

TEST_F(MujocoSceneTest, RangefindersReadTheWallsDistances) {
  MujocoScene scene(def_);
  // Square on to the south wall and, over the bench and its can, to the north wall.
  const double south_m = kWallFace_m + kStartY_m - kRingRadius_m;   // 0.2214
  const double north_m = kWallFace_m - kStartY_m - kRingRadius_m;   // 4.2214
  EXPECT_NEAR(scene.range_m(rangefinder(scene, "ir_top_10")), south_m, kTolerance_m);
  EXPECT_NEAR(scene.range_m(rangefinder(scene, "ir_top_03")), north_m, kTolerance_m);
  // Held by its servos, the base stays put: the readings still hold a simulated second later.
  for (int i = 0; i < 240; ++i) scene.step();
  EXPECT_NEAR(scene.range_m(rangefinder(scene, "ir_top_10")), south_m, kTolerance_m);
  EXPECT_NEAR(scene.range_m(rangefinder(scene, "ir_top_03")), north_m, kTolerance_m);
  EXPECT_EQ(scene.warnings(), "");
}

/// The parked hand's back lies this near the top ring's front sensors (measured 0.040 m; chosen
/// bound: well inside the ring IR's reach and nearer than any wall of the scene).
constexpr double kHandWithin_m = 0.1;

TEST_F(MujocoSceneTest, RangefindersReadWhatBulletsRaysRead) {
  const MujocoScene scene(def_);
  const peer::RingRays rays(loop_.sensors());
  std::vector<double> bullet_m;
  rays.cast(loop_.sim(), bullet_m);
  ASSERT_EQ(rays.count(), scene.rangefinders());
  int compared = 0;
  for (int i = 0; i < rays.count(); ++i) {
    SCOPED_TRACE(scene.rangefinderName(i));
    EXPECT_EQ(rays.mounts()[i].name, scene.rangefinderName(i));
    const double mujoco_m = scene.range_m(i);
    // The front two top sensors look into the parked hand (report 5.1: "blocked by the hand",
    // sensors::realHerbertFaults). MuJoCo's rangefinders see every body but their own; the
    // simulator's IR rays pass through the robot, whose blocked sensors are a stated fault.
    if (sensors::realHerbertFaults().blocked.contains(scene.rangefinderName(i))) {
      EXPECT_TRUE(mujoco_m > 0.0 && mujoco_m < kHandWithin_m) << mujoco_m;
      continue;
    }
    // Both engines find the same first world surface within the IR's reach (double-precision
    // Bullet rays are within 0.6 mm of exact, shared/bullet-notes.md).
    if (bullet_m[i] < 0.0) {
      EXPECT_TRUE(mujoco_m < 0.0 || mujoco_m > rays.reach_m(i) - kTolerance_m) << mujoco_m;
      continue;
    }
    EXPECT_NEAR(mujoco_m, bullet_m[i], kTolerance_m);
    ++compared;
  }
  EXPECT_GE(compared, 1);  // at least ir_top_10 sees the south wall
}

TEST_F(MujocoSceneTest, HoldsTheRobotStill) {
  MujocoScene scene(def_);
  const robot::PlanarPose start = scene.basePose();
  for (int i = 0; i < 2 * 240; ++i) scene.step();
  const robot::PlanarPose end = scene.basePose();
  EXPECT_LT(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m), kTolerance_m);
  EXPECT_LT(std::abs(end.yaw_rad - start.yaw_rad), 1e-3);
  EXPECT_NEAR(scene.time_s(), 2.0, 1e-9);
  EXPECT_EQ(scene.warnings(), "");
}

TEST_F(MujocoSceneTest, AUrdfMujocoRefusesIsAnInputError) {
  def_.robot.file = "tests/data/broken/urdf_truncated.urdf";
  EXPECT_THROW(MujocoScene scene(def_), InputError);
}

}  // namespace
}  // namespace herbert
