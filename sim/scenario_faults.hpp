#pragma once
// Reading a scenario's `faults:` block (sim/fault_def.hpp; the schema is in scenarios/README.md).
// Every name and number is checked where it stands; can names, which only the world knows, are
// checked against it once it is loaded.

#include "sim/fault_def.hpp"
#include "sim/scenario_def.hpp"
#include "sim/world_def.hpp"
#include "sim/yaml_reader.hpp"

namespace herbert::scenario {

/// `faults: {sensors: [..], compass: {..}, wires: [..], boards: [..], cans: [..]}`. Times lie in
/// 0..duration_s; wire and board faults need the colony. Throws InputError.
FaultsDef readFaultsBlock(const yaml::Value& value, double duration_s, ControllerKind kind);

/// Throws InputError (the scenario file and the fault's line) for a knocked can `world` lacks.
void checkFaultsAgainstWorld(const ScenarioDef& scenario, const world::WorldDef& world);

}  // namespace herbert::scenario
