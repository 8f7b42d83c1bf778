#!/usr/bin/env python3
"""Writes the small test meshes in scenes/meshes/: a unit cube (half extent 0.5, centred, 12 triangles) as
ASCII STL and as OBJ, so the mesh loader is exercised on both formats with a shape whose exact distance is
known (the box). Convex on purpose: MuJoCo collides with a mesh's convex hull."""
import os

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "meshes")
V = [((i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5) for i in range(8)]
# Two counter-clockwise triangles per face, seen from outside.
T = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
     (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]


def normal(t):
    a, b, c = (V[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])


def fmt(p):
    return " ".join(f"{x:g}" for x in p)


with open(os.path.join(HERE, "cube.stl"), "w") as f:
    f.write("solid cube\n")
    for t in T:
        f.write(f"  facet normal {fmt(normal(t))}\n    outer loop\n")
        for i in t:
            f.write(f"      vertex {fmt(V[i])}\n")
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid cube\n")
with open(os.path.join(HERE, "cube.obj"), "w") as f:
    f.write("# unit cube, 12 triangles (scripts/make_test_meshes.py)\n")
    for v in V:
        f.write(f"v {fmt(v)}\n")
    for t in T:
        f.write("f " + " ".join(str(i + 1) for i in t) + "\n")
