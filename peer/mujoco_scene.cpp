#include "peer/mujoco_scene.hpp"

#include <mujoco/mujoco.h>
#include <stdlib.h>
#include <tinyxml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <urdf_model/model.h>

#include "sim/collision_groups.hpp"
#include "sim/input_error.hpp"
#include "sim/temp_dir.hpp"
#include "sim/world_build.hpp"

namespace herbert::peer {
namespace {

namespace fs = std::filesystem;

/// Room for contacts and constraint rows (chosen: about five times the 18 contacts and 90 rows of
/// the held office; MuJoCo 2.2 allocates and clears them at mj_makeData, where larger buffers cost
/// most of the scene's build time, and warns when they overflow).
constexpr int kMaxContacts = 100;
constexpr int kMaxConstraintRows = 500;
/// MuJoCo's default torsional and rolling coefficients, unused at its default condim 3 (sliding
/// friction only; Bullet gives the cans a spinning friction too). MuJoCo takes the larger of two
/// geoms' coefficients where Bullet multiplies them.
constexpr const char* kTorsionalAndRolling = " 0.005 0.0001";
constexpr const char* kBaseJoints[3] = {"planar_x", "planar_y", "planar_yaw"};

/// A directory for the MJCF files MuJoCo 2.2 reads and writes, gone with everything in it after.

std::string numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  out.precision(17);
  const char* gap = "";
  for (double v : values) {
    out << gap << v;
    gap = " ";
  }
  return out.str();
}
std::string vec(const Eigen::Vector3d& v) { return numbers({v.x(), v.y(), v.z()}); }
std::string quat(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return numbers({q.w(), q.x(), q.y(), q.z()});
}

TiXmlElement* add(TiXmlNode& parent, const char* name) {
  return parent.LinkEndChild(new TiXmlElement(name))->ToElement();
}
TiXmlElement* firstOrAdd(TiXmlElement& parent, const char* name) {
  TiXmlElement* e = parent.FirstChildElement(name);
  return e ? e : add(parent, name);
}
void setPose(TiXmlElement& e, const Eigen::Isometry3d& pose) {
  e.SetAttribute("pos", vec(pose.translation()));
  e.SetAttribute("quat", quat(pose.linear()));
}
void setCollision(TiXmlElement& geom, int group, int mask, double friction) {
  geom.SetAttribute("contype", group);
  geom.SetAttribute("conaffinity", mask);
  geom.SetAttribute("friction", numbers({friction}) + kTorsionalAndRolling);
}

/// The robot's geoms: Bullet's robot group, and each link's lateral friction from the URDF.
void filterRobotGeoms(TiXmlElement& body, const robot::RobotDescription& robot) {
  const char* name = body.Attribute("name");
  const auto contact = name ? robot.contacts.find(name) : robot.contacts.end();
  const double friction = contact != robot.contacts.end() ? contact->second.lateral_friction
                                                          : robot::ContactDef{}.lateral_friction;
  for (TiXmlElement* geom = body.FirstChildElement("geom"); geom; geom = geom->NextSiblingElement("geom"))
    setCollision(*geom, kGroupRobot, kMaskRobot, friction);
  for (TiXmlElement* child = body.FirstChildElement("body"); child; child = child->NextSiblingElement("body"))
    filterRobotGeoms(*child, robot);
}

/// base_link as a body on the planar joints, holding what the compiler fused into the world.
TiXmlElement* addBase(TiXmlElement& worldbody, const robot::RobotDescription& robot) {
  const urdf::Link& root = *robot.model->getRoot();
  auto* base = new TiXmlElement("body");
  base->SetAttribute("name", root.name);
  if (root.inertial) {
    const urdf::Inertial& in = *root.inertial;
    TiXmlElement* inertial = add(*base, "inertial");
    const urdf::Pose& o = in.origin;
    // MJCF's fullinertia is in the body's axes: turn the URDF's from its origin's.
    const Eigen::Matrix3d r = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix();
    Eigen::Matrix3d tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d i = r * tensor * r.transpose();
    inertial->SetAttribute("pos", numbers({o.position.x, o.position.y, o.position.z}));
    inertial->SetAttribute("mass", numbers({in.mass}));
    inertial->SetAttribute("fullinertia", numbers({i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)}));
  }
  // Slides first, while the body is still square to the world, then the yaw about its own axis.
  for (int i = 0; i < 3; ++i) {
    TiXmlElement* joint = add(*base, "joint");
    joint->SetAttribute("name", kBaseJoints[i]);
    joint->SetAttribute("type", i < 2 ? "slide" : "hinge");
    joint->SetAttribute("axis", i == 0 ? "1 0 0" : i == 1 ? "0 1 0" : "0 0 1");
    joint->SetAttribute("damping", numbers({i < 2 ? kBaseDamping_n_s_per_m : kYawDamping_n_m_s_per_rad}));
  }
  // Move the compiled robot (the base's fused geoms and the arm's bodies) into the base.
  std::vector<TiXmlNode*> moved;
  for (TiXmlNode* child = worldbody.FirstChild(); child; child = child->NextSibling()) moved.push_back(child);
  for (TiXmlNode* child : moved) {
    base->LinkEndChild(child->Clone());
    worldbody.RemoveChild(child);
  }
  filterRobotGeoms(*base, robot);
  return worldbody.LinkEndChild(base)->ToElement();
}

