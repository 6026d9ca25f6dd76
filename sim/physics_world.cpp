#include "sim/physics_world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <algorithm>
#include <vector>

namespace herbert {
namespace {

/// Bullet's multibody solver with a residual that counts every row: the largest change of any
/// row's impulse in one Gauss-Seidel sweep, squared. Bullet 3.24's own leaves the multibody
/// rows out, so its early exit stops after one sweep in a world of joints and loops.
class ConvergingSolver final : public btMultiBodyConstraintSolver {
 public:
  /// Sweeps and capped solves so far (PhysicsWorld counts the steps).
  const SolverWork& work() const { return work_; }

 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds, btTypedConstraint** constraints,
                                int numConstraints, const btContactSolverInfo& info, btIDebugDraw* draw) override {
    ++work_.sweeps;
    before_.clear();
    forEachImpulse([this](btScalar impulse) { before_.push_back(impulse); });
    btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, numBodies, manifolds, numManifolds,
                                                      constraints, numConstraints, info, draw);
    std::size_t k = 0;
    btScalar largest = 0;
    forEachImpulse([&](btScalar impulse) {
      const btScalar change = impulse - before_[k++];
      largest = std::max(largest, change * change);
    });
    // Bullet's loop stops after this sweep either way (btSequentialImpulseConstraintSolver::
    // solveGroupCacheFriendlyIterations).
    if (iteration + 1 >= info.m_numIterations && largest > info.m_leastSquaresResidualThreshold) ++work_.capped;
    return largest;
  }

 private:
  template <typename F>
  void forEachImpulse(F&& f) const {
    for (const btConstraintArray* rows : {&m_tmpSolverContactConstraintPool, &m_tmpSolverNonContactConstraintPool,
                                          &m_tmpSolverContactFrictionConstraintPool,
                                          &m_tmpSolverContactRollingFrictionConstraintPool})
      for (int i = 0; i < rows->size(); ++i) f((*rows)[i].m_appliedImpulse);
    for (const btMultiBodyConstraintArray* rows :
         {&m_multiBodyNonContactConstraints, &m_multiBodyNormalContactConstraints,
          &m_multiBodyFrictionContactConstraints, &m_multiBodyTorsionalFrictionContactConstraints,
          &m_multiBodySpinningFrictionContactConstraints})
      for (int i = 0; i < rows->size(); ++i) f((*rows)[i].m_appliedImpulse);
  }

  std::vector<btScalar> before_;
  SolverWork work_;
};

}  // namespace

PhysicsWorld::PhysicsWorld(const PhysicsWorldDef& def)
    : config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<ConvergingSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                          config_.get())),
      def_(def) {
  world_->setGravity(btVector3(0, 0, -def.gravity_mps2));
  world_->getSolverInfo().m_numIterations = def.solver_iterations;
  world_->getSolverInfo().m_leastSquaresResidualThreshold = def.residual_threshold_ns * def.residual_threshold_ns;
  world_->getSolverInfo().m_erp = def.error_reduction;

  // Two friction directions, kept from step to step: without them a can on a table creeps
  // millimetres a minute.
  world_->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;

}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::step(double dt_s) {
  world_->stepSimulation(dt_s, 0, dt_s);
  ++steps_;
}

SolverWork PhysicsWorld::solverWork() const {
  SolverWork work = static_cast<const ConvergingSolver&>(*solver_).work();
  work.steps = steps_;
  return work;
}

}  // namespace herbert
