"""Shared fixtures: the shipped UR5e in the kitchen, task 0, and one plan of it (planned once per session)."""
import pytest

import knotspan


@pytest.fixture(scope="session")
def scene():
    return knotspan.shipped_scene("kitchen")


@pytest.fixture(scope="session")
def robot(scene):
    return knotspan.robot_for(scene)


@pytest.fixture(scope="session")
def task0(robot):
    return knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[0]


@pytest.fixture(scope="session")
def plan0(robot, scene, task0):
    return knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1)


@pytest.fixture(scope="session")
def knotspan_cli():
    """The knotspan program of this build (KNOTSPAN_CLI, else beside the module); skips when it is not built."""
    import os
    path = os.environ.get("KNOTSPAN_CLI") or os.path.join(os.path.dirname(knotspan.__file__), "..", "..",
                                                          "apps", "knotspan")
    if not os.path.exists(path):
        pytest.skip("the knotspan program is not built")
    return path
