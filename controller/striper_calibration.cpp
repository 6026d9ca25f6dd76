#include "controller/striper_calibration.hpp"

namespace herbert::controller {

// Measured by sensors::calibrateWorkspace on models/herbert.urdf (tests/colony checks it still
// is). Rows {far 0, near 255} are deflections whose sheet misses the workspace.
StriperCalibration herbertStriperCalibration() {
  return {.workspace_x = 206,
          .approach = {{
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {255, 255},
      {121, 255},
      {114, 255},
      {107, 255},
      {100, 255},
      {93, 255},
      {85, 255},
      {78, 255},
      {70, 255},
      {62, 255},
      {53, 77},
      {45, 67},
      {36, 57},
      {26, 47},
      {16, 36},
      {6, 24},
      {0, 12},
      {0, 0},
      {0, 255},
      {0, 255},
          }}};
}

}  // namespace herbert::controller
