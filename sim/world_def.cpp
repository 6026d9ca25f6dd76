#include "sim/world_def.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world_cans.hpp"
#include "sim/world_footprint.hpp"
#include "sim/world_furniture.hpp"
#include "sim/world_load_context.hpp"
#include "sim/world_walls.hpp"

// The schema is documented for users in worlds/README.md and at the top of worlds/office.yaml;
// keep the three in step.

namespace herbert::world {
namespace {

/// Office walls: 10 cm of plaster on studs, 2.4 m to the ceiling; an ordinary 80" (2.03 m) door
/// and a 4 cm leaf. The report gives none of these; it gives the door's width, 26" (5.4).
constexpr double kWallThickness_m = 0.1;
constexpr double kWallHeight_m = 2.4;
constexpr double kDoorWidth_m = 26 * 0.0254;
constexpr double kDoorHeight_m = 2.03;
constexpr double kLeafThickness_m = 0.04;
/// Sanity limits that only catch typing errors.
constexpr double kThickestWall_m = 1.0;
constexpr double kHighestWall_m = 10.0;
constexpr double kStrongestEarthField_ut = 100.0;
constexpr double kMostRebarNodes = 1e6;
/// Friction coefficients above 2 are no material of an office.
constexpr double kHighestFriction = 2.0;
/// A steel filing cabinet is about 20 A m^2 and a ceiling beam 50 (office.yaml); a whole steel
/// column is some thousands. Stronger dipoles are typing errors.
constexpr double kStrongestIron_am2 = 1e4;
/// Intensities are relative to an ordinary ceiling lamp; a hundred of them in one is a stage
/// floodlight, not an office light.
constexpr double kBrightestLight = 100.0;

const yaml::Range kUnit{0.0, 1.0};

void readMaterial(const yaml::Value& item, WorldDef& def) {
  yaml::Map map(item);
  Material m;
  const yaml::Value name = map.required("name");
  m.name = name.string();
  if (def.materialIndex(m.name) >= 0) name.fail("the material '" + m.name + "' is defined twice");
  m.ir_albedo = map.required("ir_albedo").number(kUnit);
  m.laser_reflectance = map.required("laser_reflectance").number(kUnit);
  m.specularity = map.required("specularity").number(kUnit);
  m.colour_rgb = map.required("colour").vector<3>(kUnit);
  m.friction = map.required("friction").number({0.0, kHighestFriction});
  map.finish();
  def.materials.push_back(m);
}

void readRoom(const yaml::Value& item, LoadContext& context, std::vector<int>& room_lines) {
  yaml::Map map(item);
  Room room;
  room.name = context.claimName(map.required("name"));
  const Rectangle r = readRectangle(map);
  map.finish();
  room.min_m = r.min_m;
  room.max_m = r.max_m;
  const double t = context.def.wall_thickness_m;
  if (((r.max_m - r.min_m).array() <= t).any())
    item.fail("the room '" + room.name + "' has no clear floor: its sides must be longer than the wall thickness (" +
              show(t) + " m)");
  for (const Room& other : context.def.rooms) {
    const Eigen::Vector2d low = room.min_m.cwiseMax(other.min_m), high = room.max_m.cwiseMin(other.max_m);
    if (((high - low).array() > kTouchTolerance_m).all())
      item.fail("the room '" + room.name + "' overlaps the room '" + other.name + "' (rooms may only share walls)");
  }
  context.def.rooms.push_back(room);
  room_lines.push_back(item.line());
}

/// "+x" -> (axis x, +1) etc.
std::pair<bool, int> readSide(const yaml::Value& value) {
  const std::string side = value.oneOf({"-x", "+x", "-y", "+y"});
  return {side[1] == 'x', side[0] == '+' ? 1 : -1};
}

void readDoorway(const yaml::Value& item, LoadContext& context, WallPlan& plan, int wall_material,
                 std::vector<PlacedPart>& parts) {
  WorldDef& def = context.def;
  yaml::Map map(item);
  Doorway door;
  door.name = context.claimName(map.required("name"));
  const yaml::Value at_value = map.required("at_m");
  const Eigen::Vector2d at = at_value.vector<2>(kPosition);
  door.width_m = kDoorWidth_m;
  if (const auto v = map.optional("width_m")) door.width_m = v->number(yaml::Range::positive());
  door.height_m = kDoorHeight_m;
  if (const auto v = map.optional("height_m")) {
    door.height_m = v->number(yaml::Range::positive());
    if (door.height_m > def.wall_height_m) v->fail("expected the door no higher than the walls (" + show(def.wall_height_m) + " m)");
  }
  const auto leaf_value = map.optional("leaf");
  map.finish();

  const WallOpening opening = plan.cut(at, door.width_m, at_value.line());
  door.wall_direction_rad = opening.along_x ? 0.0 : std::numbers::pi / 2;
  const double middle = (opening.from_m + opening.to_m) / 2;
  door.centre_m = opening.along_x ? Eigen::Vector2d(middle, opening.line_m) : Eigen::Vector2d(opening.line_m, middle);

  std::optional<LeafSpec> leaf;
  std::optional<yaml::Value> open_value;
  if (leaf_value) {
    yaml::Map leaf_map(*leaf_value);
    LeafSpec spec;
    const yaml::Value hinge_value = leaf_map.required("hinge");
    const auto [hinge_along_x, hinge_sign] = readSide(hinge_value);
    const yaml::Value opens_value = leaf_map.required("opens_to");
    const auto [opens_along_x, opens_sign] = readSide(opens_value);
    const std::string wall = opening.along_x ? "x" : "y", other = opening.along_x ? "y" : "x";
    if (hinge_along_x != opening.along_x)
      hinge_value.fail("the wall runs along " + wall + ": expected hinge -" + wall + " or +" + wall);
    if (opens_along_x == opening.along_x)
      opens_value.fail("the wall runs along " + wall + ": expected opens_to -" + other + " or +" + other);
    spec.hinge_sign = hinge_sign;
    spec.opens_sign = opens_sign;
    open_value = leaf_map.required("open_deg");
    spec.open_rad = readDegrees(*open_value, 0.0, 180.0);
    spec.material = context.material(leaf_map.required("material"));
    spec.thickness_m = kLeafThickness_m;
    if (const auto v = leaf_map.optional("thickness_m")) spec.thickness_m = v->number({1e-3, kThickestWall_m});
    leaf_map.finish();
    leaf = spec;
    door.has_leaf = true;
    door.leaf_angle_rad = spec.open_rad;
  } else {
    door.has_leaf = false;
  }
  for (StaticPart& p : doorwayParts(door, opening, leaf, def.wall_thickness_m, def.wall_height_m, wall_material)) {
    if (p.name.ends_with("/leaf")) {
      const auto c = corners(footprintOf(p));
      if (context.roomHolding({c.begin(), c.end()}) < 0)
        open_value->fail("the leaf of '" + door.name + "', open this far, does not fit in the room it swings into");
    }
    parts.push_back({std::move(p), item.line()});
  }
  def.doorways.push_back(door);
}

void readIron(const yaml::Value& item, LoadContext& context) {
  yaml::Map map(item);
  IronDef iron;
  iron.name = context.claimName(map.required("name"));
  iron.at_m = map.required("at_m").vector<3>(kPosition);
  iron.moment_am2 = map.required("moment_am2").number({std::numeric_limits<double>::min(), kStrongestIron_am2});
  if (const auto v = map.optional("direction")) {
    // Components beyond 1e6 would overflow the norm's squares to infinity.
    const Eigen::Vector3d d = v->vector<3>({-1e6, 1e6});
    if (d.norm() == 0.0) v->fail("expected a direction, not [0, 0, 0]");
    iron.direction = d.normalized();
  }
  map.finish();
  context.def.iron.push_back(iron);
}

void readRebar(const yaml::Value& value, WorldDef& def) {
  yaml::Map map(value);
  RebarDef rebar;
  const yaml::Value spacing = map.required("spacing_m");
  rebar.spacing_m = spacing.number(yaml::Range::positive());
  if (const auto v = map.optional("depth_m")) rebar.depth_m = v->number({0.0, kFarthest_m});
  rebar.moment_am2 = map.required("moment_am2").number({std::numeric_limits<double>::min(), kStrongestIron_am2});
  if (map.has("min_m") || map.has("max_m")) {
    const Rectangle r = readRectangle(map);
    rebar.min_m = r.min_m;
    rebar.max_m = r.max_m;
  } else {  // the whole building
    rebar.min_m = def.rooms.front().min_m;
    rebar.max_m = def.rooms.front().max_m;
    for (const Room& room : def.rooms) {
      rebar.min_m = rebar.min_m.cwiseMin(room.min_m);
      rebar.max_m = rebar.max_m.cwiseMax(room.max_m);
    }
  }
  map.finish();
  const Eigen::Vector2d nodes = (rebar.max_m - rebar.min_m) / rebar.spacing_m + Eigen::Vector2d::Ones();
  if (nodes.prod() > kMostRebarNodes) spacing.fail("expected a spacing giving at most a million grid nodes");
  def.rebar = rebar;
}

void readLight(const yaml::Value& item, LoadContext& context) {
  yaml::Map map(item);
  LightDef light;
  light.name = context.claimName(map.required("name"));
  const yaml::Value at = map.required("at_m");
  light.at_m = at.vector<3>(kPosition);
  light.intensity = map.required("intensity").number({std::numeric_limits<double>::min(), kBrightestLight});
  light.ir_fraction = map.required("ir_fraction").number(kUnit);
  map.finish();
  if (light.at_m.z() <= 0.0 || light.at_m.z() > context.def.wall_height_m)
    at.fail("expected the light between the floor and the ceiling (" + show(context.def.wall_height_m) + " m)");
  if (context.roomHolding({light.at_m.head<2>()}) < 0) at.fail("the light '" + light.name + "' is in no room");
  context.def.lights.push_back(light);
}

void readHome(const yaml::Value& value, LoadContext& context) {
  yaml::Map map(value);
  const Rectangle r = readRectangle(map);
  map.finish();
  if (context.roomHolding({r.min_m, r.max_m, {r.min_m.x(), r.max_m.y()}, {r.max_m.x(), r.min_m.y()}}) < 0)
    value.fail("the home area must lie on the clear floor of one room");
  context.def.home_min_m = r.min_m;
  context.def.home_max_m = r.max_m;
}

void readEarthField(const yaml::Value& value, WorldDef& def) {
  yaml::Map map(value);
  def.earth_field_horizontal_ut =
      map.required("horizontal_ut").number({std::numeric_limits<double>::min(), kStrongestEarthField_ut});
  def.earth_field_inclination_rad = readDegrees(map.required("inclination_deg"), -90.0, 90.0);
  map.finish();
}

/// No two solids share a volume, and no fixed can stands in a solid or another can.
void checkOverlaps(const LoadContext& context) {
  const WorldDef& def = context.def;
  std::vector<Footprint> solids;
  for (const StaticPart& p : def.parts) solids.push_back(footprintOf(p));
  for (std::size_t j = 0; j < solids.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (overlap(solids[i], solids[j]))
        throw InputError(def.file, context.part_lines[j],
                         "the part '" + def.parts[j].name + "' overlaps '" + def.parts[i].name + "'");
  std::vector<std::pair<const CanDef*, Footprint>> fixed;
  for (const CanDef& can : def.cans) {
    if (!can.at_m) continue;
    const Footprint f = footprintOfCan(can, *can.at_m);
    for (std::size_t i = 0; i < solids.size(); ++i)
      if (overlap(f, solids[i]))
        throw InputError(def.file, can.line, "the can '" + can.name + "' stands inside '" + def.parts[i].name + "'");
    for (const auto& [other, g] : fixed)
      if (overlap(f, g)) throw InputError(def.file, can.line, "the can '" + can.name + "' overlaps '" + other->name + "'");
    fixed.emplace_back(&can, f);
  }
}

WorldDef parse(const yaml::Value& root) {
  LoadContext context;
  WorldDef& def = context.def;
  def.file = root.file();
  yaml::Map map(root);
  def.name = map.required("name").string();
  def.north_rad = readDegrees(map.required("north_deg"));
  if (const auto v = map.optional("earth_field")) readEarthField(*v, def);

  for (const yaml::Value& item : map.required("materials").sequence(1)) readMaterial(item, def);
  def.floor_material = context.material(map.required("floor_material"));

  yaml::Map walls(map.required("walls"));
  const int wall_material = context.material(walls.required("material"));
  def.wall_thickness_m = kWallThickness_m;
  if (const auto v = walls.optional("thickness_m")) def.wall_thickness_m = v->number({1e-3, kThickestWall_m});
  def.wall_height_m = kWallHeight_m;
  if (const auto v = walls.optional("height_m")) def.wall_height_m = v->number({0.1, kHighestWall_m});
  walls.finish();

  std::vector<int> room_lines;
  for (const yaml::Value& item : map.required("rooms").sequence(1)) readRoom(item, context, room_lines);
  WallPlan plan(def.rooms, room_lines, def.file, def.wall_thickness_m);
  std::vector<PlacedPart> door_parts;
  if (const auto v = map.optional("doorways"))
    for (const yaml::Value& item : v->sequence()) readDoorway(item, context, plan, wall_material, door_parts);
  for (PlacedPart& p : plan.parts(def.wall_height_m, wall_material))
    context.addPart(std::move(p.part), p.line);
  for (PlacedPart& p : door_parts) context.addPart(std::move(p.part), p.line);

  if (const auto v = map.optional("furniture"))
    for (const yaml::Value& item : v->sequence()) readFurniture(item, context);
  CanDefaults can_defaults;
  if (const auto v = map.optional("can_defaults")) can_defaults = readCanDefaults(*v, context);
  if (const auto v = map.optional("cans"))
    for (const yaml::Value& item : v->sequence()) readCan(item, can_defaults, context);
  if (const auto v = map.optional("iron"))
    for (const yaml::Value& item : v->sequence()) readIron(item, context);
  if (const auto v = map.optional("rebar")) readRebar(*v, def);
  if (const auto v = map.optional("lights"))
    for (const yaml::Value& item : v->sequence()) readLight(item, context);
  readHome(map.required("home"), context);
  map.finish();
  checkOverlaps(context);
  return std::move(context.def);
}

}  // namespace

int WorldDef::materialIndex(const std::string& material) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == material) return static_cast<int>(i);
  return -1;
}

const Surface* WorldDef::surface(const std::string& object) const {
  for (const Surface& s : surfaces)
    if (s.object == object) return &s;
  return nullptr;
}

WorldDef loadWorld(const std::string& path) { return parse(yaml::loadFile(path)); }

WorldDef loadWorldString(const std::string& text, const std::string& file) {
  return parse(yaml::loadString(text, file));
}

}  // namespace herbert::world
