#pragma once
// A world file (worlds/*.yaml) compiled into plain definitions: the office's rooms, walls,
// doors, furniture, cans, materials, iron, lights, home area and north. Loading checks
// everything; building (world_build.hpp) only turns these into Bullet objects.
// The file format is described in worlds/README.md and at the top of worlds/office.yaml.
//
// World frame: x and y horizontal, z up, origin on the floor; angles counter-clockwise from +x.

#include <Eigen/Geometry>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace herbert::world {

/// Surface properties the senses need (report 4.1, 5.1) plus contact friction.
struct Material {
  std::string name;
  double ir_albedo = 0.8;                ///< 0..1, near-infrared reflectance (IR rings, hand IRs)
  double laser_reflectance = 0.8;        ///< 0..1, at 633 nm (light-striper)
  double specularity = 0.0;              ///< 0 matte (cosine law) .. 1 mirror
  Eigen::Vector3d colour_rgb{0.7, 0.7, 0.7};  ///< 0..1 each, for rendering
  double friction = 0.6;                 ///< Coulomb coefficient
};

enum class ShapeKind { Box, Cylinder, Mesh };

/// A collision and visual primitive. Boxes and cylinders are centred on their pose;
/// a cylinder's axis is the pose's z axis.
struct Shape {
  ShapeKind kind = ShapeKind::Box;
  Eigen::Vector3d box_size_m{1, 1, 1};   ///< full extents, Box
  double radius_m = 0.0;                 ///< Cylinder
  double height_m = 0.0;                 ///< Cylinder
  std::string mesh_path;                 ///< absolute, Mesh (read through assimp)
  Eigen::Vector3d mesh_scale{1, 1, 1};   ///< Mesh
  /// Mesh: bounding box of the scaled vertices in the part's frame, m (filled by loadWorld).
  Eigen::AlignedBox3d mesh_bounds_m;
};

/// One fixed solid part. Furniture expands into several parts (a table is a top and legs).
/// Every pose loadWorld makes is a translation and a turn about z (walls, furniture, doors).
struct StaticPart {
  std::string name;       ///< "<object>/<part>", e.g. "bench_1/leg_2", unique in the world
  std::string object;     ///< the furniture, doorway or wall ("wall_<n>") it belongs to
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int material = 0;       ///< index into WorldDef::materials
};

/// A surface cans can be placed on, found when expanding furniture: its top rectangle.
struct Surface {
  std::string object;            ///< e.g. "bench_1"
  Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();  ///< on the top face, z up
  Eigen::Vector2d size_m{0, 0};  ///< full extents along the centre's x and y
};

/// A soda can (appendix "A soda can" of herbert-facts: 66 x 122 mm, 15 g) placed at a fixed
/// spot or drawn uniformly from a rectangle of a surface or the floor when the trial is built.
struct CanDef {
  std::string name;
  int line = 0;                  ///< where it stands in the world file, for messages
  double radius_m = 0.033;
  double height_m = 0.122;
  double mass_kg = 0.015;
  int material = 0;
  bool upright = true;
  double yaw_rad = 0.0;          ///< lying cans (upright false): direction of the can's axis
  /// Fixed placement: the point of the support right below the can's centre (for an upright
  /// can the centre of its bottom face).
  std::optional<Eigen::Vector3d> at_m;
  /// Drawn placement: uniform over the rectangle [min_m, max_m] of a frame at origin_m turned by
  /// yaw_rad (zero: the world frame), at the height z_m of its surface.
  struct Region {
    Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
    double z_m = 0.0;
    std::string on;  ///< surface object name, or "floor"
    Eigen::Vector2d origin_m{0, 0};  ///< of the region's frame, world
    double yaw_rad = 0.0;            ///< of the region's frame
  };
  std::optional<Region> region;
};

/// An induced or permanent magnetic dipole for the compass (5.1, figure 5-4).
struct IronDef {
  std::string name;
  Eigen::Vector3d at_m{0, 0, 0};
  double moment_am2 = 0.0;       ///< strength of the dipole, A m^2
  /// Direction of the dipole (unit); unset = induced, along the local Earth field.
  std::optional<Eigen::Vector3d> direction;
};

/// Reinforcing bars in the floor slab: a grid of weak induced dipoles (5.1).
struct RebarDef {
  double spacing_m = 0.0;
  double depth_m = 0.1;          ///< below the floor
  double moment_am2 = 0.0;       ///< per grid node
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
};

/// A light source (bright lights trigger IR sensors falsely, 5.1).
struct LightDef {
  std::string name;
  Eigen::Vector3d at_m{0, 0, 2.5};
  double intensity = 1.0;        ///< relative; 1 = an ordinary ceiling lamp
  double ir_fraction = 0.0;      ///< 0..1, share of near-IR (incandescent high, fluorescent low)
};

/// An axis-aligned room. min_m and max_m are its walls' centre lines: the clear floor is inset
/// by half a wall thickness. Rooms that touch share one wall.
struct Room {
  std::string name;
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
};

struct Doorway {
  std::string name;
  Eigen::Vector2d centre_m{0, 0};    ///< on the wall's centre line
  double width_m = 0.66;             ///< clear opening between the jambs (the report's door is 26", 5.4)
  double height_m = 2.03;            ///< clear height; the wall above it is a lintel part
  double wall_direction_rad = 0.0;   ///< direction of the wall it is cut into: 0 or pi/2
  bool has_leaf = true;              ///< false: an open archway
  double leaf_angle_rad = 0.0;       ///< 0 = shut, pi/2 = square to the wall (the leaf is a part)
};

struct WorldDef {
  std::string file;                  ///< where it was loaded from
  std::string name;
  std::vector<Material> materials;   ///< in file order
  std::vector<Room> rooms;
  std::vector<Doorway> doorways;
  std::vector<StaticPart> parts;     ///< walls, door leaves, furniture: all fixed solids
  std::vector<Surface> surfaces;
  std::vector<CanDef> cans;
  std::vector<IronDef> iron;
  std::optional<RebarDef> rebar;
  std::vector<LightDef> lights;
  int floor_material = 0;
  double wall_thickness_m = 0.1;
  double wall_height_m = 2.4;
  Eigen::Vector2d home_min_m{0, 0}, home_max_m{0, 0};  ///< the home area on the floor
  double north_rad = std::numbers::pi / 2;  ///< direction of magnetic north, from +x counter-clockwise
  double earth_field_horizontal_ut = 20.0;  ///< horizontal component of Earth's field, microtesla
  double earth_field_inclination_rad = 1.2; ///< dip angle below the horizontal

  int materialIndex(const std::string& name) const;  ///< -1 if absent
  const Surface* surface(const std::string& object) const;
};

/// Loads and checks a world file. Throws InputError (file:line: what was expected).
WorldDef loadWorld(const std::string& path);
/// The same for text held in memory (tests); `file` names it in messages and relative mesh
/// paths are taken from its directory.
WorldDef loadWorldString(const std::string& text, const std::string& file);

}  // namespace herbert::world
