#pragma once
// A fixture for the behavior tests: Herbert's whole colony (herbertWiring) fed synthetic sensor
// streams every 10 ms, with a log of every packet each module sends. A behavior is then checked
// on its own output wire ("BACK.arm": what it commands, whether arbitration lets it through or
// not) and, where priority matters, on the winner of its resource.
//
// Boards run every 100 ms +/- 20% (report 2.3), so a module answers a new stimulus within one
// board period, kAnswer_ns, and its packets stop within one period of its gate closing.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "controller/arm_space.hpp"
#include "controller/behavior_constants.hpp"
#include "controller/colony.hpp"
#include "controller/herbert_wiring.hpp"
#include "controller/sensor_wires.hpp"

namespace herbert::controller::testing {

inline constexpr TimeNs ms = kMillisecond_ns;
inline constexpr TimeNs s = kSecond_ns;
/// The slowest board's period (100 ms + 20%) and one 10 ms tick of the fixture.
inline constexpr TimeNs kAnswer_ns = 130 * ms;

/// One tick's readings on every sensor wire.
struct Senses {
  bool finger_beam = false;
  bool tip = false;
  bool wrist = false;
  bool ir_left = false;
  bool ir_right = false;
  bool force_lo = false;
  bool force_hi = false;
  bool abs_force_hi = false;
  HandPosition hand = arm_space::kHome;
  double finger_separation_m = 0.108;  ///< fully open
  bool arm_still = false;
  IrRings rings{};
  bool stalled = false;
  body::BaseDrive base_motion = body::BaseDrive::Hold;
  body::BaseDrive base_turn = body::BaseDrive::Hold;
  std::uint8_t compass = 0;  ///< counts, 0 = north
};

/// Hand positions in the arm plane (figure 3-11), metres.
inline constexpr HandPosition kInSpaceLow{.x_m = 0.50, .z_m = 0.30};   ///< in the workspace, below home
inline constexpr HandPosition kInSpaceHigh{.x_m = 0.50, .z_m = 0.96};  ///< above ABOVE-SPACE's line
inline constexpr HandPosition kInnerBand{.x_m = 0.38, .z_m = 0.50};    ///< between the two inner lines
inline constexpr HandPosition kBeyondSpace{.x_m = 0.70, .z_m = 0.30};  ///< past the far edge

/// A ring map with the given bottom positions occupied.
inline IrRings bottom(std::initializer_list<int> positions) {
  IrRings rings;
  for (int p : positions) rings.bottom = static_cast<std::uint16_t>(rings.bottom | (1U << p));
  return rings;
}

/// A time window on the simulated clock, [from, to).
struct Window {
  TimeNs from = 0;
  TimeNs to = 0;
};

class Behaviors : public ::testing::Test {
 protected:
  /// Ticks every 10 ms for `duration` posting `senses` (and `can`, once, on the first tick);
  /// returns the window it covered.
  Window hold(const Senses& senses, TimeNs duration, std::optional<CanSighting> can = std::nullopt);

  /// What `port` ("BACK.arm") sent in `w`: its distinct values in order of first appearance, joined
  /// by ","; "" if silent.
  std::string said(std::string_view port, Window w) const;
  /// The first and last times `port` sent in `w`.
  std::optional<TimeNs> first(std::string_view port, Window w) const;
  std::optional<TimeNs> last(std::string_view port, Window w) const;
  /// How long into `w` `port` still sent: 0 if it sent nothing in `w` (it had let go already).
  TimeNs sentFor(std::string_view port, Window w) const { return last(port, w).value_or(w.from) - w.from; }
  /// The number of packets `port` sent in `w`.
  int count(std::string_view port, Window w) const;

  /// The module that won `resource`'s drive wire (the first one for a split bundle) at the last tick.
  std::string winner(Resource resource, std::size_t wire = 0) const;

  /// The space tables these tests are written against (not a robot's): the workspace on scan
  /// line 128 on every deflection (no posts), and on deflection y the window far 96 + 2y, near 160 + 2y.
  static StriperCalibration testStriper() {
    StriperCalibration c{.workspace_x = 128};
    for (int y = 0; y < vision::kDeflections; ++y)
      c.rows[static_cast<std::size_t>(y)] = {.far = static_cast<std::uint8_t>(96 + 2 * y),
                                             .near = static_cast<std::uint8_t>(160 + 2 * y),
                                             .near_post = {},
                                             .far_post = {}};
    return c;
  }

  std::mt19937_64 rng_{5};
  Colony colony_{herbertWiring(testStriper()), rng_};
  TimeNs now_ = 0;
  TickResult last_{};

