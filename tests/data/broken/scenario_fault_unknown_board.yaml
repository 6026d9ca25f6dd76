# Broken on purpose for tests/cli: a dying board the colony has not (TAIL is a module of the seek board; line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  boards:
    - {board: tail, from_s: 2}
