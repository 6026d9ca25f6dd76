# The compass 30 degrees off.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: compass-offset
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
faults:
  compass: {offset_deg: 30}
