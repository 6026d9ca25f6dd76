# The arm experiment's table set-up (report 3.7, figure 3-14) with every level of competence on,
# as the collection task grasps a can: the base's Seek level must first aim Herbert at the can
# (ALIGN) and bring it into the workspace (APPROACH), Lock must hold the arm until the base has
# finished (TUCK) and then the base while the arm is out (POINT), and the arm must grasp. Same
# world, start and success as arm-table.yaml. The report gives no rate for this combination; the
# baseline is the measured 6 of 10 (seeds 1000..1009).
name: arm-table-colony
world: ../../worlds/experiments/arm-table.yaml
robot: ../../models/herbert.urdf
start:
  at_m: [0.0, 0.70]
  heading_deg: 90
duration_s: 180
seed: 1000
success:
  - can_held: {min_lift_m: 0.05}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
experiment:
  trials: 10
  baseline: {successes: 6, trials: 10}
