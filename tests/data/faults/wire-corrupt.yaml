# Every sensor wire garbled, every packet: the colony acts on noise of every type, and must not crash.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: wire-corrupt
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 5
success:
  - can_held: {min_lift_m: 0.05}
faults:
  wires:
    - {wire: finger_beam, corrupt: 1}
    - {wire: tip_switch, corrupt: 1}
    - {wire: wrist_switch, corrupt: 1}
    - {wire: hand_ir_left, corrupt: 1}
    - {wire: hand_ir_right, corrupt: 1}
    - {wire: force_lo, corrupt: 1}
    - {wire: force_hi, corrupt: 1}
    - {wire: abs_force_hi, corrupt: 1}
    - {wire: hand_position, corrupt: 1}
    - {wire: finger_separation, corrupt: 1}
    - {wire: arm_still, corrupt: 1}
    - {wire: ir_rings, corrupt: 1}
    - {wire: stalled, corrupt: 1}
    - {wire: base_motion, corrupt: 1}
    - {wire: compass, corrupt: 1}
    - {wire: can_sighting, corrupt: 1}
