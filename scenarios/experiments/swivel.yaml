# The Swivel experiment (report 3.7): the can at the centre of the arm's workspace, displaced
# 0.5" and 1.5" left and right of the hand's line of travel. Herbert stands at one of four
# positions (drawn per trial) facing the lab bench's can (worlds/experiments/swivel.yaml: 20"
# beyond his front edge); the arm levels and Swivel (TWIST, QUENCH) are on, the other base levels
# off, so only TWIST turns the base. Success: a reliable grasp (the can held 5 cm up); a can
# knocked over fails. The report: 90% of 40 consecutive trials; the 4 failures knocked the can
# over when the hand did not rise high enough.
name: swivel
world: ../../worlds/experiments/swivel.yaml
robot: ../../models/herbert.urdf
start:
  at_m: [[-0.0381, 0.70], [-0.0127, 0.70], [0.0127, 0.70], [0.0381, 0.70]]
  heading_deg: 90
duration_s: 180
seed: 2000
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
  levels_off: [Seek, Lock, Stall, Avoid, Thigmo, Strategic]
experiment:
  trials: 40
  report: {rate: 0.9, trials: 40, source: "report 3.7: Swivel, 90% of 40 consecutive trials"}
