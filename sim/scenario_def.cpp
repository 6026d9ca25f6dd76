#include "sim/scenario_def.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

#include "controller/compiled_wiring.hpp"
#include "controller/herbert_wiring.hpp"
#include "sensors/sensor_names.hpp"
#include "sim/scenario_faults.hpp"
#include "sim/yaml_reader.hpp"

// The schema is documented for users in scenarios/README.md and at the top of scenarios/smoke.yaml;
// keep the three in step.

namespace herbert::scenario {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Physics rates outside this range are either too coarse for the contacts of the fingers or
/// so fine that a trial would take hours; neither is a setting anybody means.
constexpr double kMinPhysicsRateHz = 30.0;
constexpr double kMaxPhysicsRateHz = 2000.0;
/// A day of simulated time: far beyond any experiment of the report (a run is about 2 minutes).
constexpr double kMaxDurationS = 86400.0;
/// Start positions and areas lie within this of the world's origin, as every coordinate of a
/// world does (sim/world_load_context.hpp, kFarthest_m: 2 km).
const yaml::Range kPosition{-2000.0, 2000.0};

/// The name becomes the default results directory (results/<name>), so it must be one plain
/// path component.
std::string readName(const yaml::Value& value) {
  const std::string name = value.string();
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  };
  bool ok = name.front() != '.';
  for (char c : name) ok = ok && allowed(c);
  if (!ok)
    value.fail("expected a name of letters, digits, '_', '-' and '.' not starting with '.' (it names the results "
               "directory), got '" + name + "'");
  return name;
}

/// A rectangle on the floor given as `min_m: [x, y]` and `max_m: [x, y]`.
std::pair<Eigen::Vector2d, Eigen::Vector2d> readRectangle(yaml::Map& map) {
  const Eigen::Vector2d min_m = map.required("min_m").vector<2>(kPosition);
  const yaml::Value max_value = map.required("max_m");
  const Eigen::Vector2d max_m = max_value.vector<2>(kPosition);
  if (max_m.x() < min_m.x() || max_m.y() < min_m.y())
    max_value.fail("expected max_m at least min_m in x and in y");
  return {min_m, max_m};
}

/// An optional rectangle: both corners, or neither (then the world's home area stands in).
std::pair<std::optional<Eigen::Vector2d>, std::optional<Eigen::Vector2d>> readArea(const yaml::Value& value) {
  yaml::Map map(value);
  std::pair<std::optional<Eigen::Vector2d>, std::optional<Eigen::Vector2d>> area;
  const bool has_min = map.has("min_m"), has_max = map.has("max_m");
  if (has_min != has_max) map.fail("expected both min_m and max_m, or neither (for the world's home area)");
  if (has_min) {
    const auto [min_m, max_m] = readRectangle(map);
    area = {min_m, max_m};
  }
  map.finish();
  return area;
}

StartPose readStart(const yaml::Value& value) {
  yaml::Map map(value);
  StartPose start;
  start.file = value.file();
  start.line = value.line();
  const auto at = map.optional("at_m");
  const auto region = map.optional("region");
  if (at && region) region->fail("expected either at_m or region, not both");
  if (!at && !region) map.fail("expected at_m: [x, y] or region: {min_m: [x, y], max_m: [x, y]}");
  if (at && at->isSequence() && !at->sequence().empty() && at->sequence().front().isSequence()) {
    // A list of positions: one is drawn per trial (the swivel experiment's four offsets, 3.7).
    for (const auto& item : at->sequence(1)) start.choices_m.push_back(item.vector<2>(kPosition));
    start.at_m = start.choices_m.front();
  } else if (at) {
    start.at_m = at->vector<2>(kPosition);
  } else {
    yaml::Map rect(*region);
    const auto [min_m, max_m] = readRectangle(rect);
    rect.finish();
    start.at_m = min_m;
    start.region_max_m = max_m;
  }

  // A heading is a number, or an interval [lo, hi] to draw from.
  const yaml::Range heading_range{-360.0, 360.0};
  const yaml::Value heading = map.required("heading_deg");
  if (heading.isSequence()) {
    const Eigen::Vector2d lo_hi = heading.vector<2>(heading_range);
    if (lo_hi[1] < lo_hi[0]) heading.fail("expected heading_deg [lo, hi] with lo <= hi");
    start.heading_rad = lo_hi[0] * kRadPerDeg;
    start.heading_max_rad = lo_hi[1] * kRadPerDeg;
  } else {
    start.heading_rad = heading.number(heading_range) * kRadPerDeg;
  }
  map.finish();
  return start;
}

