# A start pose drawn per seed: anywhere in the south half of the lab, facing any way, and no
# commands, so the trace's first row shows the drawn pose. Same seed, same pose (tests/cli).
# The schema is in scenarios/README.md.
name: random-start
world: ../worlds/lab.yaml
robot: ../models/herbert.urdf
start:
  region: {min_m: [-1.0, -1.5], max_m: [1.0, -0.5]}
  heading_deg: [-180, 180]
duration_s: 5
