#include "sim/robot_description.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/arm_kinematics.hpp"
#include "sim/input_error.hpp"
#include "sim/world_mesh.hpp"

namespace herbert::robot {

std::vector<std::string> requiredFrames() {
  std::vector<std::string> frames;
  for (int k = 0; k < 16; ++k) frames.push_back((k < 10 ? "ir_bottom_0" : "ir_bottom_") + std::to_string(k));
  for (int k = 0; k < 14; ++k) frames.push_back((k < 10 ? "ir_top_0" : "ir_top_") + std::to_string(k));
  for (const char* f : {"compass", "laser_emitter", "striper_camera", "hand_ir_left", "hand_ir_right", "finger_beam",
                        "tip_switch_left_front", "tip_switch_left_back", "tip_switch_right_front",
                        "tip_switch_right_back"})
    frames.emplace_back(f);
  return frames;
}

std::vector<std::string> requiredJoints() {
  return {arm::kShoulderJoint, arm::kElbowJoint, arm::kBracketJoint, arm::kWristJoint, arm::kJawJoint,
          arm::kFingerPivotJoint};
}

namespace {

namespace fs = std::filesystem;

/// Bounds on numbers that parse but describe no robot; they catch typing errors (grams written
/// as kilograms, millimetres as metres), not design choices. Herbert weighs 40 kg in all and
/// stands 1.2 m tall.
constexpr double kHeaviestLink_kg = 1000.0;
/// No part of a robot, and no joint offset, exceeds this; it also bounds inertias
/// (a body of mass m within this size has principal moments at most m * size^2).
constexpr double kLargestLink_m = 10.0;
/// Mesh scale factors outside this turn millimetre meshes into kilometres, or into dust.
constexpr double kMinMeshScale = 1e-4, kMaxMeshScale = 1e4;
/// A URDF is a few tens of kB (Herbert's is 16 kB); larger files are not robots.
constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;
/// TinyXML parses nested elements by recursion; URDF nests 5 deep, so deeper files are refused
/// before they can exhaust the stack.
constexpr int kDeepestXml = 64;

/// How deep `text`'s elements nest, as TinyXML would recurse into them: every start tag opens
/// a level, every end tag closes one; quoted attribute values, comments, CDATA and declarations
/// open none. Mismatched tags only make it an overestimate (TinyXML then fails anyway).
int xmlDepth(const std::string& text) {
  int depth = 0, deepest = 0;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const char* skip_to = nullptr;  // the end of a comment or CDATA section starting here
    for (const auto& [open, close] : {std::pair{"<!--", "-->"}, std::pair{"<![CDATA[", "]]>"}})
      if (text.compare(i, std::strlen(open), open) == 0) skip_to = close;
    if (skip_to) {
      i = text.find(skip_to, i);
      continue;
    }
    const char kind = i + 1 < text.size() ? text[i + 1] : '\0';
    std::size_t end = i + 1;  // the tag's '>', outside quotes
    for (char quote = 0; end < text.size(); ++end) {
      const char c = text[end];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') quote = c;
      else if (c == '>') break;
    }
    if (kind == '/') depth = std::max(0, depth - 1);
    else if (kind != '!' && kind != '?' && kind != '<' && text[end - 1] != '/') deepest = std::max(deepest, ++depth);
    i = end;
  }
  return deepest;
}

/// The offset of the first byte of `text` that is not well-formed UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), or of its first NUL, which XML forbids; npos
/// if there is none. TinyXML, which urdfdom also parses with, takes a lead byte's length on
/// trust in UTF-8 mode and reads past the end of the text when the continuation bytes are
/// missing (found by fuzz_urdf), so no other bytes may reach it.
std::size_t firstBadByte(const std::string& text) {
  const auto byte = [&](std::size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  const auto continuation = [&](std::size_t i, unsigned low = 0x80, unsigned high = 0xBF) {
    return byte(i) >= low && byte(i) <= high;
  };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned b = byte(i);
    std::size_t length = 0;
    if (b >= 0x01 && b <= 0x7F) length = 1;
    else if (b >= 0xC2 && b <= 0xDF) length = continuation(i + 1) ? 2 : 0;
    else if (b >= 0xE0 && b <= 0xEF) {
      const unsigned low = b == 0xE0 ? 0xA0 : 0x80, high = b == 0xED ? 0x9F : 0xBF;
      length = continuation(i + 1, low, high) && continuation(i + 2) ? 3 : 0;
    } else if (b >= 0xF0 && b <= 0xF4) {
      const unsigned low = b == 0xF0 ? 0x90 : 0x80, high = b == 0xF4 ? 0x8F : 0xBF;
      length = continuation(i + 1, low, high) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
    }
    if (length == 0) return i;
    i += length;
  }
  return std::string::npos;
}

/// Reads the URDF's XML once more with line numbers and checks what urdfdom does not.
class Checker {
 public:
  Checker(std::string file, RobotDescription& out) : file_(std::move(file)), out_(out) {}