/// A mapping holding exactly one of `kinds`; returns which, with its value.
std::pair<std::string, yaml::Value> readTagged(yaml::Map& map, const std::vector<std::string>& kinds) {
  std::optional<std::pair<std::string, yaml::Value>> found;
  for (const auto& kind : kinds) {
    auto v = map.optional(kind);
    if (!v) continue;
    if (found) v->fail("expected one criterion per list item; '" + found->first + "' is already given");
    found.emplace(kind, *v);
  }
  map.finish();  // names an unknown kind before the generic complaint below
  if (!found) {
    std::string list;
    for (const auto& k : kinds) list += (list.empty() ? "" : ", ") + k;
    map.fail("expected one of: " + list);
  }
  return *found;
}

SuccessCriterion readSuccess(const yaml::Value& item) {
  yaml::Map map(item);
  const auto [kind, value] = readTagged(map, {"can_held", "can_in_area", "robot_in_area", "can_in_grab_zone"});
  if (kind == "can_held") {
    yaml::Map m(value);
    CanHeld held;
    if (auto lift = m.optional("min_lift_m")) held.min_lift_m = lift->number(yaml::Range::positive());
    m.finish();
    return held;
  }
  if (kind == "can_in_grab_zone") {
    yaml::Map m(value);
    CanInGrabZone zone;
    if (auto still = m.optional("still_s")) zone.still_s = still->number(yaml::Range::positive());
    m.finish();
    return zone;
  }
  const auto [min_m, max_m] = readArea(value);
  if (kind == "can_in_area") return CanInArea{min_m, max_m};
  return RobotInArea{min_m, max_m};
}

FailureCriterion readFailure(const yaml::Value& item) {
  yaml::Map map(item);
  const auto [kind, value] = readTagged(map, {"can_fallen", "collision"});
  yaml::Map m(value);
  if (kind == "collision") {
    Collision collision;
    collision.line = value.line();
    if (auto except = m.optional("except"))
      for (const auto& name : except->sequence(1)) collision.except.push_back(name.string());
    m.finish();
    return collision;
  }
  CanFallen fallen;
  if (auto tilt = m.optional("tilt_deg")) fallen.tilt_rad = tilt->number({1e-9, 180.0}) * kRadPerDeg;
  m.finish();
  return fallen;
}

body::BaseDrive readDrive(const yaml::Value& value) {
  const std::string word = value.oneOf({"increase", "decrease", "hold"});
  if (word == "increase") return body::BaseDrive::Increase;
  if (word == "decrease") return body::BaseDrive::Decrease;
  return body::BaseDrive::Hold;
}

body::ArmDirection readArm(const yaml::Value& value) {
  using body::ArmDirection;
  static const std::vector<std::pair<std::string, ArmDirection>> words = {
      {"stop", ArmDirection::Stop},
      {"up", ArmDirection::Up},
      {"down", ArmDirection::Down},
      {"out", ArmDirection::Out},
      {"in", ArmDirection::In},
      {"out_up", ArmDirection::OutUp},
      {"out_down", ArmDirection::OutDown},
      {"in_up", ArmDirection::InUp},
      {"in_down", ArmDirection::InDown},
      {"out_slightly_down", ArmDirection::OutSlightlyDown},
      {"down_slightly_out", ArmDirection::DownSlightlyOut},
  };
  std::vector<std::string> names;
  for (const auto& [name, direction] : words) names.push_back(name);
  const std::string word = value.oneOf(names);
  return std::find_if(words.begin(), words.end(), [&](const auto& entry) { return entry.first == word; })->second;
}

/// The two finger wires (3.3): hold = both, none = neither (the servo keeps its setpoint).
body::FingerWires readFingers(const yaml::Value& value) {
  const std::string word = value.oneOf({"open", "close", "hold", "none"});
  if (word == "open") return {true, false};
  if (word == "close") return {false, true};
  if (word == "hold") return {true, true};
  return {false, false};
}

