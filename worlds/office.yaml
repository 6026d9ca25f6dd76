# The office: four rooms and a corridor, home to the south (report 5.3, figures 5-12 to 5-14).
#
#   y (north, +y)
#   10.9 +---------------+---------------+---------------+
#        | room_west     = room_mid      | room_east     |     = door in a wall
#        | bench, shelf, | desk + book,  | table, boxes, |
#        | filing cab.   | radiator, bin | pedestal      |
#    5.9 +------=--------+------=--------+------=--------+
#        |   [sideboard]   corridor (1.8 m)  [sideboard] |     [ ] a can on it
#    4.0 +-------------+-----=---------+-----------------+
#                      |   [home]      |
#                      | mail_room     |
#    0.0               +---------------+
#        0             4      7.5      10              15  x (m)
#
# World file format (the same text is in worlds/README.md; sim/world_def.cpp reads it).
# SI units, the unit in every key's name (_m metres, _deg degrees, _kg, _ut microtesla,
# _am2 A m^2); x and y on the floor, z up, angles counter-clockwise from +x. Every key is
# checked: unknown or missing keys, wrong types and out-of-range values are errors with a line.
#
#   name: <word>
#   north_deg: <deg>                 direction of magnetic north (90: north is +y)
#   earth_field: {horizontal_ut, inclination_deg}          optional, default 20 uT, 68.75 deg
#   materials: list of                                     all keys required
#     {name, ir_albedo 0..1, laser_reflectance 0..1 (633 nm), specularity 0..1 (0 matte),
#      colour [r, g, b] 0..1, friction 0..2 (Coulomb)}
#   floor_material: <material>
#   walls: {material, thickness_m (0.1), height_m (2.4)}
#   rooms: list of {name, min_m: [x, y], max_m: [x, y]}
#       axis-aligned; min/max are the wall centre lines, the clear floor is half a wall thickness
#       in. Rooms may touch but not overlap; edges on one line become one wall (never doubled).
#   doorways: list of
#     {name, at_m: [x, y] (on a wall's centre line), width_m (0.66, the report's 26"),
#      height_m (2.03), leaf: optional {hinge: -x|+x|-y|+y (the jamb it hangs on, along the
#      wall), opens_to: -x|+x|-y|+y (the side it swings into), open_deg 0..180 (0 shut),
#      material, thickness_m (0.04)}}
#       the opening keeps half a wall thickness clear of corners and joining walls.
#   furniture: list of {name, kind, at_m: [x, y], yaw_deg (0), material, on (optional: stands
#       on the top of an item listed earlier), and by kind:
#     table | bench | desk: size_m [length x, depth y, height of the top], top_thickness_m,
#         leg_width_m, leg_inset_m (optional; four square legs under a slab)
#     shelf: size_m [width, depth, height], boards (3 inner boards), panel_thickness_m (0.018);
#         an open bookcase whose back is on its local +y side
#     box: size_m [length, depth, height]
#     pedestal: diameter_m, height_m (a solid cylinder)
#     mesh: mesh (file, relative to this one: metres, z up, origin on the floor), scale (1 or
#         [sx, sy, sz])}
#       every kind but mesh offers its top face to cans under its name.
#   can_defaults: {radius_m 0.033, height_m 0.122, mass_kg 0.015, material}       optional
#   cans: list of {name, radius_m, height_m, mass_kg, material (all default from can_defaults),
#       upright (true), yaw_deg (lying cans' axis), and either
#     at_m: [x, y], on: <surface> | floor (default floor)             one fixed can, or
#     on: <surface> | floor, count (1), region: {min_m, max_m}        drawn cans, named
#         <name>_1..<name>_n when count > 1; the region defaults to the whole top less a can
#         radius and is required on the floor. Each trial draws them with its "placements"
#         stream, clear of solids and of each other.}
#   iron: list of {name, at_m: [x, y, z], moment_am2, direction: [x, y, z] (optional: a
#       permanent magnet; absent: induced along the Earth's field)}
#   rebar: {spacing_m, depth_m (0.1), moment_am2 (per grid node), min_m, max_m (default: all
#       rooms)}                                                                  optional
#   lights: list of {name, at_m: [x, y, z], intensity (1 = a ceiling lamp), ir_fraction 0..1}
#   home: {min_m: [x, y], max_m: [x, y]} on the clear floor of one room
#
# Sizes: Herbert is 0.457 m across (report 1); the arm reaches from the floor to 0.99 m (3.2),
# so every top a can stands on is between 0.6 and 0.8 m high; doors are 26" (0.66 m) clear, as
# in the door experiment (5.4). Everything else is an ordinary office, not given by the report.

name: office
north_deg: 90
# Cambridge, Massachusetts, about 1989 (a geomagnetic field model; the report gives no field).
earth_field:
  horizontal_ut: 19.1
  inclination_deg: 69.5

