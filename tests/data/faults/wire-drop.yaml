# Every packet lost on the rings, the compass and the LOVP chain's can sightings.
# A short colony trial in the office (scenarios/office.yaml's start), run by tests/faults/fault_run_test.cpp:
# it must end cleanly with a recorded outcome.
name: wire-drop
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [2.2, 9.4], heading_deg: 90}
duration_s: 4
success:
  - can_held: {min_lift_m: 0.05}
faults:
  wires:
    - {wire: ir_rings, drop: 1}
    - {wire: compass, drop: 1}
    - {wire: can_sighting, drop: 1, from_s: 1}
