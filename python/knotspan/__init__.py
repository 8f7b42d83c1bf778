"""knotspan: time-optimal trajectories for robot arms (B-spline + SQP), verified in MuJoCo.

The compiled part lives in knotspan._knotspan; this file adds the helpers that need no C++.
"""
from ._knotspan import (ExecutionOptions, InputError, Plan, ProblemOptions, Robot, Scene, SimError, SimOptions,
                        Verdict, VerifyOptions, data_path, load_tasks, plan, render, replan, resolved_solver,
                        verify)

__all__ = ["InputError", "SimError", "Robot", "Scene", "Plan", "Verdict", "ProblemOptions", "VerifyOptions",
           "SimOptions", "ExecutionOptions", "plan", "replan", "resolved_solver", "verify", "render", "load_tasks",
           "data_path",
           "shipped_robot", "shipped_scene", "robot_for"]


def shipped_robot(name: str = "ur5e") -> Robot:
    """A robot of the source tree's models/ folder, e.g. "ur5e" or "ur10e"."""
    return Robot(data_path(f"models/{name}.urdf"))


def shipped_scene(name: str = "kitchen") -> Scene:
    """A scene of the source tree's scenes/ folder, e.g. "kitchen"."""
    return Scene(data_path(f"scenes/{name}.yaml"))


def robot_for(scene: Scene) -> Robot:
    """The robot the scene names (as the CLI picks it), else the UR5e."""
    urdf, side, srdf = scene.robot_files
    return Robot(urdf, side, srdf) if urdf else shipped_robot("ur5e")
