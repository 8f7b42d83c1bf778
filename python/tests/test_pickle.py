"""Robot, Scene and Plan pickle by content: each unpickles to the same model (planning with it gives the same
trajectory) or the same plan (every field), also where the files it was read from are gone; a state from
another format, with an unknown field or a file name that climbs out of its folder is an InputError."""
import os
import pickle
import shutil

import numpy as np
import pytest

import knotspan


def same_trajectory(a, b):
    """Bit for bit: the duration and the samples at 100 Hz."""
    assert a.duration == b.duration
    for x, y in zip(a.sample(100.0), b.sample(100.0)):
        np.testing.assert_array_equal(x, y)


def replanned(robot, scene, task):
    return knotspan.plan(robot, scene, task["start"]["q"], task["goal"]["q"], seed=1)


@pytest.fixture()
def moved_models(tmp_path):
    """A copy of models/ and scenes/ in a folder of its own, and a scene there that names the robot, its tool
    and a payload by relative path, with mesh obstacles: everything a pickle must carry."""
    for d in ("models", "scenes"):
        shutil.copytree(knotspan.data_path(d), tmp_path / d)
    with open(knotspan.data_path("scenes/kitchen_mesh.yaml")) as f:
        text = f.read()
    head, obstacles = text.split("obstacles:", 1)
    scene = tmp_path / "scenes" / "named_robot.yaml"
    scene.write_text(
        "name: named_robot\n"
        "robot:\n"
        "  urdf: ../models/ur5e.urdf\n"
        "  tool: ../models/tools/gripper_2f85.yaml\n"
        "  payload: {mass: 0.5, center_of_mass: [0, 0, 0.05], inertia: {ixx: 0.001, iyy: 0.001, izz: 0.001}}\n"
        "  base:\n"
        "    position: [-0.5, -0.3, 0.35]\n"
        "    rotation: [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]\n"
        "obstacles:" + obstacles)
    return tmp_path, str(scene)


# Properties that name files: an unpickled model's name its private copies (compared by content instead).
PATHS = {"urdf", "side", "srdf", "tool", "file", "robot_files", "robot_tool"}


def properties(cls):
    return [n for n in dir(cls) if isinstance(getattr(cls, n), property) and n not in PATHS]


def assert_same_properties(a, b):
    """Every property of the class (a property added later is covered without naming it here)."""
    names = properties(type(a))
    assert names
    for name in names:
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=name)
        else:
            assert x == y, name


def test_a_robot_and_a_scene_unpickle_to_the_same_models(robot, scene, task0, plan0):
    r, s = pickle.loads(pickle.dumps(robot)), pickle.loads(pickle.dumps(scene))
    assert_same_properties(r, robot)
    assert_same_properties(s, scene)
    # Not where the originals are: the files the copies were read from are the pickled bytes.
    assert os.path.dirname(r.urdf) != os.path.dirname(robot.urdf)
    for a, b in ((r.urdf, robot.urdf), (r.side, robot.side), (r.srdf, robot.srdf), (s.file, scene.file)):
        with open(a, "rb") as fa, open(b, "rb") as fb:
            assert fa.read() == fb.read()
    same_trajectory(replanned(r, s, task0), plan0)


def test_models_travel_without_their_files(moved_models, task0):
    folder, scene_file = moved_models
    scene = knotspan.Scene(scene_file)
    robot = knotspan.robot_in_scene(scene)
    assert robot.tool and robot.payload and any(o["kind"] == "mesh" for o in scene.obstacle_shapes)
    robot_bytes, scene_bytes = pickle.dumps(robot), pickle.dumps(scene)
    local = replanned(robot, scene, task0)
    shutil.rmtree(folder)  # as on another machine: none of the files remain
    r, s = pickle.loads(robot_bytes), pickle.loads(scene_bytes)
    assert (r.name, r.payload, r.joint_names) == (robot.name, robot.payload, robot.joint_names)
    assert os.path.basename(r.tool) == "gripper_2f85.yaml"
    np.testing.assert_array_equal(r.effort_limit, robot.effort_limit)
    shapes = [dict(o, file=os.path.basename(o["file"])) if "file" in o else o for o in s.obstacle_shapes]
    expected = [dict(o, file=os.path.basename(o["file"])) if "file" in o else o for o in scene.obstacle_shapes]
    assert shapes == expected
    # The scene's own robot block still resolves, to the pickled robot's files.
    again = knotspan.robot_in_scene(s)
    assert (again.payload, os.path.basename(again.tool)) == (robot.payload, "gripper_2f85.yaml")
    same_trajectory(replanned(r, s, task0), local)
    same_trajectory(replanned(again, s, task0), local)


def test_a_scene_file_named_by_absolute_path_must_be_the_same_when_unpickled(tmp_path):
    mesh = tmp_path / "cube.obj"
    shutil.copy(knotspan.data_path("scenes/meshes/cube.obj"), mesh)
    scene_file = tmp_path / "abs.yaml"
    scene_file.write_text(f"obstacles:\n  - {{name: cube, type: mesh, file: {mesh}, scale: 0.1}}\n")
    state = pickle.dumps(knotspan.Scene(str(scene_file)))
    assert pickle.loads(state).obstacle_shapes[0]["file"] == str(mesh)  # the same file: fine
    mesh.write_text(mesh.read_text().replace("v 0.5 0.5 0.5", "v 0.6 0.5 0.5"))  # another valid mesh
    with pytest.raises(knotspan.InputError, match=f"^{mesh}: .*not the file the Scene was pickled with"):
        pickle.loads(state)


