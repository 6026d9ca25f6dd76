#pragma once
// What the parts of the world loader share while one file is read: the WorldDef taking shape,
// the names taken so far and the file line each part came from (for messages about overlaps).
// Internal to sim/world_*.cpp.

#include <map>
#include <string>
#include <vector>

#include "sim/world_def.hpp"
#include "sim/yaml_reader.hpp"

namespace herbert::world {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// Every coordinate of a world lies within this of its origin: a building a few kilometres
/// across. Beyond it Bullet's double-precision contacts and the compass's dipole sums
/// (distance cubed) lose the millimetres the senses need; nothing of an office is that far.
inline constexpr double kFarthest_m = 2000.0;
/// Positions: finite and within kFarthest_m of the origin on every axis.
inline const yaml::Range kPosition{-kFarthest_m, kFarthest_m};

struct LoadContext {
  WorldDef def;
  std::vector<int> part_lines;          ///< line of the item each of def.parts came from
  std::map<std::string, int> names;     ///< rooms, doorways, furniture, cans, iron, lights: line

  /// Reads a name and claims it: one plain word, not "floor", not "wall_...", not taken.
  std::string claimName(const yaml::Value& value);
  /// Index of the material named by `value`; fails naming the known ones.
  int material(const yaml::Value& value) const;
  void addPart(StaticPart part, int line);
  /// Index of the room whose clear floor holds all of `corners`, or -1.
  int roomHolding(const std::vector<Eigen::Vector2d>& corners) const;
  /// The surface named by `value` (one declared before), failing otherwise.
  const Surface& surfaceNamed(const yaml::Value& value) const;
};

/// A number as a short text for messages ("0.033").
std::string show(double value);

/// An angle given in degrees within [-360, 360], as radians.
double readDegrees(const yaml::Value& value, double min_deg = -360.0, double max_deg = 360.0);

/// A rectangle `min_m: [x, y]`, `max_m: [x, y]` with max above min in both axes.
struct Rectangle {
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
};
Rectangle readRectangle(yaml::Map& map);

/// True if the point `p` (world) lies on `surface`'s top inset by `inset_m` on every side.
bool onSurface(const Surface& surface, const Eigen::Vector2d& p, double inset_m);

}  // namespace herbert::world
