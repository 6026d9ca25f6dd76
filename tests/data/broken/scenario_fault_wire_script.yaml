# Broken on purpose for tests/cli: line noise needs the colony's wires; a script has none (line 10).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
controller: {kind: script}
faults:
  wires:
    - {wire: ir_rings, drop: 0.5}
