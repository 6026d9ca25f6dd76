# Closed loop, navigation only (issue 5): Herbert starts in the office corridor beside its south
# wall, facing east along it. With Stall, Avoid and Thigmo on (and the hand's levels, which only
# hold the fingers) and everything else off, he must make his way along the corridor for 20 s
# without touching anything.
name: colony-wall-follow
world: ../../../worlds/office.yaml
robot: ../../../models/herbert.urdf
start:
  at_m: [0.8, 4.45]
  heading_deg: 0
duration_s: 20
controller:
  kind: colony
  levels_off: [Local, Skim, Park, Path, Swivel, Seek, Lock, Strategic]
