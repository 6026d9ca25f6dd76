# The wall-following course of report 5.4 (figure 5-15): one 9 x 5 m hall. Herbert starts west
# of the line of boxes that juts north from the south wall, follows it round its end (a U-turn),
# meets the south wall in a concave corner, runs east along it and north along the east wall into
# the concave north-east corner, and leaves west along a corridor that narrows (a partition south
# of the north wall, its west end nearer). Box sizes and the corridor's widths (1.15 m narrowing
# to 0.85 m) are chosen.
name: wall-course
north_deg: 90

materials:
  - {name: white_paper, ir_albedo: 0.85, laser_reflectance: 0.80, specularity: 0.05, colour: [0.93, 0.92, 0.88],
     friction: 0.5}
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}
  - {name: cardboard, ir_albedo: 0.65, laser_reflectance: 0.60, specularity: 0.05, colour: [0.70, 0.55, 0.35],
     friction: 0.6}

floor_material: tile
walls: {material: white_paper, thickness_m: 0.1, height_m: 2.4}

rooms:
  - {name: hall, min_m: [0, 0], max_m: [9, 5]}

furniture:
  # The line of boxes: four cartons side by side, from the south wall 2 m north, at x = 3.
  - {name: box_1, kind: box, at_m: [3.0, 0.30], size_m: [0.45, 0.50, 0.60], material: cardboard}
  - {name: box_2, kind: box, at_m: [3.0, 0.80], size_m: [0.45, 0.50, 0.60], material: cardboard}
  - {name: box_3, kind: box, at_m: [3.0, 1.30], size_m: [0.45, 0.50, 0.60], material: cardboard}
  - {name: box_4, kind: box, at_m: [3.0, 1.80], size_m: [0.45, 0.50, 0.60], material: cardboard}
  # The narrowing corridor's south side: one partition tapering from 1.15 m off the north wall's
  # face (4.95) at its east end (x = 6.0) to 0.85 m at its west end (x = 1.2), so the corridor
  # narrows gradually, as in figure 5-15 ("as the corridor narrows, the robot migrates slowly
  # toward the centerline"): centre line from (6.0, 3.75) to (1.2, 4.05).
  - {name: partition, kind: box, at_m: [3.6, 3.90], yaw_deg: -3.58, size_m: [4.809, 0.10, 1.2], material: white_paper}

lights:
  - {name: lamp, at_m: [4.5, 2.5, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [0.1, 4.1]
  max_m: [1.0, 4.9]
