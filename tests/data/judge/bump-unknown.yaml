# As bump.yaml, excepting an object the world lacks: an input error naming the line.
name: judge-bump-unknown
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.3], heading_deg: 90}
duration_s: 8
failure:
  - collision: {except: [no_such_bench]}
script:
  - {at_s: 0.0, translate: increase}
