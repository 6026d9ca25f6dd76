# For the tests of `herbert bench-peer` and `herbert bench --throughput`: Herbert in the lab
# (worlds/lab.yaml, clear floor to y = -2.45) facing east at (0, -2.0), so his top ring IR
# ir_top_10 (at 0.2286 m from his axis, looking -y, 0.95 m up) faces the south wall's face
# 2.45 - 2.0 - 0.2286 = 0.2214 m away, and ir_top_03 (looking +y, over the 0.75 m bench and its
# can) the north wall's 2.45 + 2.0 - 0.2286 = 4.2214 m away. Two simulated seconds of the colony.
name: bench-lab
world: ../../../worlds/lab.yaml
robot: ../../../models/herbert.urdf
start:
  at_m: [0.0, -2.0]
  heading_deg: 0
duration_s: 2
seed: 1
