#include "sim/world_walls.hpp"

#include <algorithm>
#include <cmath>

#include "sim/input_error.hpp"
#include "sim/world_load_context.hpp"

namespace herbert::world {
namespace {

/// Coordinates closer than this are the same line or the same point (file values are exact).
constexpr double kSame_m = 1e-9;
/// Pieces of wall shorter than this are dropped (a door flush with a corner).
constexpr double kShortestPiece_m = 1e-6;

using Span = std::pair<double, double>;

double overlapLength(const Span& a, const Span& b) { return std::min(a.second, b.second) - std::max(a.first, b.first); }

/// `spans` minus `cut`, in order.
std::vector<Span> subtract(const std::vector<Span>& spans, const Span& cut) {
  std::vector<Span> out;
  for (const Span& s : spans) {
    if (overlapLength(s, cut) <= 0.0) {
      out.push_back(s);
      continue;
    }
    if (cut.first > s.first) out.emplace_back(s.first, cut.first);
    if (cut.second < s.second) out.emplace_back(cut.second, s.second);
  }
  return out;
}

}  // namespace

WallPlan::WallPlan(const std::vector<Room>& rooms, const std::vector<int>& room_lines, const std::string& file,
                   double thickness_m)
    : room_lines_(room_lines), file_(file), thickness_m_(thickness_m) {
  const auto addEdge = [&](bool along_x, double at_m, double from_m, double to_m, int room) {
    auto line = std::find_if(lines_.begin(), lines_.end(),
                             [&](const Line& l) { return l.along_x == along_x && std::abs(l.at_m - at_m) <= kSame_m; });
    if (line == lines_.end()) line = lines_.insert(lines_.end(), Line{along_x, at_m, {}, {}});
    line->walls.push_back({from_m, to_m, room});
  };
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const Room& r = rooms[i];
    const int room = static_cast<int>(i);
    addEdge(true, r.min_m.y(), r.min_m.x(), r.max_m.x(), room);
    addEdge(true, r.max_m.y(), r.min_m.x(), r.max_m.x(), room);
    addEdge(false, r.min_m.x(), r.min_m.y(), r.max_m.y(), room);
    addEdge(false, r.max_m.x(), r.min_m.y(), r.max_m.y(), room);
  }
  // Walls along x first, each orientation by its line, so the numbering follows the layout.
  std::sort(lines_.begin(), lines_.end(),
            [](const Line& a, const Line& b) { return a.along_x != b.along_x ? a.along_x : a.at_m < b.at_m; });
  for (Line& line : lines_) {
    std::sort(line.walls.begin(), line.walls.end(),
              [](const Interval& a, const Interval& b) { return a.from_m < b.from_m; });
    std::vector<Interval> merged;
    for (const Interval& w : line.walls) {
      if (!merged.empty() && w.from_m <= merged.back().to_m + kSame_m) {
        merged.back().to_m = std::max(merged.back().to_m, w.to_m);
        merged.back().last_room = std::max(merged.back().last_room, w.last_room);
      } else {
        merged.push_back(w);
      }
    }
    line.walls = merged;
  }
  // Parallel walls whose solids (each running half a thickness past its ends) would overlap.
  for (std::size_t a = 0; a < lines_.size(); ++a)
    for (std::size_t b = a + 1; b < lines_.size(); ++b) {
      const Line &la = lines_[a], &lb = lines_[b];
      const double apart = std::abs(la.at_m - lb.at_m);
      if (la.along_x != lb.along_x || apart >= thickness_m) continue;
      for (const Interval& wa : la.walls)
        for (const Interval& wb : lb.walls) {
          if (overlapLength({wa.from_m, wa.to_m}, {wb.from_m, wb.to_m}) + thickness_m <= kShortestPiece_m) continue;
          const int room = std::max(wa.last_room, wb.last_room);
          const int other = room == wa.last_room ? wb.last_room : wa.last_room;
          throw InputError(file_, room_lines[room],
                           "a wall of room '" + rooms[room].name + "' runs " + show(apart) +
                               " m beside a wall of room '" + rooms[other].name + "', closer than the wall thickness (" +
                               show(thickness_m) + " m): rooms that touch must share the wall's centre line exactly");
        }
    }
}

std::pair<double, double> WallPlan::extent(const Line& line, const Interval& wall) const {
  const double run_on = line.along_x ? thickness_m_ / 2 : 0.0;
  return {wall.from_m - run_on, wall.to_m + run_on};
}

std::vector<std::pair<double, double>> WallPlan::junctions(const Line& line, const Interval& wall) const {
  std::vector<Span> out;
  for (const Line& other : lines_) {
    if (other.along_x == line.along_x) continue;
    if (other.at_m < wall.from_m - kSame_m || other.at_m > wall.to_m + kSame_m) continue;
    for (const Interval& w : other.walls)
      if (line.at_m >= w.from_m - kSame_m && line.at_m <= w.to_m + kSame_m)
        out.emplace_back(other.at_m - thickness_m_ / 2, other.at_m + thickness_m_ / 2);
  }
  return out;
}

