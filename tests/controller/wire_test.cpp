// Wires and packets (report 2.1): a packet is valid until the next one arrives or until it goes
// stale; a failed wire delivers nothing.

#include "controller/wire.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace herbert::controller {
namespace {

Packet packetFrom(std::uint32_t sender, TimeNs sent_ns) { return {true, sent_ns, idOf<ModuleId>(sender)}; }

TEST(Time, ConvertsUnits) {
  EXPECT_EQ(milliseconds(150), 150'000'000);       // 150 ms = 1.5e8 ns
  EXPECT_EQ(fromSeconds(1.0 / 240.0), 4'166'667);  // one 240 Hz physics step, rounded to the ns
  EXPECT_EQ(fromSeconds(2.5), 2 * kSecond_ns + 500 * kMillisecond_ns);
}

TEST(Wire, APacketIsValidUntilTheNextOneArrives) {
  Wire wire(milliseconds(150));
  EXPECT_FALSE(wire.read(0));  // nothing sent yet: no value
  ASSERT_TRUE(wire.deliver(packetFrom(1, 0)));
  EXPECT_EQ(wire.read(milliseconds(50))->sender, idOf<ModuleId>(1));  // the receiver acts on it...
  ASSERT_TRUE(wire.deliver(packetFrom(2, milliseconds(100))));
  EXPECT_EQ(wire.read(milliseconds(100))->sender, idOf<ModuleId>(2));  // ...only until the next arrives
}

TEST(Wire, APacketGoesStaleAfterTheWiresStalenessTime) {
  Wire wire(milliseconds(150));
  wire.deliver(packetFrom(1, milliseconds(1000)));
  EXPECT_TRUE(wire.read(milliseconds(1149)));   // 149 ms old < 150 ms: valid
  EXPECT_FALSE(wire.read(milliseconds(1150)));  // 150 ms old: stale, the sender fell silent
}

TEST(Wire, AFailedWireDeliversNothing) {
  Wire wire(milliseconds(150));
  wire.deliver(packetFrom(1, 0));
  wire.setFailed(true);
  EXPECT_TRUE(wire.failed());
  EXPECT_FALSE(wire.read(1));                                   // cut: the held packet is gone
  EXPECT_FALSE(wire.deliver(packetFrom(2, milliseconds(10))));  // and new ones are dropped
  EXPECT_FALSE(wire.read(milliseconds(10)));
  wire.setFailed(false);
  EXPECT_FALSE(wire.read(milliseconds(20)));  // mended: nothing from before the mend
  EXPECT_TRUE(wire.deliver(packetFrom(3, milliseconds(30))));
  EXPECT_EQ(wire.read(milliseconds(30))->sender, idOf<ModuleId>(3));
}

TEST(Wire, NeedsAPositiveStalenessTime) {
  EXPECT_THROW(Wire(0), std::invalid_argument);
  EXPECT_EQ(Wire(5).staleNs(), 5);
}

}  // namespace
}  // namespace herbert::controller
