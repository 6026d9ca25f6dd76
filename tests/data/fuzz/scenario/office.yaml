# The default office scenario (the README's first command): Herbert's whole colony (controller/,
# all 41 behaviors on their 13 boards) in worlds/office.yaml, standing in the west room 0.90 m
# from the can on the lab bench (top 0.75 m high, south edge at y = 10.075, can at (2.2, 10.3)),
# facing it. Nothing is scripted: the striper's LOVP reports bring him into reach (STARE, ALIGN,
# APPROACH), the arm deploys and explores the bench top (Park, Skim, Local), and Grip should
# grasp the can. The schema is in scenarios/README.md.
name: office
world: ../worlds/office.yaml
robot: ../models/herbert.urdf
start:
  at_m: [2.2, 9.4]
  heading_deg: 90
duration_s: 120
seed: 1
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
