# Broken on purpose for tests/sim and tests/cli: physics stepped at 10 Hz on line 7.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
physics: {rate_hz: 10}
