# Closed loop, Grip only (issue 5): a can stands between the parked hand's open jaws
# (grip-world.yaml); GRAB must close them on it. Ends after 5 s.
name: colony-grip
world: grip-world.yaml
robot: ../../../models/herbert.urdf
start:
  at_m: [0.0, 0.0]
  heading_deg: 90
duration_s: 5
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
  levels_off: [Cradle, Local, Skim, Park, Path, Swivel, Seek, Lock, Stall, Avoid, Thigmo, Strategic]
