# As bump.yaml, but the bench may be touched: the trial runs its full duration.
name: judge-bump-allowed
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.3], heading_deg: 90}
duration_s: 8
failure:
  - collision: {except: [bench_1]}
script:
  - {at_s: 0.0, translate: increase}
