# The arm experiment (report 3.7, figures 3-14 to 3-16), barrier environment: Herbert stands before
# the lab bench with a can in his arm's workspace (worlds/experiments/arm-barrier.yaml draws it per
# trial). The base levels are off, as in the report's arm runs, so the base stays put; the arm's
# levels (Local, Skim, Park, Path, with Grip and Cradle) must deploy it, find the surface and the
# can and grasp it. Success: a reliable grasp, the can held 5 cm up; a fallen can fails. The
# report: 90% of 30 runs over the three environments, a complete run about 2 minutes.
name: arm-barrier
world: ../../worlds/experiments/arm-barrier.yaml
robot: ../../models/herbert.urdf
start:
  at_m: [0.0, 0.70]
  heading_deg: 90
duration_s: 180
seed: 1000
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
  levels_off: [Swivel, Seek, Lock, Stall, Avoid, Thigmo, Strategic]
experiment:
  trials: 10
  report: {rate: 0.9, trials: 30, source: "report 3.7: 90% of 30 trials over the three arm environments"}
