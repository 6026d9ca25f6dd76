#pragma once
// Paths of the shipped worlds and a minimal valid world text shared by the world tests.

#include <string>

namespace herbert::world::test {

inline std::string worldFile(const std::string& name) { return std::string(HERBERT_SOURCE_DIR) + "/worlds/" + name; }

/// Stands in for the file name of inline worlds: relative mesh paths resolve in tests/world/data.
inline const std::string kInlineFile = std::string(HERBERT_SOURCE_DIR) + "/tests/world/data/inline.yaml";

/// Eight lines: one 4 x 4 m room, one material. Cases append from line 9 on (line 9 may add a
/// room, since the rooms list is last).
inline const std::string kHead =
    "name: t\n"
    "north_deg: 90\n"
    "floor_material: tile\n"
    "walls: {material: tile}\n"
    "materials:\n"
    "  - {name: tile, ir_albedo: 0.5, laser_reflectance: 0.5, specularity: 0, colour: [0.5, 0.5, 0.5], friction: 0.5}\n"
    "rooms:\n"
    "  - {name: r, min_m: [0, 0], max_m: [4, 4]}\n";
inline const std::string kHome = "home: {min_m: [1, 0.05], max_m: [2, 1]}\n";

}  // namespace herbert::world::test
