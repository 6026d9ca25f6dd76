// The collection task's start (scenarios/experiments/collect.yaml), sensed through `herbert
// sense` as a user would: a trip begins in the home door, so the rings must see that door.

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "controller/ir_map.hpp"
#include "tests/cli/run_herbert.hpp"

namespace herbert {
namespace {

using test_support::runHerbert;

std::uint16_t detectedBits(const nlohmann::json& ring) {
  std::uint16_t bits = 0;
  for (std::size_t i = 0; i < ring["sensors"].size(); ++i)
    if (ring["sensors"][i]["detected"].get<bool>()) bits = static_cast<std::uint16_t>(bits | (1u << i));
  return bits;
}

// 5.3: Herbert leaves home through its door, which LOST and BALK know by "both a narrow aperture
// (3-5 readings) and a wide aperture (> 8 readings)" in the IR scan. Started in the doorway, the
// merged rings at the first scans show something in the front half on each of the scenario's
// first 20 seeds (so neither LIMBO nor RETRACE holds him at home), and the door itself on 19 of
// them (seed 7006's right jamb is beyond its sensors' drawn ranges). Started 0.35 to 0.5 m
// inside the room (the old start), 4 seeds tried showed one reading or none, none a door, and
// RETRACE and LIMBO kept 2 of 10 trials at home for good. Expected: 20 of 20 and at least 18.
TEST(CollectStart, TheRingsSeeTheHomeDoorFromTheStart) {
  constexpr int kSeeds = 20;
  int doors = 0;
  for (int seed = 7000; seed < 7000 + kSeeds; ++seed) {
    const auto run = runHerbert({"sense", "scenarios/experiments/collect.yaml", "--seed", std::to_string(seed), "--at", "0.45"});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    const controller::ir_map::Map map = controller::ir_map::merge({detectedBits(json["ir_bottom"]), detectedBits(json["ir_top"])});
    EXPECT_TRUE(controller::ir_map::anyWithin(map, controller::ir_map::kFrontHalf)) << "seed " << seed << ": nothing in the front half";
    if (controller::ir_map::door(map)) ++doors;
  }
  EXPECT_GE(doors, 18) << "of " << kSeeds;
}

}  // namespace
}  // namespace herbert
