#!/usr/bin/env python3
"""Write a knotspan scene's boxes, spheres and cylinders as a moveit_msgs/PlanningScene YAML (as `ros2 topic
echo` prints it): the objects in the frame `world`, the robot's base as the virtual joint's transform. Rotations
are projected to the nearest proper rotation first, as knotspan reads them."""
import argparse
import sys

import numpy as np
import yaml


def nearest_rotation(m):
    u, _, vt = np.linalg.svd(np.asarray(m, dtype=float))
    r = u @ vt
    if np.linalg.det(r) < 0:
        sys.exit("a rotation is a reflection")
    return r


def quaternion(r):
    # x, y, z, w (MoveIt's order), w >= 0
    t = np.trace(r)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0] * 4
        q[i] = 0.25 * s
        q[j] = (r[j, i] + r[i, j]) / s
        q[k] = (r[k, i] + r[i, k]) / s
        q[3] = (r[k, j] - r[j, k]) / s
    q = np.array(q) * (1.0 if q[3] >= 0 else -1.0)
    return dict(zip("xyzw", (float(v) for v in q)))


def pose(center, rotation):
    return {"position": dict(zip("xyz", (float(v) for v in center))), "orientation": quaternion(rotation)}


def axis_rotation(axis):
    z = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    x = np.cross([0.0, 0.0, 1.0] if abs(z[2]) < 0.9 else [1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("scene")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    s = yaml.safe_load(open(a.scene))
    objects = []
    for o in s["obstacles"]:
        t = o["type"]
        if t == "box":
            prim = {"type": 1, "dimensions": [2.0 * float(h) for h in o["half_extents"]]}
            at = pose(o["center"], nearest_rotation(o.get("rotation", np.eye(3))))
        elif t == "sphere":
            prim = {"type": 2, "dimensions": [float(o["radius"])]}
            at = pose(o["center"], np.eye(3))
        elif t == "cylinder":
            prim = {"type": 3, "dimensions": [float(o["length"]), float(o["radius"])]}
            r = nearest_rotation(o["rotation"]) if "rotation" in o else axis_rotation(o["axis"])
            at = pose(o["center"], r)
        else:
            sys.exit(f"obstacle {o['name']}: a {t} has no MoveIt primitive here")
        objects.append({"header": {"frame_id": "world"}, "pose": at, "id": o["name"],
                        "primitives": [prim], "primitive_poses": [pose([0, 0, 0], np.eye(3))], "operation": 0})
    base = s.get("robot", {}).get("base", {"position": [0, 0, 0]})
    r = nearest_rotation(base.get("rotation", np.eye(3)))
    b = pose(base["position"], r)
    scene = {
        "name": s.get("name", "scene"),
        "robot_state": {"multi_dof_joint_state": {
            "header": {"frame_id": "world"}, "joint_names": ["virtual_joint"],
            "transforms": [{"translation": b["position"], "rotation": b["orientation"]}]},
            "attached_collision_objects": [], "is_diff": False},
        "world": {"collision_objects": objects},
        "is_diff": False,
    }
    with open(a.out, "w") as f:
        f.write(f"# {s.get('name', 'scene')} as a moveit_msgs/PlanningScene, written by scripts/scene-to-moveit.py "
                f"from {a.scene}\n")
        yaml.safe_dump(scene, f, sort_keys=False, default_flow_style=None, width=120)


if __name__ == "__main__":
    main()
