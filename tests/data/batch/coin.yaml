# A cheap batch scenario for tests/batch: no commands, so the robot stands where its start was
# drawn (anywhere in the lab's south half, from the trial's "placements" stream), and the trial
# succeeds at once when that is in the west 60% of the region (x <= 0.2), else times out after
# 0.5 s. So outcomes differ from seed to seed, and each trial costs a world load and 120 steps.
name: coin
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [-1.0, -1.5], max_m: [1.0, -0.5]}
  heading_deg: [-180, 180]
duration_s: 0.5
seed: 100
controller: {kind: script}
success:
  - robot_in_area: {min_m: [-1.0, -1.5], max_m: [0.2, -0.5]}
experiment:
  trials: 6
  report: {rate: 0.6, trials: 10, source: "tests/data/batch/coin.yaml: the area's share of the region"}
