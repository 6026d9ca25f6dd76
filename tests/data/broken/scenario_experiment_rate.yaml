# Broken on purpose for tests/cli: a report rate of 90 is a percentage, not a rate in 0..1 (line 9).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
experiment:
  report:
    rate: 90
    trials: 40
    source: "report 3.4, swivel"
