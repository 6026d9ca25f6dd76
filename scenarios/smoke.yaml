# A scenario file: what `herbert run` runs and `herbert check` checks. The full schema, also in
# scenarios/README.md (sim/scenario_def.cpp reads it; unknown keys are errors):
#
#   name: smoke                     letters, digits, _ - . ; names results/<name>
#   world: ../worlds/lab.yaml       world file, relative to this file
#   robot: ../models/herbert.urdf   robot URDF, relative to this file
#   start:                          where the robot's centre starts, either fixed:
#     at_m: [x, y]
#     heading_deg: h                  (degrees counter-clockwise from +x, -360..360)
#                                   or drawn uniformly from the trial's "placements" stream:
#     region: {min_m: [x, y], max_m: [x, y]}
#     heading_deg: [lo, hi]           (either form of heading goes with either form of position)
#   duration_s: 20                  simulated seconds before the trial times out
#   physics: {rate_hz: 240}         optional, fixed physics step rate, 30..2000 Hz
#   trace: {rate_hz: 20}            optional, recorder rate, at most the physics rate
#   seed: 1                         optional, default trial seed (herbert run --seed overrides)
#   stop_on_success: true           optional, end as soon as every success criterion holds
#   success:                        optional, all must hold; none = success if it runs to the end
#     - can_held: {min_lift_m: 0.05}          a can off its support, between the jaws
#     - can_in_area: {min_m: [..], max_m: [..]}  a can upright inside; {} = the world's home area
#     - robot_in_area: {min_m: [..], max_m: [..]}  the robot's centre inside; {} = home area
#   failure:                        optional, any one ends the trial as a failure
#     - can_fallen: {tilt_deg: 45}            a can tilted more than this from upright
#   script:                         optional, timed body-interface commands, at_s non-decreasing
#     - {at_s: 0, translate: increase, rotate: hold, arm: out, fingers: open}
#         translate, rotate: increase | decrease | hold    (rotate increase = turn left)
#         arm: stop | up | down | out | in | out_up | out_down | in_up | in_down
#              | out_slightly_down | down_slightly_out
#         fingers: open | close | hold (both wires) | none (neither wire)
#       each step sets at least one command; the others keep their latched value.
#   faults:                         optional, injected faults, each from from_s (0) until until_s
#     sensors:                        on/off sensors by URDF frame name, or wrist_switch
#       - {sensor: ir_bottom_03, fault: dead}   IRs: dead | stuck_on | stuck_off | noisy
#       - {sensor: ir_top_05, fault: noisy, false_positive: 0.1, false_negative: 0.2}
#       - {sensor: tip_switch_left_front, fault: stuck_closed}   switches: stuck_closed | stuck_open
#     compass: {offset_deg: 30}       the heading reads this much clockwise of the truth
#     wires:                          colony wires: packets lost or garbled (probabilities)
#       - {wire: ir_rings, drop: 0.5, corrupt: 0.1, from_s: 5, until_s: 10}
#     boards:                         a board dies at from_s and comes back at until_s
#       - {board: avoid, from_s: 20}
#     cans:                           a can of the world knocked over onto its side
#       - {can: can_1, at_s: 3, toward_deg: 90}
#   experiment:                     optional, for herbert batch and herbert report
#     trials: 40                      the default batch size
#     report: {rate: 0.9, trials: 40, source: "report 3.4"}   the report's figure, or
#     baseline: {successes: 17, trials: 20}                   a measured one (not both)
#     min_rate_for_regression: 0.8    herbert batch exits 3 below this rate
#
# This one (worlds/lab.yaml: a bench 0.75 m high whose south edge is at y = 1.2, one can on it
# at (0, 1.35)): drive 0.2 m up to the bench so the can sits at the arm's workspace centre
# (0.737 m from the robot's axis), turn a little left and back, lift the hand over the bench
# edge, reach out above the can, lower the open jaws round it, grasp and lift.
name: smoke
world: ../worlds/lab.yaml
robot: ../models/herbert.urdf
start:
  at_m: [0.0, 0.4]
  heading_deg: 90
duration_s: 40
physics: {rate_hz: 240}
trace: {rate_hz: 20}
seed: 1
stop_on_success: true
success:
  - can_held: {min_lift_m: 0.03}
failure:
  - can_fallen: {tilt_deg: 45}
script:
  - {at_s: 0.0, translate: increase}
  - {at_s: 0.8, translate: hold}
  - {at_s: 1.0, rotate: increase}
  - {at_s: 1.6, rotate: hold}
  - {at_s: 2.0, rotate: decrease}
  - {at_s: 2.6, rotate: hold}
  - {at_s: 3.0, fingers: open}
  - {at_s: 7.8, arm: out_up}
  - {at_s: 9.8, arm: out}
  - {at_s: 20.5, arm: down}
  - {at_s: 23.4, arm: stop, fingers: close}
  - {at_s: 24.6, arm: up, fingers: hold}
