#include "sim/world_cans.hpp"

#include <cmath>
#include <limits>

#include "sim/world_footprint.hpp"

namespace herbert::world {
namespace {

/// A can must be no bigger than anything a table holds; the limits only catch typing errors.
constexpr double kLargestCan_m = 1.0;
constexpr double kHeaviestCan_kg = 10.0;
/// Below 5 mm a can is thinner than Bullet's collision margin (4 mm) and falls through what it
/// stands on; a soda can is 33 mm in radius.
constexpr double kSmallestCan_m = 0.005;
/// Below a gram (a soda can is 15 g) the 40 kg robot pushing it is a mass ratio over 10^4,
/// beyond which Bullet's contact solver jitters.
constexpr double kLightestCan_kg = 0.001;
constexpr std::int64_t kMostCans = 1000;

void readBody(yaml::Map& map, CanDefaults& body) {
  const yaml::Range size{kSmallestCan_m, kLargestCan_m};
  if (const auto v = map.optional("radius_m")) body.radius_m = v->number(size);
  if (const auto v = map.optional("height_m")) body.height_m = v->number(size);
  if (const auto v = map.optional("mass_kg")) body.mass_kg = v->number({kLightestCan_kg, kHeaviestCan_kg});
}

/// True if the rectangle of centres [min_m, max_m], each with `reach_m` around it, lies on the
/// clear floor of one room.
bool onFloor(const LoadContext& context, const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double reach_m) {
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(reach_m);
  return context.roomHolding({min_m - r, max_m + r, {min_m.x() - reach_m, max_m.y() + reach_m},
                              {max_m.x() + reach_m, min_m.y() - reach_m}}) >= 0;
}

/// How far a can reaches from its centre on the floor plan: its radius standing, the half
/// diagonal of its side view lying (whatever its yaw), m.
double planRadius(const CanDef& can) {
  return can.upright ? can.radius_m : std::hypot(can.height_m / 2, can.radius_m);
}

}  // namespace

CanDefaults readCanDefaults(const yaml::Value& value, const LoadContext& context) {
  yaml::Map map(value);
  CanDefaults d;
  readBody(map, d);
  if (const auto m = map.optional("material")) d.material = context.material(*m);
  map.finish();
  return d;
}

void readCan(const yaml::Value& item, const CanDefaults& defaults, LoadContext& context) {
  yaml::Map map(item);
  const yaml::Value name_value = map.required("name");
  const std::string name = context.claimName(name_value);
  CanDefaults body = defaults;
  readBody(map, body);
  if (const auto m = map.optional("material")) body.material = context.material(*m);
  if (!body.material) map.fail("missing required key 'material' (there is no can_defaults material)");

  CanDef can;
  can.line = item.line();
  can.radius_m = body.radius_m;
  can.height_m = body.height_m;
  can.mass_kg = body.mass_kg;
  can.material = *body.material;
  if (const auto v = map.optional("upright")) can.upright = v->boolean();
  if (const auto v = map.optional("yaw_deg")) {
    if (can.upright) v->fail("yaw_deg turns a lying can's axis: it needs upright: false");
    can.yaw_rad = readDegrees(*v);
  }

  const auto at_value = map.optional("at_m");
  const auto on_value = map.optional("on");
  const auto count_value = map.optional("count");
  const auto region_value = map.optional("region");
  map.finish();
  const bool on_floor = !on_value || on_value->string() == "floor";
  const Surface* surface = on_floor ? nullptr : &context.surfaceNamed(*on_value);
  const double z_m = surface ? surface->centre.translation().z() : 0.0;

  if (at_value) {
    if (count_value) count_value->fail("count is for drawn cans; a can with at_m is a single fixed can");
    if (region_value) region_value->fail("region is for drawn cans; a can with at_m stands at that point");
    const Eigen::Vector2d xy = at_value->vector<2>(kPosition);
    can.at_m = Eigen::Vector3d(xy.x(), xy.y(), z_m);
    const auto c = corners(footprintOfCan(can, *can.at_m));
    if (surface) {
      const bool fits = can.upright ? onSurface(*surface, xy, can.radius_m) : [&] {
        for (const Eigen::Vector2d& corner : c)
          if (!onSurface(*surface, corner, 0.0)) return false;
        return true;
      }();
      if (!fits) at_value->fail("the can '" + name + "' does not stand wholly on the top of '" + surface->object + "'");
    } else if (context.roomHolding({c.begin(), c.end()}) < 0) {
      at_value->fail("the can '" + name + "' does not stand on the clear floor of any room");
    }
    can.name = name;
    context.def.cans.push_back(can);
    return;
  }

  if (!on_value) map.fail("expected at_m: [x, y] for a fixed can, or on: <surface or floor> to draw cans at random");
  const double reach = planRadius(can);
  CanDef::Region region;
  region.on = on_floor ? "floor" : surface->object;
  region.z_m = z_m;
  if (region_value) {
    yaml::Map rect_map(*region_value);
    const Rectangle rect = readRectangle(rect_map);
    rect_map.finish();
    region.min_m = rect.min_m;
    region.max_m = rect.max_m;
    if (surface) {
      for (const Eigen::Vector2d& corner : {rect.min_m, rect.max_m, Eigen::Vector2d(rect.min_m.x(), rect.max_m.y()),
                                            Eigen::Vector2d(rect.max_m.x(), rect.min_m.y())})
        if (!onSurface(*surface, corner, reach))
          region_value->fail("the region must lie on the top of '" + surface->object +
                             "' at least a can's reach (" + show(reach) + " m) in from its edges");
    } else if (!onFloor(context, rect.min_m, rect.max_m, reach)) {
      region_value->fail("the region must lie on the clear floor of one room, a can's reach in from the walls");
    }
  } else {
    if (on_floor) on_value->fail("cans drawn on the floor need a region: {min_m: [x, y], max_m: [x, y]}");
    const Eigen::Vector2d half = surface->size_m / 2 - Eigen::Vector2d::Constant(reach);
    if ((half.array() <= 0.0).any()) on_value->fail("the top of '" + surface->object + "' is too small for a can");
    region.min_m = -half;
    region.max_m = half;
    region.origin_m = surface->centre.translation().head<2>();
    region.yaw_rad = yawOf(surface->centre);
  }
  can.region = region;
  const std::int64_t count = count_value ? count_value->integer(1, kMostCans) : 1;
  for (std::int64_t i = 1; i <= count; ++i) {
    can.name = count == 1 ? name : name + "_" + std::to_string(i);
    if (count > 1 && !context.names.emplace(can.name, name_value.line()).second)
      name_value.fail("the can name '" + can.name + "' made for drawn can " + std::to_string(i) + " is already used");
    context.def.cans.push_back(can);
  }
}

}  // namespace herbert::world
