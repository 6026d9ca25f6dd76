# Broken on purpose for tests/cli: a negative sensor range on line 7.
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
sensors: {ir_bottom_range_m: -0.6}
