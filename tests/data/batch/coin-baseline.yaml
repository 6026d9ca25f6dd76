# coin.yaml with a measured baseline instead of the report's figure, and another seed, for the
# report's baseline column (tests/batch). 
name: coin-baseline
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [-1.0, -1.5], max_m: [1.0, -0.5]}
  heading_deg: [-180, 180]
duration_s: 0.5
seed: 7
controller: {kind: script}
success:
  - robot_in_area: {min_m: [-1.0, -1.5], max_m: [0.2, -0.5]}
experiment:
  baseline: {successes: 1, trials: 100}