  void run(const TiXmlElement& robot) {
    if (std::string(robot.Value()) != "robot") fail(robot, "expected the root element <robot>");
    for (const TiXmlElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (tag == "link") link(*e);
    }
    for (const TiXmlElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Value();
      if (tag == "joint") joint(*e);
      else if (tag == "herbert:loop_closure") loopClosure(*e);
    }
    for (const auto& [name, line] : mimics_)
      if (!joints_.count(name)) failAt(line, "mimic names joint '" + name + "', which does not exist");
    for (const auto& frame : requiredFrames())
      if (!links_.count(frame)) failAt(robot.Row(), "missing the sensor frame link '" + frame + "'");
    for (const auto& joint : requiredJoints())
      if (!moving_joints_.count(joint)) failAt(robot.Row(), "missing the moving joint '" + joint + "' the hardware drives");
  }

 private:
  [[noreturn]] void failAt(int line, const std::string& message) const { throw InputError(file_, line, message); }
  [[noreturn]] void fail(const TiXmlElement& e, const std::string& message) const { failAt(e.Row(), message); }

  std::string attribute(const TiXmlElement& e, const char* name) const {
    const char* v = e.Attribute(name);
    if (!v || !*v) fail(e, std::string("<") + e.Value() + "> needs the attribute '" + name + "'");
    return v;
  }

