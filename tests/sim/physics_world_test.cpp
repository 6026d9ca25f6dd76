// PhysicsWorld's account of its solver's work (what `herbert bench` reports): sweeps per step
// and solves that stop at the sweep cap, against counts worked out from the solver's rules.

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include "sim/physics_world.hpp"

namespace herbert {
namespace {

constexpr double kStep_s = 1.0 / 240;

/// A 1 kg box of 0.1 m sides, its centre `height_m` above a static ground box's top (z = 0).
struct BoxOnGround {
  explicit BoxOnGround(PhysicsWorld& world, double height_m) {
    ground_shape.setMargin(0.001);
    box_shape.setMargin(0.001);
    btRigidBody::btRigidBodyConstructionInfo g(0.0, nullptr, &ground_shape);
    g.m_startWorldTransform.setOrigin(btVector3(0, 0, -0.5));
    ground = std::make_unique<btRigidBody>(g);
    btVector3 inertia;
    box_shape.calculateLocalInertia(1.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo b(1.0, nullptr, &box_shape, inertia);
    b.m_startWorldTransform.setOrigin(btVector3(0, 0, height_m));
    box = std::make_unique<btRigidBody>(b);
    box->setActivationState(DISABLE_DEACTIVATION);  // a sleeping box would leave the solver
    world.dynamics().addRigidBody(ground.get());
    world.dynamics().addRigidBody(box.get());
    world_ = &world;
  }
  ~BoxOnGround() {
    world_->dynamics().removeRigidBody(box.get());
    world_->dynamics().removeRigidBody(ground.get());
  }
  btBoxShape ground_shape{btVector3(5, 5, 0.5)};
  btBoxShape box_shape{btVector3(0.05, 0.05, 0.05)};
  std::unique_ptr<btRigidBody> ground, box;
  PhysicsWorld* world_ = nullptr;
};

// A falling box touches nothing: one sweep a step finds no row to change, so no solve is capped.
TEST(PhysicsWorld, AFreeFallSweepsOnceAStep) {
  PhysicsWorld world;
  BoxOnGround rig(world, 10.0);  // 10 m up: 0.19 m of fall in 48 steps
  for (int k = 0; k < 48; ++k) world.step(kStep_s);
  const SolverWork work = world.solverWork();
  EXPECT_EQ(work.steps, 48);
  EXPECT_EQ(work.sweeps, 48);
  EXPECT_EQ(work.capped, 0);
}

// A box resting on the ground with one sweep allowed and no tolerance: Bullet warm-starts each
// contact with 0.85 of its last impulse, so every sweep must add the rest of the box's weight
// over the step and changes a row: every solve stops at the cap.
TEST(PhysicsWorld, ARestingBoxAtAOneSweepCapIsCappedEveryStep) {
  PhysicsWorldDef def;
  def.solver_iterations = 1;
  def.residual_threshold_ns = 0;
  PhysicsWorld world(def);
  BoxOnGround rig(world, 0.05);  // resting on the ground's top
  for (int k = 0; k < 240; ++k) world.step(kStep_s);
  const SolverWork work = world.solverWork();
  EXPECT_EQ(work.steps, 240);
  EXPECT_EQ(work.sweeps, 240);
  EXPECT_EQ(work.capped, 240);
  EXPECT_NEAR(rig.box->getWorldTransform().getOrigin().z(), 0.05, 0.005);  // it did rest there
}

// The default settings: a resting box converges within the tolerance (1 mN s) in a few sweeps.
TEST(PhysicsWorld, ARestingBoxConvergesBeforeTheCap) {
  PhysicsWorld world;
  BoxOnGround rig(world, 0.05);
  for (int k = 0; k < 240; ++k) world.step(kStep_s);
  const SolverWork work = world.solverWork();
  EXPECT_EQ(work.capped, 0);
  EXPECT_LT(work.sweeps, 240 * PhysicsWorldDef{}.solver_iterations / 5);  // under 10 sweeps a step
}

}  // namespace
}  // namespace herbert
