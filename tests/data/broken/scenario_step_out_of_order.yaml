# Broken on purpose for tests/cli: a script step earlier than the one before, on line 10.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
script:
  - {at_s: 1.0, translate: increase}
  - {at_s: 2.0, translate: hold}
  - {at_s: 1.5, arm: up}
