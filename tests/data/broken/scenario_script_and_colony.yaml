# Broken on purpose for tests/cli: a script and the colony cannot both drive (reported at the script, line 10).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
controller:
  kind: colony
script:
  - {at_s: 0.0, translate: increase}
