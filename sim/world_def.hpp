#pragma once
// A world file (worlds/*.yaml) compiled into plain definitions: the office's rooms, walls,
// doors, furniture, cans, materials, iron, lights, home area and north. Loading checks
// everything; building (world_build.hpp) only turns these into Bullet objects.
//
// World frame: x and y horizontal, z up, origin on the floor; angles counter-clockwise from +x.

#include <Eigen/Geometry>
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
};

/// One fixed solid part. Furniture expands into several parts (a table is a top and legs).
struct StaticPart {
  std::string name;       ///< "<object>/<part>", e.g. "bench_1/leg_2", unique in the world
  std::string object;     ///< the furniture or wall it belongs to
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
  double radius_m = 0.033;
  double height_m = 0.122;
  double mass_kg = 0.015;
  int material = 0;
  bool upright = true;
  /// Fixed placement: bottom centre of the can in the world.
  std::optional<Eigen::Vector3d> at_m;
  /// Drawn placement: uniform over this rectangle (world frame, z of its surface), yaw any.
  struct Region {
    Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
    double z_m = 0.0;
    std::string on;  ///< surface object name, or "floor"
  };
  std::optional<Region> region;
};

/// An induced or permanent magnetic dipole for the compass (5.1, figure 5-4).
struct IronDef {
  std::string name;
  Eigen::Vector3d at_m{0, 0, 0};
  double moment_am2 = 0.0;       ///< strength of the dipole, A m^2
  /// Direction of the dipole; unset = induced, along the local Earth field.
  std::optional<Eigen::Vector3d> direction;
};

/// Reinforcing bars in the floor slab: a grid of weak dipoles.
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

struct Room {
  std::string name;
  Eigen::Vector2d min_m{0, 0}, max_m{0, 0};
};

struct Doorway {
  std::string name;
  Eigen::Vector2d centre_m{0, 0};    ///< on the wall's centre line
  double width_m = 0.66;             ///< clear opening (the report's door is 26")
  double wall_direction_rad = 0.0;   ///< direction of the wall it is cut into
  double leaf_angle_rad = 0.0;       ///< 0 = shut... as loaded; pi/2 = wide open
};

struct WorldDef {
  std::string file;                  ///< where it was loaded from
  std::string name;
  std::vector<Material> materials;   ///< index 0 is the default material
  std::vector<Room> rooms;
  std::vector<Doorway> doorways;
  std::vector<StaticPart> parts;     ///< walls, door leaves, furniture: all fixed solids
  std::vector<Surface> surfaces;
  std::vector<CanDef> cans;
  std::vector<IronDef> iron;
  std::optional<RebarDef> rebar;
  std::vector<LightDef> lights;
  int floor_material = 0;
  Eigen::Vector2d home_min_m{0, 0}, home_max_m{0, 0};  ///< the home area on the floor
  double north_rad = M_PI / 2;       ///< direction of magnetic north, from +x counter-clockwise
  double earth_field_horizontal_ut = 20.0;  ///< horizontal component of Earth's field, microtesla
  double earth_field_inclination_rad = 1.2; ///< dip angle below the horizontal

  int materialIndex(const std::string& name) const;  ///< -1 if absent
  const Surface* surface(const std::string& object) const;
};

/// Loads and checks a world file. Throws InputError (file:line: what was expected).
WorldDef loadWorld(const std::string& path);

}  // namespace herbert::world
