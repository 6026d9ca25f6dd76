# The whole task (report 1, 5.3) in worlds/office.yaml: Herbert starts at home (the mail room's
# home area), wanders the office following walls, spots a can with the striper, centres it,
# grasps it, brings it home by retracing his path and puts it down. Success: a can standing
# upright in the home area. The report gives no rate for this; the regression baseline is
# measured.
name: collect
world: ../../worlds/office.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [6.6, 0.30], max_m: [7.4, 0.40]}
  heading_deg: [80, 100]
duration_s: 900
seed: 7000
success:
  - can_in_area: {}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
experiment:
  trials: 10
