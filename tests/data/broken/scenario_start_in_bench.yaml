# Broken on purpose for tests/sim: a fixed start (line 5) inside the lab's bench.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 1.5], heading_deg: 90}
duration_s: 5
