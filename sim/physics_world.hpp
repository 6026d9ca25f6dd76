#pragma once
// The Bullet multibody dynamics world and everything it needs to live: collision configuration,
// broadphase, solvers. One per trial; no globals.

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <cstdint>
#include <memory>

class btDefaultCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btMultiBodyConstraintSolver;

namespace herbert {

struct PhysicsWorldDef {
  double gravity_mps2 = 9.81;
  /// Sweeps at most: enough for the two parallelogram loops and a firm grasp (all 50: the hand
  /// level within 0.25 degrees and the loops closed within 1.5 mm across the workspace; 20: 0.6
  /// degrees and 2.8 mm).
  int solver_iterations = 50;
  /// The solver stops sweeping once no constraint row's impulse changed by more than this in
  /// the last sweep (chosen: 1 mN s, 0.24 N over a 240 Hz step). The arm keeps its margins: hand
  /// level within 0.27 degrees and loops closed within 1.5 mm (0.25 and 1.5 with every sweep), a
  /// gripped can slips 1.2 mm and tilts 1.5 degrees in 30 s at full speed (0.6 mm, 0.75). The
  /// office colony trial then needs 31 sweeps a step on average instead of 50. 0: only when
  /// nothing changes at all.
  double residual_threshold_ns = 1e-3;
  /// Share of a joint constraint's position error corrected per step (Bullet's default 0.2
  /// lets the loaded parallelogram loops open by 3 mm). Contacts keep Bullet's 0.2: a harsher
  /// correction squeezes a gripped can out of the jaws.
  double error_reduction = 0.5;
};

/// How hard the constraint solver has worked since the world was made (`herbert bench`).
struct SolverWork {
  std::int64_t steps = 0;
  /// Gauss-Seidel sweeps over the constraint rows, every solve of every step together.
  std::int64_t sweeps = 0;
  /// Solves that stopped at solver_iterations with a row still changing by more than the
  /// tolerance.
  std::int64_t capped = 0;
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
  SolverWork solverWork() const;
  const PhysicsWorldDef& def() const { return def_; }

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  PhysicsWorldDef def_;
  std::int64_t steps_ = 0;
};

}  // namespace herbert
