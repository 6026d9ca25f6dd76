#pragma once
// `herbert bench --throughput [SCENARIO] [--trials N] [--repeats N] [--json FILE]`: the same
// N-trial batch run by `herbert batch` with --jobs 1 and with --jobs 2, timed from start to
// exit, as trials per minute and their ratio (issue 8, part 3). The batches run as child
// processes of this binary, unpinned, into a temporary directory removed afterwards.

#include <cstdint>
#include <string>

#include "cli/bench_command.hpp"

namespace herbert::cli {

/// Trials per batch when --trials is not given (chosen: a few minutes of the office at --jobs 1,
/// and even, so two workers end together).
inline constexpr std::int64_t kThroughputTrials = 8;

/// Measures and reports; returns the exit status.
int benchThroughput(const BenchOptions& options);

}  // namespace herbert::cli
