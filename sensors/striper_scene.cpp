#include "sensors/striper_scene.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <urdf_model/model.h>

#include <Eigen/Geometry>

#include "render/mesh_load.hpp"
#include "sim/eigen_bullet.hpp"

namespace herbert::sensors {
namespace {

/// Facets round a cylinder or can (chosen: smooth enough for highlights at 2 m).
constexpr int kCylinderSegments = 32;
/// The floor is drawn as a slab this far beyond the rooms on every side (m, chosen).
constexpr double kFloorMargin = 1.0;
constexpr double kFloorThickness = 0.02;

render::Material fromWorld(const world::Material& m) {
  render::Material out;
  out.colour_rgb = m.colour_rgb.cast<float>();
  out.laser_reflectance = static_cast<float>(m.laser_reflectance);
  out.specularity = static_cast<float>(m.specularity);
  return out;
}

render::MeshData shapeMesh(const world::Shape& shape) {
  switch (shape.kind) {
    case world::ShapeKind::Box:
      return render::boxMesh(shape.box_size_m);
    case world::ShapeKind::Cylinder:
      return render::cylinderMesh(shape.radius_m, shape.height_m, kCylinderSegments);
    case world::ShapeKind::Mesh:
      break;
  }
  return render::loadMesh(shape.mesh_path, shape.mesh_scale);
}

Eigen::Isometry3d fromUrdf(const urdf::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return out;
}

/// The links of the hand, whose enclosure is bare aluminium.
bool isHand(const std::string& link) {
  return link == "hand" || link == "finger_assembly" || link.rfind("jaw", 0) == 0;
}

}  // namespace

render::Material robotPaint() {
  render::Material m;
  m.colour_rgb = {0.35f, 0.37f, 0.40f};
  m.laser_reflectance = 0.45f;
  m.specularity = 0.2f;
  return m;
}

render::Material armBlack() {
  render::Material m;
  m.colour_rgb = {0.05f, 0.05f, 0.06f};
  m.laser_reflectance = 0.004f;
  m.specularity = 0.1f;
  return m;
}

render::Material handAluminium() {
  render::Material m;
  m.colour_rgb = {0.80f, 0.81f, 0.84f};
  m.laser_reflectance = 0.85f;
  m.specularity = 0.85f;
  return m;
}

StriperScene::StriperScene(render::Renderer& renderer, const Simulation& sim, const robot::RobotDescription& robot) {
  const world::WorldDef& def = sim.world().def();
  for (const world::Material& m : def.materials) scene_.materials.push_back(fromWorld(m));
  const int paint = static_cast<int>(scene_.materials.size());
  scene_.materials.push_back(robotPaint());
  scene_.materials.push_back(armBlack());
  scene_.materials.push_back(handAluminium());

  // The floor: a slab under every room, its top at z = 0.
  Eigen::AlignedBox2d rooms;
  for (const world::Room& r : def.rooms) rooms.extend(r.min_m).extend(r.max_m);
  if (rooms.isEmpty()) rooms.extend(Eigen::Vector2d(-10, -10)).extend(Eigen::Vector2d(10, 10));
  const Eigen::Vector2d size = rooms.sizes() + Eigen::Vector2d::Constant(2 * kFloorMargin);
  render::Instance floor;
  floor.mesh = renderer.addMesh(render::boxMesh({size.x(), size.y(), kFloorThickness}));
  floor.pose.translation() << rooms.center(), -kFloorThickness / 2;
  floor.material = def.floor_material;
  scene_.instances.push_back(floor);
  objects_.push_back({SceneObject::Kind::Floor, 0, "floor"});

  for (std::size_t i = 0; i < def.parts.size(); ++i) {
    render::Instance part;
    part.mesh = renderer.addMesh(shapeMesh(def.parts[i].shape));
    part.pose = def.parts[i].pose;
    part.material = def.parts[i].material;
    scene_.instances.push_back(part);
    objects_.push_back({SceneObject::Kind::Part, static_cast<int>(i), def.parts[i].name});
  }

  first_can_ = scene_.instances.size();
  const auto& cans = sim.world().cans();
  for (std::size_t i = 0; i < cans.size(); ++i) {
    render::Instance can;
    can.mesh = renderer.addMesh(render::cylinderMesh(cans[i].radius_m, cans[i].height_m, kCylinderSegments));
    can.material = world::BuiltWorld::materialOf(*cans[i].body);
    scene_.instances.push_back(can);
    objects_.push_back({SceneObject::Kind::Can, static_cast<int>(i), cans[i].name});
  }

  first_visual_ = scene_.instances.size();
  for (const auto& [name, files] : robot.meshes) {
    const urdf::LinkConstSharedPtr link = robot.model->getLink(name);
    std::size_t next_file = 0;
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (!visual->geometry || visual->geometry->type != urdf::Geometry::MESH || next_file >= files.size()) continue;
      const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
      render::Instance instance;
      instance.mesh = renderer.addMesh(
          render::loadMesh(files[next_file++], Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)));
      instance.material = name == robot.model->getRoot()->name ? paint : isHand(name) ? paint + 2 : paint + 1;
      scene_.instances.push_back(instance);
      objects_.push_back({SceneObject::Kind::RobotLink, static_cast<int>(visuals_.size()), name});
      visuals_.push_back({name, fromUrdf(visual->origin)});
    }
  }
  update(sim);
}

const render::Scene& StriperScene::update(const Simulation& sim) {
  const auto& cans = sim.world().cans();
  for (std::size_t i = 0; i < cans.size(); ++i)
    scene_.instances[first_can_ + i].pose = toEigen(cans[i].body->getWorldTransform());
  for (std::size_t i = 0; i < visuals_.size(); ++i)
    scene_.instances[first_visual_ + i].pose = sim.body().linkFrame(visuals_[i].link) * visuals_[i].origin;
  return scene_;
}

}  // namespace herbert::sensors
