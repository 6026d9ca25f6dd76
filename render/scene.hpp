#pragma once
// A plain scene description for one frame: posed instances of meshes the renderer holds, each
// with its material. Nothing here knows where the poses came from.

#include <Eigen/Geometry>
#include <vector>

namespace herbert::render {

/// Surface properties: what the colour pass shades with and what sensors read per pixel.
struct Material {
  Eigen::Vector3f colour_rgb{0.7f, 0.7f, 0.7f};  ///< 0..1 each
  float laser_reflectance = 0.8f;                 ///< 0..1, diffuse reflectance at 633 nm
  float specularity = 0.0f;                       ///< 0 matte (cosine law) .. 1 mirror
};

/// One mesh placed in the world.
struct Instance {
  int mesh = 0;                                           ///< from Renderer::addMesh
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< mesh frame in the world
  int material = 0;                                       ///< index into Scene::materials
};

struct Scene {
  std::vector<Material> materials;
  std::vector<Instance> instances;  ///< a pixel's object id is its instance's index here
  Eigen::Vector3f ambient_rgb{0.25f, 0.25f, 0.25f};       ///< colour pass only
  Eigen::Vector3d light_direction{-0.3, -0.2, -1.0};      ///< colour pass: where the light shines to
};

}  // namespace herbert::render
