#include "sim/scenario_faults.hpp"

#include <algorithm>
#include <numbers>

#include "controller/compiled_wiring.hpp"
#include "controller/herbert_wiring.hpp"
#include "sim/input_error.hpp"

namespace herbert::scenario {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
const yaml::Range kProbability{0.0, 1.0};
const yaml::Range kDegrees{-360.0, 360.0};

/// `from_s` (default 0) in 0..duration_s and `until_s` (optional) after it.
FaultWindow readWindow(yaml::Map& map, double duration_s) {
  FaultWindow when;
  if (auto v = map.optional("from_s")) when.from_s = v->number({0.0, duration_s});
  if (auto v = map.optional("until_s")) {
    when.until_s = v->number(yaml::Range::nonNegative());
    if (*when.until_s <= when.from_s)
      v->fail("expected until_s after from_s (default 0): a fault acts from from_s until until_s");
  }
  return when;
}

sensors::BinarySensorFault readSensorFault(const yaml::Value& item, double duration_s) {
  yaml::Map map(item);
  sensors::BinarySensorFault fault;
  const yaml::Value sensor = map.required("sensor");
  fault.sensor = sensor.string();
  if (!sensors::isBinarySensorName(fault.sensor))
    sensor.fail("expected a sensor that reads on or off: ir_bottom_00..15, ir_top_00..13, hand_ir_left, hand_ir_right, "
                "finger_beam, tip_switch_{left,right}_{front,back}, wrist_switch (the compass takes faults: compass: "
                "{offset_deg}), got '" + fault.sensor + "'");
  const yaml::Value word = map.required("fault");
  using Kind = sensors::BinaryFaultKind;
  if (sensors::isSwitchName(fault.sensor)) {
    fault.kind = word.oneOf({"stuck_closed", "stuck_open"}) == "stuck_closed" ? Kind::StuckOn : Kind::StuckOff;
  } else {
    const std::string w = word.oneOf({"dead", "stuck_on", "stuck_off", "noisy"});
    fault.kind = w == "dead" ? Kind::Dead : w == "stuck_on" ? Kind::StuckOn : w == "stuck_off" ? Kind::StuckOff : Kind::Noisy;
  }
  const auto fp = map.optional("false_positive"), fn = map.optional("false_negative");
  if (fault.kind == Kind::Noisy) {
    if (fp) fault.false_positive = fp->number(kProbability);
    if (fn) fault.false_negative = fn->number(kProbability);
    if (fault.false_positive == 0.0 && fault.false_negative == 0.0)
      map.fail("expected a noisy sensor to have false_positive or false_negative above 0 (probabilities per sample)");
  } else if (fp || fn) {
    (fp ? *fp : *fn).fail("false_positive and false_negative belong to fault: noisy");
  }
  fault.when = readWindow(map, duration_s);
  map.finish();
  return fault;
}

sensors::CompassOffsetFault readCompassFault(const yaml::Value& value, double duration_s) {
  yaml::Map map(value);
  sensors::CompassOffsetFault fault;
  fault.offset_rad = map.required("offset_deg").number(kDegrees) * kRadPerDeg;
  fault.when = readWindow(map, duration_s);
  map.finish();
  return fault;
}

/// The wiring the names are checked against: Herbert's, as `herbert wiring` prints it.
const controller::CompiledWiring& herbert() {
  static const controller::CompiledWiring wiring = controller::compile(controller::herbertWiring());
  return wiring;
}

WireFault readWireFault(const yaml::Value& item, double duration_s) {
  yaml::Map map(item);
  WireFault fault;
  const yaml::Value wire = map.required("wire");
  fault.wire = wire.string();
  if (!herbert().findWire(fault.wire))
    wire.fail("expected a wire of Herbert's colony (see `herbert wiring`), got '" + fault.wire + "'");
  const auto drop = map.optional("drop"), corrupt = map.optional("corrupt");
  if (!drop && !corrupt) map.fail("expected drop or corrupt (or both): the probability a packet is lost or garbled");
  if (drop) fault.drop = drop->number(kProbability);
  if (corrupt) fault.corrupt = corrupt->number(kProbability);
  fault.when = readWindow(map, duration_s);
  map.finish();
  return fault;
}

BoardFault readBoardFault(const yaml::Value& item, double duration_s) {
  yaml::Map map(item);
  BoardFault fault;
  const yaml::Value board = map.required("board");
  fault.board = board.string();
  if (!herbert().findBoard(fault.board))
    board.fail("expected a board of Herbert's colony (see `herbert wiring`), got '" + fault.board + "'");
  fault.when = readWindow(map, duration_s);
  map.finish();
  return fault;
}

CanKnock readCanKnock(const yaml::Value& item, double duration_s) {
  yaml::Map map(item);
  CanKnock knock;
  const yaml::Value can = map.required("can");
  knock.file = can.file();
  knock.line = can.line();
  knock.can = can.string();
  knock.at_s = map.required("at_s").number({0.0, duration_s});
  if (auto v = map.optional("toward_deg")) knock.toward_rad = v->number(kDegrees) * kRadPerDeg;
  map.finish();
  return knock;
}

}  // namespace

FaultsDef readFaultsBlock(const yaml::Value& value, double duration_s, ControllerKind kind) {
  yaml::Map map(value);
  FaultsDef def;
  if (auto v = map.optional("sensors"))
    for (const auto& item : v->sequence()) def.sensors.binary.push_back(readSensorFault(item, duration_s));
  if (auto v = map.optional("compass")) def.sensors.compass.push_back(readCompassFault(*v, duration_s));
  const auto colonyOnly = [&](const yaml::Value& v, const char* key) {
    if (kind != ControllerKind::Colony)
      v.fail(std::string("faults: ") + key + " need the colony (controller kind: colony); a script has no wires or boards");
  };
  if (auto v = map.optional("wires")) {
    colonyOnly(*v, "wires");
    for (const auto& item : v->sequence()) def.wires.push_back(readWireFault(item, duration_s));
  }
  if (auto v = map.optional("boards")) {
    colonyOnly(*v, "boards");
    for (const auto& item : v->sequence()) def.boards.push_back(readBoardFault(item, duration_s));
  }
  if (auto v = map.optional("cans"))
    for (const auto& item : v->sequence()) def.cans.push_back(readCanKnock(item, duration_s));
  map.finish();
  return def;
}

void checkFaultsAgainstWorld(const ScenarioDef& scenario, const world::WorldDef& world) {
  for (const auto& knock : scenario.faults.cans) {
    const bool known = std::any_of(world.cans.begin(), world.cans.end(), [&](const auto& c) { return c.name == knock.can; });
    if (!known)
      throw InputError(knock.file, knock.line, "faults: cans: the world has no can '" + knock.can + "'");
  }
}

}  // namespace herbert::scenario
