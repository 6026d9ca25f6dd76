# Broken on purpose for tests/cli: the colony has no level "Wander" (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
controller:
  kind: colony
  levels_off: [Seek, Wander]
