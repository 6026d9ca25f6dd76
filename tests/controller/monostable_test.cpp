// The retriggerable monostable of figure 2-4: set by a trigger, reset a preset time after the last
// trigger, or at once by a clear.

#include "controller/monostable.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace herbert::controller {
namespace {

TEST(Monostable, ResetsItselfThePresetTimeAfterTheTrigger) {
  Monostable m(milliseconds(500));
  EXPECT_FALSE(m.isSet(0));  // power-on: clear
  m.trigger(milliseconds(100));
  EXPECT_TRUE(m.isSet(milliseconds(100)));
  EXPECT_TRUE(m.isSet(milliseconds(599)));   // 499 ms after the trigger: still set
  EXPECT_FALSE(m.isSet(milliseconds(600)));  // 500 ms after: reset itself
}

TEST(Monostable, RetriggeringExtendsThePulse) {
  Monostable m(milliseconds(500));
  m.trigger(0);
  m.trigger(milliseconds(400));             // retriggered before it ran out
  EXPECT_TRUE(m.isSet(milliseconds(800)));  // would have reset at 500 ms; now set until 900 ms
  EXPECT_FALSE(m.isSet(milliseconds(900)));
}

TEST(Monostable, AClearResetsItEarly) {
  Monostable m(milliseconds(500));
  m.trigger(0);
  m.clear();                               // the satisfaction clause fires
  EXPECT_FALSE(m.isSet(milliseconds(1)));  // before its timer expires
}

TEST(Monostable, NeedsAPositivePresetTime) {
  EXPECT_THROW(Monostable(0), std::invalid_argument);
  EXPECT_EQ(Monostable(7).presetNs(), 7);
}

}  // namespace
}  // namespace herbert::controller
