# The lab: one closed 5 x 5 m room with a single bench and a single can, for scripted pickups.
# The file format is described in worlds/README.md and at the top of worlds/office.yaml.
#
# KEEP THIS GEOMETRY: scenarios script a pickup against it.
#   - the room's wall centre lines run at x, y = -2.5 and 2.5 (clear floor from -2.45 to 2.45);
#   - bench_1 is centred at (0, 1.5) with its long side along x: a top 1.2 m long (x) by 0.6 m
#     deep (y) whose upper face is 0.75 m above the floor, so its south edge is at y = 1.2;
#   - can_1 stands upright on the bench top at (0, 1.35), 0.15 m in from that south edge;
#   - home is by the south wall, north is +y.

name: lab
north_deg: 90

materials:
  - {name: white_paper, ir_albedo: 0.85, laser_reflectance: 0.80, specularity: 0.05, colour: [0.93, 0.92, 0.88],
     friction: 0.5}
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}
  - {name: dark_wood, ir_albedo: 0.30, laser_reflectance: 0.06, specularity: 0.35, colour: [0.33, 0.20, 0.11],
     friction: 0.45}
  - {name: aluminium, ir_albedo: 0.90, laser_reflectance: 0.85, specularity: 0.85, colour: [0.82, 0.83, 0.86],
     friction: 0.8}

floor_material: tile
walls: {material: white_paper, thickness_m: 0.1, height_m: 2.4}

rooms:
  - {name: lab, min_m: [-2.5, -2.5], max_m: [2.5, 2.5]}

furniture:
  - {name: bench_1, kind: bench, at_m: [0, 1.5], size_m: [1.2, 0.6, 0.75], material: dark_wood}

cans:
  - {name: can_1, at_m: [0, 1.35], on: bench_1, material: aluminium}

lights:
  - {name: lamp, at_m: [0, 0, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [-0.6, -2.45]
  max_m: [0.6, -1.85]
