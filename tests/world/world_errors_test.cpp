// Broken worlds are rejected with an InputError that names the line at fault and what was
// expected there.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <iterator>

#include "sim/input_error.hpp"
#include "sim/world_def.hpp"
#include "test_worlds.hpp"

namespace herbert::world {
namespace {

using test::kHead;
using test::kHome;
using test::kInlineFile;

/// `text` with the first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

/// A material list line with one field changed; the materials sit on line 6 of kHead.
std::string headWithMaterial(const std::string& from, const std::string& to) { return replaced(kHead, from, to); }

struct BrokenWorld {
  const char* what;
  std::string text;
  int line;              ///< where the error must point
  const char* message;   ///< a part of what it must say
};

void PrintTo(const BrokenWorld& c, std::ostream* out) { *out << c.what; }

// kHead is lines 1-8 (rooms last); appended text starts on line 9.
const BrokenWorld kBroken[] = {
    {"missing home", kHead, 1, "missing required key 'home'"},
    {"unknown top-level key", kHead + "colour_scheme: dark\n" + kHome, 9, "unknown key 'colour_scheme'"},
    {"wrong type", replaced(kHead, "north_deg: 90", "north_deg: east") + kHome, 2, "expected a finite number"},
    {"material value out of range", headWithMaterial("ir_albedo: 0.5", "ir_albedo: 1.5") + kHome, 6, "<= 1"},
    {"material missing a key", headWithMaterial("specularity: 0, ", "") + kHome, 6, "missing required key 'specularity'"},
    {"rooms overlapping", kHead + "  - {name: r2, min_m: [2, 2], max_m: [6, 6]}\n" + kHome, 9, "overlaps the room 'r'"},
    {"parallel walls too close", kHead + "  - {name: r2, min_m: [4.05, 0], max_m: [8, 4]}\n" + kHome, 9,
     "closer than the wall thickness"},
    {"doorway not on any wall", kHead + "doorways:\n  - {name: d, at_m: [2, 2]}\n" + kHome, 10, "not on any wall"},
    {"doorway at a corner", kHead + "doorways:\n  - {name: d, at_m: [0.2, 0]}\n" + kHome, 10, "runs off the end"},
    {"leaf hinged across the wall", kHead + "doorways:\n  - {name: d, at_m: [2, 0],\n"
                                            "     leaf: {hinge: -y, opens_to: +y, open_deg: 90, material: tile}}\n" + kHome,
     11, "expected hinge -x or +x"},
    {"leaf swinging into a wall", kHead + "doorways:\n  - {name: d, at_m: [0.5, 4],\n"
                                          "     leaf: {hinge: -x, opens_to: -y, open_deg: 180, material: tile}}\n" + kHome,
     11, "does not fit in the room"},
    {"negative size", kHead + "furniture:\n  - {name: b, kind: box, at_m: [2, 2], size_m: [1, -0.5, 0.7], material: tile}\n" + kHome,
     10, ">= 0.001 and <= 100, got '-0.5'"},
    {"zero mass", kHead + "cans:\n  - {name: c, at_m: [2, 2], mass_kg: 0, material: tile}\n" + kHome, 10, ">= 0.001 and <= 10, got '0'"},
    {"NaN position", kHead + "cans:\n  - {name: c, at_m: [.nan, 2], material: tile}\n" + kHome, 10, "finite number"},
    {"unknown material", kHead + "furniture:\n  - {name: b, kind: box, at_m: [2, 2], size_m: [1, 1, 1], material: marble}\n" + kHome,
     10, "unknown material 'marble'"},
    {"unknown key in furniture", kHead + "furniture:\n  - name: b\n    kind: table\n    at_m: [2, 2]\n"
                                         "    size_m: [1, 1, 0.7]\n    material: tile\n    boards: 3\n" + kHome,
     15, "unknown key 'boards'"},
    {"duplicate name", kHead + "furniture:\n  - {name: b, kind: box, at_m: [1, 1], size_m: [1, 1, 1], material: tile}\n"
                               "  - {name: b, kind: box, at_m: [3, 3], size_m: [1, 1, 1], material: tile}\n" + kHome,
     11, "already used on line 10"},
    {"furniture through a wall", kHead + "furniture:\n  - {name: b, kind: box, at_m: [0.1, 2], size_m: [0.4, 0.4, 1], material: tile}\n" + kHome,
     10, "does not stand inside a room"},
    {"furniture overlapping", kHead + "furniture:\n  - {name: a, kind: box, at_m: [1, 2], size_m: [1, 1, 1], material: tile}\n"
                                      "  - {name: b, kind: box, at_m: [1.5, 2], size_m: [1, 1, 1], material: tile}\n" + kHome,
     11, "'b/body' overlaps 'a/body'"},
    {"can region on an unknown surface", kHead + "cans:\n  - {name: c, on: nowhere, material: tile}\n" + kHome, 10,
     "unknown surface 'nowhere'"},
    {"can off its table", kHead + "furniture:\n  - {name: t, kind: table, at_m: [2, 2], size_m: [1, 1, 0.7], material: tile}\n"
                                  "cans:\n  - {name: c, at_m: [2.49, 2], on: t, material: tile}\n" + kHome,
     12, "does not stand wholly on the top of 't'"},
    {"count on a fixed can", kHead + "cans:\n  - {name: c, at_m: [2, 2], count: 2, material: tile}\n" + kHome, 10,
     "count is for drawn cans"},
    {"mesh that does not exist", kHead + "furniture:\n  - {name: m, kind: mesh, at_m: [2, 2], mesh: missing.obj, material: tile}\n" + kHome,
     10, "no such file"},
    {"corrupt mesh", kHead + "furniture:\n  - name: m\n    kind: mesh\n    at_m: [2, 2]\n    mesh: corrupt.obj\n"
                             "    material: tile\n" + kHome,
     13, "cannot read the mesh"},
    {"mesh without triangles", kHead + "furniture:\n  - {name: m, kind: mesh, at_m: [2, 2], mesh: no_triangles.obj, material: tile}\n" + kHome,
     10, "(assimp: Validation failed: Mesh  contains no faces)"},
    {"mesh with a vertex at infinity", kHead + "furniture:\n  - {name: m, kind: mesh, at_m: [2, 2], mesh: nonfinite_vertex.obj, material: tile}\n" + kHome,
     10, "has a vertex that is not a finite number"},
    {"home outside every room", kHead + "home: {min_m: [5, 5], max_m: [6, 6]}\n", 9, "clear floor of one room"},
};

class WorldErrors : public testing::TestWithParam<BrokenWorld> {};

TEST_P(WorldErrors, RejectedAtTheExpectedLine) {
  const BrokenWorld& c = GetParam();
  try {
    loadWorldString(c.text, kInlineFile);
    FAIL() << c.what << ": loaded, but it should have been rejected at line " << c.line;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kInlineFile);
    EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
    EXPECT_THAT(e.what(), testing::HasSubstr(c.message)) << c.what;
  }
}

/// The case's description as a test name: "doorway not on any wall" -> doorway_not_on_any_wall.
std::string caseName(const testing::TestParamInfo<BrokenWorld>& case_info) {
  std::string name = case_info.param.what;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Table, WorldErrors, testing::ValuesIn(kBroken), caseName);

TEST(WorldErrors, TheTableHoldsAtLeastTwelveCases) { EXPECT_GE(std::size(kBroken), 12u); }

TEST(WorldErrors, MissingFileNamesIt) {
  try {
    loadWorld(test::worldFile("no_such_world.yaml"));
    FAIL() << "loaded a file that does not exist";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), testing::HasSubstr("no_such_world.yaml"));
  }
}

}  // namespace
}  // namespace herbert::world
