#include "sim/world_load_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/world_footprint.hpp"

namespace herbert::world {

std::string LoadContext::claimName(const yaml::Value& value) {
  const std::string name = value.string();
  const auto plain = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  };
  if (!std::all_of(name.begin(), name.end(), plain))
    value.fail("expected a name of letters, digits, '_' and '-', got '" + name + "'");
  if (name == "floor") value.fail("'floor' is reserved for the floor (use it with 'on')");
  if (name.starts_with("wall_")) value.fail("names starting with 'wall_' are reserved for the generated walls");
  const auto [it, fresh] = names.emplace(name, value.line());
  if (!fresh) value.fail("the name '" + name + "' is already used on line " + std::to_string(it->second));
  return name;
}

int LoadContext::material(const yaml::Value& value) const {
  const std::string name = value.string();
  const int index = def.materialIndex(name);
  if (index >= 0) return index;
  std::string known;
  for (const Material& m : def.materials) known += (known.empty() ? "" : ", ") + m.name;
  value.fail("unknown material '" + name + "' (expected one of: " + known + ")");
}

void LoadContext::addPart(StaticPart part, int line) {
  def.parts.push_back(std::move(part));
  part_lines.push_back(line);
}

int LoadContext::roomHolding(const std::vector<Eigen::Vector2d>& corners) const {
  const Eigen::Vector2d inset = Eigen::Vector2d::Constant(def.wall_thickness_m / 2 - kTouchTolerance_m);
  for (std::size_t i = 0; i < def.rooms.size(); ++i) {
    const Room& room = def.rooms[i];
    const bool all = std::all_of(corners.begin(), corners.end(), [&](const Eigen::Vector2d& c) {
      return (c.array() >= (room.min_m + inset).array()).all() && (c.array() <= (room.max_m - inset).array()).all();
    });
    if (all) return static_cast<int>(i);
  }
  return -1;
}

const Surface& LoadContext::surfaceNamed(const yaml::Value& value) const {
  const std::string name = value.string();
  if (const Surface* s = def.surface(name)) return *s;
  std::string known;
  for (const Surface& s : def.surfaces) known += (known.empty() ? "" : ", ") + s.object;
  value.fail("unknown surface '" + name + "': expected 'floor' or the name of a table, bench, desk, shelf, box or "
             "pedestal declared above (" + (known.empty() ? std::string("none yet") : known) + ")");
}

std::string show(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

double readDegrees(const yaml::Value& value, double min_deg, double max_deg) {
  return value.number({min_deg, max_deg}) * kRadPerDeg;
}

Rectangle readRectangle(yaml::Map& map) {
  Rectangle r;
  r.min_m = map.required("min_m").vector<2>(kPosition);
  const yaml::Value max_value = map.required("max_m");
  r.max_m = max_value.vector<2>(kPosition);
  if (!(r.max_m.array() > r.min_m.array()).all()) max_value.fail("expected max_m above min_m in both x and y");
  return r;
}

bool onSurface(const Surface& surface, const Eigen::Vector2d& p, double inset_m) {
  const Eigen::Vector3d local = surface.centre.inverse() * Eigen::Vector3d(p.x(), p.y(), surface.centre.translation().z());
  const Eigen::Vector2d half = surface.size_m / 2 - Eigen::Vector2d::Constant(inset_m - kTouchTolerance_m);
  return std::abs(local.x()) <= half.x() && std::abs(local.y()) <= half.y();
}

}  // namespace herbert::world
