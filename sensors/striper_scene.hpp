#pragma once
// The simulated world mirrored into a render::Scene for the light-striper (and for pictures):
// the floor, every static part of the world file (boxes, cylinders, meshes) with its material,
// the cans where Bullet has them now, and Herbert's links' visual meshes where RobotBody puts
// them. Meshes are uploaded once; update() only moves the instances.

#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "sim/simulation.hpp"

namespace herbert::sensors {

/// What an instance of the mirrored scene stands for (by instance index = pixel object id).
struct SceneObject {
  enum class Kind { Floor, Part, Can, RobotLink };
  Kind kind = Kind::Part;
  int index = 0;      ///< into WorldDef::parts, BuiltWorld::cans(), or the robot's visuals
  std::string name;   ///< part, can or URDF link name
};

/// The robot's own surfaces (chosen: the report gives none). The body is painted; the arm's bars
/// are black (as the hand was after "liberally applied electrical tape", 4.2: the parked arm
/// reaches across the camera's view and would otherwise look like a can); the hand's enclosure
/// is bare aluminium, whose highlights streak figure 4-6.
render::Material robotPaint();
render::Material armBlack();
render::Material handAluminium();

class StriperScene {
 public:
  /// Builds and uploads every mesh; `robot` is the description `sim` was built from. Throws
  /// std::runtime_error if a mesh cannot be read.
  StriperScene(render::Renderer& renderer, const Simulation& sim, const robot::RobotDescription& robot);

  /// Poses every instance as the simulation has it now.
  const render::Scene& update(const Simulation& sim);
  const render::Scene& scene() const { return scene_; }
  /// By instance index (the renderer's object id).
  const std::vector<SceneObject>& objects() const { return objects_; }

 private:
  struct Visual {
    std::string link;
    Eigen::Isometry3d origin;  ///< visual in the link frame
  };
  render::Scene scene_;
  std::vector<SceneObject> objects_;
  std::vector<Visual> visuals_;  ///< robot visuals, in instance order after the world's
  std::size_t first_can_ = 0, first_visual_ = 0;
};

}  // namespace herbert::sensors
