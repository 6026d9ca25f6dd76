# Closed loop, arm levels only (issue 5): Herbert stands before the lab bench with the can in
# his arm's workspace (0.65 m from his axis, 0.42 m beyond the front edge; the workspace spans
# 13.75" to 26.25" beyond it, 3.5). With the base levels off the base stays put; Local, Skim,
# Park and Path must deploy the arm, find the bench top, skim along it, and Grip must grasp the
# can.
name: colony-arm-bench
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  at_m: [0.0, 0.70]
  heading_deg: 90
duration_s: 90
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
  levels_off: [Swivel, Seek, Lock, Stall, Avoid, Thigmo, Strategic]
