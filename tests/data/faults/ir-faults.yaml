# Ring IRs dead, stuck on and off, and noisy, from 1 s.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: ir-faults
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
faults:
  sensors:
    - {sensor: ir_bottom_00, fault: dead, from_s: 1}
    - {sensor: ir_bottom_15, fault: stuck_on, from_s: 1}
    - {sensor: ir_top_00, fault: stuck_off}
    - {sensor: ir_bottom_04, fault: noisy, false_positive: 0.5, false_negative: 0.5}
    - {sensor: ir_top_10, fault: noisy, false_positive: 1}
