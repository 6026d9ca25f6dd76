# The soak's short form (tests/soak): the collection task's set-up (scenarios/experiments/collect.yaml:
# worlds/office.yaml, Herbert starting at home, the whole colony with the striper) cut to 8 s a
# trial, so that a few trials in one process show whether anything leaks from trial to trial.
name: short-collect
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [6.95, 3.65], max_m: [7.05, 3.8]}
  heading_deg: [85, 95]
duration_s: 8
seed: 7000
success:
  - can_in_area: {}
controller:
  kind: colony
