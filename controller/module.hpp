#pragma once
// A module (report 2.1, figure 2-3): a small, complete control system. Its applicability
// predicate decides when the output of its transfer function is gated onto its output wires. An
// event-triggered module splits the predicate into an initiation predicate that sets a one-bit
// mode memory, a satisfaction predicate that clears it, and a retriggerable monostable that resets
// it after a preset time (figure 2-4). Modules read named input wires and write named output
// ports; they share no memory: all a module keeps is its mode bit and its timers.
//
// Declaring a module is one ModuleDef: its name, its board, the wires it reads, the ports it
// writes (port "p" of module "M" drives the wire "M.p"), and its predicates and transfer function.
// A module that needs more state than its mode bit declares named timers (TimerDef): further
// retriggerable monostables (QUENCH's pair, 3.6) or delays ("seen ... for a long time", TWIST);
// its predicates and transfer function read them as they read wires.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controller/monostable.hpp"
#include "controller/time.hpp"
#include "controller/value.hpp"

namespace herbert::controller {

/// What a module's predicates and transfer function see: the latest valid value on each input
/// wire it declared, sampled when its board runs.
class InputPorts {
 public:
  /// `wires[i]` holds `values[i]` (nothing = no valid packet). `module` names errors.
  InputPorts(std::string_view module, std::span<const std::string> wires,
             std::vector<std::optional<Value>> values);

  /// The value on `wire`, or nothing if it carries no valid packet. Throws std::logic_error if
  /// the module did not declare `wire` or the wire carries another type (programmer errors).
  template <class T>
  std::optional<T> get(std::string_view wire) const {
    const std::optional<Value>& v = slot(wire, valueTypeOf<T>());
    if (!v) return std::nullopt;
    return std::get<T>(*v);
  }

  /// A bool wire that is valid and true: the usual form of a sensor predicate.
  bool on(std::string_view wire) const { return get<bool>(wire).value_or(false); }

  /// Whether the module's own timer `name` (TimerDef) is set on this run. Timers are updated in
  /// declaration order before anything else of the module runs, so a timer's input sees the
  /// timers declared before it as updated and the later ones as they were. Throws
  /// std::logic_error for a timer the module does not declare (a programmer error).
  bool timer(std::string_view name) const;

 private:
  friend class Module;
  const std::optional<Value>& slot(std::string_view wire, ValueType type) const;

  std::string_view module_;
  std::span<const std::string> wires_;
  std::vector<std::optional<Value>> values_;
  std::vector<std::pair<std::string_view, bool>> timers_;  ///< filled by Module::run
};

/// A module's output port: port `name` of module M drives the wire "M.name".
struct OutputPortDef {
  std::string name{};
  ValueType type = ValueType::Bool;
  TimeNs stale_ns = kCommandStale_ns;  ///< staleness of the wire it drives
};

/// Where a module's transfer function puts its commands for this run. Each port sent on becomes
/// one packet on its wire; ports not sent on stay silent. Sending twice keeps the last value.
class OutputPorts {
 public:
  OutputPorts(std::string_view module, std::span<const OutputPortDef> ports);

  /// Throws std::logic_error for an undeclared port or a value of the wrong type.
  void send(std::string_view port, const Value& value);

  /// Per declared port, in order: the value sent this run, if any.
  const std::vector<std::optional<Value>>& sent() const { return sent_; }

