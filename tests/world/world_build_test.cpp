// The Bullet world built from a world file: cans at rest stay at rest, every object is tagged
// with its material, and the BuiltWorld takes everything with it when it goes.

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "sim/collision_groups.hpp"
#include "sim/input_error.hpp"
#include "sim/random.hpp"
#include "sim/world_build.hpp"
#include "sim/world_def.hpp"
#include "test_worlds.hpp"

namespace herbert::world {
namespace {

constexpr double kRate_hz = 240.0;  // the default physics rate (design.md)

/// A plain discrete dynamics world with gravity along -z.
struct Dynamics {
  Dynamics() : dispatcher(&configuration), world(&dispatcher, &broadphase, &solver, &configuration) {
    world.setGravity(btVector3(0, 0, -9.81));
  }
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
};

Eigen::Vector3d position(const btRigidBody& body) {
  const btVector3& p = body.getWorldTransform().getOrigin();
  return {p.x(), p.y(), p.z()};
}

/// Angle between the can's axis and the vertical, rad.
double tilt(const btRigidBody& body) {
  const double up = body.getWorldTransform().getBasis().getColumn(2).z();
  return std::acos(std::clamp(up, -1.0, 1.0));
}

TEST(WorldBuild, CansAtRestStayAtRest) {
  for (const char* file : {"office.yaml", "lab.yaml"}) {
    const WorldDef def = loadWorld(test::worldFile(file));
    Dynamics dynamics;
    Rng placements = stream(3, "placements");
    const BuiltWorld built(def, dynamics.world, placements);
    ASSERT_EQ(built.cans().size(), def.cans.size());
    std::vector<Eigen::Vector3d> start;
    for (const BuiltCan& c : built.cans()) {
      start.push_back(position(*c.body));
      EXPECT_EQ(tilt(*c.body), 0.0) << c.name;  // placed upright
    }
    for (int step = 0; step < 2 * kRate_hz; ++step) dynamics.world.stepSimulation(1 / kRate_hz, 1, 1 / kRate_hz);
    for (std::size_t i = 0; i < built.cans().size(); ++i) {
      const BuiltCan& c = built.cans()[i];
      // A can standing on a flat support is in equilibrium: after 2 s it is where it was, to
      // within 1 mm and 1 degree of contact jitter.
      EXPECT_LT((position(*c.body) - start[i]).norm(), 1e-3) << file << ": " << c.name;
      EXPECT_LT(tilt(*c.body), std::numbers::pi / 180) << file << ": " << c.name;
    }
  }
}

TEST(WorldBuild, LabCanStandsOnTheBenchTop) {
  const WorldDef def = loadWorld(test::worldFile("lab.yaml"));
  Dynamics dynamics;
  Rng placements = stream(1, "placements");
  const BuiltWorld built(def, dynamics.world, placements);
  ASSERT_EQ(built.cans().size(), 1u);
  const BuiltCan& can = built.cans()[0];
  EXPECT_EQ(can.name, "can_1");
  // Centre half a can (0.061 m) above the 0.75 m top, at (0, 1.35).
  EXPECT_NEAR((position(*can.body) - Eigen::Vector3d(0, 1.35, 0.75 + 0.061)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(can.radius_m, 0.033, 1e-12);
  EXPECT_NEAR(can.height_m, 0.122, 1e-12);
  EXPECT_NEAR(1 / can.body->getInvMass(), 0.015, 1e-12);
  EXPECT_EQ(can.body->getActivationState(), ACTIVE_TAG);  // awake, free to sleep when still
  EXPECT_NEAR(can.body->getLinearSleepingThreshold(), kCanSleepSpeed_mps, 1e-15);
  EXPECT_NEAR(can.body->getAngularSleepingThreshold(), kCanSleepSpin_radps, 1e-15);
  EXPECT_NEAR(can.body->getSpinningFriction(), 0.002, 1e-15);  // bullet-notes: holding a can
  EXPECT_EQ(can.body->getRollingFriction(), 0.0);
  EXPECT_NEAR(can.body->getFriction(), 0.8, 1e-12);  // aluminium in lab.yaml
  EXPECT_EQ(can.body->getBroadphaseHandle()->m_collisionFilterGroup, kGroupCan);
  EXPECT_EQ(can.body->getBroadphaseHandle()->m_collisionFilterMask, kMaskCan);
  EXPECT_NEAR(can.body->getCollisionShape()->getMargin(), kCollisionMargin_m, 1e-15);
}

TEST(WorldBuild, LyingCanLiesAlongItsYawAndStaysPut) {
  const WorldDef def = loadWorldString(test::kHead + "cans:\n  - {name: c, at_m: [2, 2], upright: false, yaw_deg: 30, material: tile}\n" +
                                           test::kHome,
                                       test::kInlineFile);
  Dynamics dynamics;
  Rng placements = stream(1, "placements");
  const BuiltWorld built(def, dynamics.world, placements);
  const btRigidBody& can = *built.cans()[0].body;
  // Centre one radius above the floor; axis horizontal, 30 degrees from +x.
  EXPECT_NEAR((position(can) - Eigen::Vector3d(2, 2, 0.033)).norm(), 0.0, 1e-12);
  const btVector3 axis = can.getWorldTransform().getBasis().getColumn(2);
  EXPECT_NEAR(axis.z(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), std::numbers::pi / 6, 1e-12);
  for (int step = 0; step < 2 * kRate_hz; ++step) dynamics.world.stepSimulation(1 / kRate_hz, 1, 1 / kRate_hz);
  // A cylinder lying on a plane is in (neutral) equilibrium too.
  EXPECT_LT((position(can) - Eigen::Vector3d(2, 2, 0.033)).norm(), 1e-3);
}

TEST(WorldBuild, EveryObjectCarriesItsMaterialAndRobotLinksNone) {
  const WorldDef def = loadWorld(test::worldFile("office.yaml"));
  Dynamics dynamics;
  Rng placements = stream(1, "placements");
  const BuiltWorld built(def, dynamics.world, placements);
  const btCollisionObjectArray& objects = dynamics.world.getCollisionObjectArray();
  // The floor, every static part, every can.
  ASSERT_EQ(objects.size(), static_cast<int>(1 + def.parts.size() + def.cans.size()));
  int meshes = 0;
  EXPECT_EQ(BuiltWorld::materialOf(*objects[0]), def.floor_material);
  for (std::size_t i = 0; i < def.parts.size(); ++i) {
    const btCollisionObject& o = *objects[static_cast<int>(1 + i)];
    EXPECT_EQ(BuiltWorld::materialOf(o), def.parts[i].material) << def.parts[i].name;
    EXPECT_EQ(o.getFriction(), def.materials[def.parts[i].material].friction) << def.parts[i].name;
    EXPECT_TRUE(o.isStaticObject()) << def.parts[i].name;
    EXPECT_EQ(o.getBroadphaseHandle()->m_collisionFilterGroup, kGroupStatic);
    EXPECT_EQ(o.getBroadphaseHandle()->m_collisionFilterMask, kMaskStatic);
    const int shape = o.getCollisionShape()->getShapeType();
    if (shape == TRIANGLE_MESH_SHAPE_PROXYTYPE) ++meshes;
  }
  EXPECT_EQ(meshes, 1);  // the waste bin, a btBvhTriangleMeshShape
  for (const BuiltCan& c : built.cans()) EXPECT_EQ(BuiltWorld::materialOf(*c.body), def.materialIndex("aluminium"));
  // A robot link: Bullet's default user index -1, or its owner's own numbering.
  btCollisionObject link;
  EXPECT_EQ(BuiltWorld::materialOf(link), -1);
  link.setUserIndex(0);
  EXPECT_EQ(BuiltWorld::materialOf(link), -1);
}

TEST(WorldBuild, DestructionRemovesEverything) {
  const WorldDef def = loadWorld(test::worldFile("office.yaml"));
  Dynamics dynamics;
  {
    Rng placements = stream(1, "placements");
    const BuiltWorld built(def, dynamics.world, placements);
    EXPECT_GT(dynamics.world.getNumCollisionObjects(), 0);
    dynamics.world.stepSimulation(1 / kRate_hz, 1, 1 / kRate_hz);
  }
  EXPECT_EQ(dynamics.world.getNumCollisionObjects(), 0);
}

TEST(WorldBuild, FailedPlacementAddsNothing) {
  const WorldDef def = loadWorldString(test::kHead +
                                           "furniture:\n  - {name: b, kind: box, at_m: [2, 2], size_m: [0.3, 0.3, 0.7], material: tile}\n"
                                           "cans:\n  - {name: c, on: b, count: 40, material: tile}\n" + test::kHome,
                                       test::kInlineFile);
  Dynamics dynamics;
  Rng placements = stream(1, "placements");
  EXPECT_THROW({ const BuiltWorld built(def, dynamics.world, placements); }, InputError);
  EXPECT_EQ(dynamics.world.getNumCollisionObjects(), 0);
}

TEST(WorldBuild, CanInertiaIsAThinClosedShell) {
  // Closed form for a shell of even wall: side share h/(h+r), ends r/(h+r) of the mass;
  // axis: m_side r^2 + m_ends r^2/2; diameter: m_side (r^2/2 + h^2/12) + m_ends (r^2/4 + h^2/4).
  const double m = 0.015, r = 0.033, h = 0.122;
  const double side = m * h / (h + r), ends = m * r / (h + r);
  const Eigen::Vector3d i = canInertia(m, r, h);
  EXPECT_NEAR(i.z(), side * r * r + ends * r * r / 2, 1e-15);
  EXPECT_NEAR(i.x(), side * (r * r / 2 + h * h / 12) + ends * (r * r / 4 + h * h / 4), 1e-15);
  EXPECT_EQ(i.x(), i.y());
  // Between a solid cylinder (m r^2 / 2) and a bare tube (m r^2) about the axis.
  EXPECT_GT(i.z(), m * r * r / 2);
  EXPECT_LT(i.z(), m * r * r);
}

}  // namespace
}  // namespace herbert::world
