#include "sim/world_build.hpp"

#include <btBulletDynamicsCommon.h>

#include <map>
#include <numbers>

#include "sim/collision_groups.hpp"
#include "sim/input_error.hpp"
#include "sim/world_mesh.hpp"
#include "sim/world_placement.hpp"

namespace herbert::world {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

btTransform bt(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, bt(Eigen::Vector3d(pose.translation())));
}

}  // namespace

Eigen::Vector3d canInertia(double mass_kg, double radius_m, double height_m) {
  const double r = radius_m, h = height_m;
  // Mass shares by area: the side 2 pi r h, the two ends 2 pi r^2.
  const double side_kg = mass_kg * h / (h + r), ends_kg = mass_kg * r / (h + r);
  const double axial = side_kg * r * r + ends_kg * r * r / 2;
  const double diametral = side_kg * (r * r / 2 + h * h / 12) + ends_kg * (r * r / 4 + h * h / 4);
  return {diametral, diametral, axial};
}

/// Owns every Bullet object made for the world. Members are destroyed in reverse order: bodies
/// before the shapes they use, shapes before the triangle meshes they refer to.
struct BuiltWorld::Impl {
  explicit Impl(btDynamicsWorld& world) : dynamics(world) {}
  ~Impl() {
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) dynamics.removeRigidBody(it->get());
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  btCollisionShape* keep(std::unique_ptr<btCollisionShape> shape) {
    shape->setMargin(kCollisionMargin_m);
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  btRigidBody* add(btRigidBody::btRigidBodyConstructionInfo info, const std::string& name, int material, int group,
                   int mask) {
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies.back().get();
    names.emplace(body, name);
    body->setUserIndex(material);
    body->setUserIndex2(kWorldObjectTag);
    dynamics.addRigidBody(body, group, mask);
    return body;
  }

  /// A static body of mass 0 for a part; meshes are read once per file.
  void addStatic(const StaticPart& part, const std::vector<Material>& materials) {
    btCollisionShape* shape = nullptr;
    switch (part.shape.kind) {
      case ShapeKind::Box:
        shape = keep(std::make_unique<btBoxShape>(bt(Eigen::Vector3d(part.shape.box_size_m / 2))));
        break;
      case ShapeKind::Cylinder:
        shape = keep(std::make_unique<btCylinderShapeZ>(
            btVector3(part.shape.radius_m, part.shape.radius_m, part.shape.height_m / 2)));
        break;
      case ShapeKind::Mesh: {
        TriangleMesh m;  // parsed once per process (render/mesh_file_cache.hpp)
        try {
          m = readTriangleMesh(part.shape.mesh_path);
        } catch (const MeshError& e) {
          throw InputError(part.shape.mesh_path, 0, e.what());
        }
        auto triangles = std::make_unique<btTriangleMesh>();
        const Eigen::Vector3d& s = part.shape.mesh_scale;
        for (const auto& t : m.triangles)
          triangles->addTriangle(bt(Eigen::Vector3d(m.vertices_m[t[0]].cwiseProduct(s))),
                                 bt(Eigen::Vector3d(m.vertices_m[t[1]].cwiseProduct(s))),
                                 bt(Eigen::Vector3d(m.vertices_m[t[2]].cwiseProduct(s))));
        shape = keep(std::make_unique<btBvhTriangleMeshShape>(triangles.get(), true));
        meshes.push_back(std::move(triangles));
        break;
      }
    }
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = bt(part.pose);
    info.m_friction = materials[part.material].friction;
    info.m_rollingFriction = 0.0;
    add(info, part.name, part.material, kGroupStatic, kMaskStatic);
  }

  btDynamicsWorld& dynamics;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::map<const btCollisionObject*, std::string> names;
};

BuiltWorld::BuiltWorld(const WorldDef& def, btDynamicsWorld& dynamics, Rng& placements) : def_(def) {
  const std::vector<Eigen::Vector3d> at = placeCans(def_, placements);
  impl_ = std::make_unique<Impl>(dynamics);

  btCollisionShape* floor = impl_->keep(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
  btRigidBody::btRigidBodyConstructionInfo floor_info(0.0, nullptr, floor);
  floor_info.m_friction = def_.materials[def_.floor_material].friction;
  impl_->add(floor_info, "floor", def_.floor_material, kGroupStatic, kMaskStatic);

  for (const StaticPart& part : def_.parts) impl_->addStatic(part, def_.materials);

  for (std::size_t i = 0; i < def_.cans.size(); ++i) {
    const CanDef& can = def_.cans[i];
    btCollisionShape* shape =
        impl_->keep(std::make_unique<btCylinderShapeZ>(btVector3(can.radius_m, can.radius_m, can.height_m / 2)));
    // Upright: the axis is z. Lying: the axis turned down to horizontal, along yaw_rad.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (can.upright) {
      pose.translation() = at[i] + Eigen::Vector3d(0, 0, can.height_m / 2);
    } else {
      pose = Eigen::Translation3d(at[i] + Eigen::Vector3d(0, 0, can.radius_m)) *
             Eigen::AngleAxisd(can.yaw_rad, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY());
    }
    btRigidBody::btRigidBodyConstructionInfo info(can.mass_kg, nullptr, shape,
                                                  bt(canInertia(can.mass_kg, can.radius_m, can.height_m)));
    info.m_startWorldTransform = bt(pose);
    info.m_friction = def_.materials[can.material].friction;
    info.m_rollingFriction = 0.0;
    info.m_spinningFriction = kCanSpinningFriction;
    btRigidBody* body = impl_->add(info, can.name, can.material, kGroupCan, kMaskCan);
    body->setSleepingThresholds(kCanSleepSpeed_mps, kCanSleepSpin_radps);
    cans_.push_back({can.name, body, can.radius_m, can.height_m});
  }
}

BuiltWorld::~BuiltWorld() = default;

const std::string* BuiltWorld::nameOf(const btCollisionObject& object) const {
  const auto found = impl_->names.find(&object);
  return found == impl_->names.end() ? nullptr : &found->second;
}

int BuiltWorld::materialOf(const btCollisionObject& object) {
  return object.getUserIndex2() == kWorldObjectTag ? object.getUserIndex() : -1;
}

}  // namespace herbert::world
