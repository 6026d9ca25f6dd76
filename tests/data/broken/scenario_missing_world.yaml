# Broken on purpose for tests/cli: the world on line 3 does not exist.
name: broken
world: ../../../worlds/no_such_world.yaml
robot: ../../../models/herbert.urdf
start: {at_m: [0, 0], heading_deg: 0}
duration_s: 5
