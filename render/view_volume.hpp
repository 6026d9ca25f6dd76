#pragma once
// Whether a camera can see anything of a bounding sphere: one wholly outside its view volume
// gives no fragment, so the renderer need not draw it. On llvmpipe each draw call costs its
// state and vertex set-up whatever it covers (most of a striper render's CPU time beside the
// raster); skipping those outside leaves every pixel as it was.

#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "render/mesh.hpp"

namespace herbert::render {

struct BoundingSphere {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< in the mesh's frame
  double radius_m = 0.0;
};

/// A sphere holding every vertex of `mesh` (centred on its bounding box).
BoundingSphere boundingSphere(const MeshData& mesh);

class ViewVolume {
 public:
  explicit ViewVolume(const Camera& camera);
  /// False only when the sphere (centre in the world) lies wholly outside the view volume by a
  /// margin, so that float rounding in the clipper never decides.
  bool mayContain(const Eigen::Vector3d& centre_m, double radius_m) const;

 private:
  Eigen::Isometry3d camera_from_world_;
  double tan_x_, tan_y_;      ///< half-angle tangents across the width and the height
  double norm_x_, norm_y_;    ///< sqrt(1 + tan^2): the side planes' normals' lengths
  double near_m_, far_m_;
};

}  // namespace herbert::render
