# Closed loop, Seek only: Herbert stands 0.84 m from a can on the bench, heading 8 degrees left of
# it, so ALIGN turns him right in brief pulses, one per scan (4.3). Nothing else drives the base.
name: colony-align
world: ../../../worlds/experiments/swivel.yaml
robot: ../../../models/herbert.urdf
start:
  at_m: [0.0, 0.60]
  heading_deg: 98
duration_s: 8
controller:
  kind: colony
  levels_off: [Local, Skim, Park, Path, Swivel, Lock, Stall, Avoid, Thigmo, Strategic]
