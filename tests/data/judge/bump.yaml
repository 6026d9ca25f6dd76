# The base drives north from 0.3 m into the lab bench (south edge y = 1.2): its front edge meets
# the bench top's edge at 1.2 - 0.23 = 0.97 m, about 3 s in at 0.25 m/s.
name: judge-bump
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.3], heading_deg: 90}
duration_s: 8
failure:
  - collision: {}
script:
  - {at_s: 0.0, translate: increase}
