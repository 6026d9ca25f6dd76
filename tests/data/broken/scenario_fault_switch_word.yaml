# Broken on purpose for tests/cli: a tip switch sticks closed or open, not on (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  sensors:
    - {sensor: tip_switch_left_back, fault: stuck_on}
