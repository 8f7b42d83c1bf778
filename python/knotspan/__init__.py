"""knotspan: time-optimal trajectories for robot arms (B-spline + SQP), verified in MuJoCo.

The compiled part lives in knotspan._knotspan; this file adds the helpers that need no C++.
"""
import os as _os

from ._knotspan import (ExecutionOptions, InputError, OutputError, Plan, ProblemOptions, Robot, Scene, SimError,
                        SimOptions, Verdict, VerifyOptions, clearance, load_tasks, plan, render, replan,
                        resolved_solver, verify, verify_plant)
from ._knotspan import __version__  # CMake's project(knotspan VERSION ...), as `knotspan --version` prints it
from ._data_dir import DATA_DIR as _DATA_DIR

__all__ = ["__version__", "InputError", "SimError", "OutputError", "Robot", "Scene", "Plan", "Verdict",
           "ProblemOptions", "VerifyOptions", "SimOptions", "ExecutionOptions", "plan", "replan", "resolved_solver",
           "verify", "verify_plant", "render", "load_tasks", "clearance", "data_path", "shipped_robot",
           "shipped_scene", "robot_for", "robot_in_scene"]


# The build tree's _data_dir.py names the source tree; the installed one share/knotspan relative to this folder.
_DATA_ROOT = _os.path.normpath(_os.path.join(_os.path.dirname(_os.path.abspath(__file__)), _DATA_DIR))


def data_path(relative: str = "") -> str:
    """Path of a shipped file (models/..., scenes/...): in the source tree for the build tree's package, in
    <prefix>/share/knotspan for an installed one. FileNotFoundError when that folder has no models/ (a package
    copied without its data)."""
    if not _os.path.isdir(_os.path.join(_DATA_ROOT, "models")):
        raise FileNotFoundError(f"knotspan data not found: {_DATA_ROOT} has no models/ (the package expects "
                                "share/knotspan of its install prefix)")
    return _os.path.join(_DATA_ROOT, relative) if relative else _DATA_ROOT


def shipped_robot(name: str = "ur5e") -> Robot:
    """A robot of the shipped models/ folder (data_path), e.g. "ur5e" or "ur10e"."""
    return Robot(data_path(f"models/{name}.urdf"))


def shipped_scene(name: str = "kitchen") -> Scene:
    """A scene of the shipped scenes/ folder (data_path), e.g. "kitchen"."""
    return Scene(data_path(f"scenes/{name}.yaml"))


def robot_for(scene: Scene) -> Robot:
    """The robot the scene names (as the CLI picks it), else the UR5e; with the tool the scene names, if any."""
    return robot_in_scene(scene)


def robot_in_scene(scene: Scene, urdf: str = "", side: str = "", srdf: str = "", tool: str = "",
                   payload=()) -> Robot:
    """The robot as the CLI picks it for `scene`: `urdf` (side, srdf) or the robot the scene names, else the
    UR5e; the tool is `tool` (like --tool), else the scene's robot.tool, else the side file's `tool:`. An error
    in a tool the scene names names the scene file and robot.tool."""
    if not urdf:
        urdf, scene_side, scene_srdf = scene.robot_files
        urdf = urdf or data_path("models/ur5e.urdf")
        side, srdf = side or scene_side, srdf or scene_srdf
    from_scene = not tool and scene.robot_tool
    try:
        return Robot(urdf, side, srdf, tool or scene.robot_tool, list(payload) or scene.robot_payload)
    except InputError as e:
        if from_scene and str(e).startswith(scene.robot_tool):
            raise InputError(f"{scene.file}: robot.tool: {e}") from e
        raise
