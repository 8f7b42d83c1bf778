#!/usr/bin/env python3
"""Writes scenes/kitchen_mesh.yaml: scenes/kitchen.yaml with every box given as the unit cube mesh
(meshes/cube.stl) scaled to the box's size, at the same pose. Same layout, so planning on it against the box
kitchen measures what meshes cost (issue 14's benchmark)."""
import os

import yaml

SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
with open(os.path.join(SCENES, "kitchen.yaml")) as f:
    kitchen = yaml.safe_load(f)


def flow(v):
    return "[" + ", ".join(flow(x) if isinstance(x, list) else repr(x) for x in v) + "]"


lines = ["# scenes/kitchen.yaml with every box as meshes/cube.stl scaled to its size (scripts/make_kitchen_mesh.py).",
         "name: kitchen_mesh", "robot:", "  base:",
         f"    position: {flow(kitchen['robot']['base']['position'])}",
         f"    rotation: {flow(kitchen['robot']['base']['rotation'])}", "obstacles:"]
for o in kitchen["obstacles"]:
    assert o["type"] == "box"
    lines += [f"  - name: {o['name']}", "    type: mesh", "    file: meshes/cube.stl",
              f"    scale: {flow([2 * h for h in o['half_extents']])}", f"    center: {flow(o['center'])}",
              f"    rotation: {flow(o['rotation'])}"]
with open(os.path.join(SCENES, "kitchen_mesh.yaml"), "w") as f:
    f.write("\n".join(lines) + "\n")
