# The arm experiments' nominal environment (report 3.7, figure 3-14): the lab bench (top 0.75 m
# high, south edge at y = 1.2) with one can on its top, drawn per trial in the middle of the arm's
# workspace for a robot standing at (0, 0.70) facing north: 16" to 24" beyond his front edge
# (y 1.335 to 1.538) and within 1/2" of his arm's plane (x = 0), inside the gripper's tolerance
# (3.6: about 0.75" either way).
name: arm-table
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

cans:
  - {name: can, on: bench_1, region: {min_m: [-0.0127, 1.335], max_m: [0.0127, 1.538]}, material: aluminium}

lights:
  - {name: lamp, at_m: [0, 0, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [-0.6, -2.45]
  max_m: [0.6, -1.85]
