# Broken on purpose for tests/cli: the flow list opened on line 7 is never closed (yaml-cpp notices on line 8).
name: broken
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
success: [can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
