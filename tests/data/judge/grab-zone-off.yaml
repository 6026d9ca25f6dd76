# As grab-zone.yaml, 0.1 m east: the can rests 0.1 m left of the arm's plane, outside the
# zone's 1.5" half-width.
name: judge-grab-zone-off
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.1, 0.4], heading_deg: 90}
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
