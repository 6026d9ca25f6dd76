# The judge's "set down" (sim/trial_judge.hpp): the can stands upright on its post between the
# parked hand's jaws, inside the area, while Grip closes them on it. A can in the hand is not a
# can set down, so the area never holds one.
name: judge-can-in-hand
world: ../colony/grip-world.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.0], heading_deg: 90}
duration_s: 3
success:
  - can_in_area: {min_m: [-0.2, 0.1], max_m: [0.2, 0.5]}
controller:
  kind: colony
  levels_off: [Cradle, Local, Skim, Park, Path, Swivel, Seek, Lock, Stall, Avoid, Thigmo, Strategic]
