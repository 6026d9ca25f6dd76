#pragma once
// The exit statuses of `herbert`, the same for every subcommand (design.md: bad input exits 2).

namespace herbert::cli {

inline constexpr int kExitRan = 0;           ///< did what was asked, whatever a trial's outcome
inline constexpr int kExitInternalError = 1; ///< a bug, or results that could not be written
inline constexpr int kExitBadInput = 2;      ///< a malformed input file, or a usage error
inline constexpr int kExitBelowMinSuccess = 3; ///< `herbert batch --min-success P`: the rate fell below P
/// `herbert soak`: a physics error, a non-finite value or memory growth (the same status: a check
/// the run was asked to pass failed).
inline constexpr int kExitSoakFailed = kExitBelowMinSuccess;

}  // namespace herbert::cli
