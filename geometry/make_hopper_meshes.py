#!/usr/bin/python3
"""Generates the hopper meshes of geometry/ (surfaces of revolution about z, outlet at z = 0).

  reference_cone.obj  the study's reference cone: outlet L = 10, wall 70 degrees to the horizontal,
                      height 64; 256 segments around, 64 along the wall (vertices on the exact cone)
  silo.obj / silo.stl a silo: a 60-degree cone from outlet L = 6 up to radius 12, then a vertical
                      cylinder of radius 12 up to z = 40; 128 segments around (the STL is binary)

usage: /usr/bin/python3 geometry/make_hopper_meshes.py   (writes beside this script)
"""
import math
import os
import struct


def revolve(profile, segments):
    """profile: [(r, z)] from the outlet up; returns vertices, triangles (0-based)."""
    verts, tris = [], []
    for r, z in profile:
        for k in range(segments):
            t = 2 * math.pi * k / segments
            verts.append((r * math.cos(t), r * math.sin(t), z))
    for i in range(len(profile) - 1):
        for k in range(segments):
            a = i * segments + k
            b = i * segments + (k + 1) % segments
            c, d = a + segments, b + segments
            tris.append((a, b, d))
            tris.append((a, d, c))
    return verts, tris


def write_obj(path, verts, tris, comment):
    with open(path, "w") as f:
        for line in comment.splitlines():
            f.write("# " + line + "\n")
        for v in verts:
            f.write("v %.17g %.17g %.17g\n" % v)
        for t in tris:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def write_binary_stl(path, verts, tris):
    with open(path, "wb") as f:
        f.write(b"hopperflow silo".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            p = [verts[i] for i in t]
            u = [p[1][j] - p[0][j] for j in range(3)]
            w = [p[2][j] - p[0][j] for j in range(3)]
            n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
            norm = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<3f", *(x / norm for x in n)))
            for q in p:
                f.write(struct.pack("<3f", *q))
            f.write(struct.pack("<H", 0))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    # Reference cone.
    L, alpha, H, along, around = 10.0, 70.0, 64.0, 64, 256
    cot = 1 / math.tan(math.radians(alpha))
    profile = [(L / 2 + z * cot, z) for z in (H * i / along for i in range(along + 1))]
    v, t = revolve(profile, around)
    write_obj(os.path.join(here, "reference_cone.obj"), v, t,
              "hopperflow reference cone: outlet diameter 10 at z = 0, wall 70 deg to the horizontal, height 64\n"
              "made by geometry/make_hopper_meshes.py (%d x %d segments)" % (around, along))
    # Silo: cone then cylinder (a real crease at the junction: 30 degrees).
    L, alpha, R, H, around = 6.0, 60.0, 12.0, 40.0, 128
    cot = 1 / math.tan(math.radians(alpha))
    z_j = (R - L / 2) / cot
    profile = [(L / 2 + z * cot, z) for z in (z_j * i / 16 for i in range(17))]
    profile += [(R, z_j + (H - z_j) * i / 24) for i in range(1, 25)]
    v, t = revolve(profile, around)
    write_obj(os.path.join(here, "silo.obj"), v, t,
              "hopperflow silo: 60 deg cone from outlet diameter 6 to radius 12 (z = %.4f), cylinder to z = 40\n"
              "made by geometry/make_hopper_meshes.py" % z_j)
    write_binary_stl(os.path.join(here, "silo.stl"), v, t)


if __name__ == "__main__":
    main()
