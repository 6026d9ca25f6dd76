# Broken on purpose for tests/cli: a NaN duration on line 6.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: .nan
