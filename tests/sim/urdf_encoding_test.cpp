// The URDF loader takes UTF-8 text and refuses any other bytes, with the line they are on,
// before TinyXML sees them: TinyXML trusts a lead byte's length and reads past the end of the
// text when its continuation bytes are missing (found by fuzz_urdf; the fix is in
// sim/robot_description.cpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/temp_dir.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;

/// herbert.urdf with `comment_bytes` inside a comment on line 2, written beside a link to its
/// meshes so that it loads from the temporary directory.
class Utf8Urdf : public testing::Test {
 protected:
  Utf8Urdf() : dir_("herbert-utf8") {
    fs::create_directory_symlink(test::sourcePath("models/meshes"), dir_.path() / "meshes");
    std::ifstream in(test::sourcePath("models/herbert.urdf"), std::ios::binary);
    shipped_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  std::string withComment(const std::string& comment_bytes) const {
    const std::string file = dir_ / "robot.urdf";
    const std::size_t first_line_end = shipped_.find('\n') + 1;
    std::ofstream(file, std::ios::binary)
        << shipped_.substr(0, first_line_end) << "<!-- " << comment_bytes << " -->\n" << shipped_.substr(first_line_end);
    return file;
  }

  TempDir dir_;
  std::string shipped_;
};

TEST_F(Utf8Urdf, LoadsTextInEveryLengthOfUtf8) {
  // 2-, 3- and 4-byte sequences: "0.5° Ångström 漢字 🤖".
  EXPECT_NO_THROW(robot::loadRobot(withComment("0.5\xC2\xB0 \xC3\x85ngstr\xC3\xB6m \xE6\xBC\xA2\xE5\xAD\x97 \xF0\x9F\xA4\x96")));
}

TEST_F(Utf8Urdf, RejectsANulByteAtItsLine) {
  try {
    robot::loadRobot(withComment(std::string("NUL \0 here", 10)));
    FAIL() << "loaded a URDF holding a NUL byte";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), testing::HasSubstr("a NUL byte"));
  }
}

struct BadBytes {
  const char* bytes;
  const char* reported;  ///< the byte the message names: the first one that is not UTF-8
};

class Utf8UrdfRejects : public Utf8Urdf, public testing::WithParamInterface<BadBytes> {};

TEST_P(Utf8UrdfRejects, NamingTheByteAndItsLine) {
  const std::string file = withComment(GetParam().bytes);
  try {
    robot::loadRobot(file);
    FAIL() << "loaded a URDF holding bytes that are not UTF-8";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), testing::HasSubstr(std::string("the byte ") + GetParam().reported + " is not UTF-8 text"));
  }
}

INSTANTIATE_TEST_SUITE_P(Rfc3629, Utf8UrdfRejects,
                         testing::Values(BadBytes{"\xE2\x82", "0xE2"},          // a 3-byte sequence cut short
                                         BadBytes{"\xC0\xAF", "0xC0"},          // '/' in an overlong form
                                         BadBytes{"\xED\xA0\x80", "0xED"},      // a UTF-16 surrogate
                                         BadBytes{"\xF4\x90\x80\x80", "0xF4"},  // above U+10FFFF
                                         BadBytes{"\x80", "0x80"},              // a continuation byte alone
                                         BadBytes{"Latin-1 \xE9t\xE9", "0xE9"}));

}  // namespace
}  // namespace herbert
