#include "render/mesh.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace herbert::render {
namespace {

void addTriangle(MeshData& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                 const Eigen::Vector3f& na, const Eigen::Vector3f& nb, const Eigen::Vector3f& nc) {
  m.positions.insert(m.positions.end(), {a, b, c});
  m.normals.insert(m.normals.end(), {na, nb, nc});
}

}  // namespace

MeshData boxMesh(const Eigen::Vector3d& size_m) {
  MeshData m;
  const Eigen::Vector3f h = (size_m / 2).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side;
      std::array<Eigen::Vector3f, 4> corner;
      const std::array<std::array<float, 2>, 4> uv{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side * h[axis];
        corner[k][u] = uv[k][0] * h[u];
        corner[k][v] = uv[k][1] * h[v];
      }
      addTriangle(m, corner[0], corner[1], corner[2], n, n, n);
      addTriangle(m, corner[0], corner[2], corner[3], n, n, n);
    }
  }
  return m;
}

MeshData cylinderMesh(double radius_m, double height_m, int segments) {
  MeshData m;
  const auto r = static_cast<float>(radius_m);
  const auto hz = static_cast<float>(height_m / 2);
  const Eigen::Vector3f up(0, 0, 1);
  for (int k = 0; k < segments; ++k) {
    const double t0 = 2 * std::numbers::pi * k / segments, t1 = 2 * std::numbers::pi * (k + 1) / segments;
    const Eigen::Vector3f n0(static_cast<float>(std::cos(t0)), static_cast<float>(std::sin(t0)), 0);
    const Eigen::Vector3f n1(static_cast<float>(std::cos(t1)), static_cast<float>(std::sin(t1)), 0);
    const Eigen::Vector3f b0 = r * n0 - hz * up, b1 = r * n1 - hz * up;
    const Eigen::Vector3f t0p = r * n0 + hz * up, t1p = r * n1 + hz * up;
    addTriangle(m, b0, b1, t1p, n0, n1, n1);
    addTriangle(m, b0, t1p, t0p, n0, n1, n0);
    addTriangle(m, hz * up, t0p, t1p, up, up, up);
    addTriangle(m, -hz * up, b1, b0, -up, -up, -up);
  }
  return m;
}

}  // namespace herbert::render
