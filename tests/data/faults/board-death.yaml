# Boards dying mid-run: seek for good at 1 s, park from 2 s to 3 s.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: board-death
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
faults:
  boards:
    - {board: seek, from_s: 1}
    - {board: park, from_s: 2, until_s: 3}
