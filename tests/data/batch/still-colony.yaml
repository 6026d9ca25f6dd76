# The colony, for `herbert ablate` in tests/batch: 0.2 s in the lab with no success criterion,
# so every trial that runs to its end succeeds, with or without any one board.
name: still-colony
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, -1.0], heading_deg: 90}
duration_s: 0.2
