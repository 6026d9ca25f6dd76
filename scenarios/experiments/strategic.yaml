# Strategic navigation (report 5.2 to 5.4, figures 5-12 to 5-14) in worlds/office.yaml: rooms
# joined by doors off a corridor, home (the mail room) to the south. Herbert starts in the east
# room and, with every level on but nothing to fetch, must find his way home by the compass and
# the doors (Strategic: a door oriented like the home door is one to go through). Success: his
# centre in the home area.
name: strategic
world: ../../worlds/office.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [11.5, 7.0], max_m: [13.5, 9.0]}
  heading_deg: [0, 360]
duration_s: 600
seed: 6000
success:
  - robot_in_area: {}
controller:
  kind: colony
experiment:
  trials: 5
