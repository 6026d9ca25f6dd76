#pragma once
// The walls of a set of axis-aligned rooms, and the doorways cut into them.
//
// Each room edge lies on a wall's centre line. Edges on the same line merge into one wall, so two
// rooms that touch share a single wall. Walls along x run half a thickness past their ends and
// fill the corners; walls along y stop where a wall along x crosses them. No two solids overlap.
// Internal to sim/world_*.cpp.

#include <optional>
#include <string>
#include <vector>

#include "sim/world_def.hpp"

namespace herbert::world {

/// An opening cut into a wall: [from_m, to_m] along the wall's centre line at `line_m`.
struct WallOpening {
  bool along_x = true;   ///< the wall runs along x (its centre line is y = line_m), else along y
  double line_m = 0.0;
  double from_m = 0.0, to_m = 0.0;
};

/// A wall or doorway part with the file line it comes from.
struct PlacedPart {
  StaticPart part;
  int line = 0;
};

class WallPlan {
 public:
  /// Lays the walls out; fails (InputError at the later room's line) where two parallel walls
  /// would run closer than a wall thickness without sharing their centre line.
  WallPlan(const std::vector<Room>& rooms, const std::vector<int>& room_lines, const std::string& file,
           double thickness_m);

  /// Cuts an opening `width_m` wide centred on `at_m` (which must lie within half a thickness of
  /// a wall's centre line) or fails at `line`.
  WallOpening cut(const Eigen::Vector2d& at_m, double width_m, int line);

  /// The walls that remain, named "wall_<n>/<k>", n counting merged walls, k their pieces; each
  /// with the line of the latest room it bounds.
  std::vector<PlacedPart> parts(double height_m, int material) const;

 private:
  struct Interval {
    double from_m, to_m;
    int last_room;  ///< the latest room with an edge in it, for messages
  };
  struct Line {
    bool along_x;
    double at_m;
    std::vector<Interval> walls;  ///< merged, sorted
    std::vector<std::pair<double, double>> openings;
  };
  /// The span a wall's solid may fill along its line, before junctions and openings.
  std::pair<double, double> extent(const Line& line, const Interval& wall) const;
  /// Where perpendicular walls meet `wall`: half a thickness either side of their centre lines.
  std::vector<std::pair<double, double>> junctions(const Line& line, const Interval& wall) const;

  std::vector<Line> lines_;
  std::vector<int> room_lines_;
  std::string file_;
  double thickness_m_;
};

/// How a door leaf hangs: on which jamb, to which side it swings, how far it stands open.
struct LeafSpec {
  int hinge_sign = -1;      ///< -1: on the jamb at the low end of the opening, +1: the high end
  int opens_sign = +1;      ///< +1: swings toward +y (wall along x) or +x (wall along y)
  double open_rad = 0.0;    ///< 0 shut, pi/2 square to the wall
  double thickness_m = 0.04;
  int material = 0;
};

/// The lintel over a doorway (if the wall is taller than the door) and its leaf, if any: a slab
/// as wide as the opening, hinged on a vertical axis just off the wall face on the swing side.
std::vector<StaticPart> doorwayParts(const Doorway& door, const WallOpening& opening,
                                     const std::optional<LeafSpec>& leaf, double wall_thickness_m,
                                     double wall_height_m, int wall_material);

}  // namespace herbert::world
