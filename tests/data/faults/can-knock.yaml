# The bench can knocked over at 1 s: the can_fallen criterion ends the trial as a failure.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: can-knock
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
faults:
  cans:
    - {can: bench_can, at_s: 1}
