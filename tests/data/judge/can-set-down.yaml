# The judge's "set down": the lab's can stands on the bench top, clear of the parked hand,
# inside the area: a success at the first step.
name: judge-can-set-down
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0.0, 0.3], heading_deg: 90}
duration_s: 3
success:
  - can_in_area: {min_m: [-0.3, 1.1], max_m: [0.3, 1.6]}
