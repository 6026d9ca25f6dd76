# The hand's switches and beams stuck: a tip and the wrist closed, the finger beam broken, the crossed IRs noisy.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: hand-faults
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
faults:
  sensors:
    - {sensor: tip_switch_left_front, fault: stuck_closed, from_s: 1}
    - {sensor: wrist_switch, fault: stuck_closed, from_s: 2, until_s: 3}
    - {sensor: finger_beam, fault: stuck_on}
    - {sensor: hand_ir_left, fault: noisy, false_positive: 0.3}
    - {sensor: hand_ir_right, fault: stuck_on}
