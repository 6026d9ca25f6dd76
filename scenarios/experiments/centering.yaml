# The visual centering experiment (report 4.4, figure 4-19): a can on the lab bench at various
# bearings and ranges in front of Herbert (his start is drawn per trial: 0.9 to 1.3 m from the
# can, up to 20 degrees either side of it). Only the vision levels drive the base (Seek: ALIGN,
# APPROACH, STARE; Lock); the arm stays parked. Success: when the base, having moved, comes to
# rest, the can's centre lies in the arm's 3" x 12" grab zone. The report: 70% of 10 trials,
# the errors mostly over-rotation.
name: centering
world: ../../worlds/experiments/swivel.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [-0.25, 0.15], max_m: [0.25, 0.45]}
  heading_deg: [75, 105]
duration_s: 90
seed: 3000
success:
  - can_in_grab_zone: {still_s: 3}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
  levels_off: [Local, Skim, Path, Swivel, Stall, Avoid, Thigmo, Strategic]
experiment:
  trials: 10
  report: {rate: 0.7, trials: 10, source: "report 4.4, figure 4-19: 70% of 10 centering trials"}
