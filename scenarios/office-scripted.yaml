# The office pickup by script (the colony-free reference): Herbert in worlds/office.yaml,
# facing the west room's lab bench (top 0.75 m high, south edge at y = 10.075), fetches the can
# standing at (2.2, 10.3). A timed script of
# body-interface commands does it: drive 0.25 m so the can sits in the arm's logical workspace
# (0.75 m from the robot's axis), lift the hand over the bench edge, reach out above the can,
# lower the open jaws round its top, grasp and lift. The schema is in scenarios/README.md.
name: office-scripted
world: ../worlds/office.yaml
robot: ../models/herbert.urdf
start:
  at_m: [2.2, 9.3]
  heading_deg: 90
duration_s: 45
seed: 1
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
script:
  - {at_s: 0.0, translate: increase}
  - {at_s: 1.0, translate: hold}
  - {at_s: 1.5, fingers: open}
  - {at_s: 6.3, arm: out_up}
  - {at_s: 8.3, arm: out}
  - {at_s: 19.3, arm: down}
  - {at_s: 22.2, arm: stop, fingers: close}
  - {at_s: 23.4, arm: up, fingers: hold}
