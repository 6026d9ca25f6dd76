#pragma once
// The worker side of worker_pool.hpp (`herbert batch-worker`): reads "index seed" lines on
// stdin, runs each trial and writes its record as one JSON line, until stdin ends.
//
// Test-only fault hook: HERBERT_TEST_TRIAL_FAULT="K:abort" (or K:throw, K:hang) makes the worker
// abort, throw from, or hang in trial K instead of running it, so the tests can see a batch
// record a crash or a wall-clock kill and go on. Nothing else reads it.

#include <filesystem>

#include "sim/scenario_def.hpp"

namespace herbert::batch {

inline constexpr const char* kTrialFaultVariable = "HERBERT_TEST_TRIAL_FAULT";

/// Serves trials of `def` until stdin ends; returns the process's exit status. The worker dies
/// with its parent (PR_SET_PDEATHSIG), so a killed batch leaves no orphans running trials.
/// With a `traces_dir`, trial k also writes traces_dir/<k>/trace.csv and control.csv (each
/// appears only once complete, as `herbert run` writes them).
int serveTrials(const scenario::ScenarioDef& def, const std::filesystem::path& traces_dir = {});

}  // namespace herbert::batch
