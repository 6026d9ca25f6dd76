# coin.yaml with a stated path spread (tests/batch/report_ablate_test.cpp): its robot never moves,
# so each successful trial's base path is its start point and the spread `herbert report`
# measures is the largest distance between two successful trials' starts.
name: coin-paths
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
  trials: 12
  path_spread_m: 0.5
