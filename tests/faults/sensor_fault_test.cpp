// Timed sensor faults (sensors/sensor_fault_injector.hpp) on readings built by hand: each kind
// reads what it should, only inside its window, and noisy IRs flip at their stated rates.

#include "sensors/sensor_fault_injector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sensors/sensor_names.hpp"

namespace herbert::sensors {
namespace {

using body::SensorStatus;

BinarySensorFault fault(const std::string& sensor, BinaryFaultKind kind, FaultWindow when = {}) {
  BinarySensorFault f;
  f.sensor = sensor;
  f.kind = kind;
  f.when = when;
  return f;
}

/// Both rings sampled at `t_s`, every sensor Good, the ones listed seeing something.
struct Rings {
  body::BottomRingReading bottom;
  body::TopRingReading top;
  explicit Rings(double t_s, std::initializer_list<int> bottom_seeing = {}) {
    bottom.time_s = top.time_s = t_s;
    for (auto& s : bottom.sensors) s = {SensorStatus::Good, 0, false};
    for (auto& s : top.sensors) s = {SensorStatus::Good, 0, false};
    for (int i : bottom_seeing) bottom.sensors[i] = {SensorStatus::Good, 2, true};
  }
};

body::HandReading handAt(double t_s) {
  body::HandReading h;
  h.time_s = t_s;
  h.status = SensorStatus::Good;
  return h;
}

SensorFaultInjector injector(std::vector<BinarySensorFault> binary, std::vector<CompassOffsetFault> compass = {}) {
  return SensorFaultInjector(TimedSensorFaults{std::move(binary), std::move(compass)}, stream(1, "fault_sensors"));
}

TEST(SensorFaults, RingIrsDeadStuckOnAndStuckOff) {
  auto faults = injector({fault(bottomRingName(2), BinaryFaultKind::Dead), fault(bottomRingName(5), BinaryFaultKind::StuckOn),
                          fault(bottomRingName(7), BinaryFaultKind::StuckOff), fault(topRingName(13), BinaryFaultKind::StuckOn)});
  Rings r(1.0, {2, 7});
  faults.rings(r.bottom, r.top);
  // Dead: reads nothing and says so (as sensor_faults' dead sensors do).
  EXPECT_EQ(r.bottom.sensors[2].status, SensorStatus::Dead);
  EXPECT_FALSE(r.bottom.sensors[2].detected);
  // Stuck on: on with nothing in front, at the outermost threshold; the fault is silent.
  EXPECT_TRUE(r.bottom.sensors[5].detected);
  EXPECT_EQ(r.bottom.sensors[5].bin, 1);
  EXPECT_EQ(r.bottom.sensors[5].status, SensorStatus::Good);
  EXPECT_TRUE(r.top.sensors[13].detected);
  // Stuck off: blind to what is in front.
  EXPECT_FALSE(r.bottom.sensors[7].detected);
  EXPECT_EQ(r.bottom.sensors[7].bin, 0);
  // The others are untouched.
  EXPECT_FALSE(r.bottom.sensors[4].detected);
  EXPECT_EQ(r.bottom.sensors[4].status, SensorStatus::Good);
}

TEST(SensorFaults, ActOnlyInsideTheirWindow) {
  auto faults = injector({fault(bottomRingName(0), BinaryFaultKind::StuckOn, {2.0, 5.0})});
  for (const auto& [t_s, on] : {std::pair{1.95, false}, {2.0, true}, {4.95, true}, {5.0, false}, {9.0, false}}) {
    Rings r(t_s);
    faults.rings(r.bottom, r.top);
    EXPECT_EQ(r.bottom.sensors[0].detected, on) << "t=" << t_s;
  }
}

TEST(SensorFaults, ASensorBlockedBySensorFaultsStaysSo) {
  auto faults = injector({fault(bottomRingName(1), BinaryFaultKind::StuckOn)});
  Rings r(1.0);
  r.bottom.sensors[1] = {SensorStatus::Blocked, 0, false};
  faults.rings(r.bottom, r.top);
  EXPECT_EQ(r.bottom.sensors[1].status, SensorStatus::Blocked);
  EXPECT_FALSE(r.bottom.sensors[1].detected);
}

// A noisy IR: of n samples that see nothing, a fraction false_positive reads on; of n that see
// something, false_negative reads off. n = 20000: the binomial standard deviation of a count at
// p = 0.1 is sqrt(n p (1 - p)) = 42, at p = 0.3 it is 65; 5 of them fail by chance with odds
// under 1e-6 (the stream is seeded, so the test gives the same answer every run).
TEST(SensorFaults, NoisyIrFlipsAtItsRates) {
  BinarySensorFault noisy = fault(bottomRingName(3), BinaryFaultKind::Noisy);
  noisy.false_positive = 0.1;
  noisy.false_negative = 0.3;
  auto faults = injector({noisy});
  constexpr int n = 20000;
  int false_on = 0, false_off = 0;
  for (int k = 0; k < n; ++k) {
    Rings blank(0.05 * k), seeing(0.05 * k, {3});
    faults.rings(blank.bottom, blank.top);
    faults.rings(seeing.bottom, seeing.top);
    false_on += blank.bottom.sensors[3].detected;
    false_off += !seeing.bottom.sensors[3].detected;
  }
  EXPECT_NEAR(false_on, 0.1 * n, 5 * std::sqrt(n * 0.1 * 0.9));
  EXPECT_NEAR(false_off, 0.3 * n, 5 * std::sqrt(n * 0.3 * 0.7));
}

TEST(SensorFaults, HandSwitchesAndBeamsStuck) {
  auto faults = injector({fault(kTipSwitches[2], BinaryFaultKind::StuckOn), fault(kWristSwitch, BinaryFaultKind::StuckOn),
                          fault(kFingerBeam, BinaryFaultKind::StuckOn), fault(kHandIrLeft, BinaryFaultKind::StuckOff),
                          fault(kHandIrRight, BinaryFaultKind::StuckOn, {0.0, 3.0})});
  body::HandReading h = handAt(1.0);
  h.crossed_ir_left = true;  // something is there; the stuck-off IR does not see it
  faults.hand(h);
  EXPECT_TRUE(h.tip_switches[2]);
  EXPECT_TRUE(h.tip_switch_any);  // the ORed wire the boards read follows
  EXPECT_FALSE(h.tip_switches[0]);
  EXPECT_TRUE(h.wrist_switch);
  EXPECT_TRUE(h.finger_beam_broken);
  EXPECT_FALSE(h.crossed_ir_left);
  EXPECT_TRUE(h.crossed_ir_right);
  body::HandReading later = handAt(3.0);  // the right IR's window has closed
  faults.hand(later);
  EXPECT_FALSE(later.crossed_ir_right);
}

TEST(SensorFaults, SwitchStuckOpenHidesAPress) {
  auto faults = injector({fault(kTipSwitches[0], BinaryFaultKind::StuckOff), fault(kWristSwitch, BinaryFaultKind::StuckOff)});
  body::HandReading h = handAt(1.0);
  h.tip_switches[0] = h.tip_switch_any = h.wrist_switch = true;
  faults.hand(h);
  EXPECT_FALSE(h.tip_switches[0]);
  EXPECT_FALSE(h.tip_switch_any);
  EXPECT_FALSE(h.wrist_switch);
}

TEST(SensorFaults, CompassOffsetsAddInsideTheirWindows) {
  auto faults = injector({}, {{0.5, {1.0, 2.0}}, {0.25, {1.5, std::nullopt}}});
  EXPECT_EQ(faults.compassOffset(0.5), 0.0);
  EXPECT_DOUBLE_EQ(faults.compassOffset(1.2), 0.5);
  EXPECT_DOUBLE_EQ(faults.compassOffset(1.7), 0.75);
  EXPECT_DOUBLE_EQ(faults.compassOffset(100.0), 0.25);
}

TEST(SensorFaults, UnknownSensorIsRefused) {
  EXPECT_THROW(injector({fault("ir_bottom_16", BinaryFaultKind::Dead)}), std::invalid_argument);
  EXPECT_THROW(injector({fault(kCompass, BinaryFaultKind::Dead)}), std::invalid_argument);
}

}  // namespace
}  // namespace herbert::sensors
