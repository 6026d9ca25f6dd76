#!/usr/bin/env python3
"""Writes models/herbert.urdf from herbert_dims.py.

URDF cannot close a kinematic loop, so each parallelogram's closing link is declared with a
<herbert:loop_closure> element (ignored by urdfdom and check_urdf) that the simulator's builder
turns into a Bullet point-to-point constraint. The second jaw mimics the first; the builder
enforces the mimic with a gear constraint. <contact> follows Bullet's URDF extension.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import herbert_dims as d  # noqa: E402


def f(*xs):
    return " ".join(f"{x:.9g}" for x in xs)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def cyl_inertia_z(m, r, h):
    return (m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2)


def cyl_inertia_x(m, r, h):
    izz, iyy, ixx = cyl_inertia_z(m, r, h)
    return (ixx, iyy, izz)


out = []


def w(s=""):
    out.append(s)


def inertial(mass, com, diag):
    w(f'    <inertial><origin xyz="{f(*com)}"/><mass value="{mass:.6g}"/>')
    w(f'      <inertia ixx="{diag[0]:.6g}" iyy="{diag[1]:.6g}" izz="{diag[2]:.6g}" ixy="0" ixz="0" iyz="0"/></inertial>')


def visual(mesh, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    w(f'    <visual><origin xyz="{f(*xyz)}" rpy="{f(*rpy)}"/><geometry><mesh filename="meshes/{mesh}.obj"/></geometry></visual>')


def col_box(centre, size):
    w(f'    <collision><origin xyz="{f(*centre)}"/><geometry><box size="{f(*size)}"/></geometry></collision>')


def col_cyl(centre, r, h, rpy=(0, 0, 0)):
    w(f'    <collision><origin xyz="{f(*centre)}" rpy="{f(*rpy)}"/><geometry><cylinder radius="{r:.6g}" length="{h:.6g}"/></geometry></collision>')


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None, mimic=None, damping=None):
    w(f'  <joint name="{name}" type="{kind}">')
    w(f'    <parent link="{parent}"/><child link="{child}"/>')
    w(f'    <origin xyz="{f(*xyz)}" rpy="{f(*rpy)}"/>')
    if axis:
        w(f'    <axis xyz="{f(*axis)}"/>')
    if limit:
        lo, hi, effort, vel = limit
        w(f'    <limit lower="{lo:.6g}" upper="{hi:.6g}" effort="{effort:.6g}" velocity="{vel:.6g}"/>')
    if mimic:
        w(f'    <mimic joint="{mimic}" multiplier="1" offset="0"/>')
    if damping is not None:
        w(f'    <dynamics damping="{damping:.6g}" friction="0"/>')
    w("  </joint>")


def frame(name, parent, xyz, rpy=(0, 0, 0)):
    """A massless sensor frame; +x is the sensing direction."""
    w(f'  <link name="{name}"/>')
    joint(name + "_mount", "fixed", parent, name, xyz, rpy)


PITCH = (0, -1, 0)  # arm joints: a positive angle raises the link (x toward z)

w('<?xml version="1.0"?>')
w("<!-- Herbert, the can-collecting robot of Connell, MIT AI-TR 1151 (1989).")
w("     Written by models/tools/make_herbert_urdf.py from herbert_dims.py: edit those, not this file.")
w("     Frames: x forward, y left, z up; origin on the floor at the base's centre. -->")
w('<robot name="herbert" xmlns:herbert="https://herbert-sim.invalid/urdf">')

# Base: one rigid synchro-drive body (wheels, rings and arm always face the same way, 5.1).
w('  <link name="base_link">')
h = d.BASE_HEIGHT - d.BASE_CLEARANCE
inertial(d.BASE_MASS, (0, 0, d.BASE_CLEARANCE + h / 2), cyl_inertia_z(d.BASE_MASS, d.BASE_RADIUS, h))
visual("base")
col_cyl((0, 0, d.BASE_CLEARANCE + h / 2), d.BASE_RADIUS, h)
w("  </link>")

# First parallelogram: upper arm, rear rod, elbow bracket (keeps the bracket level).
L1, L2 = d.UPPER_ARM_LENGTH, d.FOREARM_LENGTH
w('  <link name="upper_arm">')
inertial(d.UPPER_ARM_MASS, (L1 / 2, 0, 0), box_inertia(d.UPPER_ARM_MASS, L1, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
visual("upper_arm")
col_box((L1 / 2, 0, 0), (L1, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
w("  </link>")
joint("shoulder", "revolute", "base_link", "upper_arm", d.SHOULDER, axis=PITCH,
      limit=(math.radians(-40), math.radians(94), 80, 0.3), damping=0.5)

w('  <link name="rod_upper">')
inertial(d.ROD1_MASS, (L1 / 2, 0, 0), cyl_inertia_x(d.ROD1_MASS, d.ROD_RADIUS, L1))
visual("rod_upper")
col_cyl((L1 / 2, 0, 0), d.ROD_RADIUS, L1, rpy=(0, math.pi / 2, 0))
w("  </link>")
rod1_pivot = tuple(s + o for s, o in zip(d.SHOULDER, d.ROD1_OFFSET))
joint("rod_upper_pivot", "revolute", "base_link", "rod_upper", rod1_pivot, axis=PITCH,
      limit=(math.radians(-40), math.radians(94), 0, 10), damping=0.01)

w('  <link name="elbow_bracket">')
inertial(d.BRACKET_MASS, (0, 0, 0), box_inertia(d.BRACKET_MASS, 0.10, 0.06, 0.10))
visual("elbow_bracket")
col_box((0, 0, 0), (0.10, 0.06, 0.10))
w("  </link>")
joint("elbow_bracket_pivot", "revolute", "upper_arm", "elbow_bracket", (L1, 0, 0), axis=PITCH,
      limit=(math.radians(-94), math.radians(40), 0, 10), damping=0.01)

# Second parallelogram: forearm, front rod, hand (keeps the hand level, 3.1).
w('  <link name="forearm">')
inertial(d.FOREARM_MASS, (L2 / 2, 0, 0), box_inertia(d.FOREARM_MASS, L2, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
visual("forearm")
col_box((L2 / 2, 0, 0), (L2, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
w("  </link>")
joint("elbow", "revolute", "elbow_bracket", "forearm", (0, 0, 0), axis=PITCH,
      limit=(math.radians(-143), math.radians(-29), 40, 0.3), damping=0.5)

w('  <link name="rod_fore">')
inertial(d.ROD2_MASS, (L2 / 2, 0, 0), cyl_inertia_x(d.ROD2_MASS, d.ROD_RADIUS, L2))
visual("rod_fore")
col_cyl((L2 / 2, 0, 0), d.ROD_RADIUS, L2, rpy=(0, math.pi / 2, 0))
w("  </link>")
joint("rod_fore_pivot", "revolute", "elbow_bracket", "rod_fore", d.ROD2_OFFSET, axis=PITCH,
      limit=(math.radians(-143), math.radians(-29), 0, 10), damping=0.01)

w('  <link name="hand">')
inertial(d.HAND_MASS, d.HAND_PLATE_CENTRE, box_inertia(d.HAND_MASS, *d.HAND_PLATE_SIZE))
visual("hand")
col_box(d.HAND_PLATE_CENTRE, d.HAND_PLATE_SIZE)
w("  </link>")
joint("wrist", "revolute", "forearm", "hand", (L2, 0, 0), axis=PITCH,
      limit=(math.radians(29), math.radians(143), 0, 10), damping=0.01)

# Finger assembly on a passive sprung pivot at the hand's front edge (3.2, wrist switch).
# The spring is part of the simulated hardware (sim/hand_hardware), not of the URDF.
w('  <link name="finger_assembly">')
inertial(d.FINGER_ASSEMBLY_MASS, d.CROSSBAR_CENTRE, box_inertia(d.FINGER_ASSEMBLY_MASS, *d.CROSSBAR_SIZE))
visual("finger_assembly")
col_box(d.CROSSBAR_CENTRE, d.CROSSBAR_SIZE)
w("  </link>")
joint("wrist_pivot", "revolute", "hand", "finger_assembly", d.PIVOT_IN_HAND, axis=(0, 1, 0),
      limit=(0.0, 0.15, 0, 10), damping=0.002)

# Two coupled parallel jaws with rubber pads (3.1): jaw_right mimics jaw_left.
jaw_centre = (0, d.JAW_THICKNESS / 2, -d.JAW_LENGTH / 2)
for side, axis, rpy in (("left", (0, 1, 0), (0, 0, 0)), ("right", (0, -1, 0), (0, 0, math.pi))):
    centre = jaw_centre if side == "left" else (0, -d.JAW_THICKNESS / 2, -d.JAW_LENGTH / 2)
    w(f'  <link name="jaw_{side}">')
    w('    <contact><lateral_friction value="1.2"/><spinning_friction value="0.002"/><friction_anchor/></contact>')
    inertial(d.JAW_MASS, centre, box_inertia(d.JAW_MASS, d.JAW_DEPTH, d.JAW_THICKNESS, d.JAW_LENGTH))
    visual("jaw", rpy=rpy)
    col_box(centre, (d.JAW_DEPTH, d.JAW_THICKNESS, d.JAW_LENGTH))
    w("  </link>")
    joint(f"jaw_{side}", "prismatic", "finger_assembly", f"jaw_{side}", d.JAW_ROOT, axis=axis,
          limit=(0.0, d.JAW_TRAVEL, 44.0, 0.0381), mimic=None if side == "left" else "jaw_left",
          damping=0.5)
    sign = 1 if side == "left" else -1
    for edge, x in (("front", d.JAW_DEPTH / 2 - 0.006), ("back", -d.JAW_DEPTH / 2 + 0.006)):
        frame(f"tip_switch_{side}_{edge}", f"jaw_{side}", (x, sign * d.JAW_THICKNESS / 2, -d.JAW_LENGTH),
              rpy=(0, math.pi / 2, 0))

w(f'  <herbert:loop_closure name="upper_parallelogram" link_a="rod_upper" point_a="{f(L1, 0, 0)}"'
  f' link_b="elbow_bracket" point_b="{f(*d.ROD1_OFFSET)}"/>')
w(f'  <herbert:loop_closure name="fore_parallelogram" link_a="rod_fore" point_a="{f(L2, 0, 0)}"'
  f' link_b="hand" point_b="{f(*d.ROD2_OFFSET)}"/>')

# Sensor frames (+x is the sensing direction).
beam_x = d.JAW_ROOT[0] - d.JAW_DEPTH / 2
beam_z = d.JAW_ROOT[2] - d.JAW_LENGTH + d.FINGER_BEAM_HEIGHT
frame("finger_beam", "finger_assembly", (beam_x, 0, beam_z), rpy=(0, 0, math.pi / 2))
for side, sign in (("left", 1), ("right", -1)):
    x, y, z = d.HAND_IR_POS
    frame(f"hand_ir_{side}", "hand", (x, sign * y, z), rpy=(0, d.HAND_IR_DOWN, -sign * d.HAND_IR_INWARD))
for ring, count, height in (("bottom", d.IR_BOTTOM_COUNT, d.IR_BOTTOM_HEIGHT), ("top", d.IR_TOP_COUNT, d.IR_TOP_HEIGHT)):
    for k in range(count):
        # Evenly spaced, half a spacing off the heading so two sensors straddle the front (5.2).
        a = (k + 0.5) * 2 * math.pi / count
        frame(f"ir_{ring}_{k:02d}", "base_link", (d.BASE_RADIUS * math.cos(a), d.BASE_RADIUS * math.sin(a), height),
              rpy=(0, 0, a))
frame("compass", "base_link", (0, 0, d.COMPASS_HEIGHT))
frame("laser_emitter", "base_link", d.LASER_POS)
# Camera: optical axis +x, tilted 20 degrees down, rolled on its side so that its scan lines
# run from the image bottom to its top along the frame's +z (4.1); successive scan lines step
# toward the frame's -y (the image's right). The frame carries no roll: the roll is which way
# the sensor reads out, not a turn of the frame.
frame("striper_camera", "base_link", d.CAMERA_POS, rpy=(0, d.CAMERA_TILT_DOWN, 0))
w("</robot>")

# Usage: make_herbert_urdf.py [OUTPUT] (default models/herbert.urdf); the tests write to a
# temporary file and compare, so the committed URDF cannot drift from this script.
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "herbert.urdf")
with open(path, "w") as fh:
    fh.write("\n".join(out) + "\n")