WallOpening WallPlan::cut(const Eigen::Vector2d& at_m, double width_m, int line_number) {
  std::string why;
  for (Line& line : lines_) {
    const double across = line.along_x ? at_m.y() : at_m.x();
    const double along = line.along_x ? at_m.x() : at_m.y();
    if (std::abs(across - line.at_m) > thickness_m_ / 2 + kSame_m) continue;
    for (const Interval& wall : line.walls) {
      const Span room = extent(line, wall);
      if (along < room.first || along > room.second) continue;
      const Span opening{along - width_m / 2, along + width_m / 2};
      const std::string where = "the wall along " + std::string(line.along_x ? "x at y = " : "y at x = ") +
                                show(line.at_m) + " (from " + show(wall.from_m) + " to " + show(wall.to_m) + ")";
      if (opening.first < room.first - kSame_m || opening.second > room.second + kSame_m) {
        why = "the opening from " + show(opening.first) + " to " + show(opening.second) + " runs off the end of " +
              where;
        continue;
      }
      const auto j = junctions(line, wall);
      if (std::any_of(j.begin(), j.end(), [&](const Span& s) { return overlapLength(s, opening) > kSame_m; })) {
        why = "the opening from " + show(opening.first) + " to " + show(opening.second) + " in " + where +
              " must keep half a wall thickness clear of every corner and joining wall";
        continue;
      }
      if (std::any_of(line.openings.begin(), line.openings.end(),
                      [&](const Span& s) { return overlapLength(s, opening) > -kSame_m; })) {
        why = "the opening from " + show(opening.first) + " to " + show(opening.second) + " in " + where +
              " meets another doorway's opening";
        continue;
      }
      line.openings.push_back(opening);
      return {line.along_x, line.at_m, opening.first, opening.second};
    }
  }
  if (why.empty())
    why = "the doorway is not on any wall: expected a point within half a wall thickness (" +
          show(thickness_m_ / 2) + " m) of a wall's centre line, that is of a room's edge";
  throw InputError(file_, line_number, why);
}

std::vector<PlacedPart> WallPlan::parts(double height_m, int material) const {
  std::vector<PlacedPart> out;
  int wall_number = 0;
  for (const Line& line : lines_)
    for (const Interval& wall : line.walls) {
      const std::string object = "wall_" + std::to_string(++wall_number);
      std::vector<Span> pieces{extent(line, wall)};
      if (!line.along_x)
        for (const Span& j : junctions(line, wall)) pieces = subtract(pieces, j);
      for (const Span& o : line.openings) pieces = subtract(pieces, o);
      int piece_number = 0;
      for (const Span& p : pieces) {
        const double length = p.second - p.first, middle = (p.first + p.second) / 2;
        if (length < kShortestPiece_m) continue;
        StaticPart part;
        part.object = object;
        part.name = object + "/" + std::to_string(++piece_number);
        part.material = material;
        part.shape.kind = ShapeKind::Box;
        part.shape.box_size_m = line.along_x ? Eigen::Vector3d(length, thickness_m_, height_m)
                                             : Eigen::Vector3d(thickness_m_, length, height_m);
        part.pose.translation() = line.along_x ? Eigen::Vector3d(middle, line.at_m, height_m / 2)
                                               : Eigen::Vector3d(line.at_m, middle, height_m / 2);
        out.push_back({part, room_lines_[wall.last_room]});
      }
    }
  return out;
}

std::vector<StaticPart> doorwayParts(const Doorway& door, const WallOpening& opening,
                                     const std::optional<LeafSpec>& leaf, double wall_thickness_m,
                                     double wall_height_m, int wall_material) {
  std::vector<StaticPart> out;
  const Eigen::Vector2d along = opening.along_x ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
  const Eigen::Vector2d across = opening.along_x ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d middle = along * (opening.from_m + opening.to_m) / 2 + across * opening.line_m;
  const double width_m = opening.to_m - opening.from_m;
  if (wall_height_m - door.height_m > kShortestPiece_m) {
    StaticPart lintel;
    lintel.object = door.name;
    lintel.name = door.name + "/lintel";
    lintel.material = wall_material;
    const double h = wall_height_m - door.height_m;
    lintel.shape.box_size_m = opening.along_x ? Eigen::Vector3d(width_m, wall_thickness_m, h)
                                              : Eigen::Vector3d(wall_thickness_m, width_m, h);
    lintel.pose.translation() << middle, door.height_m + h / 2;
    out.push_back(lintel);
  }
  if (leaf) {
    // Shut, the leaf lies flat against the wall face on the swing side, from the hinge jamb
    // along `shut`; opening turns it about the hinge axis toward `swing`.
    const Eigen::Vector2d shut = along * -leaf->hinge_sign;
    const Eigen::Vector2d swing = across * leaf->opens_sign;
    const double jamb = leaf->hinge_sign < 0 ? opening.from_m : opening.to_m;
    const Eigen::Vector2d hinge =
        along * jamb + across * opening.line_m + swing * (wall_thickness_m / 2 + leaf->thickness_m / 2);
    const Eigen::Vector2d toward = shut * std::cos(leaf->open_rad) + swing * std::sin(leaf->open_rad);
    StaticPart slab;
    slab.object = door.name;
    slab.name = door.name + "/leaf";
    slab.material = leaf->material;
    slab.shape.box_size_m = {width_m, leaf->thickness_m, door.height_m};
    slab.pose = Eigen::Translation3d(Eigen::Vector3d((hinge + toward * width_m / 2).x(),
                                                     (hinge + toward * width_m / 2).y(), door.height_m / 2)) *
                Eigen::AngleAxisd(std::atan2(toward.y(), toward.x()), Eigen::Vector3d::UnitZ());
    out.push_back(slab);
  }
  return out;
}

}  // namespace herbert::world
