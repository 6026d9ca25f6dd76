# Broken on purpose for tests/cli: a fault list names a sensor the robot has not (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
sensor_faults:
  dead:
    - ir_bottom_16
