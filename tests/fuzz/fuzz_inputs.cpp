#include "tests/fuzz/fuzz_inputs.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/mesh_load.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/world_def.hpp"
#include "sim/world_mesh.hpp"

namespace herbert::fuzz {
namespace {

namespace fs = std::filesystem;

/// A private directory laid out like the repository where the loaders look for what an input
/// names: robot/meshes, worlds and models link to the real ones, so seeds copied from models/,
/// worlds/ and scenarios/ resolve their relative paths. Removed when the process ends.
class Sandbox {
 public:
  Sandbox() {
    std::string pattern = (fs::temp_directory_path() / "herbert-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    root_ = pattern;
    const fs::path source = HERBERT_SOURCE_DIR;
    for (const char* dir : {"robot", "scenarios", "mesh"}) fs::create_directory(root_ / dir);
    fs::create_directory_symlink(source / "models/meshes", root_ / "robot/meshes");
    fs::create_directory_symlink(source / "models", root_ / "models");
    fs::create_directory_symlink(source / "worlds", root_ / "worlds");
  }
  ~Sandbox() {
    std::error_code ignored;  // a leftover temporary directory is not worth a failure
    fs::remove_all(root_, ignored);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  std::string write(const std::string& name, std::string_view bytes) const {
    const fs::path file = root_ / name;
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file.string();
  }

 private:
  fs::path root_;
};

const Sandbox& sandbox() {
  static const Sandbox box;
  return box;
}

}  // namespace

const std::vector<std::pair<Target, std::string>>& targets() {
  static const std::vector<std::pair<Target, std::string>> all = {
      {Target::Urdf, "urdf"}, {Target::World, "world"}, {Target::Scenario, "scenario"}, {Target::Mesh, "mesh"}};
  return all;
}

Outcome feed(Target target, std::string_view bytes) {
  try {
    switch (target) {
      case Target::Urdf:
        robot::loadRobot(sandbox().write("robot/input.urdf", bytes));
        break;
      case Target::World:
        // In memory, named as a file in worlds/ so that meshes/waste_bin.obj resolves.
        world::loadWorldString(std::string(bytes), std::string(HERBERT_SOURCE_DIR) + "/worlds/input.yaml");
        break;
      case Target::Scenario:
        scenario::loadScenario(sandbox().write("scenarios/input.yaml", bytes));
        break;
      case Target::Mesh: {
        const std::string file = sandbox().write("mesh/input.obj", bytes);
        try {
          world::readTriangleMesh(file);
        } catch (const world::MeshError&) {
          return Outcome::Rejected;
        }
        // The renderer reads the same file with other assimp steps (normals, sorting).
        try {
          render::loadMesh(file);
        } catch (const std::runtime_error&) {
          return Outcome::Rejected;
        }
        break;
      }
    }
  } catch (const InputError&) {
    return Outcome::Rejected;
  }
  return Outcome::Loaded;
}

}  // namespace herbert::fuzz
