# Broken on purpose for tests/cli: a noisy IR's false-positive chance above 1 (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  sensors:
    - {sensor: ir_bottom_02, fault: noisy, false_positive: 1.5}
