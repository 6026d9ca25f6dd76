# The arm experiments' barrier (report 3.7, figure 3-16): a thick book lying on the lab bench
# between the robot and the can, for a robot standing at (0, 0.70) facing north. The hand finds
# the book's top, skims it in vain until SURFACE times out, and DESCEND takes it down behind the
# book, where the crossed IRs find the can. The book is 24 x 17 x 5 cm (chosen); the can is drawn
# 1 to 7 cm behind its far edge (y 1.425), within 1/2" of the arm's plane.
name: arm-barrier
north_deg: 90

materials:
  - {name: white_paper, ir_albedo: 0.85, laser_reflectance: 0.80, specularity: 0.05, colour: [0.93, 0.92, 0.88],
     friction: 0.5}
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}
  - {name: dark_wood, ir_albedo: 0.30, laser_reflectance: 0.06, specularity: 0.35, colour: [0.33, 0.20, 0.11],
     friction: 0.45}
  - {name: red_cloth, ir_albedo: 0.60, laser_reflectance: 0.70, specularity: 0.05, colour: [0.60, 0.12, 0.10],
     friction: 0.6}
  - {name: aluminium, ir_albedo: 0.90, laser_reflectance: 0.85, specularity: 0.85, colour: [0.82, 0.83, 0.86],
     friction: 0.8}

floor_material: tile
walls: {material: white_paper, thickness_m: 0.1, height_m: 2.4}

rooms:
  - {name: lab, min_m: [-2.5, -2.5], max_m: [2.5, 2.5]}

furniture:
  - {name: bench_1, kind: bench, at_m: [0, 1.5], size_m: [1.2, 0.6, 0.75], material: dark_wood}
  - {name: book, kind: box, on: bench_1, at_m: [0, 1.34], size_m: [0.24, 0.17, 0.05], material: red_cloth}

cans:
  - {name: can, on: bench_1, region: {min_m: [-0.0127, 1.468], max_m: [0.0127, 1.528]}, material: aluminium}

lights:
  - {name: lamp, at_m: [0, 0, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [-0.6, -2.45]
  max_m: [0.6, -1.85]
