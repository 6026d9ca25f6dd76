#pragma once
// A divergence check run after every step: NaN or infinite state, or velocities no part of an
// office robot can reach, ends the trial as a physics error that names the body and the time.

#include <optional>
#include <string>
#include <vector>

class btMultiBody;
class btRigidBody;

namespace herbert {

/// Beyond these the simulation has exploded: the fastest real motion is a can falling off a
/// bench (about 4 m/s) or a jaw snapping shut.
inline constexpr double kMaxSaneSpeed_mps = 20.0;
inline constexpr double kMaxSaneSpin_radps = 200.0;

/// Names the first diverged part of the robot ("link 'forearm': ..."), or nothing if healthy.
std::optional<std::string> checkMultiBody(const btMultiBody& body, const std::vector<std::string>& link_names);
/// Same for a free rigid body such as a can.
std::optional<std::string> checkRigidBody(const btRigidBody& body, const std::string& name);

}  // namespace herbert
