# The default office job (office.yaml) with faults injected (the `faults:` block of
# scenarios/README.md): a noisy bottom IR and a top IR stuck on at the back, the left front tip
# switch stuck closed for ten seconds, a compass 20 degrees off, a fifth of the IR rings' packets
# lost, the avoid board dead from 30 s to 60 s, and one of the two cans drawn on the bench knocked
# over at 15 s. The trial must still end with a recorded outcome, whatever the faults do to it.
name: faults-example
world: ../worlds/office.yaml
robot: ../models/herbert.urdf
start:
  at_m: [2.2, 9.4]
  heading_deg: 90
duration_s: 120
seed: 1
success:
  - can_held: {min_lift_m: 0.05}
faults:
  sensors:
    - {sensor: ir_bottom_08, fault: noisy, false_positive: 0.05, false_negative: 0.2}
    - {sensor: ir_top_07, fault: stuck_on}
    - {sensor: tip_switch_left_front, fault: stuck_closed, from_s: 40, until_s: 50}
  compass: {offset_deg: 20}
  wires:
    - {wire: ir_rings, drop: 0.2}
  boards:
    - {board: avoid, from_s: 30, until_s: 60}
  cans:
    - {can: bench_drawn_1, at_s: 15, toward_deg: 180}
