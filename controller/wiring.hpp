#pragma once
// The wiring is data (report 2.1-2.3, figures 2-1 and 3-6): a WiringDef declares the levels of
// competence, the boards that host modules, the sensor wires, the modules, the arbitration nodes
// and which final wire drives which actuator resource. compile() checks it and resolves names
// into ids once (compiled_wiring.hpp); a Colony runs it; wiring_print.hpp prints it.
//
// Wires are named, not declared: a sensor declares its wire, port "p" of module "M" drives the
// wire "M.p", and every node declares its output wire(s). Each wire has exactly one writer and
// any number of readers (Herbert's inputs came "from paired jacks to allow for the daisy-chaining
// of signals", 2.3).

#include <string>
#include <string_view>
#include <vector>

#include "controller/module.hpp"
#include "controller/time.hpp"
#include "controller/value.hpp"

namespace herbert::controller {

/// A level of competence: a group of boards that can be switched off together (2.3, 3.3).
struct LevelDef {
  std::string name{};  ///< "Grip"
};

/// A processor board: it hosts a few modules and runs them on its own clock (2.3).
struct BoardDef {
  std::string name{};   ///< "grip"
  std::string level{};  ///< the level it belongs to
  TimeNs nominal_period_ns = kPacketPeriod_ns;
};

/// A sensor reading that enters the colony as packets on a wire.
struct SensorDef {
  std::string wire{};  ///< "finger_beam"
  ValueType type = ValueType::Bool;
  TimeNs stale_ns = kCommandStale_ns;  ///< set to a little over the sensor's sample period
};

/// Suppressor node (figure 2-2): `dominant` replaces `inferior` on `output`; same value type.
struct SuppressorDef {
  std::string output{};
  std::string inferior{};
  std::string dominant{};
  TimeNs hold_ns = kNodeHold_ns;  ///< stays switched this long after the last dominant packet
};

/// Inhibitor node (figure 2-2): a packet on `dominant` (any type) blocks `inferior` on `output`.
struct InhibitorDef {
  std::string output{};
  std::string inferior{};
  std::string dominant{};
  TimeNs hold_ns = kNodeHold_ns;  ///< stays blocked this long after the last dominant packet
};

/// Where a bundle splits into its component wires (figure 3-6), so that a suppressor can act on
/// one wire only (3.3). Each bundle packet becomes one bool packet on each component wire, with
/// the same sender.
struct SplitDef {
  std::string bundle{};  ///< a Fingers or Rotation wire
  std::string first{};   ///< open (fingers) or left (rotation)
  std::string second{};  ///< close (fingers) or right (rotation)
};

/// The actuator resources of body::ActuatorCommands (3.6: translation and rotation are
/// independent resources).
enum class Resource : std::uint8_t { Translate, Rotate, Arm, Fingers };
inline constexpr int kResourceCount = 4;
std::string_view toString(Resource resource);  ///< "translate", "rotate", "arm", "fingers"

/// Which final wire(s) drive a resource. Translate: one BaseDrive wire. Arm: one ArmDirection
/// wire. Fingers: one Fingers wire, or two bool wires (open, close). Rotate: one Rotation wire,
/// or two bool wires (left, right). A resource without a valid packet takes the default of
/// body::ActuatorCommands (hold, stop, fingers don't care).
struct DriveDef {
  Resource resource = Resource::Translate;
  std::vector<std::string> wires{};
};

/// A whole colony, declared. Declaration order is evaluation order wherever order matters.
struct WiringDef {
  std::string name{};  ///< "hand"
  std::vector<LevelDef> levels{};
  std::vector<BoardDef> boards{};
  std::vector<SensorDef> sensors{};
  std::vector<ModuleDef> modules{};
  std::vector<SuppressorDef> suppressors{};
  std::vector<InhibitorDef> inhibitors{};
  std::vector<SplitDef> splits{};
  std::vector<DriveDef> drives{};
  double max_clock_skew = kMaxClockSkew;  ///< each board's period is nominal * (1 +/- this)
};

/// Declares the suppressor chain of one actuator resource (figure 3-6), `modules` lowest priority
/// first: the wire of port `port` of modules[0] is suppressed by that of modules[1] on the wire
/// "<prefix>.<modules[1] in lower case>", which is suppressed by modules[2]'s on the next, and so
/// on. Returns the chain's last wire (modules[0]'s port wire if it is alone). Throws
/// std::invalid_argument for an empty chain.
std::string addSuppressorChain(WiringDef& wiring, std::string_view prefix, std::string_view port,
                               const std::vector<std::string>& modules);

}  // namespace herbert::controller
