// The serial lines from the simulated sensors to the colony (controller/sensor_adapter.hpp):
// which packets a set of readings becomes, and the two wires computed from successive samples.

#include "controller/sensor_adapter.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "controller/herbert_wiring.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert::controller {
namespace {

class Adapter : public ::testing::Test {
 protected:
  std::mt19937_64 rng_{3};
  Colony colony_{herbertWiring(), rng_};
  SensorAdapter adapter_{colony_};

  /// The value posted on `wire` among `packets`, if one was.
  std::optional<Value> on(const std::vector<SensorPacket>& packets, std::string_view wire) const {
    for (const auto& p : packets)
      if (p.wire == colony_.wire(wire)) return p.value;
    return std::nullopt;
  }
};

body::SensorReadings goodAt(double t_s) {
  body::SensorReadings r;
  for (auto* reading : {&r.hand.time_s, &r.arm.time_s, &r.base.time_s, &r.compass.time_s}) *reading = t_s;
  for (auto* status : {&r.hand.status, &r.arm.status, &r.base.status, &r.compass.status})
    *status = body::SensorStatus::Good;
  r.ir_bottom.time_s = r.ir_top.time_s = t_s;
  for (auto& s : r.ir_bottom.sensors) s.status = body::SensorStatus::Good;
  for (auto& s : r.ir_top.sensors) s.status = body::SensorStatus::Good;
  return r;
}

TEST_F(Adapter, NothingIsPostedBeforeTheFirstSampleNorTwiceForOne) {
  EXPECT_TRUE(adapter_.packets(body::SensorReadings{}, 0).empty());  // every status NoData
  const body::SensorReadings r = goodAt(0.1);
  // Hand 5 wires, arm 5 (no motion predicate yet), rings 1, base 3, compass 1.
  EXPECT_EQ(adapter_.packets(r, milliseconds(100)).size(), 15u);
  EXPECT_TRUE(adapter_.packets(r, milliseconds(110)).empty());  // the same samples again
}

TEST_F(Adapter, ReadingsBecomeTheirWiresValues) {
  body::SensorReadings r = goodAt(0.1);
  r.hand.finger_beam_broken = true;
  r.hand.crossed_ir_right = true;
  r.ir_bottom.sensors[0].detected = true;
  r.ir_bottom.sensors[15].detected = true;
  r.ir_top.sensors[13].detected = true;
  r.arm.raw.hand_x_m = 0.4;
  r.arm.raw.hand_z_m = 0.8;
  r.arm.raw.finger_separation_m = 0.066;
  r.arm.force.force_hi = true;
  r.compass.heading_from_north_rad = M_PI / 2;  // east: 64 of 256
  const auto packets = adapter_.packets(r, milliseconds(100));
  EXPECT_EQ(std::get<bool>(*on(packets, sensor::kFingerBeam)), true);
  EXPECT_EQ(std::get<bool>(*on(packets, sensor::kIrRight)), true);
  EXPECT_EQ(std::get<bool>(*on(packets, sensor::kIrLeft)), false);
  const auto rings = std::get<IrRings>(*on(packets, sensor::kIrRings));
  EXPECT_EQ(rings.bottom, 0x8001);  // sensors 0 and 15
  EXPECT_EQ(rings.top, 0x2000);     // sensor 13
  const auto hand = std::get<HandPosition>(*on(packets, sensor::kHandPosition));
  EXPECT_DOUBLE_EQ(hand.x_m, 0.4);
  EXPECT_DOUBLE_EQ(hand.z_m, 0.8);
  EXPECT_DOUBLE_EQ(std::get<Length>(*on(packets, sensor::kFingerSeparation)).m, 0.066);
  EXPECT_TRUE(std::get<bool>(*on(packets, sensor::kForceHi)));
  EXPECT_EQ(std::get<Heading>(*on(packets, sensor::kCompass)).counts, 64);
}

TEST_F(Adapter, TheMotionPredicateComesEveryFiveSecondsFromTheHandsTravel) {
  // 3.5: posted every 5 s, true when the hand moved less than 1/2" (12.7 mm) since the last.
  body::SensorReadings r = goodAt(0.0);
  r.arm.raw.hand_x_m = 0.30;
  EXPECT_FALSE(on(adapter_.packets(r, 0), sensor::kArmStill));  // the first interval starts
  int posted = 0;
  bool last = false;
  for (int i = 1; i <= 143; ++i) {  // 10 s of arm samples at 14.3 Hz
    r.arm.time_s = i / 14.3;
    const double t = r.arm.time_s;  // 2 mm/s for 5 s, then 20 mm/s
    r.arm.raw.hand_x_m = t < 5.0 ? 0.30 + 0.002 * t : 0.31 + 0.02 * (t - 5.0);
    if (auto v = on(adapter_.packets(r, fromSeconds(r.arm.time_s)), sensor::kArmStill)) {
      ++posted;
      last = std::get<bool>(*v);
      if (posted == 1) {
        EXPECT_TRUE(last);  // 10 mm in the first 5 s: still
      }
    }
  }
  EXPECT_EQ(posted, 2);
  EXPECT_FALSE(last);  // ~100 mm in the next 5 s: moving
}

TEST_F(Adapter, BaseMotionIsTheOdometersSignBeyondACentimetre) {
  body::SensorReadings r = goodAt(0.1);
  EXPECT_EQ(std::get<body::BaseDrive>(*on(adapter_.packets(r, 0), sensor::kBaseMotion)), body::BaseDrive::Hold);
  const auto after = [&](double t_s, double odometer_m) {
    r.base.time_s = t_s;
    r.base.raw.odometer_m = odometer_m;
    return std::get<body::BaseDrive>(*on(adapter_.packets(r, fromSeconds(t_s)), sensor::kBaseMotion));
  };
  EXPECT_EQ(after(0.2, 0.025), body::BaseDrive::Increase);  // 25 mm in 0.1 s: 0.25 m/s forward
  EXPECT_EQ(after(0.3, 0.030), body::BaseDrive::Hold);      // 5 mm: within the deadband
  EXPECT_EQ(after(0.4, 0.010), body::BaseDrive::Decrease);  // 20 mm back
}

TEST_F(Adapter, BaseTurnIsTheSteeringEncodersSignBeyondADegree) {
  body::SensorReadings r = goodAt(0.1);
  EXPECT_EQ(std::get<body::BaseDrive>(*on(adapter_.packets(r, 0), sensor::kBaseTurn)), body::BaseDrive::Hold);
  const auto after = [&](double t_s, double heading_deg) {
    r.base.time_s = t_s;
    r.base.raw.heading_enc_rad = heading_deg * std::numbers::pi / 180;
    return std::get<body::BaseDrive>(*on(adapter_.packets(r, fromSeconds(t_s)), sensor::kBaseTurn));
  };
  EXPECT_EQ(after(0.2, 2.25), body::BaseDrive::Increase);  // 22.5 deg/s for 0.1 s: turning left
  EXPECT_EQ(after(0.3, 2.75), body::BaseDrive::Hold);      // half a degree: within the deadband
  EXPECT_EQ(after(0.4, 1.0), body::BaseDrive::Decrease);   // 1.75 degrees right
}

TEST_F(Adapter, AStriperSweepBecomesOneCanSightingAtItsLastLine) {
  vision::DisparityLine line;
  line.disparity.fill(vision::kNoReturn);
  for (int row = 0; row < vision::kDeflections - 1; ++row) {
    line.row = row;
    EXPECT_FALSE(adapter_.striperLine(line).has_value());
  }
  line.row = vision::kDeflections - 1;
  const auto packet = adapter_.striperLine(line);
  ASSERT_TRUE(packet.has_value());
  EXPECT_EQ(packet->wire, colony_.wire(sensor::kCanSighting));
  EXPECT_FALSE(std::get<CanSighting>(packet->value).seen);  // an empty image: no can
  ASSERT_TRUE(adapter_.lastCan().has_value());
}

}  // namespace
}  // namespace herbert::controller
