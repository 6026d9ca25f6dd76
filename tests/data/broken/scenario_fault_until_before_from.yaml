# Broken on purpose for tests/cli: a fault that would end before it begins (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  sensors:
    - {sensor: ir_bottom_02, fault: dead, from_s: 4, until_s: 2}
