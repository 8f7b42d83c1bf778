#!/usr/bin/python3
"""Writes scenes/clouds/tabletop.ply: the surfaces of scenes/tabletop.yaml sampled on a 1 cm grid, as a fused
multi-view depth scan would see them (every face, with 1.5 mm of deterministic noise along the surface normal),
as a binary little-endian PLY of float x, y, z. Only the surfaces are sampled: the cloud is a shell, like a
camera's. The surfaces of the crate, block, bottle and ball standing on the table are sampled too; the table
top under them is left out where it is covered (no camera sees it). Re-running writes the same file."""
import math
import os
import struct

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "scenes", "tabletop.yaml")
OUT = os.path.join(HERE, "..", "scenes", "clouds", "tabletop.ply")
SPACING = 0.01
NOISE = 0.0015
rng = np.random.default_rng(14)


def rotation(o):
    r = o.get("rotation")
    if r is None:
        return np.eye(3)
    if isinstance(r, dict):
        w, x, y, z = r["quaternion"]
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    return np.array(r, dtype=float)


def grid(lo, hi):
    n = max(1, int(math.ceil((hi - lo) / SPACING)))
    return lo + (np.arange(n) + 0.5) * (hi - lo) / n


def box_surface(c, h, r):
    """Points and outward normals on the six faces, in the world."""
    pts, nrm = [], []
    for axis in range(3):
        u, v = [k for k in range(3) if k != axis]
        a, b = np.meshgrid(grid(-h[u], h[u]), grid(-h[v], h[v]), indexing="ij")
        for sign in (-1.0, 1.0):
            p = np.zeros((a.size, 3))
            p[:, u], p[:, v], p[:, axis] = a.ravel(), b.ravel(), sign * h[axis]
            n = np.zeros(3)
            n[axis] = sign
            pts.append(p @ r.T + c)
            nrm.append(np.tile(r @ n, (a.size, 1)))
    return np.vstack(pts), np.vstack(nrm)


def sphere_surface(c, radius):
    n = int(4 * math.pi * radius * radius / SPACING ** 2)
    k = np.arange(n) + 0.5  # Fibonacci lattice: even spacing
    z = 1 - 2 * k / n
    phi = k * math.pi * (3 - math.sqrt(5))
    d = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], axis=1)
    return c + radius * d, d


def capsule_surface(p1, p2, radius):
    axis = p2 - p1
    length = np.linalg.norm(axis)
    e = axis / length
    x = np.cross(e, [1.0, 0, 0] if abs(e[0]) < 0.9 else [0, 1.0, 0])
    x /= np.linalg.norm(x)
    y = np.cross(e, x)
    t, ang = np.meshgrid(grid(0, length), grid(0, 2 * math.pi * radius) / radius, indexing="ij")
    d = np.cos(ang.ravel())[:, None] * x + np.sin(ang.ravel())[:, None] * y
    side = p1 + t.ravel()[:, None] * e + radius * d
    caps = [sphere_surface(p, radius) for p in (p1, p2)]
    keep = [(cp - p1) @ e < 0 for cp, _ in caps[:1]] + [(cp - p2) @ e > 0 for cp, _ in caps[1:]]
    pts = np.vstack([side] + [cp[k] for (cp, _), k in zip(caps, keep)])
    nrm = np.vstack([d] + [cn[k] for (_, cn), k in zip(caps, keep)])
    return pts, nrm


def main():
    scene = yaml.safe_load(open(SCENE))
    obstacles = scene["obstacles"]
    pts, nrm = [], []
    for o in obstacles:
        if o["type"] == "box":
            p, n = box_surface(np.array(o["center"], float), np.array(o["half_extents"], float), rotation(o))
        elif o["type"] == "sphere":
            p, n = sphere_surface(np.array(o["center"], float), o["radius"])
        elif o["type"] == "capsule":
            p, n = capsule_surface(np.array(o["p1"], float), np.array(o["p2"], float), o["radius"])
        else:
            raise SystemExit("unexpected obstacle type " + o["type"])
        pts.append(p)
        nrm.append(n)
    pts, nrm = np.vstack(pts), np.vstack(nrm)
    # Drop surface points buried inside another obstacle (the table top under the crate, the panel's foot).
    inside = np.zeros(len(pts), bool)
    for o in obstacles:
        if o["type"] != "box":
            continue
        r = rotation(o)
        local = (pts - np.array(o["center"], float)) @ r
        inside |= np.all(np.abs(local) < np.array(o["half_extents"], float) - 1e-9, axis=1)
    pts, nrm = pts[~inside], nrm[~inside]
    pts = pts + rng.normal(0.0, NOISE, (len(pts), 1)) * nrm
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\n"
                 "comment the surfaces of tabletop.yaml on a 1 cm grid, 1.5 mm normal noise "
                 "(scripts/make_tabletop_cloud.py)\n"
                 "element vertex %d\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
                 % len(pts)).encode())
        f.write(pts.astype("<f4").tobytes())
    print("%s: %d points, %d bytes" % (OUT, len(pts), os.path.getsize(OUT)))


if __name__ == "__main__":
    main()
