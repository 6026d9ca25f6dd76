# The whole task (report 1, 5.3) in worlds/office.yaml: Herbert starts at home, in the mail room's
# doorway facing out through it, as a trip begins; he follows the corridor's walls, spots a can on
# a sideboard with the striper, centres it, grasps it, turns round (TAIL) and comes back along the
# walls; at the mail-room door ORIENT and BALK turn him south through it, LIMBO halts him in the
# open beyond, TUCK lets the arm go, and DIAGONAL puts the can down. Success: a can set down
# upright in the home area. The report gives no rate for this; the measured baseline is 10 of 80
# (seeds 7000..7079; interval [0.069, 0.215]; the first 20 seeds alone gave 5, the next 60 five
# more). tests/regression runs 40 of them and fails at 0 of 40.
# He starts in the doorway, his centre 0.15 to 0.3 m short of the door's wall, within 5 cm of its
# middle and 5 degrees of north: there the jambs are in the bottom ring's range (positions 2
# and 13, a door to LOST and BALK, on 19 of seeds 7000..7019, one jamb on the 20th; tests/cli/
# collect_start_test.cpp), where 0.35 to 0.5 m short of it the rings saw one reading or none,
# RETRACE backed him into the open and LIMBO held him there for the whole trial (2 of 10). He
# faces out, coming at the door "from the direction of home", as LOST requires of an outbound
# robot (5.3).
name: collect
world: ../../worlds/office.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [6.95, 3.65], max_m: [7.05, 3.8]}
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
  trials: 80
  baseline: {successes: 10, trials: 80}
