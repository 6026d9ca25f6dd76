#pragma once
// What the batch tests share: reading a results database's tables back as text, running other
// programs (mpirun) as runHerbert runs herbert, and starting a batch to kill it.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/cli/run_herbert.hpp"

namespace herbert::test_support {

/// The cheap test scenario: outcomes differ by seed, a trial costs a world load and 120 steps.
inline constexpr const char* kCoinScenario = "tests/data/batch/coin.yaml";

/// Every row of `query` on the database, one string per row: columns joined by '|', numbers
/// printed exactly (%.17g), so two tables compare row for row.
std::vector<std::string> tableRows(const std::filesystem::path& db, const std::string& query);
/// The trial table: "SELECT * FROM trials ORDER BY trial_index".
std::vector<std::string> trialTable(const std::filesystem::path& db);

/// Starts `herbert args...` without waiting, its output thrown away; returns its pid.
pid_t startHerbert(const std::vector<std::string>& args);

}  // namespace herbert::test_support
