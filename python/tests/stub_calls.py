"""Calls of knotspan's documented Python API (docs/python.md), type-checked by mypy against the stub in
test_stub.py: a valid call the stub refused would fail there. Not run."""
import numpy as np

import knotspan


def documented_calls() -> None:
    robot = knotspan.Robot(knotspan.data_path("models/ur5e.urdf"),
                           tool=knotspan.data_path("models/tools/gripper_2f85.yaml"))
    scene = knotspan.Scene(knotspan.data_path("scenes/kitchen.yaml"))
    tool_path: str = robot.tool
    in_scene = knotspan.robot_in_scene(scene, tool="")
    task = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[0]
    start = np.asarray(task["start"], dtype=np.float64)
    result = knotspan.plan(in_scene, scene, start, task["goal"])
    verdict = knotspan.verify(robot, scene, result)
    passed: bool = verdict.passed
    print(tool_path, passed, start.shape)
