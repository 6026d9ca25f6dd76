# Broken on purpose for tests/sim and tests/cli: an IR range override of 0 m on line 8.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
sensors:
  ir_top_range_m: 0
