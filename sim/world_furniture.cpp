#include "sim/world_furniture.hpp"

#include <cmath>

#include "sim/world_footprint.hpp"
#include "sim/world_mesh.hpp"

namespace herbert::world {
namespace {

/// Proportions of the legged kinds. The report gives none; these are ordinary office pieces
/// (a lab bench is heavier than a table).
struct LeggedDefaults {
  double top_thickness_m, leg_width_m, leg_inset_m;
};
constexpr LeggedDefaults kTable{0.025, 0.04, 0.03};
constexpr LeggedDefaults kBench{0.04, 0.06, 0.03};
constexpr LeggedDefaults kDesk{0.03, 0.05, 0.02};
/// A bookcase of 18 mm board with three shelves between its bottom and top (not given).
constexpr double kShelfPanel_m = 0.018;
constexpr int kShelfBoards = 3;
/// Every length of a piece of furniture: at least 1 mm (thinner solids fall inside Bullet's
/// collision margin and let cans through) and at most 100 m (no office object is longer; the
/// rooms bound it anyway, this keeps the arithmetic before that check finite).
const yaml::Range kPartLength{1e-3, 100.0};
/// Mesh scale factors outside this turn millimetre meshes into kilometres, or into dust.
const yaml::Range kMeshScale{1e-4, 1e4};

/// Where the item stands and what it is made of, common to all kinds.
struct Placement {
  std::string name;
  int line = 0;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< footprint centre on its support, z up
  int material = 0;
  const Surface* on = nullptr;                              ///< the support, null = the floor
};

StaticPart box(const Placement& at, const std::string& part, const Eigen::Vector3d& size_m,
               const Eigen::Vector3d& centre_m) {
  StaticPart p;
  p.object = at.name;
  p.name = at.name + "/" + part;
  p.material = at.material;
  p.shape.kind = ShapeKind::Box;
  p.shape.box_size_m = size_m;
  p.pose = at.base * Eigen::Translation3d(centre_m);
  return p;
}

Surface top(const Placement& at, double height_m, const Eigen::Vector2d& size_m) {
  Surface s;
  s.object = at.name;
  s.centre = at.base * Eigen::Translation3d(0, 0, height_m);
  s.size_m = size_m;
  return s;
}

/// Length along x, depth along y, height: each positive.
Eigen::Vector3d readSize(yaml::Map& map) { return map.required("size_m").vector<3>(kPartLength); }

double optionalLength(yaml::Map& map, const std::string& key, double fallback) {
  const auto v = map.optional(key);
  return v ? v->number(kPartLength) : fallback;
}

void legged(yaml::Map& map, const Placement& at, const LeggedDefaults& d, std::vector<StaticPart>& parts,
            std::optional<Surface>& surface) {
  const yaml::Value size_value = map.required("size_m");
  const Eigen::Vector3d size = size_value.vector<3>(kPartLength);
  const auto top_value = map.optional("top_thickness_m");
  const double top_m = top_value ? top_value->number(kPartLength) : d.top_thickness_m;
  const auto leg_value = map.optional("leg_width_m");
  const double leg_m = leg_value ? leg_value->number(kPartLength) : d.leg_width_m;
  const auto inset_value = map.optional("leg_inset_m");
  const double inset_m = inset_value ? inset_value->number({0.0, kPartLength.max}) : d.leg_inset_m;
  if (top_m >= size.z())
    (top_value ? *top_value : size_value).fail("expected the top thickness below the height (size_m[2])");
  if (2 * (leg_m + inset_m) >= std::min(size.x(), size.y()))
    (leg_value ? *leg_value : size_value)
        .fail("expected two legs and their insets to fit across the top's length and depth");
  parts.push_back(box(at, "top", {size.x(), size.y(), top_m}, {0, 0, size.z() - top_m / 2}));
  const double leg_height = size.z() - top_m;
  const Eigen::Vector2d offset = size.head<2>() / 2 - Eigen::Vector2d::Constant(inset_m + leg_m / 2);
  const Eigen::Vector2d signs[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int i = 0; i < 4; ++i)
    parts.push_back(box(at, "leg_" + std::to_string(i + 1), {leg_m, leg_m, leg_height},
                        {signs[i].x() * offset.x(), signs[i].y() * offset.y(), leg_height / 2}));
  surface = top(at, size.z(), size.head<2>());
}

/// An open bookcase facing -y (local): two sides, a back, a bottom, a top and inner boards.
void shelf(yaml::Map& map, const Placement& at, std::vector<StaticPart>& parts, std::optional<Surface>& surface) {
  const yaml::Value size_value = map.required("size_m");
  const Eigen::Vector3d size = size_value.vector<3>(kPartLength);
  const auto boards_value = map.optional("boards");
  const int boards = boards_value ? static_cast<int>(boards_value->integer(0, 20)) : kShelfBoards;
  const double p = optionalLength(map, "panel_thickness_m", kShelfPanel_m);
  if (size.x() <= 2 * p || size.y() <= p || size.z() <= (boards + 2) * p)
    size_value.fail("expected room for the panels: width above 2, depth above 1 and height above boards + 2 "
                    "panel thicknesses");
  const double w = size.x(), d = size.y(), h = size.z();
  parts.push_back(box(at, "side_1", {p, d, h}, {-(w - p) / 2, 0, h / 2}));
  parts.push_back(box(at, "side_2", {p, d, h}, {(w - p) / 2, 0, h / 2}));
  parts.push_back(box(at, "back", {w - 2 * p, p, h}, {0, (d - p) / 2, h / 2}));
  const Eigen::Vector3d board{w - 2 * p, d - p, p};
  const double pitch = (h - p) / (boards + 1);  // bottom board at 0, top board at h - p
  for (int i = 0; i <= boards + 1; ++i)
    parts.push_back(box(at, "board_" + std::to_string(i), board, {0, -p / 2, p / 2 + i * pitch}));
  surface = top(at, h, size.head<2>());
}

void mesh(yaml::Map& map, const Placement& at, std::vector<StaticPart>& parts) {
  const yaml::Value path_value = map.required("mesh");
  const std::string path = path_value.existingPath();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const auto s = map.optional("scale"))
    scale = s->isSequence() ? s->vector<3>(kMeshScale) : Eigen::Vector3d::Constant(s->number(kMeshScale));
  TriangleMesh triangles;
  try {
    triangles = readTriangleMesh(path);
  } catch (const MeshError& e) {
    path_value.fail(e.what());
  }
  StaticPart p;
  p.object = at.name;
  p.name = at.name + "/mesh";
  p.material = at.material;
  p.shape.kind = ShapeKind::Mesh;
  p.shape.mesh_path = path;
  p.shape.mesh_scale = scale;
  for (const Eigen::Vector3d& v : triangles.vertices_m) p.shape.mesh_bounds_m.extend(v.cwiseProduct(scale));
  if ((p.shape.mesh_bounds_m.sizes().array() <= 0.0).any())
    path_value.fail("expected a mesh with extent in x, y and z, got a flat one");
  p.pose = at.base;
  parts.push_back(p);
}

}  // namespace

