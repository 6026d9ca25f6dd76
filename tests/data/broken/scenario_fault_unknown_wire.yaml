# Broken on purpose for tests/cli: line noise on a wire the colony has not (the sensor wire is ir_rings; line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  wires:
    - {wire: ir_ring, drop: 0.5}
