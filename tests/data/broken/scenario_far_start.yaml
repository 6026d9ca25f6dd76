# Broken on purpose for tests/sim and tests/cli: a start 10 km from the origin on line 5.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [10000, 0], heading_deg: 0}
duration_s: 5
