// Divergence detection: a blown-up state is named, never stepped on silently.
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_fixtures.hpp"

namespace herbert {
namespace {

TEST(PhysicsHealth, AHealthyRobotAtRestPasses) {
  test::Rig rig(test::emptyWorld());
  rig.run({}, 1.0);
  EXPECT_FALSE(rig.sim->health());
}

TEST(PhysicsHealth, NamesTheLinkWhoseStateWentNaN) {
  test::Rig rig(test::emptyWorld());
  const int link = rig.sim->body().jointLink("elbow");
  rig.sim->body().multibody().setJointVel(link, std::numeric_limits<double>::quiet_NaN());
  const auto bad = rig.sim->health();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("forearm"), std::string::npos) << *bad;
}

TEST(PhysicsHealth, NamesACanFlyingAbsurdlyFast) {
  auto w = test::emptyWorld();
  test::addCan(w, "can_7", {2, 0, 0});
  test::Rig rig(std::move(w));
  rig.sim->world().cans().at(0).body->setLinearVelocity(btVector3(0, 0, 50));  // 50 m/s > 20 m/s
  const auto bad = rig.sim->health();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("can_7"), std::string::npos) << *bad;
}

}  // namespace
}  // namespace herbert