  std::vector<double> numbers(const TiXmlElement& e, const char* name, std::size_t count, const char* fallback) const {
    const char* raw = e.Attribute(name);
    const std::string text = raw ? raw : fallback ? fallback : "";
    if (!raw && !fallback) fail(e, std::string("<") + e.Value() + "> needs the attribute '" + name + "'");
    std::istringstream in(text);
    std::vector<double> values;
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v))
        fail(e, std::string("'") + name + "' of <" + e.Value() + "> must be finite numbers, got '" + text + "'");
      values.push_back(v);
    }
    if (values.size() != count)
      fail(e, std::string("'") + name + "' of <" + e.Value() + "> must be " + std::to_string(count) +
                  " numbers, got '" + text + "'");
    return values;
  }

  double number(const TiXmlElement& e, const char* name, double min, const char* what) const {
    const double v = numbers(e, name, 1, nullptr)[0];
    if (v < min) fail(e, std::string("'") + name + "' of <" + e.Value() + "> must be " + what);
    return v;
  }

  void origin(const TiXmlElement& parent) const {
    if (const TiXmlElement* o = parent.FirstChildElement("origin")) {
      for (double v : numbers(*o, "xyz", 3, "0 0 0"))
        if (std::abs(v) > kLargestLink_m)
          fail(*o, "origin xyz must lie within " + std::to_string(int(kLargestLink_m)) + " m of its frame");
      numbers(*o, "rpy", 3, "0 0 0");
    }
  }

  /// A shape's length: > 0 and at most kLargestLink_m.
  void length(const TiXmlElement& s, const char* name) const {
    const double v = numbers(s, name, 1, nullptr)[0];
    if (v <= 0.0 || v > kLargestLink_m)
      fail(s, std::string("'") + name + "' of <" + s.Value() + "> must be > 0 and <= " +
                  std::to_string(int(kLargestLink_m)) + " m");
  }

  void link(const TiXmlElement& e) {
    const std::string name = attribute(e, "name");
    if (!links_.insert(name).second) fail(e, "duplicate link name '" + name + "'");
    if (const TiXmlElement* in = e.FirstChildElement("inertial")) {
      inertial(*in);
      massive_.insert(name);
    }
    for (const TiXmlElement* g = e.FirstChildElement(); g; g = g->NextSiblingElement()) {
      const std::string tag = g->Value();
      if (tag == "visual" || tag == "collision") {
        origin(*g);
        const TiXmlElement* geometry = g->FirstChildElement("geometry");
        if (!geometry || !geometry->FirstChildElement()) fail(*g, "<" + tag + "> needs a <geometry> with a shape");
        shape(name, *geometry->FirstChildElement(), tag == "collision");
      }
    }
    if (const TiXmlElement* c = e.FirstChildElement("contact")) {
      ContactDef contact;
      if (const TiXmlElement* f = c->FirstChildElement("lateral_friction"))
        contact.lateral_friction = number(*f, "value", 0.0, ">= 0");
      if (const TiXmlElement* f = c->FirstChildElement("spinning_friction"))
        contact.spinning_friction = number(*f, "value", 0.0, ">= 0");
      contact.friction_anchor = c->FirstChildElement("friction_anchor") != nullptr;
      out_.contacts[name] = contact;
    }
  }

  void inertial(const TiXmlElement& e) const {
    origin(e);
    const TiXmlElement* mass = e.FirstChildElement("mass");
    if (!mass) fail(e, "<inertial> needs a <mass>");
    const double mass_kg = numbers(*mass, "value", 1, nullptr)[0];
    if (mass_kg <= 0.0) fail(*mass, "mass must be a finite number > 0 kg");
    if (mass_kg > kHeaviestLink_kg)
      fail(*mass, "mass must be at most " + std::to_string(int(kHeaviestLink_kg)) + " kg (grams written as kg?)");
    const TiXmlElement* in = e.FirstChildElement("inertia");
    if (!in) fail(e, "<inertial> needs an <inertia>");
    auto get = [&](const char* n) { return numbers(*in, n, 1, nullptr)[0]; };
    // Read before filling: a bad value throws, and a throw inside Eigen's comma initializer
    // leaves it unfinished (its destructor asserts; found by fuzz_urdf).
    const double ixx = get("ixx"), ixy = get("ixy"), ixz = get("ixz"), iyy = get("iyy"), iyz = get("iyz"), izz = get("izz");
    Eigen::Matrix3d I;
    I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (p.minCoeff() <= 0.0) fail(*in, "inertia must be positive definite (principal moments > 0 kg m^2)");
    // A rigid body's principal moments obey the triangle inequality: each at most the sum of the others.
    const double slack = 1e-9 * p.sum();
    if (p[0] + p[1] < p[2] - slack || p[0] + p[2] < p[1] - slack || p[1] + p[2] < p[0] - slack)
      fail(*in, "inertia violates the triangle inequality (each principal moment must be <= the sum of the others)");
    if (p.maxCoeff() > mass_kg * kLargestLink_m * kLargestLink_m)
      fail(*in, "inertia too large for the mass: a principal moment above mass * (" +
                    std::to_string(int(kLargestLink_m)) + " m)^2 belongs to no robot link");
  }

  void shape(const std::string& link_name, const TiXmlElement& s, bool collision) {
    const std::string kind = s.Value();
    if (kind == "box") {
      for (double v : numbers(s, "size", 3, nullptr))
        if (v <= 0.0 || v > kLargestLink_m)
          fail(s, "box size must be three numbers > 0 and <= " + std::to_string(int(kLargestLink_m)) + " m");
    } else if (kind == "cylinder") {
      length(s, "radius");
      length(s, "length");
    } else if (kind == "sphere") {
      length(s, "radius");
    } else if (kind == "mesh") {
      if (collision) fail(s, "collision shapes must be primitives (box, cylinder, sphere); meshes are for visuals");
      const fs::path given = attribute(s, "filename");
      const fs::path full = given.is_absolute() ? given : fs::path(file_).parent_path() / given;
      std::error_code ec;
      if (!fs::is_regular_file(full, ec)) fail(s, "mesh file not found: '" + full.string() + "'");
      try {
        world::readTriangleMesh(full.string());
      } catch (const world::MeshError& e) {
        fail(s, e.what());
      }
      if (s.Attribute("scale"))
        for (double v : numbers(s, "scale", 3, nullptr))
          if (v < kMinMeshScale || v > kMaxMeshScale) fail(s, "mesh scale must be three numbers from 1e-4 to 1e4");
      out_.meshes[link_name].push_back(full.string());
    } else {
      fail(s, "unknown shape <" + kind + "> (expected box, cylinder, sphere or mesh)");
    }
  }

  void joint(const TiXmlElement& e) {
    const std::string name = attribute(e, "name");
    if (!joints_.insert(name).second) fail(e, "duplicate joint name '" + name + "'");
    const std::string type = attribute(e, "type");
    static const std::set<std::string> kTypes{"revolute", "continuous", "prismatic", "fixed"};
    if (!kTypes.count(type)) fail(e, "joint type '" + type + "' is not supported (revolute, continuous, prismatic, fixed)");
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* p = e.FirstChildElement(end);
      if (!p) fail(e, std::string("joint '") + name + "' needs a <" + end + ">");
      const std::string link_name = attribute(*p, "link");
      if (!links_.count(link_name)) fail(*p, "joint '" + name + "' names link '" + link_name + "', which does not exist");
      if (std::string(end) == "child" && !children_.insert(link_name).second)
        fail(*p, "link '" + link_name + "' is the child of two joints");
    }
    origin(e);
    if (const TiXmlElement* a = e.FirstChildElement("axis")) {
      const auto v = numbers(*a, "xyz", 3, nullptr);
      if (std::hypot(v[0], v[1], v[2]) < 1e-9) fail(*a, "joint axis must not be zero");
    }
    if (type != "fixed") {
      moving_joints_.insert(name);
      const std::string child = attribute(*e.FirstChildElement("child"), "link");
      if (!massive_.count(child)) fail(e, "the child link '" + child + "' of a moving joint needs an <inertial>");
    }
    if (type == "revolute" || type == "prismatic") {
      const TiXmlElement* l = e.FirstChildElement("limit");
      if (!l) fail(e, "a " + type + " joint needs a <limit>");
      const double lower = numbers(*l, "lower", 1, "0")[0], upper = numbers(*l, "upper", 1, "0")[0];
      if (lower > upper) fail(*l, "joint limit lower must be <= upper");
      // Effort 0 marks a passive joint (Herbert's parallelogram links); a joint that may not move
      // at all is a fixed joint, so its velocity limit must be > 0.
      if (numbers(*l, "effort", 1, nullptr)[0] < 0.0) fail(*l, "joint effort must be >= 0 (0: a passive joint)");
      if (numbers(*l, "velocity", 1, nullptr)[0] <= 0.0) fail(*l, "joint velocity limit must be > 0");
    }
    if (const TiXmlElement* d = e.FirstChildElement("dynamics")) {
      if (numbers(*d, "damping", 1, "0")[0] < 0.0) fail(*d, "joint damping must be >= 0");
      if (numbers(*d, "friction", 1, "0")[0] < 0.0) fail(*d, "joint friction must be >= 0");
    }
    if (const TiXmlElement* m = e.FirstChildElement("mimic")) {
      mimics_.emplace_back(attribute(*m, "joint"), m->Row());
      numbers(*m, "multiplier", 1, "1");
      numbers(*m, "offset", 1, "0");
    }
  }

  void loopClosure(const TiXmlElement& e) {
    LoopClosure c;
    c.name = attribute(e, "name");
    c.link_a = attribute(e, "link_a");
    c.link_b = attribute(e, "link_b");
    for (const auto* l : {&c.link_a, &c.link_b})
      if (!links_.count(*l)) fail(e, "loop closure '" + c.name + "' names link '" + *l + "', which does not exist");
    if (c.link_a == c.link_b) fail(e, "a loop closure joins two different links");
    const auto a = numbers(e, "point_a", 3, nullptr), b = numbers(e, "point_b", 3, nullptr);
    c.point_a = {a[0], a[1], a[2]};
    c.point_b = {b[0], b[1], b[2]};
    out_.loop_closures.push_back(c);
  }

  std::string file_;
  RobotDescription& out_;
  std::set<std::string> links_, joints_, moving_joints_, children_, massive_;
  std::vector<std::pair<std::string, int>> mimics_;
};

}  // namespace

