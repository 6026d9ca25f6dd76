#pragma once
// The path-spread lines `herbert report` prints under its table: for each batch whose scenario's
// experiment states `path_spread_m`, how far apart its successful trials' base paths lie
// (batch/path_spread.hpp), measured from the traces the batch kept.

#include <filesystem>
#include <string>

#include "cli/batch_scenario.hpp"

namespace herbert::cli {

/// One line, or "" when the experiment states no spread: "wall-following: the base paths of 5
/// successful trials lie within 0.214 m of each other (stated 0.300 m): within". Says so when
/// fewer than two successful trials kept a trace. Throws InputError for a malformed trace.
std::string pathSpreadLine(const BatchOnDisk& batch);

}  // namespace herbert::cli
