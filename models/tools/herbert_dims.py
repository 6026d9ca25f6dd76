"""Herbert's dimensions, in metres and kilograms, in one place for the URDF and mesh writers.

Figures from the report (MIT AI-TR 1151) are marked with their section; the rest are not given
in the report and are chosen here (marked "chosen").
"""
import math

INCH = 0.0254

# Base (1, 5.1): 18" diameter, about 4 ft tall.
BASE_RADIUS = 9 * INCH
BASE_HEIGHT = 48 * INCH
BASE_CLEARANCE = 0.01      # chosen: collider starts above the floor (wheels are not modelled as bodies)
BASE_MASS = 40.0           # chosen: batteries, boards, laser

# Arm (3.1): planar, twin parallelograms, 10 lb.
SHOULDER = (0.20, 0.0, 1.00)   # chosen: on the front face, so the reach covers the logical workspace
UPPER_ARM_LENGTH = 0.60        # chosen: reaches the far low corner (0.896 m out, floor) with margin
FOREARM_LENGTH = 0.60
ARM_BAR_WIDTH = 0.03
ARM_BAR_DEPTH = 0.04
ROD_RADIUS = 0.006
# Parallelogram offsets: directions chosen away from every link direction in the joint ranges,
# so neither loop passes through its degenerate (collinear) configuration.
ROD1_OFFSET = (0.08 * math.cos(math.radians(120)), 0.0, 0.08 * math.sin(math.radians(120)))
ROD2_OFFSET = (0.06, 0.0, 0.0)
UPPER_ARM_MASS = 1.6
FOREARM_MASS = 1.2
ROD1_MASS = 0.25
ROD2_MASS = 0.20
BRACKET_MASS = 0.30
HAND_MASS = 0.50
FINGER_ASSEMBLY_MASS = 0.25
JAW_MASS = 0.10                 # each; arm total 4.5 kg (3.1: "weighs only 10 pounds")

# Hand (3.1, 3.2): fingers 3" long, opening 0 to 4.25", finger assembly pivoted at its front edge.
HAND_PLATE_CENTRE = (0.0, 0.0, -0.02)
HAND_PLATE_SIZE = (0.10, 0.14, 0.03)
PIVOT_IN_HAND = (0.05, 0.0, -0.035)        # front edge of the hand plate
CROSSBAR_CENTRE = (-0.05, 0.0, -0.0125)    # in the finger assembly frame (at the pivot)
CROSSBAR_SIZE = (0.06, 0.14, 0.02)
JAW_ROOT = (-0.05, 0.0, -0.025)            # jaw joints, in the finger assembly frame
JAW_LENGTH = 3 * INCH
JAW_DEPTH = 0.05
JAW_THICKNESS = 0.012
JAW_TRAVEL = 4.25 * INCH / 2               # each jaw; separation 0 to 108 mm
FINGER_BEAM_HEIGHT = 1 * INCH              # 3.2: "roughly 1 inch up from the tips"
# Crossed IRs (3.2): at the hand's leading edge, angled 45 degrees in and 30 degrees down. The
# place is chosen: the report shows only the fields (figure 3-5, "nearly three times the width of
# the grab zone"), and this sensor model lacks the specular can top that shaped them. Each head is
# 35 mm off the centreline and 97 mm above the fingertips, so its beam crosses the centreline
# 57 mm along, well inside the 4" range: a can off to one side is seen by the opposite head, as
# TWIST expects ("the activation of just the left sensor ... the can is offset to the right",
# 3.6). Both heads see a can straight ahead (OVER's pattern) until the hand is high enough to
# move in over it (3.4), and a can enters between the 3" jaws only with their tips 44 mm over
# the table (the crossbar is 78.5 mm above them, a can 122 mm tall). Measured on the seeded
# batches (swivel 40 trials; arm table, pedestal, barrier 10 each; the colony on the table 10):
#   heads +-60 mm, 119 mm up:   swivel 17, arm 10 9 10, colony 7 (the 1.5" swivel trials inverted)
#   heads +-30 mm, 106 mm up:   swivel 11, arm 6 7 10, colony 2
#   heads +-30 mm, 100 mm up:   swivel 30, arm 10 10 10, colony 6
#   heads +-25 mm,  97 mm up:   swivel 28, arm 9 10 10, colony 6
#   heads +-30 mm,  97 mm up:   swivel 34, arm 10 9 10, colony 5
#   heads +-35 mm,  97 mm up:   swivel 35, arm 10 10 10, colony 6   (this)
#   heads +-40 mm,  97 mm up:   swivel 27, arm 10 10 10, colony 8
#   heads +-30 mm,  91 mm up:   swivel 28, arm 10 10 10, colony 6
# and on 40 and 10 other seeds (9100..), swivel 34, 30, 32 and colony 5, 6, 7 for +-30, +-35,
# +-40 mm at 97 mm up.
HAND_IR_POS = (0.05, 0.035, -0.0395)
HAND_IR_INWARD = math.radians(45)          # 3.2
HAND_IR_DOWN = math.radians(30)            # 3.2

# Sensor heights (5.1): compass about 24" up; ring heights chosen below and above the panels.
COMPASS_HEIGHT = 24 * INCH
IR_BOTTOM_COUNT, IR_BOTTOM_HEIGHT = 16, 0.30
IR_TOP_COUNT, IR_TOP_HEIGHT = 14, 0.95

# Light-striper (4.1): laser and mirror on top of the robot, camera lower on the tube and to one
# side, on a short mast at the front edge of the top (chosen). Both clear the body (BASE_HEIGHT,
# BASE_RADIUS), so nothing of the base hides the view, and sit left of the arm's plane, so the
# arm folded at its parking spot (controller/arm_space.hpp), its bars within 0.1 m ahead of the
# striper, stays outside the camera's 60 degrees and the laser's 90. The vertical baseline
# (0.18 m, chosen) gives the triangulation, the sideways one (0.09 m, chosen) the one-sided
# shadow of figure 4-7. STRIPER_X places the mast of the base mesh.
STRIPER_X = 0.14
LASER_POS = (0.20, 0.12, 1.44)
CAMERA_POS = (0.20, 0.21, 1.26)
CAMERA_TILT_DOWN = math.radians(20)
