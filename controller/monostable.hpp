#pragma once
// The retriggerable monostable (report 2.1, figure 2-4): "when its input goes high this unit
// remembers one bit of information. However, if its input has been low for a preset length of
// time, it automatically resets itself." Each trigger restarts the preset time; a direct clear
// (a module's satisfaction predicate) resets it early. It is "safe" state (2.2): it always
// forgets. Modules use it as their mode memory; suppressor and inhibitor nodes use it to stay
// switched for their time constant after the last dominant packet.

#include "controller/time.hpp"

namespace herbert::controller {

class Monostable {
 public:
  /// `preset_ns` > 0: the bit stays set for this long after the last trigger.
  explicit Monostable(TimeNs preset_ns);

  /// Sets the bit until `now_ns + preset`, extending a pulse already running (retrigger).
  void trigger(TimeNs now_ns);

  /// Resets the bit at once.
  void clear() { set_ = false; }

  /// Whether the bit is set at `now_ns`: triggered less than the preset time ago and not cleared.
  bool isSet(TimeNs now_ns) const { return set_ && now_ns < until_ns_; }

  TimeNs presetNs() const { return preset_ns_; }

 private:
  TimeNs preset_ns_;
  bool set_ = false;
  TimeNs until_ns_ = 0;
};

}  // namespace herbert::controller
