# Strategic navigation (report 5.3, figures 5-12 and 5-14 left) on worlds/experiments/strategic.yaml:
# a north room over the home room, joined by one 26" doorway in the east-west wall between them.
# Herbert starts beside the north room's east wall heading south, with every level on and nothing
# to fetch (no cans). Following the walls he comes to the doorway from the east or the west, not
# from the home direction, so LOST closes his hand: TAIL turns him round, and ORIENT and BALK,
# now enabled, send him south through the door whenever he is at it. Past the door, heading
# south into the open, LIMBO halts him: "it has arrived at home when it can no longer go any
# further south". Success: his centre in the world's home area (the home room's floor up to 3.5 m
# south of the wall and 1.5 m either side of the door) when the trial ends, so a robot that passes
# the door and comes back does not count.
# The report gives no rate: the baseline is this simulator's, 14 of 20 (seeds 6000..6019), Wilson
# [0.48, 0.86]. The failures: wedged in the doorway with the parked hand against a jamb (the base
# then held by POINT), or back through the door into the north room.
name: strategic
world: ../../worlds/experiments/strategic.yaml
robot: ../../models/herbert.urdf
start:
  region: {min_m: [5.45, 5.5], max_m: [5.55, 6.5]}
  heading_deg: [-95, -85]
duration_s: 600
seed: 6000
stop_on_success: false
success:
  - robot_in_area: {}
controller:
  kind: colony
experiment:
  trials: 20
  baseline: {successes: 14, trials: 20}
