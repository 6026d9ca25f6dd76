# The whole task (report 1, 5.3) in worlds/office.yaml: Herbert starts at home, in the mail room
# just inside its door and facing out through it, as a trip begins; he follows the corridor's
# walls, spots a can on a sideboard with the striper, centres it, grasps it, turns round (TAIL)
# and comes back along the walls; at the mail-room door ORIENT and BALK turn him south through
# it, LIMBO halts him in the open beyond, TUCK lets the arm go, and DIAGONAL puts the can down.
# Success: a can set down upright in the home area. The report gives no rate for this; the
# measured baseline is 1 of 10 (seeds 7000..7009), too low for a regression that could fail.
# He starts 0.35 to 0.5 m short of the door's wall, centred on it, within 5 degrees of north:
# near enough that the rings see the jambs (from 0.7 m they see nothing, RETRACE backs him into
# the open and LIMBO holds him there), and coming at it "from the direction of home", as LOST
# requires of an outbound robot (5.3).
name: collect
world: ../../worlds/office.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [6.95, 3.45], max_m: [7.05, 3.6]}
  heading_deg: [85, 95]
duration_s: 900
seed: 7000
success:
  - can_in_area: {}
failure:
  - can_fallen: {tilt_deg: 45}
controller:
  kind: colony
experiment:
  trials: 10
  baseline: {successes: 1, trials: 10}
