# The colony for a control timeline in tests/report: 1.5 s in the lab, facing north across the
# open floor, with no success criterion (every trial that runs to its end succeeds). TREK drives
# the base forward from the boards' first packets on, so the translate wire has an owner.
name: report-wander
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, -1.0], heading_deg: 90}
duration_s: 1.5
