// `herbert check`: every broken file under tests/data/broken is rejected with exit status 2 and
// its file and line, and every file the project ships passes. Paths are relative to the
// repository root, where the tests run.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "tests/cli/run_herbert.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::runHerbert;

struct BrokenFile {
  const char* file;  ///< under tests/data/broken
  int line;          ///< where the fault is reported; 0 = the whole file (no line)
};

// Each file says its fault in its first comment, where the format allows one.
const BrokenFile kBrokenFiles[] = {
    {"urdf_truncated.urdf", 42},         // ends in the middle of an element
    {"urdf_empty.urdf", 0},
    {"urdf_negative_mass.urdf", 7},
    {"urdf_nan_inertia.urdf", 14},
    {"urdf_inertia_triangle.urdf", 8},   // izz > ixx + iyy
    {"urdf_missing_mesh.urdf", 15},
    {"urdf_corrupt_mesh.urdf", 9},       // meshes/corrupt.obj is not an OBJ assimp can read
    {"urdf_limits_reversed.urdf", 22},
    {"urdf_missing_frame.urdf", 5},      // no compass link: reported at <robot>
    {"urdf_not_utf8.urdf", 4},           // a UTF-8 lead byte without its continuation bytes
    {"urdf_nul_byte.urdf", 3},
    {"scenario_missing_world.yaml", 3},
    {"scenario_unknown_key.yaml", 8},
    {"scenario_nan_duration.yaml", 6},
    {"scenario_bad_enum.yaml", 10},
    {"scenario_step_out_of_order.yaml", 10},
    {"scenario_negative_rate.yaml", 8},
    {"scenario_empty.yaml", 0},
    {"scenario_malformed.yaml", 8},      // yaml-cpp notices the open bracket of line 7 here
    {"scenario_region_swapped.yaml", 6},
    {"scenario_unknown_sensor.yaml", 9},   // ir_bottom_16: the bottom ring is 00..15
    {"scenario_negative_range.yaml", 7},
    {"scenario_unknown_level.yaml", 9},
    {"scenario_script_and_colony.yaml", 10},  // the script's first step
    {"scenario_unknown_wire.yaml", 8},
    {"scenario_experiment_rate.yaml", 9},  // a percentage where a rate 0..1 belongs
    {"scenario_path_spread.yaml", 8},      // a spread in centimetres where metres belong
    {"scenario_baseline_over.yaml", 8},    // more successes than trials
    {"world_unknown_key.yaml", 11},
    {"world_negative_size.yaml", 14},
    {"world_unknown_material.yaml", 7},
    {"world_missing_key.yaml", 2},       // no home: reported at the top-level mapping
    {"world_wrong_type.yaml", 3},        // a word for north_deg
    {"world_material_no_albedo.yaml", 7},  // the IR sensors need every material's ir_albedo
    // Bad numbers in good syntax; their reasons are checked in tests/sim/bad_numbers_test.cpp.
    {"urdf_heavy_link.urdf", 7},
    {"urdf_zero_velocity.urdf", 22},
    {"urdf_huge_box.urdf", 16},
    {"urdf_inertia_too_large.urdf", 106},
    {"urdf_far_origin.urdf", 20},
    {"urdf_negative_damping.urdf", 23},
    {"urdf_mesh_format.urdf", 9},
    {"urdf_deep_nesting.urdf", 0},
    {"world_heavy_can.yaml", 12},
    {"world_tiny_can.yaml", 12},
    {"world_bright_light.yaml", 12},
    {"world_strong_iron.yaml", 12},
    {"world_far_iron.yaml", 12},
    {"world_far_room.yaml", 11},
    {"world_infinite_size.yaml", 12},
    {"world_thin_part.yaml", 16},
    {"world_mesh_format.yaml", 12},
    {"world_mesh_scale.yaml", 12},
    {"scenario_trace_faster.yaml", 8},
    {"scenario_zero_trace.yaml", 7},
    {"scenario_slow_physics.yaml", 7},
    {"scenario_long_duration.yaml", 6},
    {"scenario_far_start.yaml", 5},
    {"scenario_zero_range.yaml", 8},
    {"scenario_start_in_bench.yaml", 5},  // checked against the world and robot once loaded
    // The faults block (sim/scenario_faults.cpp).
    {"scenario_fault_unknown_sensor.yaml", 9},
    {"scenario_fault_probability.yaml", 9},
    {"scenario_fault_unknown_wire.yaml", 9},
    {"scenario_fault_unknown_board.yaml", 9},
    {"scenario_fault_unknown_can.yaml", 9},  // checked against the world once it is loaded
    {"scenario_fault_until_before_from.yaml", 9},
    {"scenario_fault_switch_word.yaml", 9},
    {"scenario_fault_wire_script.yaml", 10},  // the list under wires:
};

