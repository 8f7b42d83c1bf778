"""The Python module against the C++ planner and the CLI: plans, round trips, errors, threads."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import knotspan


def test_plan_task0_succeeds_and_passes_mujoco(robot, scene, plan0):
    assert plan0.success, plan0.failure_reason
    assert plan0.failure_reason == ""
    assert 0.0 < plan0.duration < 10.0
    assert plan0.worst_margins and all(isinstance(v, float) for v in plan0.worst_margins.values())
    assert plan0.stats["n_eval"] > 0 and plan0.stats["attempts"] >= 1
    verdict = knotspan.verify(robot, scene, plan0)
    assert verdict.passed, verdict.violations
    assert verdict.violations == [] and verdict.goal_reached
    assert verdict.simulator_approximations == []  # the kitchen's boxes: MuJoCo measures capsule-box exactly


def test_sample_shapes_and_boundaries(robot, task0, plan0):
    t, q, qd, qdd = plan0.sample(200.0)
    n = len(t)
    assert n == int(np.ceil(plan0.duration * 200.0)) + 1
    assert q.shape == qd.shape == qdd.shape == (n, robot.dof)
    assert t[0] == 0.0 and t[-1] == plan0.duration and np.all(np.diff(t) > 0)
    np.testing.assert_allclose(q[0], task0["start"]["q"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(q[-1], task0["goal"]["q"], rtol=0, atol=1e-9)
    for a in (qd[0], qd[-1], qdd[0], qdd[-1]):
        np.testing.assert_allclose(a, 0.0, rtol=0, atol=1e-9)


def test_json_round_trip_reproduces_samples(plan0):
    text = plan0.to_json()
    assert json.loads(text)["duration_s"] == plan0.duration
    back = knotspan.Plan.from_json(text)
    assert back.duration == plan0.duration and back.success == plan0.success
    assert back.worst_margins == plan0.worst_margins and back.joint_names == plan0.joint_names
    for a, b in zip(plan0.sample(100.0), back.sample(100.0)):
        np.testing.assert_array_equal(a, b)
    assert back.to_json() == text


def test_bad_json_names_the_field():
    with pytest.raises(knotspan.InputError, match=r"<json>.*knots"):
        knotspan.Plan.from_json('{"degree": 5, "num_control_points": 16}')
    with pytest.raises(knotspan.InputError, match="malformed JSON"):
        knotspan.Plan.from_json("{not json")


def test_wrong_joint_count_is_input_error(robot, scene, task0):
    with pytest.raises(knotspan.InputError, match=r"start: expected 6 values, got 5"):
        knotspan.plan(robot, scene, task0["start"]["q"][:5], task0["goal"]["q"])
    with pytest.raises(knotspan.InputError, match=r"goal_qd: expected 6 values"):
        knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], goal_qd=[0.0])
    assert issubclass(knotspan.InputError, ValueError)


def test_bad_options_and_limits_are_input_errors(robot, scene, task0):
    s, g = task0["start"]["q"], task0["goal"]["q"]
    with pytest.raises(knotspan.InputError, match="nosuch"):
        knotspan.plan(robot, scene, s, g, method="nosuch")
    with pytest.raises(knotspan.InputError, match="nosuch"):
        knotspan.plan(robot, scene, s, g, solver="nosuch")
    with pytest.raises(knotspan.InputError, match="time_limit"):
        knotspan.plan(robot, scene, s, g, time_limit=0.0)
    beyond = np.array(s)
    beyond[0] = robot.upper[0] + 1.0
    with pytest.raises(knotspan.InputError, match="start"):
        knotspan.plan(robot, scene, beyond, g)


def test_missing_files_are_named(tmp_path):
    missing = str(tmp_path / "nosuch.urdf")
    with pytest.raises(knotspan.InputError, match="nosuch.urdf"):
        knotspan.Robot(missing)
    with pytest.raises(knotspan.InputError, match="nosuch.yaml"):
        knotspan.Scene(str(tmp_path / "nosuch.yaml"))


def test_scene_tool_is_attached_like_the_cli_and_named_when_bad(tmp_path):
    (tmp_path / "tools").mkdir()
    tool = tmp_path / "tools" / "g.yaml"
    tool.write_text(open(knotspan.data_path("models/tools/gripper_2f85.yaml")).read())
    text = open(knotspan.data_path("scenes/kitchen.yaml")).read()
    scene_file = tmp_path / "kitchen.yaml"
    scene_file.write_text(text.replace("robot:\n", "robot:\n  tool: tools/g.yaml\n", 1))
    scene = knotspan.Scene(str(scene_file))
    assert scene.robot_tool == str(tool)
    assert knotspan.robot_for(scene).tool == str(tool)
    gripper = knotspan.data_path("models/tools/gripper_2f85.yaml")
    assert knotspan.robot_in_scene(scene, tool=gripper).tool == gripper  # like --tool
    tool.unlink()
    with pytest.raises(knotspan.InputError, match=r"kitchen.yaml: robot.tool: .*g.yaml: cannot open"):
        knotspan.robot_for(scene)


def test_same_seed_same_duration_as_cli(plan0):
    cli = os.environ.get("KNOTSPAN_CLI") or os.path.join(os.path.dirname(knotspan.__file__), "..", "..",
                                                         "apps", "knotspan")
    if not os.path.exists(cli):
        pytest.skip("the knotspan program is not built")
    out = subprocess.run([cli, "plan", "--task", "0", "--seed", "1", "--json", "--out",
                          os.path.join(os.environ.get("TMPDIR", "/tmp"), f"knotspan-py-cli-{os.getpid()}")],
                         check=True, capture_output=True, text=True).stdout
    summary = json.loads(out)
    plan = summary.get("plan", summary)
    assert plan["success"]
    assert plan["duration_s"] == plan0.duration


def test_concurrent_plans_match_sequential(robot, scene):
    tasks = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[:4]
    solve = lambda t: knotspan.plan(robot, scene, t["start"]["q"], t["goal"]["q"], seed=3)  # noqa: E731
    sequential = [solve(t) for t in tasks]
    parallel = [None] * len(tasks)

    def worker(i):
        parallel[i] = solve(tasks[i])

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(len(tasks))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for a, b in zip(sequential, parallel):
        assert b is not None
        assert (a.success, a.duration) == (b.success, b.duration)
        for x, y in zip(a.sample(50.0), b.sample(50.0)):
            np.testing.assert_array_equal(x, y)


def test_render_writes_the_video(robot, scene, plan0, tmp_path):
    if not any(os.access(os.path.join(d, "ffmpeg"), os.X_OK) for d in os.environ.get("PATH", "").split(":")):
        pytest.skip("ffmpeg is not on PATH")
    path = knotspan.render(robot, scene, plan0, str(tmp_path / "clip.mp4"), width=160, height=120, fps=10.0)
    assert path.endswith("clip.mp4") and os.path.getsize(path) > 0
    # yuv420p needs an even size: bad input, found before any work.
    with pytest.raises(knotspan.InputError, match="width: must be an even number"):
        knotspan.render(robot, scene, plan0, str(tmp_path / "odd.mp4"), width=161, height=120)
    assert not (tmp_path / "odd.mp4").exists()


def test_gil_is_released_while_planning(robot, scene, task0):
    # With the GIL held, this thread could not run a single iteration until plan() returned.
    done = threading.Event()
    worker = threading.Thread(
        target=lambda: (knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"]), done.set()))
    ticks = 0
    worker.start()
    while not done.is_set() and worker.is_alive():
        ticks += 1
    worker.join()
    assert ticks > 1000


def test_payload_loads_the_robot_like_the_cli(robot, scene, task0, tmp_path):
    loaded = knotspan.Robot(robot.urdf, payload=[2.0, 0.0, 0.0, 0.05])
    assert loaded.payload[:4] == [2.0, 0.0, 0.0, 0.05]
    assert robot.payload == []
    plan = knotspan.plan(loaded, scene, task0["start"]["q"], task0["goal"]["q"], seed=1)
    assert json.loads(plan.to_json())["payload"]["mass_kg"] == 2.0
    # A verdict is for the payload planned for: another robot payload is refused unless forced, as the CLI does.
    with pytest.raises(knotspan.InputError, match="the plan was planned for 2 kg"):
        knotspan.verify(robot, scene, plan)
    with pytest.raises(knotspan.InputError, match="force_model=True"):
        knotspan.verify_plant(robot, scene, plan, "payload=1", samples=0, margins=False)
    assert knotspan.verify(loaded, scene, plan).passed
    assert isinstance(knotspan.verify(robot, scene, plan, force_model=True), knotspan.Verdict)
    with pytest.raises(knotspan.InputError, match="payload: -1 kg is not a mass"):
        knotspan.Robot(robot.urdf, payload=[-1.0])
    with pytest.raises(knotspan.InputError, match="payload: expected MASS"):
        knotspan.Robot(robot.urdf, payload=[1.0, 0.0])
    with_scene = tmp_path / "kitchen.yaml"
    text = open(scene.file).read().replace("robot:\n", "robot:\n  payload: {mass: 1.5}\n", 1)
    with_scene.write_text(text)
    assert knotspan.robot_in_scene(knotspan.Scene(str(with_scene))).payload[0] == 1.5
