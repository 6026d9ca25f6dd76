# The base drives 0.8 s north from 0.4 m, turns a little left and back, and rests with the lab's
# can (0, 1.35) in the arm's grab zone (scenarios/smoke.yaml's opening moves).
name: judge-grab-zone
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.4], heading_deg: 90}
duration_s: 10
success:
  - can_in_grab_zone: {still_s: 2}
script:
  - {at_s: 0.0, translate: increase}
  - {at_s: 0.8, translate: hold}
  - {at_s: 1.0, rotate: increase}
  - {at_s: 1.6, rotate: hold}
  - {at_s: 2.0, rotate: decrease}
  - {at_s: 2.6, rotate: hold}
