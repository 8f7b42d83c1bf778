"""The bad-input rules seen from Python: the module reads files through the same readers as the CLI, so
unknown keys, repeated names and joint lists that are no permutation are knotspan.InputError naming the file
and the path."""
import pytest

import knotspan

JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
          "wrist_3_joint"]


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_load_tasks_refuses_a_joint_named_twice_and_one_omitted(tmp_path, robot):
    joints = JOINTS[:5] + ["wrist_2_joint"]
    path = write(tmp_path, "t.yaml", f"joints: [{', '.join(joints)}]\n"
                                     "tasks:\n  - {start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 1]}\n")
    with pytest.raises(knotspan.InputError, match=r"joints\[5\]: joint 'wrist_2_joint' is listed twice"):
        knotspan.load_tasks(path, robot)


def test_load_tasks_refuses_an_unknown_key_and_names_the_nearest(tmp_path, robot):
    path = write(tmp_path, "t.yaml", f"joints: [{', '.join(JOINTS)}]\n"
                                     "tasks:\n  - {start: [0, 0, 0, 0, 0, 0], gaol: [0, 0, 0, 0, 0, 1]}\n")
    with pytest.raises(knotspan.InputError, match=r"tasks\[0\]\.gaol: unknown key 'gaol' \(did you mean 'goal'\?\)"):
        knotspan.load_tasks(path, robot)


def test_a_scene_with_a_misspelt_key_is_refused(tmp_path):
    path = write(tmp_path, "s.yaml", "obstacles:\n  - {name: b, type: box, center: [1, 1, 1], "
                                     "half_extents: [0.1, 0.1, 0.1], rotatoin: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n")
    with pytest.raises(knotspan.InputError, match=r"obstacles\[0\]\.rotatoin: unknown key .*did you mean 'rotation'"):
        knotspan.Scene(path)


def test_a_urdf_with_a_kinematic_loop_is_refused(tmp_path):
    import shutil
    for name in ("ur5e.urdf", "ur5e.collision.yaml", "ur5e.srdf"):
        shutil.copy(knotspan.data_path(f"models/{name}"), tmp_path / name)
    urdf = tmp_path / "ur5e.urdf"
    urdf.write_text(urdf.read_text().replace(
        "</robot>", '<joint name="loop_back" type="fixed"><parent link="tool0"/>'
                    '<child link="shoulder_link"/></joint>\n</robot>'))
    with pytest.raises(knotspan.InputError, match="is the child of two joints, 'loop_back' and 'shoulder_pan_joint'"):
        knotspan.Robot(str(urdf))
