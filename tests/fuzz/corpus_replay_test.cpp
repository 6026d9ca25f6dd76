// The fuzz corpora replayed through the loaders in every build: each seed (copies of the files
// the project ships, and a few broken ones) and each input a fuzzer once crashed on must end in
// success or the loader's documented rejection, never a crash or another exception. Under
// build-asan (scripts/sanitize.sh) the replay runs with ASan and UBSan too.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <vector>

#include "tests/fuzz/fuzz_inputs.hpp"

namespace herbert::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpora = fs::path(HERBERT_SOURCE_DIR) / "tests/data/fuzz";

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The seeds copied from the shipped files load; the rest are rejected. Stated per file so a
/// loader that starts refusing a good file, or accepting a broken one, fails here.
const std::map<std::string, Outcome> kSeeds = {
    {"urdf/herbert.urdf", Outcome::Loaded},
    {"urdf/urdf_inertia_triangle.urdf", Outcome::Rejected},
    {"urdf/urdf_limits_reversed.urdf", Outcome::Rejected},
    {"world/lab.yaml", Outcome::Loaded},
    {"world/office.yaml", Outcome::Loaded},
    {"scenario/faults-example.yaml", Outcome::Loaded},
    {"scenario/office-scripted.yaml", Outcome::Loaded},
    {"scenario/office.yaml", Outcome::Loaded},
    {"scenario/random-start.yaml", Outcome::Loaded},
    {"scenario/smoke.yaml", Outcome::Loaded},
    {"mesh/hand.obj", Outcome::Loaded},
    {"mesh/rod_fore.obj", Outcome::Loaded},
    {"mesh/waste_bin.obj", Outcome::Loaded},
    {"mesh/quads_normals_uv.obj", Outcome::Loaded},
};

/// Inputs the fuzzers crashed on, kept after the fix (tests/data/fuzz/regressions/<target>/),
/// with what the fixed loader does with them and why.
struct Regression {
  const char* file;
  Outcome outcome;
  const char* why;
};
const std::vector<Regression> kRegressions = {
    {"urdf/inertia-missing-attribute.urdf", Outcome::Rejected,
     "<inertia> without ixz (the fuzzer merged it into another attribute's name): the error was thrown inside "
     "Eigen's comma initializer, whose destructor then asserted"},
    {"urdf/utf8-lead-byte-before-nul.urdf", Outcome::Rejected,
     "the lead byte 0xF0 just before a NUL: TinyXML took its 4-byte length on trust and read past the end of the "
     "text (heap-buffer-overflow in TiXmlBase::ReadName; whether ASan saw it depended on the heap's layout). Now "
     "refused as not UTF-8 before TinyXML parses it"},
};

TEST(FuzzCorpus, EverySeedEndsAsStated) {
  std::set<std::string> present;
  for (const auto& [target, name] : targets())
    for (const auto& entry : fs::directory_iterator(kCorpora / name)) {
      const std::string key = name + "/" + entry.path().filename().string();
      present.insert(key);
      const auto expected = kSeeds.find(key);
      ASSERT_NE(expected, kSeeds.end()) << key << " is not listed in kSeeds";
      EXPECT_EQ(feed(target, bytesOf(entry.path())), expected->second) << key;
    }
  EXPECT_EQ(present.size(), kSeeds.size()) << "kSeeds lists a file that is not in " << kCorpora;
}

TEST(FuzzCorpus, EveryRegressionEndsAsStated) {
  std::set<std::string> listed, present;
  for (const Regression& r : kRegressions) {
    listed.insert(r.file);
    const fs::path file = kCorpora / "regressions" / r.file;
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string target_name = fs::path(r.file).parent_path().string();
    for (const auto& [target, name] : targets())
      if (name == target_name) {
        EXPECT_EQ(feed(target, bytesOf(file)), r.outcome) << r.file << ": " << r.why;
      }
  }
  if (fs::exists(kCorpora / "regressions"))
    for (const auto& entry : fs::recursive_directory_iterator(kCorpora / "regressions"))
      if (entry.is_regular_file()) present.insert(fs::relative(entry.path(), kCorpora / "regressions").string());
  EXPECT_EQ(listed, present) << "every file under regressions/ is listed in kRegressions";
}

TEST(FuzzCorpus, EveryTargetHasSeeds) {
  for (const auto& [target, name] : targets())
    EXPECT_FALSE(fs::is_empty(kCorpora / name)) << name;
}

}  // namespace
}  // namespace herbert::fuzz