std::vector<ScriptStep> readScript(const yaml::Value& value, double duration_s) {
  std::vector<ScriptStep> script;
  for (const auto& item : value.sequence()) {
    yaml::Map map(item);
    ScriptStep step;
    step.line = item.line();
    const yaml::Value at = map.required("at_s");
    step.at_s = at.number({0.0, duration_s});
    if (!script.empty() && step.at_s < script.back().at_s)
      at.fail("expected steps in time order: at_s no less than the step before (line " +
              std::to_string(script.back().line) + "), got '" + at.node().Scalar() + "'");
    if (auto v = map.optional("translate")) step.translate = readDrive(*v);
    if (auto v = map.optional("rotate")) step.rotate = readDrive(*v);
    if (auto v = map.optional("arm")) step.arm = readArm(*v);
    if (auto v = map.optional("fingers")) step.fingers = readFingers(*v);
    map.finish();
    if (!step.translate && !step.rotate && !step.arm && !step.fingers)
      item.fail("expected a step to set at least one of translate, rotate, arm, fingers");
    script.push_back(step);
  }
  return script;
}

/// `key: {rate_hz: N}`, N in range.
std::optional<double> readRate(yaml::Map& map, const std::string& key, yaml::Range range) {
  auto value = map.optional(key);
  if (!value) return std::nullopt;
  yaml::Map m(*value);
  const double rate_hz = m.required("rate_hz").number(range);
  m.finish();
  return rate_hz;
}

/// `sensor_faults: {dead: [names], blocked: [names]}`, each name a sensor's URDF frame.
sensors::SensorFaults readFaults(const yaml::Value& value) {
  yaml::Map map(value);
  sensors::SensorFaults faults;
  const auto readNames = [&](const char* key, std::set<std::string>& into) {
    auto list = map.optional(key);
    if (!list) return;
    for (const auto& item : list->sequence()) {
      const std::string name = item.string();
      if (!sensors::isSensorName(name))
        item.fail("expected a sensor name (a URDF sensor frame: ir_bottom_00..15, ir_top_00..13, hand_ir_left, "
                  "hand_ir_right, finger_beam, tip_switch_{left,right}_{front,back}, compass), got '" + name + "'");
      into.insert(name);
    }
  };
  readNames("dead", faults.dead);
  readNames("blocked", faults.blocked);
  map.finish();
  return faults;
}

/// `sensors: {ir_bottom_range_m, ir_top_range_m, hand_ir_range_m}`, all optional, each > 0.
SensorRanges readSensorRanges(const yaml::Value& value) {
  yaml::Map map(value);
  SensorRanges ranges;
  // Beyond 10 m no returned-intensity sensor of the report's kind sees anything.
  const yaml::Range range{std::numeric_limits<double>::min(), 10.0};
  if (auto v = map.optional("ir_bottom_range_m")) ranges.ir_bottom_m = v->number(range);
  if (auto v = map.optional("ir_top_range_m")) ranges.ir_top_m = v->number(range);
  if (auto v = map.optional("hand_ir_range_m")) ranges.hand_ir_m = v->number(range);
  map.finish();
  return ranges;
}

/// `controller: {kind: colony|script, boards_off: [..], levels_off: [..], failed_wires: [..]}`;
/// every name must be one of Herbert's wiring (controller/herbert_wiring.hpp).
ControllerDef readController(const yaml::Value& value, bool has_script) {
  yaml::Map map(value);
  ControllerDef def;
  def.kind = has_script ? ControllerKind::Script : ControllerKind::Colony;
  if (auto kind = map.optional("kind")) def.kind = kind->oneOf({"colony", "script"}) == "colony" ? ControllerKind::Colony : ControllerKind::Script;
  static const controller::CompiledWiring herbert = controller::compile(controller::herbertWiring());
  const auto readNames = [&](const char* key, const char* what, auto known, std::vector<std::string>& into) {
    auto list = map.optional(key);
    if (!list) return;
    if (def.kind != ControllerKind::Colony) list->fail(std::string("'") + key + "' needs kind: colony");
    for (const auto& item : list->sequence()) {
      std::string name = item.string();
      if (!(herbert.*known)(name)) item.fail(std::string("expected ") + what + " of Herbert's colony (see `herbert wiring`), got '" + name + "'");
      into.push_back(std::move(name));
    }
  };
  readNames("boards_off", "a board", &controller::CompiledWiring::findBoard, def.boards_off);
  readNames("levels_off", "a level", &controller::CompiledWiring::findLevel, def.levels_off);
  readNames("failed_wires", "a wire", &controller::CompiledWiring::findWire, def.failed_wires);
  map.finish();
  return def;
}