// Names the case in test output, instead of gtest's dump of its bytes.
void PrintTo(const BrokenFile& c, std::ostream* out) { *out << c.file << ":" << c.line; }

std::string brokenPath(const char* file) { return std::string("tests/data/broken/") + file; }

class CheckBrokenFile : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(CheckBrokenFile, ExitsTwoNamingFileAndLine) {
  const BrokenFile& c = GetParam();
  const std::string path = brokenPath(c.file);
  ASSERT_TRUE(fs::exists(path)) << path;
  const auto run = runHerbert({"check", path});
  EXPECT_EQ(run.status, 2) << run.err;
  const std::string prefix = c.line > 0 ? path + ":" + std::to_string(c.line) + ": " : path + ": ";
  EXPECT_TRUE(run.err.starts_with(prefix)) << "expected '" << prefix << "...', got: " << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;  // one message, one line
  EXPECT_EQ(run.out, "");
}

INSTANTIATE_TEST_SUITE_P(Table, CheckBrokenFile, ::testing::ValuesIn(kBrokenFiles),
                         [](const ::testing::TestParamInfo<BrokenFile>& param_info) {
                           std::string name = fs::path(param_info.param.file).stem().string();
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(CheckBrokenFiles, TableListsEveryBrokenFile) {
  std::set<std::string> listed, present;
  for (const auto& c : kBrokenFiles) listed.insert(c.file);
  for (const auto& entry : fs::directory_iterator("tests/data/broken"))
    if (entry.is_regular_file()) present.insert(entry.path().filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(listed.size(), 20u);
}

/// Every robot, world and scenario in the repository, found when the test runs.
std::vector<std::string> shippedFiles() {
  std::vector<std::string> files;
  const auto add = [&](const fs::path& file) { files.push_back(file.string()); };
  for (const auto& e : fs::directory_iterator("models"))
    if (e.path().extension() == ".urdf") add(e.path());
  for (const auto& e : fs::directory_iterator("worlds"))
    if (e.path().extension() == ".yaml") add(e.path());
  for (const auto& e : fs::recursive_directory_iterator("scenarios"))
    if (e.path().extension() == ".yaml") add(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CheckShippedFiles, EveryModelWorldAndScenarioPasses) {
  const auto files = shippedFiles();
  for (const char* must : {"models/herbert.urdf", "worlds/lab.yaml", "scenarios/smoke.yaml"})
    EXPECT_NE(std::find(files.begin(), files.end(), must), files.end()) << must;
  for (const auto& file : files) {
    const auto run = runHerbert({"check", file});
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.out, file + ": ok\n");
    EXPECT_EQ(run.err, "");
  }
}

TEST(Check, GoesOnPastABadFileAndStillExitsTwo) {
  const std::string bad = brokenPath("scenario_unknown_key.yaml");
  const auto run = runHerbert({"check", "models/herbert.urdf", bad, "scenarios/smoke.yaml"});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "models/herbert.urdf: ok\nscenarios/smoke.yaml: ok\n");
  EXPECT_TRUE(run.err.starts_with(bad + ":8: unknown key")) << run.err;
}

TEST(Check, MissingFileAndUnknownKindExitTwo) {
  const auto missing = runHerbert({"check", "worlds/no_such_world.yaml"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(missing.err.starts_with("worlds/no_such_world.yaml: ")) << missing.err;
  const auto unknown = runHerbert({"check", "scenarios/README.md"});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(unknown.err.starts_with("scenarios/README.md: expected a robot (.urdf)")) << unknown.err;
}

}  // namespace
}  // namespace herbert
