# A can on a thin post where Herbert's parked hand holds its open jaws: Herbert at the origin
# facing +y (north), his fingertip centre 0.3586 m ahead at 0.66 m up. The post's top, 0.60 m
# up, puts the can's side across the finger beam (25 mm above the tips) and its top (0.722 m)
# under the palm.
name: grip
north_deg: 90
materials:
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}
  - {name: aluminium, ir_albedo: 0.90, laser_reflectance: 0.85, specularity: 0.85, colour: [0.82, 0.83, 0.86],
     friction: 0.8}
floor_material: tile
walls: {material: tile, thickness_m: 0.1, height_m: 2.4}
rooms:
  - {name: lab, min_m: [-2.5, -2.5], max_m: [2.5, 2.5]}
furniture:
  - {name: post, kind: pedestal, at_m: [0, 0.3586], diameter_m: 0.10, height_m: 0.60, material: tile}
cans:
  - {name: can_1, at_m: [0, 0.3586], on: post, material: aluminium}
home:
  min_m: [-0.6, -2.45]
  max_m: [0.6, -1.85]