void addRangefinderSites(TiXmlElement& base, TiXmlElement& sensor, const std::vector<RangefinderMount>& mounts) {
  // A rangefinder looks along its site's +z; the IR looks along its frame's +x.
  const Eigen::Matrix3d z_to_x = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (const RangefinderMount& m : mounts) {
    TiXmlElement* site = add(base, "site");
    site->SetAttribute("name", m.name);
    site->SetAttribute("pos", vec(m.in_base.translation()));
    site->SetAttribute("quat", quat(m.in_base.linear() * z_to_x));
    site->SetAttribute("size", "0.005");
    TiXmlElement* finder = add(sensor, "rangefinder");
    finder->SetAttribute("name", m.name);
    finder->SetAttribute("site", m.name);
  }
}

void addStaticWorld(TiXmlElement& worldbody, TiXmlElement& asset, const world::WorldDef& world) {
  TiXmlElement* floor = add(worldbody, "geom");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("size", "0 0 1");
  setCollision(*floor, kGroupStatic, kMaskStatic, world.materials[world.floor_material].friction);
  int meshes = 0;
  for (const world::StaticPart& part : world.parts) {
    TiXmlElement* geom = add(worldbody, "geom");
    geom->SetAttribute("name", part.name);
    setPose(*geom, part.pose);
    const world::Shape& s = part.shape;
    switch (s.kind) {
      case world::ShapeKind::Box:
        geom->SetAttribute("type", "box");
        geom->SetAttribute("size", vec(0.5 * s.box_size_m));
        break;
      case world::ShapeKind::Cylinder:
        geom->SetAttribute("type", "cylinder");
        geom->SetAttribute("size", numbers({s.radius_m, 0.5 * s.height_m}));
        break;
      case world::ShapeKind::Mesh: {
        // MuJoCo collides with the mesh's convex hull (Bullet with its triangles).
        const std::string name = "mesh_" + std::to_string(meshes++);
        TiXmlElement* mesh = add(asset, "mesh");
        mesh->SetAttribute("name", name);
        mesh->SetAttribute("file", s.mesh_path);
        mesh->SetAttribute("scale", vec(s.mesh_scale));
        geom->SetAttribute("type", "mesh");
        geom->SetAttribute("mesh", name);
        break;
      }
    }
    setCollision(*geom, kGroupStatic, kMaskStatic, world.materials[part.material].friction);
  }
}

void addCans(TiXmlElement& worldbody, const std::vector<LooseCan>& cans) {
  for (const LooseCan& can : cans) {
    TiXmlElement* body = add(worldbody, "body");
    body->SetAttribute("name", can.name);
    setPose(*body, can.pose);
    add(*body, "freejoint")->SetAttribute("name", can.name);
    const Eigen::Vector3d inertia = world::canInertia(can.mass_kg, can.radius_m, can.height_m);
    TiXmlElement* inertial = add(*body, "inertial");
    inertial->SetAttribute("pos", "0 0 0");
    inertial->SetAttribute("mass", numbers({can.mass_kg}));
    inertial->SetAttribute("diaginertia", vec(inertia));
    TiXmlElement* geom = add(*body, "geom");
    geom->SetAttribute("type", "cylinder");
    geom->SetAttribute("size", numbers({can.radius_m, 0.5 * can.height_m}));
    setCollision(*geom, kGroupCan, kMaskCan, can.friction);
  }
}

