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
  // Never stop iterating early: the solver's residual leaves out multibody constraint rows, so
  // in a world without rigid contacts it reads 0 after one sweep and the parallelogram loops,
  // motors and gears would be solved by a single Gauss-Seidel pass.
  world_->getSolverInfo().m_leastSquaresResidualThreshold = -1.0;
  world_->getSolverInfo().m_erp = def.error_reduction;

  // Two friction directions, kept from step to step: without them a can on a table creeps
  // millimetres a minute.
  world_->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;

}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::step(double dt_s) { world_->stepSimulation(dt_s, 0, dt_s); }

}  // namespace herbert
