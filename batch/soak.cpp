#include "batch/soak.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace herbert::batch {
namespace {

constexpr double kSecondsPerHour = 3600.0;

/// Counts the recorded numbers that are not finite; keeps nothing else.
class FiniteCheck final : public TraceSink {
 public:
  void begin(const TraceHeader&) override {}
  void frame(const TraceFrame& f) override {
    ++frames_;
    for (const double v : {f.time_s, f.base_x_m, f.base_y_m, f.base_yaw_rad, f.hand_x_m, f.hand_y_m, f.hand_z_m, f.hand_pitch_rad})
      count(v);
    for (const double v : f.joint_positions) count(v);
    for (const double v : f.cans) count(v);
  }
  std::int64_t nonfinite() const { return nonfinite_; }
  std::int64_t frames() const { return frames_; }

 private:
  void count(double v) { nonfinite_ += std::isfinite(v) ? 0 : 1; }
  std::int64_t nonfinite_ = 0;
  std::int64_t frames_ = 0;
};

/// A verdict's sentence: `format` takes two numbers.
std::string sentence(const char* format, double a, double b) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) throw std::runtime_error("cannot read /proc/self/statm");
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

SoakVerdict judgeSoak(const std::vector<SoakTrial>& trials, double max_growth_mib) {
  SoakVerdict v;
  double sim_s = 0.0;
  for (const SoakTrial& t : trials) {
    sim_s += t.sim_time_s;
    ++v.outcomes[std::string(toString(t.outcome))];
    v.physics_errors += t.outcome == Outcome::PhysicsError ? 1 : 0;
    v.nonfinite_values += t.nonfinite_values;
    v.max_resident_mib = std::max(v.max_resident_mib, t.resident_mib);
  }
  v.sim_hours = sim_s / kSecondsPerHour;
  if (trials.empty()) {
    v.why = "no trial ran";
    return v;
  }
  v.first_resident_mib = trials.front().resident_mib;
  v.last_resident_mib = trials.back().resident_mib;
  for (std::size_t k = 1; k < trials.size(); ++k)
    v.growth_mib = std::max(v.growth_mib, trials[k].resident_mib - v.first_resident_mib);
  if (v.physics_errors > 0) {
    v.why = sentence("%.0f of %.0f trials ended in a physics error", static_cast<double>(v.physics_errors),
                     static_cast<double>(trials.size()));
  } else if (v.nonfinite_values > 0) {
    v.why = sentence("%.0f recorded values were not finite (over %.0f trials)", static_cast<double>(v.nonfinite_values),
                     static_cast<double>(trials.size()));
  } else if (v.growth_mib > max_growth_mib) {
    v.why = sentence("resident memory grew %.1f MiB after the first trial, more than the %.1f MiB allowed", v.growth_mib,
                     max_growth_mib);
  } else {
    v.passed = true;
    v.why = sentence("no physics error, every value finite, memory grew %.1f MiB (at most %.1f allowed)", v.growth_mib,
                     max_growth_mib);
  }
  return v;
}

std::vector<SoakTrial> runSoak(const scenario::ScenarioDef& scenario, std::uint64_t first_seed, double sim_hours,
                               const std::function<void(const SoakTrial&)>& on_trial) {
  std::vector<SoakTrial> trials;
  double sim_s = 0.0;
  while (sim_s < sim_hours * kSecondsPerHour) {
    FiniteCheck check;
    SoakTrial t;
    t.index = static_cast<std::int64_t>(trials.size());
    t.seed = first_seed + static_cast<std::uint64_t>(t.index);
    const TrialResult result = runTrial(scenario, t.seed, TrialHooks{.trace = &check});
    t.outcome = result.outcome;
    t.reason = result.reason;
    t.sim_time_s = result.sim_time_s;
    t.frames = check.frames();
    t.nonfinite_values = check.nonfinite();
    t.resident_mib = residentMiB();
    // A trial that ends before its first step would never add up to the soak's time.
    if (result.steps == 0) throw std::runtime_error("trial " + std::to_string(t.index) + " ended before its first step");
    sim_s += t.sim_time_s;
    trials.push_back(t);
    on_trial(t);
  }
  return trials;
}

}  // namespace herbert::batch