/// Position servos on the base's planar joints and on every driven URDF joint (effort > 0) that
/// does not mimic another; the mimic joints and loop closures as equalities.
void addActuatorsAndEqualities(TiXmlElement& actuator, TiXmlElement& equality, const robot::RobotDescription& robot) {
  for (int i = 0; i < 3; ++i) {
    TiXmlElement* hold = add(actuator, "position");
    hold->SetAttribute("name", std::string("hold_") + kBaseJoints[i]);
    hold->SetAttribute("joint", kBaseJoints[i]);
    hold->SetAttribute("kp", numbers({i < 2 ? kBaseHold_n_per_m : kYawHold_n_m_per_rad}));
  }
  for (const auto& [name, joint] : robot.model->joints_) {
    if (joint->type == urdf::Joint::FIXED || !joint->limits) continue;
    if (joint->mimic) {
      TiXmlElement* mimic = add(equality, "joint");
      mimic->SetAttribute("joint1", name);
      mimic->SetAttribute("joint2", joint->mimic->joint_name);
      mimic->SetAttribute("polycoef", numbers({joint->mimic->offset, joint->mimic->multiplier, 0, 0, 0}));
      continue;
    }
    if (joint->limits->effort <= 0.0) continue;
    TiXmlElement* hold = add(actuator, "position");
    hold->SetAttribute("name", "hold_" + name);
    hold->SetAttribute("joint", name);
    hold->SetAttribute("kp", numbers({joint->type == urdf::Joint::PRISMATIC ? kJawHold_n_per_m : kArmHold_n_m_per_rad}));
    hold->SetAttribute("forcerange", numbers({-joint->limits->effort, joint->limits->effort}));
  }
  // MuJoCo places body2's point where body1's anchor is in the reference pose (all joints 0);
  // Herbert's parallelograms are closed there (mujoco_scene_test checks the start pose too).
  for (const robot::LoopClosure& loop : robot.loop_closures) {
    TiXmlElement* connect = add(equality, "connect");
    connect->SetAttribute("name", loop.name);
    connect->SetAttribute("body1", loop.link_a);
    connect->SetAttribute("body2", loop.link_b);
    connect->SetAttribute("anchor", vec(loop.point_a));
  }
}

void printWarning(const char* message) { std::cerr << "MuJoCo: " << message << '\n'; }

}  // namespace

std::string mujocoVersion() { return mj_versionString(); }

