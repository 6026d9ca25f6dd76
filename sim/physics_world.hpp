#pragma once
// The Bullet multibody dynamics world and everything it needs to live: collision configuration,
// broadphase, solvers. One per trial; no globals.

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>

class btDefaultCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btMultiBodyConstraintSolver;

namespace herbert {

struct PhysicsWorldDef {
  double gravity_mps2 = 9.81;
  int solver_iterations = 50;  ///< enough for the two parallelogram loops and a firm grasp
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsWorldDef& def = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btMultiBodyDynamicsWorld& dynamics() { return *world_; }
  /// Advances exactly one fixed step of dt_s (no Bullet sub-stepping or interpolation).
  void step(double dt_s);

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
};

}  // namespace herbert
