# Broken on purpose for tests/cli: a baseline of 12 successes in 10 trials (line 8).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
experiment:
  baseline: {successes: 12, trials: 10}
