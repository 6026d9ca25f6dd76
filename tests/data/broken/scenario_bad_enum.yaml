# Broken on purpose for tests/cli: an arm direction that does not exist on line 10.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
script:
  - at_s: 0
    translate: increase
    arm: sideways
