#include "controller/module.hpp"

#include <stdexcept>

namespace herbert::controller {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

/// Whether a predicate that is `now` this run and was `was` on the previous one fires `trigger`.
bool fires(Trigger trigger, bool now, bool was) {
  switch (trigger) {
    case Trigger::Level: return now;
    case Trigger::RisingEdge: return now && !was;
    case Trigger::AnyEdge: break;
  }
  return now != was;
}

}  // namespace

InputPorts::InputPorts(std::string_view module, std::span<const std::string> wires,
                       std::vector<std::optional<Value>> values)
    : module_(module), wires_(wires), values_(std::move(values)) {
  if (values_.size() != wires_.size()) throw std::logic_error("InputPorts: one value per wire");
}

const std::optional<Value>& InputPorts::slot(std::string_view wire, ValueType type) const {
  for (std::size_t i = 0; i < wires_.size(); ++i) {
    if (wires_[i] != wire) continue;
    const std::optional<Value>& v = values_[i];
    if (v && typeOf(*v) != type) {
      throw std::logic_error("module " + quoted(module_) + " reads wire " + quoted(wire) + " as " +
                             std::string(toString(type)) + " but it carries " +
                             std::string(toString(typeOf(*v))));
    }
    return v;
  }
  throw std::logic_error("module " + quoted(module_) + " reads wire " + quoted(wire) +
                         " that it does not declare as an input");
}

bool InputPorts::timer(std::string_view name) const {
  for (const auto& [timer, set] : timers_) {
    if (timer == name) return set;
  }
  throw std::logic_error("module " + quoted(module_) + " reads timer " + quoted(name) +
                         " that it does not declare");
}

OutputPorts::OutputPorts(std::string_view module, std::span<const OutputPortDef> ports)
    : module_(module), ports_(ports), sent_(ports.size()) {}

void OutputPorts::send(std::string_view port, const Value& value) {
  for (std::size_t i = 0; i < ports_.size(); ++i) {
    if (ports_[i].name != port) continue;
    if (typeOf(value) != ports_[i].type) {
      throw std::logic_error("module " + quoted(module_) + " sends a " +
                             std::string(toString(typeOf(value))) + " on port " + quoted(port) +
                             ", declared " + std::string(toString(ports_[i].type)));
    }
    sent_[i] = value;
    return;
  }
  throw std::logic_error("module " + quoted(module_) + " has no output port " + quoted(port));
}

Module::Module(const ModuleDef& def) : def_(&def) {
  const auto fail = [&](std::string_view what) {
    throw std::invalid_argument("module " + quoted(def.name) + " " + std::string(what));
  };
  if (!def.transfer) fail("has no transfer function");
  if (def.mode) {
    if (!def.mode->initiation) fail("has a mode memory without an initiation predicate");
    if (def.mode->monostable_ns <= 0) fail("has a mode memory whose monostable time is not positive");
    mode_.emplace(def.mode->monostable_ns);
  }
  if (def.refractory_ns < 0) fail("has a negative refractory period");
  if (def.refractory_ns > 0) refractory_.emplace(def.refractory_ns);
  for (const TimerDef& timer : def.timers) {
    if (timer.name.empty()) fail("has a timer without a name");
    if (!timer.input) fail("has timer " + quoted(timer.name) + " without an input predicate");
    if (timer.preset_ns <= 0) fail("has timer " + quoted(timer.name) + " whose preset time is not positive");
    TimerState& state = timers_.emplace_back();
    if (timer.kind == TimerKind::Monostable) state.monostable.emplace(timer.preset_ns);
  }
}

bool Module::timerSet(std::size_t t, TimeNs now_ns) const {
  const TimerState& state = timers_[t];
  if (state.monostable) return state.monostable->isSet(now_ns);
  return state.held_since_ns && now_ns - *state.held_since_ns >= def_->timers[t].preset_ns;
}

bool Module::run(TimeNs now_ns, const InputPorts& inputs, OutputPorts& out) {
  InputPorts in = inputs;
  in.timers_.clear();
  for (std::size_t t = 0; t < timers_.size(); ++t)
    in.timers_.emplace_back(def_->timers[t].name, timerSet(t, now_ns));
  for (std::size_t t = 0; t < timers_.size(); ++t) {
    const TimerDef& def = def_->timers[t];
    TimerState& state = timers_[t];
    const bool input = def.input(in);
    if (state.monostable) {
      if (fires(def.trigger, input, state.input_was)) state.monostable->trigger(now_ns);
    } else if (!input) {
      state.held_since_ns.reset();
    } else if (!state.held_since_ns) {
      state.held_since_ns = now_ns;
    }
    state.input_was = input;
    in.timers_[t].second = timerSet(t, now_ns);
  }

  const bool refractory = refractory_ && refractory_->isSet(now_ns);
  bool open = !def_->applicable || def_->applicable(in);
  if (mode_) {
    const ModeMemoryDef& mode = *def_->mode;
    const bool initiation = mode.initiation(in);
    const bool fired = fires(mode.trigger, initiation, initiation_was_);
    initiation_was_ = initiation;
    if (fired && !refractory) mode_->trigger(now_ns);
    if (mode.satisfaction && mode.satisfaction(in)) mode_->clear();
    open = open && mode_->isSet(now_ns);
  }
  open = open && !refractory;
  if (active_ && !open && refractory_) refractory_->trigger(now_ns);
  active_ = open;
  if (open) def_->transfer(in, out);
  return open;
}

void Module::reset() {
  for (TimerState& state : timers_) {
    if (state.monostable) state.monostable->clear();
    state.held_since_ns.reset();
    state.input_was = false;
  }
  if (mode_) mode_->clear();
  if (refractory_) refractory_->clear();
  initiation_was_ = false;
  active_ = false;
}

}  // namespace herbert::controller