materials:
  - name: white_paper        # walls: bright and matte, the striper's best return
    ir_albedo: 0.85
    laser_reflectance: 0.80
    specularity: 0.05
    colour: [0.93, 0.92, 0.88]
    friction: 0.5
  - name: tile               # the tiled floor of the door experiment (5.4)
    ir_albedo: 0.55
    laser_reflectance: 0.50
    specularity: 0.25
    colour: [0.72, 0.70, 0.66]
    friction: 0.6
  - name: dark_wood          # dark, glossy table tops: little diffuse red (chosen 0.06), so they rarely return a stripe (4.2)
    ir_albedo: 0.30
    laser_reflectance: 0.06
    specularity: 0.35
    colour: [0.33, 0.20, 0.11]
    friction: 0.45
  - name: light_wood         # the door of the door experiment (5.4)
    ir_albedo: 0.70
    laser_reflectance: 0.60
    specularity: 0.15
    colour: [0.82, 0.66, 0.45]
    friction: 0.5
  - name: black_plastic      # black objects look farther to the IR rings (5.1)
    ir_albedo: 0.08
    laser_reflectance: 0.05
    specularity: 0.30
    colour: [0.04, 0.04, 0.05]
    friction: 0.5
  - name: aluminium          # cans: highly specular (3.2, 4.2)
    ir_albedo: 0.90
    laser_reflectance: 0.85
    specularity: 0.85
    colour: [0.82, 0.83, 0.86]
    friction: 0.8
  - name: cardboard
    ir_albedo: 0.70
    laser_reflectance: 0.55
    specularity: 0.02
    colour: [0.68, 0.52, 0.34]
    friction: 0.6
  - name: grey_steel
    ir_albedo: 0.50
    laser_reflectance: 0.45
    specularity: 0.50
    colour: [0.55, 0.57, 0.60]
    friction: 0.35
  - name: painted_steel
    ir_albedo: 0.75
    laser_reflectance: 0.70
    specularity: 0.30
    colour: [0.90, 0.90, 0.86]
    friction: 0.4
  - name: red_cloth          # a book's cover: red reflects the 633 nm laser well
    ir_albedo: 0.60
    laser_reflectance: 0.65
    specularity: 0.05
    colour: [0.60, 0.10, 0.10]
    friction: 0.6

floor_material: tile
walls:
  material: white_paper
  thickness_m: 0.1
  height_m: 2.4

rooms:
  - {name: corridor, min_m: [0, 4.0], max_m: [15, 5.9]}
  - {name: room_west, min_m: [0, 5.9], max_m: [5, 10.9]}
  - {name: room_mid, min_m: [5, 5.9], max_m: [10, 10.9]}
  - {name: room_east, min_m: [10, 5.9], max_m: [15, 10.9]}
  - {name: mail_room, min_m: [4, 0], max_m: [10, 4.0]}

doorways:
  - name: west_door
    at_m: [2.5, 5.9]
    width_m: 0.66
    leaf: {hinge: -x, opens_to: +y, open_deg: 75, material: light_wood}
  - name: mid_door
    at_m: [7.5, 5.9]
    width_m: 0.66
    leaf: {hinge: +x, opens_to: +y, open_deg: 90, material: light_wood}
  - name: east_door
    at_m: [12.5, 5.9]
    width_m: 0.66
    leaf: {hinge: -x, opens_to: +y, open_deg: 60, material: light_wood}
  - name: west_mid_door
    at_m: [5, 9.8]
    width_m: 0.66
    leaf: {hinge: +y, opens_to: +x, open_deg: 80, material: light_wood}
  # The home door: an open doorway, no leaf (a leaf swung into the mail room stood in the way of
  # the LIMBO halt that makes home, and one swung into the corridor in the way of its walls).
  - name: mail_door
    at_m: [7, 4.0]
    width_m: 0.66

