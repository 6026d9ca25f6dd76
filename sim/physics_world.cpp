#include "sim/physics_world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>


namespace herbert {

PhysicsWorld::PhysicsWorld(const PhysicsWorldDef& def)
    : config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                          config_.get())) {
  world_->setGravity(btVector3(0, 0, -def.gravity_mps2));
  world_->getSolverInfo().m_numIterations = def.solver_iterations;

}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::step(double dt_s) { world_->stepSimulation(dt_s, 0, dt_s); }

}  // namespace herbert