/// A batch of more trials than this would run for weeks; a larger number is a typo.
constexpr std::int64_t kMaxTrials = 1000000;
/// A path spread to state: from 1 mm (the trace's resolution is far finer; below it the spread is
/// noise) to 100 m (beyond any office).
constexpr double kMinPathSpread_m = 0.001;
constexpr double kMaxPathSpread_m = 100.0;

/// `experiment: {trials, report: {rate, trials, source}, baseline: {successes, trials},
/// min_rate_for_regression, path_spread_m}`.
ExperimentDef readExperiment(const yaml::Value& value) {
  yaml::Map map(value);
  ExperimentDef def;
  if (auto v = map.optional("trials")) def.trials = v->integer(1, kMaxTrials);
  if (auto v = map.optional("report")) {
    yaml::Map m(*v);
    ReportFigure figure;
    figure.rate = m.required("rate").number({0.0, 1.0});
    figure.trials = m.required("trials").integer(1, kMaxTrials);
    figure.source = m.required("source").string();
    m.finish();
    def.report = figure;
  }
  if (auto v = map.optional("baseline")) {
    if (def.report) v->fail("expected either report or baseline, not both: a baseline stands in for a missing figure");
    yaml::Map m(*v);
    Baseline baseline;
    const yaml::Value successes = m.required("successes");
    baseline.successes = successes.integer(0, kMaxTrials);
    baseline.trials = m.required("trials").integer(1, kMaxTrials);
    if (baseline.successes > baseline.trials) successes.fail("expected successes no more than trials");
    m.finish();
    def.baseline = baseline;
  }
  if (auto v = map.optional("min_rate_for_regression")) def.min_rate_for_regression = v->number({0.0, 1.0});
  if (auto v = map.optional("path_spread_m")) def.path_spread_m = v->number({kMinPathSpread_m, kMaxPathSpread_m});
  map.finish();
  return def;
}

}  // namespace

ScenarioDef loadScenario(const std::string& path) {
  const yaml::Value root = yaml::loadFile(path);
  yaml::Map map(root);
  ScenarioDef def;
  std::error_code ec;
  def.file = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec).string();
  def.name = readName(map.required("name"));
  def.world_file = map.required("world").existingPath();
  def.robot_file = map.required("robot").existingPath();
  def.start = readStart(map.required("start"));
  def.duration_s = map.required("duration_s").number({std::numeric_limits<double>::min(), kMaxDurationS});
  if (auto rate = readRate(map, "physics", {kMinPhysicsRateHz, kMaxPhysicsRateHz})) def.physics_rate_hz = *rate;
  // Recording faster than the physics steps would only repeat frames.
  if (auto rate = readRate(map, "trace", {std::numeric_limits<double>::min(), def.physics_rate_hz}))
    def.trace_rate_hz = *rate;
  if (auto v = map.optional("seed")) def.seed = v->unsignedInteger();
  if (auto v = map.optional("stop_on_success")) def.stop_on_success = v->boolean();
  if (auto v = map.optional("success"))
    for (const auto& item : v->sequence()) def.success.push_back(readSuccess(item));
  if (auto v = map.optional("failure"))
    for (const auto& item : v->sequence()) def.failure.push_back(readFailure(item));
  const std::optional<yaml::Value> script = map.optional("script");
  if (script) def.script = readScript(*script, def.duration_s);
  def.controller.kind = script ? ControllerKind::Script : ControllerKind::Colony;
  if (auto v = map.optional("controller")) def.controller = readController(*v, script.has_value());
  if (script && def.controller.kind == ControllerKind::Colony)
    script->fail("a script cannot drive the body with the colony: remove it or set controller kind: script");
  if (auto v = map.optional("unit_seed")) def.unit_seed = v->unsignedInteger();
  if (auto v = map.optional("sensor_faults")) def.sensor_faults = readFaults(*v);
  if (auto v = map.optional("faults")) def.faults = readFaultsBlock(*v, def.duration_s, def.controller.kind);
  if (auto v = map.optional("sensors")) def.sensor_ranges = readSensorRanges(*v);
  if (auto v = map.optional("experiment")) def.experiment = readExperiment(*v);
  map.finish();
  return def;
}

}  // namespace herbert::scenario
