// Bad numbers in good syntax (issue 9): files that parse but describe no physical robot, world
// or scenario are rejected by their loader with the file, the line at fault and the reason.
// `herbert check` rejects the same files with exit status 2 (tests/cli/check_test.cpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/world_def.hpp"

namespace herbert {
namespace {

struct BadNumbers {
  const char* file;     ///< under tests/data/broken
  int line;             ///< where the fault is reported; 0 = the whole file
  const char* reason;   ///< a part of what the message must say
};

void PrintTo(const BadNumbers& c, std::ostream* out) { *out << c.file << ":" << c.line; }

const BadNumbers kCases[] = {
    {"urdf_heavy_link.urdf", 7, "mass must be at most 1000 kg"},
    {"urdf_zero_velocity.urdf", 22, "velocity limit must be > 0"},
    {"urdf_huge_box.urdf", 16, "box size must be three numbers > 0 and <= 10 m"},
    {"urdf_inertia_too_large.urdf", 106, "inertia too large for the mass"},
    {"urdf_far_origin.urdf", 20, "origin xyz must lie within 10 m"},
    {"urdf_negative_damping.urdf", 23, "joint damping must be >= 0"},
    {"urdf_mesh_format.urdf", 9, "not of a format the simulator reads (expected .obj)"},
    {"urdf_deep_nesting.urdf", 0, "nest more than 64 deep"},
    {"world_heavy_can.yaml", 12, "<= 10, got '50'"},
    {"world_tiny_can.yaml", 12, ">= 0.005 and <= 1, got '0.001'"},
    {"world_bright_light.yaml", 12, "<= 100, got '10000'"},
    {"world_strong_iron.yaml", 12, "<= 10000, got '1.0e6'"},
    {"world_far_iron.yaml", 12, ">= -2000 and <= 2000, got '10000'"},
    {"world_far_room.yaml", 11, ">= -2000 and <= 2000, got '5.0e6'"},
    {"world_infinite_size.yaml", 12, "a finite number >= 0.001 and <= 100, got '.inf'"},
    {"world_thin_part.yaml", 16, ">= 0.001 and <= 100, got '1.0e-5'"},
    {"world_mesh_format.yaml", 12, "not of a format the simulator reads (expected .obj)"},
    {"world_mesh_scale.yaml", 12, ">= 0.0001 and <= 10000, got '1.0e6'"},
    {"scenario_trace_faster.yaml", 8, "<= 240, got '1000'"},
    {"scenario_zero_trace.yaml", 7, "greater than 0 and <= 240, got '0'"},
    {"scenario_slow_physics.yaml", 7, ">= 30 and <= 2000, got '10'"},
    {"scenario_long_duration.yaml", 6, "<= 86400, got '31536000'"},
    {"scenario_far_start.yaml", 5, ">= -2000 and <= 2000, got '10000'"},
    {"scenario_zero_range.yaml", 8, "greater than 0 and <= 10, got '0'"},
};

class BadNumbersTest : public testing::TestWithParam<BadNumbers> {};

TEST_P(BadNumbersTest, RejectedWithFileLineAndReason) {
  const BadNumbers& c = GetParam();
  const std::string path = std::string(HERBERT_SOURCE_DIR) + "/tests/data/broken/" + c.file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const std::string kind(c.file, std::string(c.file).find('_'));
  try {
    if (kind == "urdf") robot::loadRobot(path);
    if (kind == "world") world::loadWorld(path);
    if (kind == "scenario") scenario::loadScenario(path);
    FAIL() << c.file << ": loaded, but it should have been rejected at line " << c.line;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_THAT(e.what(), testing::HasSubstr(c.reason));
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadNumbersTest, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadNumbers>& param_info) {
                           std::string name = std::filesystem::path(param_info.param.file).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace herbert
