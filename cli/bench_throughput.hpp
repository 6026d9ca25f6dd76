#pragma once
// `herbert bench --throughput [SCENARIO] [--trials N] [--repeats N] [--json FILE]`: the same
// N-trial batch run by `herbert batch` with --jobs 1 and with --jobs 2, timed from start to
// exit, as trials per minute and their ratio (issue 8, part 3). The batches run as child
// processes of this binary, unpinned, into a temporary directory removed afterwards.

#include <cstdint>
#include <string>

#include "cli/bench_command.hpp"

namespace herbert::cli {

/// Trials per batch when --trials is not given (chosen: office trials take 1 to 4 s each, and at
/// the batch's end one worker waits for the other's last trial; over 8 trials that wait cost
/// jobs 2 a tenth of its time, over 24 (about a minute at --jobs 1) a fiftieth).
inline constexpr std::int64_t kThroughputTrials = 24;

/// Measures and reports; returns the exit status.
int benchThroughput(const BenchOptions& options);

}  // namespace herbert::cli
