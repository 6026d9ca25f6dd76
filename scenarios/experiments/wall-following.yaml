# The wall-following experiment (report 5.4, figure 5-15) on worlds/experiments/wall-course.yaml:
# Herbert starts beside the line of boxes, about 0.3 m off its west face, facing north along it,
# and must go round its end (a U-turn), through the concave corners and along the narrowing
# corridor to its west end, touching nothing. He starts beside something because LIMBO holds the
# base wherever the front half of the ring sees nothing (5.2): from open floor he never moves.
# Only the navigation levels below Strategic (Stall, Avoid, Thigmo) drive the base; the arm
# stays parked. The report: 5 runs, near-identical paths, no box hit, no backing up.
name: wall-following
world: ../../worlds/experiments/wall-course.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [2.20, 0.45], max_m: [2.30, 0.55]}
  heading_deg: [85, 95]
duration_s: 300
seed: 4000
success:
  - robot_in_area: {min_m: [0.1, 4.1], max_m: [1.5, 4.9]}
failure:
  - collision: {}
controller:
  kind: colony
  levels_off: [Local, Skim, Park, Path, Swivel, Seek, Lock, Strategic]
experiment:
  trials: 5
  report: {rate: 1.0, trials: 5, source: "report 5.4, figure 5-15: 5 runs, no box hit"}
  # Figure 5-15's runs are "near-identical"; the report gives no number. Chosen: every two
  # successful runs' base paths within 0.3 m (about a foot, the top ring's reach) of each other.
  path_spread_m: 0.3
