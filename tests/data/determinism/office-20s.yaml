# The determinism matrix's scenario (tests/determinism): the default office trial
# (scenarios/office.yaml: the whole colony, every sensor and the striper, the base driving
# toward the can on the lab bench) cut to its first 20 s, so that every part of the loop has
# acted before the traces are compared.
name: office-20s
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start:
  region: {min_m: [2.1, 9.3], max_m: [2.3, 9.5]}
  heading_deg: [85, 95]
duration_s: 20
seed: 40
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