 private:
  struct Sent {
    TimeNs at_ns;
    Value value;
  };
  std::map<std::string, std::vector<Sent>, std::less<>> log_;
};

/// A value as text: arm directions, base drives and bundles by name.

inline std::string str(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, body::BaseDrive>) {
          return v == body::BaseDrive::Increase   ? "increase"
                 : v == body::BaseDrive::Decrease ? "decrease"
                                                  : "hold";
        } else if constexpr (std::is_same_v<T, body::ArmDirection>) {
          static constexpr std::array<const char*, body::kArmDirectionCount + 1> kNames = {
              "stop",
              "up",
              "down",
              "out",
              "in",
              "out-up",
              "out-down",
              "in-up",
              "in-down",
              "out-slightly-down",
              "down-slightly-out"};
          return kNames[static_cast<std::size_t>(v)];
        } else if constexpr (std::is_same_v<T, body::FingerWires>) {
          return v.open ? (v.close ? "stay" : "open") : (v.close ? "close" : "dont-care");
        } else if constexpr (std::is_same_v<T, RotationWires>) {
          return v.left ? (v.right ? "no-rotation" : "left") : (v.right ? "right" : "dont-care");
        } else {
          return "other";
        }
      },
      value);
}

inline Window Behaviors::hold(const Senses& in, TimeNs duration, std::optional<CanSighting> can) {
  using namespace sensor;
  const Window w{now_, now_ + duration};
  for (; now_ < w.to; now_ += 10 * ms) {
    std::vector<SensorPacket> p = {
        {colony_.wire(kFingerBeam), in.finger_beam},
        {colony_.wire(kTipSwitch), in.tip},
        {colony_.wire(kWristSwitch), in.wrist},
        {colony_.wire(kIrLeft), in.ir_left},
        {colony_.wire(kIrRight), in.ir_right},
        {colony_.wire(kForceLo), in.force_lo},
        {colony_.wire(kForceHi), in.force_hi},
        {colony_.wire(kAbsForceHi), in.abs_force_hi},
        {colony_.wire(kHandPosition), in.hand},
        {colony_.wire(kFingerSeparation), Length{in.finger_separation_m}},
        {colony_.wire(kArmStill), in.arm_still},
        {colony_.wire(kIrRings), in.rings},
        {colony_.wire(kStalled), in.stalled},
        {colony_.wire(kBaseMotion), in.base_motion},
        {colony_.wire(kBaseTurn), in.base_turn},
        {colony_.wire(kCompass), Heading{in.compass}},
    };
    if (can) p.push_back({colony_.wire(kCanSighting), *can});
    can.reset();
    last_ = colony_.tick(now_, p);
    const CompiledWiring& wiring = colony_.wiring();
    for (std::size_t m = 0; m < wiring.modules.size(); ++m) {
      for (WireId out : wiring.modules[m].outputs) {
        if (const std::optional<Packet>& packet = colony_.arrived(out)) {
          log_[wiring.wires[index(out)].name].push_back({now_, packet->value});
        }
      }
    }
  }
  return w;
}

inline std::string Behaviors::said(std::string_view port, Window w) const {
  std::vector<std::string> seen;
  const auto it = log_.find(port);
  if (it == log_.end()) return "";
  for (const Sent& sent : it->second) {
    if (sent.at_ns < w.from || sent.at_ns >= w.to) continue;
    const std::string v = str(sent.value);
    if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  }
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : ",") + v;
  return out;
}

inline std::optional<TimeNs> Behaviors::first(std::string_view port, Window w) const {
  const auto it = log_.find(port);
  if (it == log_.end()) return std::nullopt;
  for (const Sent& sent : it->second) {
    if (sent.at_ns >= w.from && sent.at_ns < w.to) return sent.at_ns;
  }
  return std::nullopt;
}

inline std::optional<TimeNs> Behaviors::last(std::string_view port, Window w) const {
  std::optional<TimeNs> at;
  const auto it = log_.find(port);
  if (it == log_.end()) return std::nullopt;
  for (const Sent& sent : it->second) {
    if (sent.at_ns >= w.from && sent.at_ns < w.to) at = sent.at_ns;
  }
  return at;
}

inline int Behaviors::count(std::string_view port, Window w) const {
  int n = 0;
  const auto it = log_.find(port);
  if (it == log_.end()) return 0;
  for (const Sent& sent : it->second) n += sent.at_ns >= w.from && sent.at_ns < w.to ? 1 : 0;
  return n;
}

inline std::string Behaviors::winner(Resource resource, std::size_t wire) const {
  std::size_t k = 0;
  for (const WireWinner& w : last_.trace.winners) {
    if (w.resource != resource) continue;
    if (k++ != wire) continue;
    return w.module ? std::string(colony_.name(*w.module)) : "";
  }
  return "";
}

}  // namespace herbert::controller::testing
