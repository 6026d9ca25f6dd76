# A small batch for tests/report: Herbert starts somewhere south of the lab bench (drawn from the
# trial's "placements" stream), drives forward for a second while his hand reaches out and up,
# then turns left. Base, fingertip and the can in his frame all move, so every batch figure has
# paths. The trial succeeds when it ends in the west half of the start region (x <= 0), so about
# half the trials fail and the report page has failed trials to film. 2 s, 480 steps a trial.
name: report-reach
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [-0.5, -0.3], max_m: [0.5, 0.2]}
  heading_deg: [80, 100]
duration_s: 2.0
seed: 7
controller: {kind: script}
stop_on_success: false
success:
  - robot_in_area: {min_m: [-1.0, -0.5], max_m: [0.0, 0.6]}
script:
  - {at_s: 0.0, translate: increase, arm: out_up, fingers: open}
  - {at_s: 1.0, translate: hold, rotate: increase}
experiment:
  trials: 4
