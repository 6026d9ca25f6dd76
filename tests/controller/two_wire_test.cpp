// The two-wire command encodings of 3.3 (fingers) and 6.4 (rotation), and partial suppression of
// one wire of a bundle.

#include "controller/two_wire.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "controller/nodes.hpp"

namespace herbert::controller {
namespace {

TEST(FingerBundle, TruthTableOfSection3_3) {
  // open close -> finger action, "velocity"
  EXPECT_EQ(fingerAction({.open = false, .close = false}), FingerAction::DontCare);  // 0 0 don't care
  EXPECT_EQ(fingerAction({.open = false, .close = true}), FingerAction::Squeeze);    // 0 1 squeeze together
  EXPECT_EQ(fingerAction({.open = true, .close = false}), FingerAction::DrawApart);  // 1 0 draw apart
  EXPECT_EQ(fingerAction({.open = true, .close = true}), FingerAction::StayPut);     // 1 1 stay put
  EXPECT_EQ(fingerVelocity({.open = false, .close = false}), std::nullopt);          // undefined
  EXPECT_EQ(fingerVelocity({.open = false, .close = true}), +1);
  EXPECT_EQ(fingerVelocity({.open = true, .close = false}), -1);
  EXPECT_EQ(fingerVelocity({.open = true, .close = true}), 0);
  EXPECT_EQ(fingerAction(kFingersOpen), FingerAction::DrawApart);
  EXPECT_EQ(fingerAction(kFingersClose), FingerAction::Squeeze);
  EXPECT_EQ(fingerAction(kFingersHold), FingerAction::StayPut);
}

TEST(RotationBundle, TruthTableOfSection6_4) {
  // L R -> resulting action (Increase = turn left, counter-clockwise)
  EXPECT_EQ(rotationDrive({.left = false, .right = false}), std::nullopt);              // 0 0 don't care
  EXPECT_EQ(rotationDrive({.left = true, .right = false}), body::BaseDrive::Increase);  // 1 0 turn left
  EXPECT_EQ(rotationDrive({.left = false, .right = true}), body::BaseDrive::Decrease);  // 0 1 turn right
  EXPECT_EQ(rotationDrive({.left = true, .right = true}), body::BaseDrive::Hold);       // 1 1 no rotation
  EXPECT_EQ(rotationDrive(kTurnLeft), body::BaseDrive::Increase);
  EXPECT_EQ(rotationDrive(kTurnRight), body::BaseDrive::Decrease);
  EXPECT_EQ(rotationDrive(kNoRotation), body::BaseDrive::Hold);
}

TEST(Bundles, SplitIntoTheirComponentWires) {
  EXPECT_TRUE(isBundle(ValueType::Fingers));
  EXPECT_TRUE(isBundle(ValueType::Rotation));
  EXPECT_FALSE(isBundle(ValueType::Bool));
  EXPECT_EQ(splitBundle(kFingersClose), std::make_pair(false, true));  // (open, close)
  EXPECT_EQ(splitBundle(kTurnLeft), std::make_pair(true, false));      // (left, right)
  EXPECT_THROW(splitBundle(Value{true}), std::invalid_argument);
}

TEST(PartialSuppression, OneWireSuppressorBlocksOneDirectionOnly) {
  // CRUSH's suppressor sits on the open wire only (3.3); the close wire passes untouched.
  SuppressorNode open_wire(milliseconds(150));
  const ModuleId grab = idOf<ModuleId>(1), crush = idOf<ModuleId>(2);
  const auto bit = [](bool v, TimeNs t, ModuleId from) { return Packet{v, t, from}; };
  const auto decoded = [&](TimeNs t, bool inferior_open, bool inferior_close) {
    const auto open = open_wire.step(t, bit(inferior_open, t, grab), bit(true, t, crush));
    return fingerAction({.open = std::get<bool>(open->value), .close = inferior_close});
  };
  // The fingers are closing (01) and CRUSH raises open: 11, stay put.
  EXPECT_EQ(decoded(0, false, true), FingerAction::StayPut);
  // Another module now commands open (10): CRUSH has already set open, so the command passes
  // through unaltered: 10, draw apart. CRUSH relinquishes control in the direction that relieves.
  EXPECT_EQ(decoded(milliseconds(100), true, false), FingerAction::DrawApart);
}

}  // namespace
}  // namespace herbert::controller
