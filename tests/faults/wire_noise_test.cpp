// Line noise on the colony's wires (controller/wire_noise.hpp): a wire that drops every packet
// delivers nothing, one that drops half delivers half, a garbled packet keeps its wire's type,
// and nothing changes outside the noise's window.

#include "controller/wire_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "controller/colony.hpp"
#include "controller/herbert_wiring.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert::controller {
namespace {

class NoisyWire : public ::testing::Test {
 protected:
  std::mt19937_64 clocks_{3};
  Colony colony_{herbertWiring(), clocks_};
  WireId rings_ = colony_.wire(sensor::kIrRings);
  WireId compass_ = colony_.wire(sensor::kCompass);

  void SetUp() override { colony_.setNoiseDraws(std::mt19937_64(11)); }

  /// Ticks at `k` x 100 ms with one packet on each of the two wires; whether each arrived.
  std::pair<bool, bool> send(int k) {
    colony_.tick(milliseconds(100) * k, {{rings_, IrRings{.bottom = 0x0101, .top = 0x0002}}, {compass_, Heading{64}}});
    return {colony_.arrived(rings_).has_value(), colony_.arrived(compass_).has_value()};
  }
};

TEST_F(NoisyWire, AllDroppedDeliversNothing) {
  colony_.addWireNoise(rings_, {.drop = 1.0});
  for (int k = 0; k < 200; ++k) {
    const auto [rings, compass] = send(k);
    EXPECT_FALSE(rings);
    EXPECT_FALSE(colony_.read(rings_).has_value());
    EXPECT_TRUE(compass);  // the other wire is not touched
  }
}

// drop 0.5 over n = 4000 packets: the count delivered is binomial, sd sqrt(n / 4) = 32; 5 sd
// fail by chance with odds under 1e-6.
TEST_F(NoisyWire, HalfDroppedDeliversHalf) {
  colony_.addWireNoise(rings_, {.drop = 0.5});
  constexpr int n = 4000;
  int delivered = 0;
  for (int k = 0; k < n; ++k) delivered += send(k).first;
  EXPECT_NEAR(delivered, n / 2, 5 * std::sqrt(n / 4.0));
}

TEST_F(NoisyWire, GarbledPacketsKeepTheirTypeAndVary) {
  colony_.addWireNoise(compass_, {.corrupt = 1.0});
  std::set<int> seen;
  for (int k = 0; k < 300; ++k) {
    send(k);
    const auto& packet = colony_.arrived(compass_);
    ASSERT_TRUE(packet.has_value());
    ASSERT_EQ(typeOf(packet->value), ValueType::Heading);
    seen.insert(std::get<Heading>(packet->value).counts);
  }
  // 300 uniform bytes: the chance that fewer than 150 of the 256 values show up is below 1e-20
  // (the expected number of distinct values is 256 (1 - e^(-300/256)) = 177).
  EXPECT_GT(seen.size(), 150u);
  // The heading sent, 64 (east), is one byte among 256: garbling replaced it, not kept it.
  EXPECT_LT(std::count_if(seen.begin(), seen.end(), [](int c) { return c == 64; }), 2);
}

TEST_F(NoisyWire, ActsOnlyInItsWindow) {
  colony_.addWireNoise(rings_, {.drop = 1.0, .from_ns = milliseconds(1000), .until_ns = milliseconds(2000)});
  for (int k = 0; k < 30; ++k) EXPECT_EQ(send(k).first, k < 10 || k >= 20) << "tick " << k;
}

TEST_F(NoisyWire, ModulePortsCarryNoiseToo) {
  // EGYPT (local board, 3.4) reads nothing and sends on every run of its board; every packet
  // on its port dropped, nothing ever arrives there.
  const WireId out = colony_.wire("EGYPT.arm");
  colony_.addWireNoise(out, {.drop = 1.0});
  for (int k = 0; k < 100; ++k) {
    send(k);
    EXPECT_FALSE(colony_.arrived(out).has_value());
  }
}

TEST(RandomValue, EveryTypeGivesAValueOfThatType) {
  std::mt19937_64 draws(5);
  for (int t = 0; t <= static_cast<int>(ValueType::CanSighting); ++t) {
    const auto type = static_cast<ValueType>(t);
    for (int k = 0; k < 50; ++k) {
      const Value v = randomValue(type, draws);
      ASSERT_EQ(typeOf(v), type) << toString(type);
      if (const auto* drive = std::get_if<body::BaseDrive>(&v)) {
        const int word = static_cast<int>(*drive);
        EXPECT_TRUE(word >= -1 && word <= 1);
      }
      if (const auto* arm = std::get_if<body::ArmDirection>(&v)) {
        EXPECT_LE(static_cast<int>(*arm), body::kArmDirectionCount);
      }
      if (const auto* rings = std::get_if<IrRings>(&v)) {
        EXPECT_LT(rings->top, 1u << body::kTopRingSize);
      }
      if (const auto* length = std::get_if<Length>(&v)) {
        EXPECT_GE(length->m, 0.0);
        EXPECT_LT(length->m, kGarbledLengthMax_m);
      }
    }
  }
}

}  // namespace
}  // namespace herbert::controller
