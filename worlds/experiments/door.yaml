# The door experiment of report 5.4 (figure 5-16): two rooms of light-wood walls and a tiled
# floor joined by a 26" (0.66 m) doorway, 4" wider than Herbert; he follows the south room's
# east wall north to the door and should pass through it into the north room without grazing
# the frame. Room sizes are chosen.
name: door
north_deg: 90

materials:
  - {name: light_wood, ir_albedo: 0.70, laser_reflectance: 0.60, specularity: 0.15, colour: [0.80, 0.66, 0.45],
     friction: 0.5}
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}

floor_material: tile
walls: {material: light_wood, thickness_m: 0.1, height_m: 2.4}

rooms:
  - {name: south_room, min_m: [0, 0], max_m: [4, 4]}
  - {name: north_room, min_m: [0, 4], max_m: [4, 8]}

doorways:
  - {name: door, at_m: [3.2, 4.0], width_m: 0.66, height_m: 2.03}

lights:
  - {name: lamp, at_m: [2.0, 2.0, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [0.2, 0.2]
  max_m: [1.2, 1.2]
