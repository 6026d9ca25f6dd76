#pragma once
// A can knocked over (an injected fault, scenario `faults: cans`): re-posed as if it had tipped
// about the edge of its bottom onto its side, and left at rest there; the physics carries on
// from that pose (it may roll, or fall off a bench's edge).

#include "sim/world_build.hpp"

namespace herbert {

/// Tips an upright `can` (tilted less than 45 degrees) toward `toward_rad` (world frame, CCW
/// from +x): it ends lying with its axis horizontal along that direction, its side on the
/// support it stood on, its centre moved r + h/2 that way. A can already lying is left alone.
void knockOver(const world::BuiltCan& can, double toward_rad);

}  // namespace herbert