furniture:
  # room_west: a lab bench along the north wall, a bookcase on the west wall, a filing cabinet.
  - {name: bench_west, kind: bench, at_m: [2.5, 10.45], size_m: [1.8, 0.75, 0.75], material: dark_wood}
  - {name: shelf_west, kind: shelf, at_m: [0.22, 8.4], yaw_deg: 90, size_m: [0.9, 0.32, 1.8], boards: 4,
     material: light_wood}
  - {name: filing_cabinet, kind: box, at_m: [4.62, 7.0], yaw_deg: 90, size_m: [0.46, 0.62, 1.32],
     material: grey_steel}
  # room_mid: a desk with a book on it (the pedestal of figure 3-15), a radiator, a waste bin.
  - {name: desk_mid, kind: desk, at_m: [7.5, 10.45], size_m: [1.5, 0.75, 0.74], material: dark_wood}
  - {name: book, kind: box, on: desk_mid, at_m: [7.9, 10.4], yaw_deg: 10, size_m: [0.24, 0.17, 0.035],
     material: red_cloth}
  - {name: radiator, kind: box, at_m: [6.0, 10.79], size_m: [1.0, 0.1, 0.6], material: painted_steel}
  - {name: waste_bin, kind: mesh, at_m: [8.6, 10.6], mesh: meshes/waste_bin.obj, material: black_plastic}
  # room_east: a table in the middle, a line of boxes (the U-turn of figure 5-15), a pedestal.
  - {name: table_east, kind: table, at_m: [12.5, 8.6], size_m: [1.2, 0.8, 0.72], material: light_wood}
  - {name: box_1, kind: box, at_m: [10.8, 7.0], size_m: [0.5, 0.4, 0.45], material: cardboard}
  - {name: box_2, kind: box, at_m: [11.35, 7.0], size_m: [0.5, 0.4, 0.45], material: cardboard}
  - {name: box_3, kind: box, at_m: [11.9, 7.0], size_m: [0.5, 0.4, 0.45], material: cardboard}
  - {name: plinth, kind: pedestal, at_m: [14.4, 10.3], diameter_m: 0.4, height_m: 0.7, material: black_plastic}
  # corridor: two dark sideboards against its north wall, a can on each, on the way along it.
  # Solid to the floor (no legs for the striper to take for cans, 4.4) and at a table's height,
  # since the striper finds cans at table height: its camera's lowest line of sight meets the
  # floor 1.0 m out, beyond the arm's grab zone, so it never centres a can on the floor.
  - {name: sideboard_east, kind: box, at_m: [10.5, 5.6], size_m: [1.5, 0.5, 0.75], material: dark_wood}
  - {name: sideboard_west, kind: box, at_m: [4.5, 5.6], size_m: [1.5, 0.5, 0.75], material: dark_wood}
  # mail_room: a bench on the east wall and a crate; home is south of its door.
  - {name: bench_mail, kind: bench, at_m: [9.55, 2.0], yaw_deg: 90, size_m: [1.5, 0.7, 0.75], material: dark_wood}
  - {name: crate, kind: box, at_m: [4.5, 3.4], size_m: [0.6, 0.4, 0.3], material: cardboard}

can_defaults:
  material: aluminium

cans:
  - {name: bench_can, at_m: [2.2, 10.3], on: bench_west}
  - {name: bench_drawn, on: bench_west, count: 2}
  - {name: book_can, at_m: [7.9, 10.4], on: book}
  - {name: desk_drawn, on: desk_mid, region: {min_m: [6.9, 10.25], max_m: [7.5, 10.65]}}
  - {name: table_drawn, on: table_east, count: 3}
  - {name: plinth_can, at_m: [14.4, 10.3], on: plinth}
  - {name: floor_west, on: floor, count: 2, region: {min_m: [1.0, 7.0], max_m: [3.5, 8.5]}}
  - {name: sideboard_east_can, on: sideboard_east, region: {min_m: [9.9, 5.4], max_m: [11.1, 5.45]}}
  - {name: sideboard_west_can, on: sideboard_west, region: {min_m: [3.9, 5.4], max_m: [5.1, 5.45]}}

# Iron-rich objects shift the compass (5.1, figure 5-4). Moments are not given; these are tuned
# with the compass (sensors/compass.hpp, tests/sensors/compass_test.cpp): perceived north up to
# 20 degrees off near the cabinet and the radiator, never more than 45 degrees off anywhere
# Herbert fits, and within 22.5 degrees between spots 0.25 m apart.
iron:
  - {name: cabinet_steel, at_m: [4.62, 7.0, 0.66], moment_am2: 20}
  - {name: radiator_iron, at_m: [6.0, 10.79, 0.3], moment_am2: 6}
  - {name: ceiling_beam, at_m: [7.5, 4.95, 2.7], moment_am2: 50, direction: [1, 0, 0]}
# "The structural steel and rebars in the concrete" (5.1): a grid of weak dipoles.
rebar:
  spacing_m: 0.3
  depth_m: 0.05
  moment_am2: 0.5

# Fluorescent ceiling lamps (little near-IR) and one incandescent desk lamp (mostly near-IR,
# the kind that triggers single IR sensors falsely, 5.1).
lights:
  - {name: lamp_west, at_m: [2.5, 8.4, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_mid, at_m: [7.5, 8.4, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_east, at_m: [12.5, 8.4, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_corridor_1, at_m: [3.75, 4.95, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_corridor_2, at_m: [11.25, 4.95, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: lamp_mail, at_m: [7.0, 2.0, 2.35], intensity: 1.0, ir_fraction: 0.1}
  - {name: desk_lamp, at_m: [7.1, 10.7, 1.15], intensity: 0.5, ir_fraction: 0.9}

# Home (5.3, figure 5-12 middle): homeward, Herbert passes a door in an east-west wall and turns
# south, "out into the middle of some large open region"; LIMBO halts him there and the can is
# put down. So home is the mail room's open floor south of its door: up to 3.45 m south of the
# wall and 1.5 m either side of the door, as in worlds/experiments/strategic.yaml. (A strip
# along the south wall, where this was before, is a wall he follows, never a place he stops.)
home:
  min_m: [5.5, 0.5]
  max_m: [8.5, 3.95]
