#pragma once
// The `can_defaults:` and `cans:` sections of a world file. Internal to sim/world_*.cpp.

#include <optional>

#include "sim/world_load_context.hpp"

namespace herbert::world {

/// What a can is unless its entry says otherwise: a 12 oz soda can, 66 x 122 mm, 15 g empty
/// (herbert-facts, "A soda can").
struct CanDefaults {
  double radius_m = 0.033;
  double height_m = 0.122;
  double mass_kg = 0.015;
  std::optional<int> material;
};

CanDefaults readCanDefaults(const yaml::Value& value, const LoadContext& context);

/// Reads one entry of `cans:`: one fixed can, or `count` cans drawn from a region.
void readCan(const yaml::Value& item, const CanDefaults& defaults, LoadContext& context);

}  // namespace herbert::world