std::string mujocoSceneXml(const PeerSceneDef& def) {
  char error[1000] = "";
  mjModel* urdf = mj_loadXML(def.robot.file.c_str(), nullptr, error, sizeof error);
  if (!urdf) throw InputError(def.robot.file, 0, std::string("MuJoCo's URDF compiler refused it: ") + error);
  const TempDir dir("herbert-mujoco");
  const std::string saved = dir / "robot.xml";
  const int written = mj_saveLastXML(saved.c_str(), urdf, error, sizeof error);
  mj_deleteModel(urdf);
  if (!written) throw std::runtime_error(std::string("MuJoCo could not save the compiled URDF: ") + error);
  TiXmlDocument doc(saved.c_str());
  if (!doc.LoadFile()) throw std::runtime_error("cannot read back MuJoCo's " + saved + ": " + doc.ErrorDesc());

  TiXmlElement& root = *doc.RootElement();
  root.SetAttribute("model", "herbert-peer");
  TiXmlElement* size = firstOrAdd(root, "size");
  size->SetAttribute("nconmax", kMaxContacts);
  size->SetAttribute("njmax", kMaxConstraintRows);
  firstOrAdd(root, "option")->SetAttribute("timestep", numbers({1.0 / def.physics_rate_hz}));
  TiXmlElement& worldbody = *firstOrAdd(root, "worldbody");
  TiXmlElement& asset = *firstOrAdd(root, "asset");
  TiXmlElement& base = *addBase(worldbody, def.robot);
  addStaticWorld(worldbody, asset, def.world);
  addCans(worldbody, def.cans);
  addActuatorsAndEqualities(*firstOrAdd(root, "actuator"), *firstOrAdd(root, "equality"), def.robot);
  addRangefinderSites(base, *firstOrAdd(root, "sensor"), def.rangefinders);

  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

MujocoScene::MujocoScene(const PeerSceneDef& def) {
  mju_user_warning = printWarning;  // not MuJoCo's default: a MUJOCO_LOG.TXT in the working directory
  const std::string xml = mujocoSceneXml(def);
  {
    const TempDir dir("herbert-mujoco");
    const std::string file = dir / "scene.xml";
    std::ofstream(file) << xml;
    char error[1000] = "";
    model_ = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    if (!model_) throw InputError(def.robot.file, 0, std::string("MuJoCo cannot compile the scene made from it: ") + error);
  }
  data_ = mj_makeData(model_);
  for (int i = 0; i < model_->nsensor; ++i)
    if (model_->sensor_type[i] == mjSENS_RANGEFINDER) {
      rangefinder_names_.push_back(mj_id2name(model_, mjOBJ_SENSOR, i));
      rangefinder_adr_.push_back(model_->sensor_adr[i]);
    }
  const auto qposOf = [&](const std::string& joint) {
    const int id = mj_name2id(model_, mjOBJ_JOINT, joint.c_str());
    if (id < 0) throw std::runtime_error("the MuJoCo scene has no joint " + joint);
    return model_->jnt_qposadr[id];
  };
  base_x_ = qposOf(kBaseJoints[0]);
  base_y_ = qposOf(kBaseJoints[1]);
  base_yaw_ = qposOf(kBaseJoints[2]);
  data_->qpos[base_x_] = def.start.x_m;
  data_->qpos[base_y_] = def.start.y_m;
  data_->qpos[base_yaw_] = def.start.yaw_rad;
  for (const auto& [joint, position] : def.joints) data_->qpos[qposOf(joint)] = position;
  // Every servo holds its joint where it starts.
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = data_->qpos[model_->jnt_qposadr[model_->actuator_trnid[2 * i]]];
  mj_forward(model_, data_);
}

MujocoScene::~MujocoScene() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void MujocoScene::step() { mj_step(model_, data_); }

void MujocoScene::enableSensors(bool on) {
  if (on)
    model_->opt.disableflags &= ~mjDSBL_SENSOR;
  else
    model_->opt.disableflags |= mjDSBL_SENSOR;
}

MujocoModelSummary MujocoScene::summary() const {
  static constexpr std::array<const char*, 3> kSolvers = {"PGS", "CG", "Newton"};
  const mjModel& m = *model_;
  MujocoModelSummary s;
  s.bodies = m.nbody;
  s.joints = m.njnt;
  s.dofs = m.nv;
  s.geoms = m.ngeom;
  s.rangefinders = rangefinders();
  s.actuators = m.nu;
  s.equalities = m.neq;
  s.solver = kSolvers.at(static_cast<std::size_t>(m.opt.solver));
  s.integrator = m.opt.integrator == mjINT_RK4 ? "RK4" : m.opt.integrator == mjINT_IMPLICIT ? "implicit" : "Euler";
  s.cone = m.opt.cone == mjCONE_ELLIPTIC ? "elliptic" : "pyramidal";
  s.iterations = m.opt.iterations;
  s.tolerance = m.opt.tolerance;
  s.timestep_s = m.opt.timestep;
  return s;
}

int MujocoScene::contacts() const { return data_->ncon; }
double MujocoScene::time_s() const { return data_->time; }

double MujocoScene::range_m(int rangefinder) const { return data_->sensordata[rangefinder_adr_.at(rangefinder)]; }

robot::PlanarPose MujocoScene::basePose() const {
  return {data_->qpos[base_x_], data_->qpos[base_y_], data_->qpos[base_yaw_]};
}

std::string MujocoScene::warnings() const {
  static constexpr std::array<const char*, mjNWARNING> kNames = {
      "singular inertia", "contact list full", "constraints full", "visual geoms full",
      "bad qpos",         "bad qvel",          "bad qacc",         "bad ctrl"};
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i)
    if (data_->warning[i].number > 0) out += (out.empty() ? "" : ", ") + std::string(kNames[i]);
  return out;
}

}  // namespace herbert::peer
