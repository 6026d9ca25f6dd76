# Broken on purpose for tests/sim and tests/cli: a trace rate of 0 Hz on line 7.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
trace: {rate_hz: 0}
