# Broken on purpose for tests/cli: no wire "ir_ring" (the sensor wire is ir_rings; line 8).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
controller:
  failed_wires: [ir_ring]
