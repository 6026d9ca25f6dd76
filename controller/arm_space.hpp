#pragma once
// The 8 position predicates of figure 3-11 (report 3.5), "the only spatial knowledge the system
// uses", computed from the mutant's hand x-z (sensor wire hand_position). x is out from the
// body's front edge, z up from the floor, metres. The figure is not reproduced in the text; the
// boundaries below are read off its description and are chosen where it gives no number:
//
//   - the logical workspace is 12.5" wide by 39" high, centred 20" beyond the robot's edge, from
//     the floor up (3.1): x in [13.75", 26.25"], z in [0, 39"];
//   - AT-HOME is "the roughly 4 inch square" around the tucked parking spot, IN-YARD a looser one;
//   - ABOVE-HOME and BEYOND-HOME are half-planes through the parking spot, telling which way
//     home is; BEYOND-SPACE is past the far edge, ABOVE-SPACE above the top (near the top: the
//     hand need not reach the very edge); BEHIND-SPACE is nearer the body than the inner edge
//     ("once the hand gets to the BEHIND-SPACE line, any motion toward home is safe") and IN-SPACE
//     beyond the second, farther inner boundary.

#include "controller/behavior_constants.hpp"
#include "controller/value.hpp"

namespace herbert::controller::arm_space {

/// The parking spot, the one number behind both the controller's AT-HOME and the simulated arm's
/// start (sim/herbert_hardware.hpp reads it). "When travelling the robot folds the four links of
/// the arm against each other causing its hand to be positioned directly in front of the main
/// body" (3.5); the report gives no coordinates. Chosen for models/herbert.urdf (shoulder 1.0 m
/// up, 0.2 m out, two 0.6 m links, tips 0.136 m below the wrist): the tips 2.5" beyond the front
/// edge, so the hand's back edge clears the body by 14 mm, and 34" up, which puts the wrist level
/// with the shoulder and folds the forearm back down along the upper arm (both 86 degrees from
/// the horizontal). The elbow then stands 1.6 m up, 19 mm beyond the edge, above the striper
/// camera and beside it, and no part of the arm sticks out more than 0.13 m in front of the body
/// (the front parallelogram rod). Checked on the URDF by tests/sim/robot_body_test.cpp (the fold)
/// and tests/striper/striper_test.cpp (nothing of the arm in the camera's view or the laser's sheet).
inline constexpr HandPosition kHome{.x_m = 2.5 * behavior::kInch_m, .z_m = 34 * behavior::kInch_m};
/// AT-HOME: within 2" of the parking spot each way (the "roughly 4 inch square").
inline constexpr double kAtHomeHalf_m = 2 * behavior::kInch_m;
/// IN-YARD: chosen within 4" each way.
inline constexpr double kInYardHalf_m = 4 * behavior::kInch_m;
/// The logical workspace (3.1): a vertical plane 12.5" wide by 39" high, centred 20" beyond the
/// robot's edge, from the floor up. The one statement of these numbers: the simulated arm, the
/// striper's calibration and the plots read them from here.
inline constexpr double kWorkspaceWidth_m = 12.5 * behavior::kInch_m;
inline constexpr double kWorkspaceHeight_m = 39 * behavior::kInch_m;
inline constexpr double kWorkspaceCentreBeyondEdge_m = 20 * behavior::kInch_m;
/// Its inner and far edges and its top.
inline constexpr double kSpaceInner_m = kWorkspaceCentreBeyondEdge_m - kWorkspaceWidth_m / 2;
inline constexpr double kSpaceFar_m = kWorkspaceCentreBeyondEdge_m + kWorkspaceWidth_m / 2;
inline constexpr double kSpaceTop_m = kWorkspaceHeight_m;
/// IN-SPACE's boundary, the farther of the two inner ones: chosen 2" beyond the inner edge.
inline constexpr double kInSpace_m = kSpaceInner_m + 2 * behavior::kInch_m;
/// ABOVE-SPACE's line, "near the top of its workspace": chosen 2" below the top.
inline constexpr double kAboveSpace_m = kSpaceTop_m - 2 * behavior::kInch_m;

/// The 8 predicates of figure 3-11.
struct Predicates {
  bool at_home = false;
  bool in_yard = false;
  bool above_home = false;    ///< higher than the parking spot: home is down
  bool beyond_home = false;   ///< farther out than the parking spot: home is in
  bool beyond_space = false;  ///< past the far edge
  bool above_space = false;   ///< near the top
  bool in_space = false;      ///< beyond the farther inner boundary
  bool behind_space = false;  ///< nearer the body than the inner edge
};

Predicates predicates(HandPosition hand);

}  // namespace herbert::controller::arm_space
