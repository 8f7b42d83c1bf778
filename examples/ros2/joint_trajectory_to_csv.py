#!/usr/bin/python3
"""Convert a ROS 2 trajectory_msgs/JointTrajectory, as `ros2 topic echo` prints it (YAML), to the CSV that
`knotspan verify --csv` reads: t,<joint>_q...[,<joint>_qd...][,<joint>_qdd...].

    ros2 topic echo --once /arm_controller/joint_trajectory > traj.yaml
    examples/ros2/joint_trajectory_to_csv.py traj.yaml traj.csv
    knotspan verify --csv traj.csv --robot my/robot.urdf --scene my/scene.yaml

t is time_from_start (sec + nanosec / 1e9). Velocities and accelerations are written only when every point
has them for every joint (knotspan estimates missing ones by finite differences); efforts are ignored.
Bad input: one line on stderr naming the file and field, exit code 2, no output file.
"""
import csv
import math
import os
import sys

import yaml


class InputError(Exception):
    pass


def numbers(path, field, values, count):
    if not isinstance(values, list) or len(values) != count:
        raise InputError(f"{path}: {field}: expected {count} numbers, got {values!r}")
    out = []
    for i, v in enumerate(values):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"{path}: {field}[{i}]: {v!r} is not a finite number")
        out.append(float(v))
    return out


def read_message(path):
    try:
        with open(path) as f:
            # `ros2 topic echo` ends every message with '---'; the first one is the trajectory.
            docs = [d for d in yaml.safe_load_all(f) if d is not None]
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except yaml.YAMLError as e:
        raise InputError(f"{path}: malformed YAML: {str(e).splitlines()[0]}")
    if not docs or not isinstance(docs[0], dict):
        raise InputError(f"{path}: expected a JointTrajectory message (joint_names, points)")
    return docs[0]


def convert(path):
    msg = read_message(path)
    names = msg.get("joint_names")
    if not isinstance(names, list) or not names or not all(isinstance(n, str) and n for n in names):
        raise InputError(f"{path}: joint_names: expected a list of joint names")
    if len(set(names)) != len(names):
        raise InputError(f"{path}: joint_names: a joint is named twice")
    points = msg.get("points")
    if not isinstance(points, list) or len(points) < 2:
        raise InputError(f"{path}: points: expected at least 2 points")
    n = len(names)
    rows, has = [], {"velocities": True, "accelerations": True}
    for k, p in enumerate(points):
        where = f"points[{k}]"
        if not isinstance(p, dict):
            raise InputError(f"{path}: {where}: expected a JointTrajectoryPoint")
        stamp = p.get("time_from_start")
        if not isinstance(stamp, dict) or not isinstance(stamp.get("sec"), int) or not isinstance(
                stamp.get("nanosec"), int):
            raise InputError(f"{path}: {where}.time_from_start: expected {{sec, nanosec}} integers")
        t = stamp["sec"] + stamp["nanosec"] * 1e-9
        if rows and not t > rows[-1][0]:
            raise InputError(f"{path}: {where}.time_from_start: {t} s does not increase")
        row = [t, numbers(path, where + ".positions", p.get("positions"), n)]
        for key in ("velocities", "accelerations"):
            values = p.get(key) or []
            if values:
                row.append(numbers(path, f"{where}.{key}", values, n))
            else:
                has[key] = False
                row.append(None)
        rows.append(row)
    header = ["t"] + [j + "_q" for j in names]
    for key, suffix in (("velocities", "_qd"), ("accelerations", "_qdd")):
        if has[key]:
            header += [j + suffix for j in names]
    out = []
    for t, q, qd, qdd in rows:
        values = [t] + q + (qd if has["velocities"] else []) + (qdd if has["accelerations"] else [])
        out.append([repr(v) for v in values])
    return header, out


def main(argv):
    if len(argv) != 3:
        print("usage: joint_trajectory_to_csv.py TRAJECTORY.yaml OUT.csv", file=sys.stderr)
        return 2
    try:
        header, rows = convert(argv[1])
    except InputError as e:
        print(f"joint_trajectory_to_csv: error: {e}", file=sys.stderr)
        return 2
    tmp = argv[2] + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, argv[2])  # nothing half-written
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
