# A can on a thin post where Herbert's parked hand holds its open jaws: Herbert at the origin
# facing +y (north), his fingertip centre at the parking spot (controller/arm_space.hpp kHome),
# 0.2921 m ahead at 0.8636 m up. The post's top, 0.80 m up, puts the can's side across the
# finger beam (25 mm above the tips) and its top (0.922 m) under the palm (0.964 m); the post's
# back stands 13 mm clear of the base.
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
  - {name: post, kind: pedestal, at_m: [0, 0.2921], diameter_m: 0.10, height_m: 0.80, material: tile}
cans:
  - {name: can_1, at_m: [0, 0.2921], on: post, material: aluminium}
home:
  min_m: [-0.6, -2.45]
  max_m: [0.6, -1.85]
