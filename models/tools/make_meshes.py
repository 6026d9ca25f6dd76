#!/usr/bin/env python3
"""Writes Herbert's visual meshes (Wavefront OBJ, read through assimp) into models/meshes/.

Each mesh is a few primitives in its link's URDF frame, in metres. Run it after changing a
dimension in make_herbert_urdf.py, which imports the same numbers from herbert_dims.py.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import herbert_dims as d  # noqa: E402


class Mesh:
    def __init__(self):
        self.v, self.f = [], []

    def box(self, centre, size):
        cx, cy, cz = centre
        hx, hy, hz = (s / 2 for s in size)
        base = len(self.v)
        for sx in (-1, 1):
            for sy in (-1, 1):
                for sz in (-1, 1):
                    self.v.append((cx + sx * hx, cy + sy * hy, cz + sz * hz))
        # vertex index = 4*ix + 2*iy + iz; faces wound outward
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        for q in quads:
            a, b, c, e = (base + i for i in q)
            self.f += [(a, b, c), (a, c, e)]

    def cylinder(self, centre, radius, height, segments=32, axis="z"):
        cx, cy, cz = centre
        base = len(self.v)
        for ring in (-0.5, 0.5):
            for k in range(segments):
                t = 2 * math.pi * k / segments
                u, w, h = radius * math.cos(t), radius * math.sin(t), ring * height
                p = {"z": (u, w, h), "y": (u, h, w), "x": (h, u, w)}[axis]
                self.v.append((cx + p[0], cy + p[1], cz + p[2]))
        for k in range(segments):
            a, b = base + k, base + (k + 1) % segments
            self.f += [(a, b, b + segments), (a, b + segments, a + segments)]
        for ring in (0, segments):
            centre_index = len(self.v)
            off = -0.5 if ring == 0 else 0.5
            p = {"z": (0, 0, off * height), "y": (0, off * height, 0), "x": (off * height, 0, 0)}[axis]
            self.v.append((cx + p[0], cy + p[1], cz + p[2]))
            for k in range(segments):
                a, b = base + ring + k, base + ring + (k + 1) % segments
                self.f.append((centre_index, b, a) if ring == 0 else (centre_index, a, b))

    def write(self, path):
        with open(path, "w") as out:
            out.write("# Herbert visual mesh, metres, written by models/tools/make_meshes.py\n")
            for x, y, z in self.v:
                out.write(f"v {x:.5f} {y:.5f} {z:.5f}\n")
            for a, b, c in self.f:
                out.write(f"f {a + 1} {b + 1} {c + 1}\n")


def main():
    out_dir = os.path.join(os.path.dirname(__file__), "..", "meshes")
    os.makedirs(out_dir, exist_ok=True)
    meshes = {}

    body = Mesh()  # the round base, the processor panels and the striper mast
    body.cylinder((0, 0, d.BASE_CLEARANCE + d.BASE_HEIGHT * 0.25), d.BASE_RADIUS, d.BASE_HEIGHT * 0.5)
    body.cylinder((0, 0, d.BASE_CLEARANCE + d.BASE_HEIGHT * 0.75), d.BASE_RADIUS * 0.92, d.BASE_HEIGHT * 0.5)
    body.box((d.STRIPER_X, 0, d.BASE_HEIGHT + 0.05), (0.06, 0.06, 0.10))
    meshes["base"] = body

    upper = Mesh()
    upper.box((d.UPPER_ARM_LENGTH / 2, 0, 0), (d.UPPER_ARM_LENGTH, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
    meshes["upper_arm"] = upper

    fore = Mesh()
    fore.box((d.FOREARM_LENGTH / 2, 0, 0), (d.FOREARM_LENGTH, d.ARM_BAR_WIDTH, d.ARM_BAR_DEPTH))
    meshes["forearm"] = fore

    for name, length in (("rod_upper", d.UPPER_ARM_LENGTH), ("rod_fore", d.FOREARM_LENGTH)):
        rod = Mesh()
        rod.cylinder((length / 2, 0, 0), d.ROD_RADIUS, length, segments=12, axis="x")
        meshes[name] = rod

    bracket = Mesh()
    bracket.box((0, 0, 0), (0.10, 0.06, 0.10))
    meshes["elbow_bracket"] = bracket

    hand = Mesh()
    hand.box(d.HAND_PLATE_CENTRE, d.HAND_PLATE_SIZE)
    meshes["hand"] = hand

    fingers = Mesh()
    fingers.box(d.CROSSBAR_CENTRE, d.CROSSBAR_SIZE)
    meshes["finger_assembly"] = fingers

    jaw = Mesh()
    jaw.box((0, d.JAW_THICKNESS / 2, -d.JAW_LENGTH / 2), (d.JAW_DEPTH, d.JAW_THICKNESS, d.JAW_LENGTH))
    meshes["jaw"] = jaw

    for name, mesh in meshes.items():
        mesh.write(os.path.join(out_dir, name + ".obj"))


if __name__ == "__main__":
    main()
