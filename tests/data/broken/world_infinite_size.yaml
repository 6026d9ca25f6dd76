# Broken on purpose for tests/sim and tests/cli: a box of infinite height on line 12.
name: broken
north_deg: 90
materials:
  - {name: plaster, ir_albedo: 0.8, laser_reflectance: 0.7, specularity: 0.1, colour: [0.9, 0.9, 0.85], friction: 0.6}
  - {name: wood, ir_albedo: 0.6, laser_reflectance: 0.5, specularity: 0.2, colour: [0.6, 0.4, 0.2], friction: 0.5}
floor_material: plaster
walls: {material: plaster}
rooms:
  - {name: room, min_m: [-2.5, -2.5], max_m: [2.5, 2.5]}
furniture:
  - {name: crate, kind: box, at_m: [1, 1], size_m: [0.5, 0.5, .inf], material: wood}
home: {min_m: [-0.5, -2.0], max_m: [0.5, -1.5]}
