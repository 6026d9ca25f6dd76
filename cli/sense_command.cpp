#include "cli/sense_command.hpp"

#include <charconv>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/exit_status.hpp"
#include "cli/seed_option.hpp"
#include "cli/striper_command.hpp"
#include "cli/scenario_input.hpp"
#include "sim/trial_loop.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial.hpp"

namespace herbert::cli {
namespace {

using nlohmann::ordered_json;

const char* toString(body::SensorStatus status) {
  switch (status) {
    case body::SensorStatus::NoData: return "no_data";
    case body::SensorStatus::Good: return "good";
    case body::SensorStatus::Dead: return "dead";
    case body::SensorStatus::Blocked: return "blocked";
  }
  return "unknown";
}

template <int N>
ordered_json ringJson(const body::IrRingReading<N>& ring) {
  ordered_json sensors = ordered_json::array();
  for (const auto& s : ring.sensors)
    sensors.push_back({{"status", toString(s.status)}, {"bin", s.bin}, {"detected", s.detected}});
  return {{"time_s", ring.time_s}, {"sensors", sensors}};
}

ordered_json toJson(const body::SensorReadings& r) {
  const auto& h = r.hand;
  const auto& a = r.arm;
  const auto& b = r.base;
  const auto& c = r.compass;
  return {
      {"ir_bottom", ringJson(r.ir_bottom)},
      {"ir_top", ringJson(r.ir_top)},
      {"hand",
       {{"time_s", h.time_s},
        {"status", toString(h.status)},
        {"finger_beam_broken", h.finger_beam_broken},
        {"tip_switches", {{"left_front", h.tip_switches[0]}, {"left_back", h.tip_switches[1]},
                          {"right_front", h.tip_switches[2]}, {"right_back", h.tip_switches[3]}}},
        {"tip_switch_any", h.tip_switch_any},
        {"wrist_switch", h.wrist_switch},
        {"crossed_ir_left", h.crossed_ir_left},
        {"crossed_ir_right", h.crossed_ir_right}}},
      {"arm",
       {{"time_s", a.time_s},
        {"status", toString(a.status)},
        {"hand_x_m", a.raw.hand_x_m},
        {"hand_z_m", a.raw.hand_z_m},
        {"finger_separation_m", a.raw.finger_separation_m},
        {"finger_force_n", a.raw.finger_force_n},
        {"force_hi", a.force.force_hi},
        {"force_lo", a.force.force_lo},
        {"abs_force_hi", a.force.abs_force_hi},
        {"shoulder_error_rad", a.raw.shoulder_error_rad},
        {"elbow_error_rad", a.raw.elbow_error_rad},
        {"finger_error_m", a.raw.finger_error_m}}},
      {"base",
       {{"time_s", b.time_s},
        {"status", toString(b.status)},
        {"odometer_m", b.raw.odometer_m},
        {"heading_enc_rad", b.raw.heading_enc_rad},
        {"stalled", b.raw.stalled}}},
      {"compass",
       {{"time_s", c.time_s},
        {"status", toString(c.status)},
        {"heading_from_north_rad", c.heading_from_north_rad},
        {"heading_counts", c.heading_counts}}},
  };
}

}  // namespace

CLI::App* addSenseCommand(CLI::App& app, SenseOptions& options) {
  CLI::App* sense = app.add_subcommand("sense", "Print every sensor reading at a simulated time, as JSON");
  sense->add_option("SCENARIO", options.scenario_file, "Scenario file (scenarios/*.yaml)")->required();
  addSeedOption(*sense, options.seed);
  sense->add_option("--at", options.at_s, "Simulated time, s (default 0: the start)")->check(CLI::NonNegativeNumber);
  sense->footer(
      "Runs the scenario (its colony or its script) up to the time asked (no end conditions), then reads every "
      "sensor; `striper` is the last light-striper sweep that has ended (null before the first, at 1.07 s). "
      "Exit status: 0 printed, 2 bad input or usage (a time beyond the scenario's duration too), 1 internal error.");
  return sense;
}

int senseScenario(const SenseOptions& options) {
  scenario::ScenarioDef def;
  try {
    def = loadScenarioAndItsFiles(options.scenario_file);
    if (options.at_s > def.duration_s)
      throw InputError(def.file, 0,
                       "--at " + std::to_string(options.at_s) + " s is beyond the scenario's duration_s of " +
                           std::to_string(def.duration_s) + " s");
    const std::uint64_t seed = options.seed.value_or(def.seed);
    // The trial as `herbert run` steps it, with the striper on even for a script (it only looks).
    TrialLoop loop(def, seed, TrialLoop::Striper::Always);
    loop.runTo(options.at_s);
    loop.sensors().sampleAll(loop.sim());
    nlohmann::json out = toJson(loop.sensors().readings());
    // The last sweep that has ended (none in the first 1.07 s).
    const auto& sweep = loop.striper()->lastSweep();
    out["striper"] = sweep && loop.lastCan() ? striperJson(sweep->image, *loop.lastCan()) : nlohmann::json(nullptr);
    std::cout << out.dump(2) << '\n';
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  return kExitRan;
}

}  // namespace herbert::cli
