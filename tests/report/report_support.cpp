#include "tests/report/report_support.hpp"

#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "tests/cli/scratch_dir.hpp"

namespace herbert::test_support {

CliRun reachBatch(const std::filesystem::path& dir) {
  return runHerbert({"batch", kReachScenario, "--trials", std::to_string(kReachTrials), "--jobs", "2", "--keep-traces",
                     "--out", dir.string()});
}

}  // namespace herbert::test_support