def test_a_plan_unpickles_with_every_field(robot, scene, task0, plan0):
    back = pickle.loads(pickle.dumps(plan0))
    same_trajectory(back, plan0)
    assert back.to_json() == plan0.to_json()  # the record: boundary states, method, models, solver block
    assert_same_properties(back, plan0)
    assert {"success", "duration", "worst_constraint", "stats", "notes"} <= set(properties(knotspan.Plan))
    # It is a plan replan() starts from (its trajectory, as a plan from from_json).
    again = knotspan.replan(robot, scene, back, task0["start"]["q"], task0["goal"]["q"], seed=1)
    assert again.success


def test_a_plan_loaded_from_json_keeps_having_no_verdict(plan0):
    loaded = knotspan.Plan.from_json(plan0.to_json())
    back = pickle.loads(pickle.dumps(loaded))
    assert back.to_json() == loaded.to_json()
    same_trajectory(back, plan0)


def fresh(cls, state):
    obj = cls.__new__(cls)
    obj.__setstate__(state)
    return obj


def test_bad_states_are_input_errors(robot, scene, plan0):
    plan_state = plan0.__getstate__()
    with pytest.raises(knotspan.InputError, match="^pickle: a Plan pickled by another knotspan version"):
        fresh(knotspan.Plan, dict(plan_state, format=99))
    unknown = dict(plan_state, fields=dict(plan_state["fields"], colour="red"))
    with pytest.raises(knotspan.InputError, match="^pickle: unknown Plan field 'colour'"):
        fresh(knotspan.Plan, unknown)
    wrong = dict(plan_state, fields=dict(plan_state["fields"], success="yes"))
    with pytest.raises(knotspan.InputError, match="^pickle: success: a value of the wrong type"):
        fresh(knotspan.Plan, wrong)
    robot_state = robot.__getstate__()
    with pytest.raises(knotspan.InputError, match="^pickle: a Robot pickled by another knotspan version"):
        fresh(knotspan.Robot, dict(robot_state, format=0))
    for bad in ("../ur5e.urdf", "/etc/ur5e.urdf", "a/../../ur5e.urdf"):
        files = dict(robot_state["files"])
        files[bad] = files.pop(robot_state["urdf"])
        with pytest.raises(knotspan.InputError, match=f"^pickle: file name '{bad}' is not a plain path"):
            fresh(knotspan.Robot, dict(robot_state, files=files, urdf=bad))
    scene_state = scene.__getstate__()
    with pytest.raises(knotspan.InputError, match="^pickle: a Scene pickled by another knotspan version"):
        fresh(knotspan.Scene, dict(scene_state, format=2))


def test_scene_from_yaml_text_is_the_scene_of_the_file():
    path = knotspan.data_path("scenes/kitchen_mesh.yaml")
    with open(path) as f:
        text = f.read()
    from_file = knotspan.Scene(path)
    from_text = knotspan.Scene.from_yaml(text, base_dir=knotspan.data_path("scenes"))
    assert (from_text.name, from_text.obstacle_shapes) == (from_file.name, from_file.obstacle_shapes)
    # Relative names resolve against the working directory by default.
    cwd = os.getcwd()
    try:
        os.chdir(knotspan.data_path("scenes"))
        assert knotspan.Scene.from_yaml(text).obstacle_shapes == from_file.obstacle_shapes
    finally:
        os.chdir(cwd)
    # A scene built in code pickles like any other.
    assert pickle.loads(pickle.dumps(from_text)).obstacle_shapes == from_file.obstacle_shapes


def test_scene_from_yaml_errors_name_the_text_and_field():
    with pytest.raises(knotspan.InputError, match="^Scene.from_yaml: "):
        knotspan.Scene.from_yaml("scenes/kitchen.yaml")  # a path is text, not a file to open
    with pytest.raises(knotspan.InputError, match=r"^Scene.from_yaml: obstacles\[0\]\.radius"):
        knotspan.Scene.from_yaml("obstacles:\n  - {name: ball, type: sphere, center: [0, 0, 0], radius: -1}\n")
    with pytest.raises(knotspan.InputError, match="^Scene.from_yaml: not YAML"):
        knotspan.Scene.from_yaml("obstacles: [\n")


def test_obstacle_shapes_give_each_kind_its_numbers(scene):
    shapes = {o["name"]: o for o in scene.obstacle_shapes}
    assert list(shapes) == scene.obstacles
    box = shapes["cupboard_top"]
    assert box["kind"] == "box"
    assert box["center"] == pytest.approx([0.427, -0.29838, 1.5298])
    assert box["half_extents"] == pytest.approx([0.36029, 0.84629, 0.03])
    assert box["rotation"] == [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    # The bounding sphere holds the box's corners.
    assert box["bound_radius"] >= np.linalg.norm(box["half_extents"]) - 1e-12
