# Broken on purpose for tests/cli: a start region whose corners are swapped, on line 6.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [1, 1], max_m: [-1, -1]}
  heading_deg: 0
duration_s: 5