void readFurniture(const yaml::Value& item, LoadContext& context) {
  yaml::Map map(item);
  Placement at;
  at.name = context.claimName(map.required("name"));
  at.line = item.line();
  const std::string kind = map.required("kind").oneOf({"table", "bench", "desk", "shelf", "box", "pedestal", "mesh"});
  const yaml::Value at_value = map.required("at_m");
  const Eigen::Vector2d xy = at_value.vector<2>(kPosition);
  const auto yaw_value = map.optional("yaw_deg");
  const double yaw = yaw_value ? readDegrees(*yaw_value) : 0.0;
  at.material = context.material(map.required("material"));
  const auto on_value = map.optional("on");
  if (on_value) at.on = &context.surfaceNamed(*on_value);
  const double base_z = at.on ? at.on->centre.translation().z() : 0.0;
  at.base = Eigen::Translation3d(xy.x(), xy.y(), base_z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());

  std::vector<StaticPart> parts;
  std::optional<Surface> surface;
  if (kind == "table") legged(map, at, kTable, parts, surface);
  if (kind == "bench") legged(map, at, kBench, parts, surface);
  if (kind == "desk") legged(map, at, kDesk, parts, surface);
  if (kind == "shelf") shelf(map, at, parts, surface);
  if (kind == "box") {
    const Eigen::Vector3d size = readSize(map);
    parts.push_back(box(at, "body", size, {0, 0, size.z() / 2}));
    surface = top(at, size.z(), size.head<2>());
  }
  if (kind == "pedestal") {
    const double diameter = map.required("diameter_m").number(kPartLength);
    const double height = map.required("height_m").number(kPartLength);
    StaticPart p;
    p.object = at.name;
    p.name = at.name + "/body";
    p.material = at.material;
    p.shape.kind = ShapeKind::Cylinder;
    p.shape.radius_m = diameter / 2;
    p.shape.height_m = height;
    p.pose = at.base * Eigen::Translation3d(0, 0, height / 2);
    parts.push_back(p);
    // A round top offers cans the square inscribed in it.
    surface = top(at, height, Eigen::Vector2d::Constant(diameter / std::sqrt(2.0)));
  }
  if (kind == "mesh") mesh(map, at, parts);
  map.finish();

  for (const StaticPart& p : parts) {
    const auto c = corners(footprintOf(p));
    if (at.on) {
      for (const Eigen::Vector2d& corner : c)
        if (!onSurface(*at.on, corner, 0.0))
          at_value.fail("'" + at.name + "' overhangs the top of '" + at.on->object + "' it stands on (part '" +
                        p.name + "')");
    } else if (context.roomHolding({c.begin(), c.end()}) < 0) {
      at_value.fail("'" + at.name + "' does not stand inside a room: part '" + p.name +
                    "' reaches beyond the clear floor of every room");
    }
  }
  for (StaticPart& p : parts) context.addPart(std::move(p), at.line);
  if (surface) context.def.surfaces.push_back(*surface);
}

}  // namespace herbert::world
