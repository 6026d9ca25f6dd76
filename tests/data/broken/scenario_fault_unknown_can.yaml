# Broken on purpose for tests/cli: knocks over a can the world has not (the lab's is can_1; line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
faults:
  cans:
    - {can: can_2, at_s: 1}
