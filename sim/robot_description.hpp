#pragma once
// Herbert's URDF, read with urdfdom and checked beyond what urdfdom checks: masses and inertias
// finite, positive and of a size a robot link can have, with the triangle inequality; shapes
// and joint offsets within 10 m; limits ordered with a velocity > 0; damping and friction
// >= 0; every mesh present, OBJ and readable by assimp (render/mesh_file.hpp); every sensor
// frame of the report present. Errors carry the XML line.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace herbert::robot {

/// A kinematic loop URDF cannot express, declared as
/// `<herbert:loop_closure name link_a point_a link_b point_b/>`: the two points (each in its
/// link's URDF frame, metres) are held together by a point-to-point constraint.
struct LoopClosure {
  std::string name;
  std::string link_a, link_b;
  Eigen::Vector3d point_a{0, 0, 0}, point_b{0, 0, 0};
};

/// Bullet's URDF contact extension: `<contact><lateral_friction value/>...</contact>` in a link.
/// `<friction_anchor/>` makes the link's static friction positional: a contact point that has
/// stayed within its friction cone is held where it first touched, so a gripped can does not
/// creep while the solver's sweeps fall short of convergence.
struct ContactDef {
  double lateral_friction = 0.6;
  double spinning_friction = 0.0;
  bool friction_anchor = false;
};

struct RobotDescription {
  std::string file;                              ///< absolute path of the URDF
  std::shared_ptr<urdf::ModelInterface> model;   ///< urdfdom's parse, already validated
  std::vector<LoopClosure> loop_closures;
  std::map<std::string, ContactDef> contacts;    ///< by link name; absent = defaults
  /// Visual mesh files (absolute) by link name, checked readable by assimp.
  std::map<std::string, std::vector<std::string>> meshes;
};

/// Sensor frames every Herbert URDF must carry (report 3.2, 4.1, 5.1).
std::vector<std::string> requiredFrames();
/// Moving joints Herbert's hardware drives or reads (sim/arm_kinematics.hpp names them).
std::vector<std::string> requiredJoints();

/// Loads and checks a URDF. Throws InputError (file:line: what was expected).
RobotDescription loadRobot(const std::string& path);

/// The round base: the root link's largest collision cylinder.
struct BaseCylinder {
  double radius_m = 0.0;  ///< the body's front edge, from its axis
  double top_m = 0.0;     ///< height of its top above the root link's origin (the floor)
};
/// Throws InputError if the root link has no collision cylinder.
BaseCylinder baseCylinder(const RobotDescription& robot);

}  // namespace herbert::robot
