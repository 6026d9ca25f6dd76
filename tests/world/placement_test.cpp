// Drawn cans: reproducible from the seed, different for another seed, clear of each other and
// of every solid, and standing on the surface they were drawn on.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "sim/input_error.hpp"
#include "sim/random.hpp"
#include "sim/world_def.hpp"
#include "sim/world_footprint.hpp"
#include "sim/world_placement.hpp"
#include "test_worlds.hpp"

namespace herbert::world {
namespace {

std::vector<Eigen::Vector3d> placementsFor(const WorldDef& w, std::uint64_t seed) {
  Rng rng = stream(seed, "placements");
  return placeCans(w, rng);
}

TEST(Placement, SameSeedSamePlacesOtherSeedOtherPlaces) {
  const WorldDef w = loadWorld(test::worldFile("office.yaml"));
  const auto a = placementsFor(w, 7), again = placementsFor(w, 7), other = placementsFor(w, 8);
  ASSERT_EQ(a.size(), w.cans.size());
  for (std::size_t i = 0; i < w.cans.size(); ++i) {
    EXPECT_EQ(a[i], again[i]) << w.cans[i].name;  // bit for bit
    if (w.cans[i].at_m) {
      EXPECT_EQ(a[i], other[i]) << w.cans[i].name << " is fixed";
    } else {
      // Two continuous draws coincide with probability 0.
      EXPECT_GT((a[i] - other[i]).norm(), 0.0) << w.cans[i].name << " is drawn";
    }
  }
}

TEST(Placement, DrawnCansStandOnTheirSurfaceClearOfEverything) {
  const WorldDef w = loadWorld(test::worldFile("office.yaml"));
  std::vector<Footprint> solids;
  for (const StaticPart& p : w.parts) solids.push_back(footprintOf(p));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto at = placementsFor(w, seed);
    for (std::size_t i = 0; i < w.cans.size(); ++i) {
      const CanDef& c = w.cans[i];
      const Footprint f = footprintOfCan(c, at[i]);
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(overlap(f, footprintOfCan(w.cans[j], at[j]))) << "seed " << seed << ": " << c.name << ", " << w.cans[j].name;
      for (std::size_t k = 0; k < solids.size(); ++k)
        EXPECT_FALSE(overlap(f, solids[k])) << "seed " << seed << ": " << c.name << " in " << w.parts[k].name;
      if (!c.region) continue;
      if (c.region->on == "floor") {
        EXPECT_EQ(at[i].z(), 0.0) << c.name;
        EXPECT_TRUE(inside(f, c.region->min_m - Eigen::Vector2d::Constant(c.radius_m),
                           c.region->max_m + Eigen::Vector2d::Constant(c.radius_m)))
            << c.name;
        continue;
      }
      const Surface* s = w.surface(c.region->on);
      ASSERT_NE(s, nullptr) << c.name;
      EXPECT_EQ(at[i].z(), s->centre.translation().z()) << c.name << " stands on " << s->object;
      // The whole can (radius 33 mm) lies within the top's rectangle, in the top's own frame.
      const Eigen::Vector3d local = s->centre.inverse() * at[i];
      EXPECT_LE(std::abs(local.x()) + c.radius_m, s->size_m.x() / 2 + 1e-12) << c.name;
      EXPECT_LE(std::abs(local.y()) + c.radius_m, s->size_m.y() / 2 + 1e-12) << c.name;
    }
  }
}

TEST(Placement, TooManyCansForTheirRegionIsAnInputErrorAtTheCansLine) {
  // A 0.3 x 0.3 m box top holds at most 16 cans of 66 mm in a square grid; ask for 40.
  const WorldDef w = loadWorldString(test::kHead +
                                         "furniture:\n  - {name: b, kind: box, at_m: [2, 2], size_m: [0.3, 0.3, 0.7], material: tile}\n"
                                         "cans:\n  - {name: c, on: b, count: 40, material: tile}\n" + test::kHome,
                                     test::kInlineFile);
  Rng rng = stream(1, "placements");
  try {
    placeCans(w, rng);
    FAIL() << "40 cans fitted on a 0.3 m square";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_THAT(e.what(), testing::HasSubstr("region is too small"));
  }
}

}  // namespace
}  // namespace herbert::world
