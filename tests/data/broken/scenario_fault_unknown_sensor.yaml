# Broken on purpose for tests/cli: a fault names a sensor the robot has not (ir_top_14: the top ring is 00..13; line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  sensors:
    - {sensor: ir_top_14, fault: dead}
