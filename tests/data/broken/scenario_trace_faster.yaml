# Broken on purpose for tests/sim and tests/cli: a trace recorded faster than the physics steps on line 8.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
physics: {rate_hz: 240}
trace: {rate_hz: 1000}
