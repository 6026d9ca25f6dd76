#pragma once
// Simulated time inside the controller: integer nanoseconds on the trial's clock, passed in by
// the stepping loop. Integers keep board schedules, hold windows and staleness exact and
// bit-identical across builds. Nothing in controller/ reads the wall clock.

#include <cmath>
#include <cstdint>

namespace herbert::controller {

/// A point on (or a span of) the simulated clock, in nanoseconds. Time 0 is the trial's start.
using TimeNs = std::int64_t;

inline constexpr TimeNs kMillisecond_ns = 1'000'000;
inline constexpr TimeNs kSecond_ns = 1'000'000'000;

/// `ms` milliseconds as TimeNs.
constexpr TimeNs milliseconds(std::int64_t ms) { return ms * kMillisecond_ns; }

/// `s` seconds (the stepping loop's double clock) rounded to the nearest nanosecond.
inline TimeNs fromSeconds(double s) { return std::llround(s * 1e9); }

/// Nominal packet period of a board: "about 10 packets a second" (report 2.3).
inline constexpr TimeNs kPacketPeriod_ns = milliseconds(100);

/// Largest relative deviation of a board's packet period from nominal: "the clocks of the sender
/// and receiver [may] differ by as much as 20% and have an arbitrary phase" (2.3).
inline constexpr double kMaxClockSkew = 0.2;

/// Default time constant of suppressor and inhibitor nodes. The report sets the potentiometer
/// "slightly longer than the standard interpacket time" (2.3) without a number; 150 ms exceeds the
/// slowest board's period (100 ms + 20% = 120 ms) with a margin of a few physics steps.
inline constexpr TimeNs kNodeHold_ns = milliseconds(150);

/// Default staleness of a command wire: a packet older than this no longer counts, so a silent
/// sender releases its actuator. Not given in the report; chosen equal to kNodeHold_ns.
inline constexpr TimeNs kCommandStale_ns = milliseconds(150);

}  // namespace herbert::controller