RobotDescription loadRobot(const std::string& path) {
  std::error_code ec;
  const std::string file = fs::weakly_canonical(fs::path(path), ec).string();
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the file");
  if (fs::file_size(path, ec) > kMaxUrdfBytes && !ec)
    throw InputError(path, 0, "the file is larger than " + std::to_string(kMaxUrdfBytes >> 20) + " MiB; no URDF is");
  std::stringstream read;
  read << in.rdbuf();
  const std::string text = read.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, 0, "the file is empty");
  if (const std::size_t bad = firstBadByte(text); bad != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + bad, '\n'));
    if (text[bad] == '\0') throw InputError(path, line, "a NUL byte, which XML text may not hold");
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(path, line, std::string("the byte ") + hex + " is not UTF-8 text (a URDF is XML, read as UTF-8)");
  }
  if (xmlDepth(text) > kDeepestXml)
    throw InputError(path, 0, "XML elements nest more than " + std::to_string(kDeepestXml) + " deep; a URDF nests 5");

  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) throw InputError(path, doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root) throw InputError(path, 1, "expected the root element <robot>");

  RobotDescription out;
  out.file = file;
  Checker(path, out).run(*root);

  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  out.model = urdf::parseURDF(text);
  if (!out.model) throw InputError(path, root->Row(), "urdfdom rejected the robot (a loop, or several root links?)");
  return out;
}

BaseCylinder baseCylinder(const RobotDescription& robot) {
  BaseCylinder base;
  for (const auto& c : robot.model->getRoot()->collision_array) {
    if (c->geometry->type != urdf::Geometry::CYLINDER) continue;
    const auto& cylinder = static_cast<const urdf::Cylinder&>(*c->geometry);
    base.radius_m = std::max(base.radius_m, cylinder.radius);
    base.top_m = std::max(base.top_m, c->origin.position.z + cylinder.length / 2);
  }
  if (base.radius_m <= 0.0) throw InputError(robot.file, 0, "the root link needs a cylinder collision shape (the round base)");
  return base;
}

}  // namespace herbert::robot
