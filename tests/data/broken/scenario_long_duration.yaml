# Broken on purpose for tests/sim and tests/cli: a trial of a simulated year on line 6.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 31536000
