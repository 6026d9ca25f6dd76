#pragma once
// Herbert's URDF, read with urdfdom and checked beyond what urdfdom checks: masses and inertias
// finite and positive with the triangle inequality, limits ordered, every mesh present and
// readable by assimp, every sensor frame of the report present. Errors carry the XML line.

#include <memory>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace herbert::robot {

struct RobotDescription {
  std::string file;                              ///< absolute path of the URDF
  std::shared_ptr<urdf::ModelInterface> model;   ///< urdfdom's parse, already validated
};

/// Loads and checks a URDF. Throws InputError (file:line: what was expected).
RobotDescription loadRobot(const std::string& path);

}  // namespace herbert::robot
