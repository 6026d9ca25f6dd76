#pragma once
// Furniture of a world file expanded into static parts and surfaces. Internal to sim/world_*.cpp.
//
// Kinds (worlds/README.md): table, bench and desk are a top slab on four thin legs, so IR beams
// can pass between the legs (report 5.1); shelf is an open bookcase; box a solid block; pedestal
// a solid cylinder; mesh a triangle mesh read through assimp. Every kind but mesh records its top
// face as a Surface for cans.

#include "sim/world_load_context.hpp"

namespace herbert::world {

/// Reads one entry of `furniture:` and adds its parts and surface to `context`.
void readFurniture(const yaml::Value& item, LoadContext& context);

}  // namespace herbert::world
