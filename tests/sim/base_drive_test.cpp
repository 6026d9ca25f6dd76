// The synchro-drive base (3.6): timed commands give closed-form distances and turns.
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixtures.hpp"

namespace herbert {
namespace {

using body::BaseDrive;

TEST(BaseDrive, DrivesOneMetreAsCommanded) {
  test::Rig rig(test::emptyWorld());
  const BaseDriveDef def;
  body::ActuatorCommands c;
  c.translate = BaseDrive::Increase;
  // Increase for 1 m / speed (a whole number of command periods), then stop: the symmetric
  // acceleration and braking ramps cancel, so the distance is speed x time.
  const double seconds = 1.0 / def.speed_mps;
  rig.run(c, seconds);
  c.translate = BaseDrive::Hold;
  rig.run(c, 2.0);
  const auto pose = rig.sim->body().basePose();
  EXPECT_NEAR(pose.x_m, 1.0, 0.01);    // within 1 cm
  EXPECT_NEAR(pose.y_m, 0.0, 0.002);   // no sideways creep
  EXPECT_NEAR(pose.yaw_rad, 0.0, 1e-3);
  EXPECT_NEAR(rig.sim->hardware().baseReadout().odometer_m, 1.0, 0.01);
  EXPECT_NEAR(rig.sim->body().baseVelocity().norm(), 0.0, 1e-3);  // stopped
}

TEST(BaseDrive, TurnsNinetyDegreesAsCommanded) {
  test::Rig rig(test::emptyWorld(), {0.5, -0.5, 0.3});
  const BaseDriveDef def;
  body::ActuatorCommands c;
  c.rotate = BaseDrive::Increase;
  rig.run(c, (M_PI / 2) / def.turn_rate_radps);
  c.rotate = BaseDrive::Hold;
  rig.run(c, 2.0);
  const auto pose = rig.sim->body().basePose();
  // turn rate x time, less the backlash taken up before the body moves (1 degree play, half of
  // it from the centred start) and the stiction delay: within 2 degrees of 90.
  EXPECT_NEAR(pose.yaw_rad - 0.3, M_PI / 2, 2.0 * M_PI / 180);
  EXPECT_NEAR(pose.x_m, 0.5, 1e-3);  // turns in place
  EXPECT_NEAR(pose.y_m, -0.5, 1e-3);
}

TEST(BaseDrive, ShortestTurnIsAboutFiveDegrees) {
  // 3.6: "the minimum achievable turn is about 5 degrees": one command period at the turn rate.
  test::Rig rig(test::emptyWorld());
  const BaseDriveDef def;
  body::ActuatorCommands c;
  c.rotate = BaseDrive::Decrease;
  rig.sim->step(c);
  c.rotate = BaseDrive::Hold;
  rig.run(c, 2.0);
  const double turned_deg = -rig.sim->body().basePose().yaw_rad * 180 / M_PI;
  EXPECT_GT(turned_deg, 3.0);
  EXPECT_LT(turned_deg, 7.0);
}

TEST(BaseDrive, ReversingATurnFirstTakesUpTheBacklash) {
  test::Rig rig(test::emptyWorld());
  body::ActuatorCommands c;
  c.rotate = BaseDrive::Increase;
  rig.run(c, 1.0);
  c.rotate = BaseDrive::Hold;
  rig.run(c, 1.0);
  const double before = rig.sim->body().basePose().yaw_rad;
  c.rotate = BaseDrive::Decrease;
  rig.run(c, 1.0);
  c.rotate = BaseDrive::Hold;
  rig.run(c, 1.0);
  const double back = before - rig.sim->body().basePose().yaw_rad;
  // The same command time turns less on the way back: the full 1 degree play is lost.
  EXPECT_NEAR(before - back, BaseDriveDef{}.backlash_rad / 2, 0.003);
}

TEST(BaseDrive, StallsAgainstAWall) {
  auto w = test::emptyWorld();
  test::addBox(w, "kerb", {1.0, 0, 0.15}, {0.1, 3.0, 0.3});  // face at x = 0.95, below the parked hand
  test::Rig rig(std::move(w));
  body::ActuatorCommands c;
  c.translate = BaseDrive::Increase;
  rig.run(c, 4.0);
  const auto pose = rig.sim->body().basePose();
  EXPECT_NEAR(pose.x_m, 0.95 - 9 * 0.0254, 0.01);  // stopped by the wall, not through it
  EXPECT_TRUE(rig.sim->hardware().baseReadout().stalled);  // 5.1: exerting itself, not moving
  c.translate = BaseDrive::Decrease;
  rig.run(c, 1.0);
  EXPECT_FALSE(rig.sim->hardware().baseReadout().stalled);
}

// An untouched can sleeps (world_build.hpp: its contacts leave the solver once it has stayed
// under 1 mm/s for Bullet's 2 s), and the base driving into it wakes it: a can on the floor
// 0.37 m ahead of the base's front is asleep after 3 s, and 1 m of driving pushes it along.
TEST(BaseDrive, WakesASleepingCanAndPushesIt) {
  auto w = test::emptyWorld();
  test::addCan(w, "can", {0.6, 0, 0});
  test::Rig rig(std::move(w));
  const btRigidBody& can = *rig.sim->world().cans().at(0).body;
  body::ActuatorCommands c;
  rig.run(c, 3.0);
  EXPECT_EQ(can.getActivationState(), ISLAND_SLEEPING);
  c.translate = BaseDrive::Increase;
  rig.run(c, 1.0 / BaseDriveDef{}.speed_mps);
  EXPECT_NE(can.getActivationState(), ISLAND_SLEEPING);
  // The front (9" from the centre) meets the can after 0.34 m and pushes it for the rest of
  // the metre: at least 0.5 m however it slides off the bumper (chosen margin).
  EXPECT_GT(can.getWorldTransform().getOrigin().x() - 0.6, 0.5);
}

}  // namespace
}  // namespace herbert
