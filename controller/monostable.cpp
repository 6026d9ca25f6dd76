#include "controller/monostable.hpp"

#include <stdexcept>

namespace herbert::controller {

Monostable::Monostable(TimeNs preset_ns) : preset_ns_(preset_ns) {
  if (preset_ns <= 0) throw std::invalid_argument("a monostable's preset time must be positive");
}

void Monostable::trigger(TimeNs now_ns) {
  set_ = true;
  until_ns_ = now_ns + preset_ns_;
}

}  // namespace herbert::controller
