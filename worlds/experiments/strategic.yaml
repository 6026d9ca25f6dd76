# Strategic navigation (report 5.3, figures 5-12 and 5-14 left): a north room joined to the
# home room south of it by one 26" doorway in the east-west wall between them, a door "whose
# axis is oriented directly along the home vector". No cans: nothing to fetch. Room sizes chosen.
name: strategic
north_deg: 90

materials:
  - {name: white_paper, ir_albedo: 0.85, laser_reflectance: 0.80, specularity: 0.05, colour: [0.93, 0.92, 0.88],
     friction: 0.5}
  - {name: tile, ir_albedo: 0.55, laser_reflectance: 0.50, specularity: 0.25, colour: [0.72, 0.70, 0.66],
     friction: 0.6}

floor_material: tile
walls: {material: white_paper, thickness_m: 0.1, height_m: 2.4}

rooms:
  - {name: home_room, min_m: [0, 0], max_m: [6, 4]}
  - {name: north_room, min_m: [0, 4], max_m: [6, 8]}

doorways:
  - {name: home_door, at_m: [3.0, 4.0], width_m: 0.66, height_m: 2.03}

lights:
  - {name: lamp_north, at_m: [3.0, 6.0, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_home, at_m: [3.0, 2.0, 2.35], intensity: 1.0, ir_fraction: 0.1}

home:
  min_m: [1.5, 0.5]
  max_m: [4.5, 3.9]
