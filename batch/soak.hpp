#pragma once
// A soak: one scenario's trials run back to back in one process (seeds S, S+1, ...) until a
// given simulated time has passed, checking what a long batch must never show: a diverging
// simulation (Outcome::PhysicsError), a recorded number that is not finite, or resident memory
// that grows from trial to trial (a leak: GL contexts, worlds or meshes not given back).
// Running in one process is the hard case: a batch worker process also runs trial after trial.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"

namespace herbert::batch {

/// Default limit on resident-memory growth after the first trial. Chosen: Herbert's trial
/// process peaks near 150 MiB (herbert bench); a leak of the smallest thing a trial builds
/// twice (an OSMesa context's buffers, ~5 MiB) over a few trials passes it.
inline constexpr double kDefaultMaxGrowthMiB = 16.0;

struct SoakTrial {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::Timeout;
  std::string reason;
  double sim_time_s = 0.0;
  std::int64_t frames = 0;            ///< trace frames checked
  std::int64_t nonfinite_values = 0;  ///< numbers in those frames that are NaN or infinite
  double resident_mib = 0.0;          ///< the process's resident memory after the trial
};

struct SoakVerdict {
  double sim_hours = 0.0;
  std::map<std::string, std::int64_t> outcomes;  ///< trials per outcome name
  std::int64_t physics_errors = 0;
  std::int64_t nonfinite_values = 0;
  double first_resident_mib = 0.0;  ///< after the first trial, the baseline (caches warm)
  double last_resident_mib = 0.0;
  double max_resident_mib = 0.0;
  /// Largest resident memory after the first trial, minus the first's; 0 with one trial.
  double growth_mib = 0.0;
  bool passed = false;
  std::string why;  ///< a sentence: what passed, or the first thing that failed
};

/// Judges a soak's trials: it passes with no physics error, no non-finite value, and memory
/// growth at most `max_growth_mib`.
SoakVerdict judgeSoak(const std::vector<SoakTrial>& trials, double max_growth_mib);

/// Runs trials of `scenario` with seeds first_seed, first_seed + 1, ... until their simulated
/// times add up to `sim_hours`, calling `on_trial` after each (to write it down at once).
std::vector<SoakTrial> runSoak(const scenario::ScenarioDef& scenario, std::uint64_t first_seed, double sim_hours,
                               const std::function<void(const SoakTrial&)>& on_trial);

/// The process's resident memory now (/proc/self/statm), in MiB.
double residentMiB();

}  // namespace herbert::batch
