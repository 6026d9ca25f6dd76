# The soak's short form (tests/soak): the collection task's set-up (scenarios/experiments/collect.yaml:
# worlds/office.yaml, Herbert starting at home, the whole colony with the striper) cut to 8 s a
# trial, so that a few trials in one process show whether anything leaks from trial to trial.
name: short-collect
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [6.6, 0.30], max_m: [7.4, 0.40]}
  heading_deg: [80, 100]
duration_s: 8
seed: 7000
success:
  - can_in_area: {}
controller:
  kind: colony
