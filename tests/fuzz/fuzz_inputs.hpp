#pragma once
// What the fuzz targets and their replay test feed the loaders: bytes handed to one loader as a
// file of its kind. The same function serves libFuzzer (tests/fuzz/fuzz_target.cpp, clang
// with ASan and UBSan) and the replay of the committed corpora in the ordinary tests.

#include <string>
#include <string_view>
#include <vector>

namespace herbert::fuzz {

enum class Target { Urdf, World, Scenario, Mesh };

/// Every target with its name, as the corpus folders tests/data/fuzz/<name>/ spell it.
const std::vector<std::pair<Target, std::string>>& targets();

enum class Outcome { Loaded, Rejected };

/// Hands `bytes` to the target's loader as a file (robot/input.urdf beside Herbert's meshes,
/// an in-memory world file in worlds/, scenarios/input.yaml beside worlds/ and models/, or a
/// mesh/input.obj) in a private temporary directory. Returns Rejected when the loader refuses
/// the input the documented way (InputError; for meshes their MeshError or runtime_error);
/// anything else (another exception, a crash, a sanitizer report) is a bug.
Outcome feed(Target target, std::string_view bytes);

}  // namespace herbert::fuzz