 private:
  std::string_view module_;
  std::span<const OutputPortDef> ports_;
  std::vector<std::optional<Value>> sent_;
};

using Predicate = std::function<bool(const InputPorts&)>;
using TransferFunction = std::function<void(const InputPorts&, OutputPorts&)>;

/// How the initiation predicate triggers the mode memory's monostable.
enum class Trigger : std::uint8_t {
  /// Every run on which the predicate holds retriggers it, so the mode lasts while the predicate
  /// holds and the preset time after (figure 2-4; the "watchdog" of 2.2 is retriggered on every
  /// pass that still satisfies the predicate). DEPOSIT, EXCESS, EXTEND.
  Level,
  /// Only a rising edge of the predicate (false on the previous run, true now) triggers it, so
  /// one event gates the transfer function for a fixed time however long the predicate stays
  /// true ("we use the rising edge of the recognition predicate", TWIST, 3.6).
  RisingEdge,
  /// Any change of the predicate (false to true or true to false) triggers it: STOP freezes the
  /// arm on "either a rising or falling (for the deposit phase) edge" of the finger beam (3.4).
  AnyEdge,
};

/// What a module's timer is.
enum class TimerKind : std::uint8_t {
  /// A retriggerable monostable (figure 2-4): set for the preset time after its input last
  /// fired (per its Trigger), "it automatically resets itself".
  Monostable,
  /// A delay: set once its input has held on every run for the preset time, clear on the first
  /// run it does not ("waits until it is sure that it has seen an object on one side only", 3.6).
  Delay,
};

/// A named timer of a module, beyond its mode memory. Like the mode bit it is the module's own:
/// nothing outside the module reads it.
struct TimerDef {
  std::string name{};
  TimerKind kind = TimerKind::Monostable;
  Predicate input{};                 ///< sees the wires and the timers declared before this one
  TimeNs preset_ns = kSecond_ns;     ///< monostable: pulse length; delay: how long input must hold
  Trigger trigger = Trigger::Level;  ///< monostable only: which runs of `input` fire it
};

/// The mode memory of an event-triggered module (figure 2-3, bottom).
struct ModeMemoryDef {
  Predicate initiation{};             ///< detects the triggering event: sets the mode bit
  Predicate satisfaction{};           ///< optional: the goal is achieved, clear the mode bit now
  TimeNs monostable_ns = kSecond_ns;  ///< preset time of the retriggerable monostable
  Trigger trigger = Trigger::Level;
};

/// One module, declared. The gate is open when the applicability predicate (if any) holds and
/// the mode bit (if there is a mode memory) is set; a module with neither is always applicable.
struct ModuleDef {
  std::string name{};                    ///< as the report spells it: "GRAB"
  std::string board{};                   ///< the board that hosts it
  std::vector<std::string> inputs{};     ///< wires it reads
  std::vector<OutputPortDef> outputs{};  ///< at least one
  Predicate applicable{};                ///< optional
  std::optional<ModeMemoryDef> mode{};   ///< event-triggered modules only
  std::vector<TimerDef> timers{};        ///< updated first on every run, in order
  /// After its gate closes, the module stays off and ignores its initiation predicate for this
  /// long ("a short refractory period", ENGARDE, 3.5). 0 = none.
  TimeNs refractory_ns = 0;
  TransferFunction transfer{};
};

/// A module's run-time state: its mode memory, its refractory timer and whether it is active.
class Module {
 public:
  /// `def` must outlive the Module. Throws std::invalid_argument if it has no transfer function,
  /// a mode memory without an initiation predicate or with a monostable time that is not
  /// positive, or a negative refractory period.
  explicit Module(const ModuleDef& def);

  /// Runs the module once at `now_ns` (its board is due): updates its timers, then the mode
  /// memory from the predicates, then, if the gate is open, runs the transfer function into `out`.
  /// Returns whether the module is active (its gate open). On one run the satisfaction predicate
  /// acts after the initiation predicate, so a satisfied goal wins over a trigger.
  bool run(TimeNs now_ns, const InputPorts& in, OutputPorts& out);

  /// Back to the power-on state: mode bit and timers clear, no refractory period, inactive.
  void reset();

  /// Whether the gate was open on the last run.
  bool active() const { return active_; }

 private:
  /// One TimerDef's state.
  struct TimerState {
    std::optional<Monostable> monostable{};  ///< kind Monostable
    std::optional<TimeNs> held_since_ns{};   ///< kind Delay: since when the input has held
    bool input_was = false;                  ///< the input on the previous run (edges)
  };

  /// Whether timer `t` is set at `now_ns`.
  bool timerSet(std::size_t t, TimeNs now_ns) const;

  const ModuleDef* def_;
  std::vector<TimerState> timers_;  ///< per def_->timers
  std::optional<Monostable> mode_;
  std::optional<Monostable> refractory_;  ///< set while the refractory period runs
  bool initiation_was_ = false;           ///< the initiation predicate on the previous run (edges)
  bool active_ = false;
};

}  // namespace herbert::controller
