# Broken on purpose for tests/cli: a path spread of 300 is in centimetres, not metres (line 8).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
experiment:
  path_spread_m: 300
