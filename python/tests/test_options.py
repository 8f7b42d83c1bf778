"""ProblemOptions, VerifyOptions, SimOptions, ExecutionOptions and replan(): the C++ defaults, round trips,
the CLI's results for the same non-default options, and bad values named."""
import json
import os
import pickle
import subprocess
import threading

import numpy as np
import pytest

import knotspan


def cli_path():
    cli = os.environ.get("KNOTSPAN_CLI") or os.path.join(os.path.dirname(knotspan.__file__), "..", "..",
                                                         "apps", "knotspan")
    if not os.path.exists(cli):
        pytest.skip("the knotspan program is not built")
    return cli


def run_cli(*args, exit_code=0):
    done = subprocess.run([cli_path(), *args], capture_output=True, text=True)
    assert done.returncode == exit_code, done.stderr
    return done.stdout


# --- ProblemOptions ------------------------------------------------------------------------------------------

def test_problem_options_defaults_are_the_cpp_ones():
    o = knotspan.ProblemOptions()
    assert (o.degree, o.num_control, o.samples_per_span) == (5, 16, 10)
    assert (o.safety_margin_m, o.solver_limit_scale, o.solver_clearance_margin_m) == (0.0, 0.99, 0.0015)
    assert o.backend == "fast"


def test_problem_options_round_trip():
    o = knotspan.ProblemOptions(num_control=12, samples_per_span=7, backend="fcl", solver_limit_scale=0.98)
    assert o != knotspan.ProblemOptions()
    assert eval(repr(o), {"knotspan": knotspan}) == o
    assert pickle.loads(pickle.dumps(o)) == o
    o.num_control = 20
    assert o.num_control == 20 and o != pickle.loads(pickle.dumps(knotspan.ProblemOptions(num_control=12)))


def test_bad_problem_options_name_the_field():
    with pytest.raises(knotspan.InputError, match=r"K: must be at least 7 for degree 5 \(got 3\)"):
        knotspan.ProblemOptions(num_control=3)
    o = knotspan.ProblemOptions()
    with pytest.raises(knotspan.InputError, match=r"samples per span: must be positive \(got 0\)"):
        o.samples_per_span = 0
    assert o.samples_per_span == 10  # a refused value leaves the options as they were
    with pytest.raises(knotspan.InputError, match=r"solver limit scale: must be in \(0, 1\]"):
        o.solver_limit_scale = 1.5
    with pytest.raises(knotspan.InputError, match="solver limit scale"):
        o.solver_limit_scale = float("nan")
    with pytest.raises(knotspan.InputError, match="safety margin: must not be negative"):
        o.safety_margin_m = -0.01
    with pytest.raises(knotspan.InputError, match="solver clearance margin: must not be negative"):
        knotspan.ProblemOptions(solver_clearance_margin_m=-1e-3)
    with pytest.raises(knotspan.InputError, match="degree: must be at least 3"):
        o.degree = 2
    with pytest.raises(knotspan.InputError, match="backend: unknown backend 'exact' \\(fast or fcl\\)"):
        o.backend = "exact"
    with pytest.raises(TypeError, match="unknown option 'K'"):
        knotspan.ProblemOptions(K=12)
    assert o == knotspan.ProblemOptions()


def test_non_default_problem_options_give_the_cli_plan(robot, scene, task0, tmp_path):
    options = knotspan.ProblemOptions(num_control=12, samples_per_span=8)
    plan = knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1, problem=options)
    assert plan.success, plan.failure_reason
    assert json.loads(plan.to_json())["num_control_points"] == 12
    out = run_cli("plan", "--task", "0", "--seed", "1", "-K", "12", "--samples-per-span", "8", "--json",
                  "--out", str(tmp_path / "cli"))
    summary = json.loads(out)
    cli = summary.get("plan", summary)
    assert cli["success"]
    assert cli["duration_s"] == plan.duration
    # ... and not the default problem's plan.
    default = knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1)
    assert default.duration != plan.duration
    with open(tmp_path / "cli" / "trajectory.json") as f:
        recorded = json.load(f)
    assert recorded["control_points"] == json.loads(plan.to_json())["control_points"]


# --- VerifyOptions, SimOptions, ExecutionOptions -------------------------------------------------------------

def test_verify_options_defaults_and_round_trip():
    v = knotspan.VerifyOptions()
    assert (v.limit_tolerance, v.penetration_tolerance) == (1e-3, 0.0)
    assert (v.max_tcp_tracking_error, v.max_joint_tracking_error, v.max_torque_model_error) == (1e-3, 2e-3, 12.0)
    assert v.check_settle_phase and v.csv_stride == 1 and not v.keep_series
    s, e = knotspan.SimOptions(), knotspan.ExecutionOptions()
    assert (s.timestep_s, s.contact_margin_m) == (1e-3, 0.005)
    assert (e.settle_time, e.damping_ratio, e.feedback) == (0.5, 1.0, True)
    assert e.bandwidth == pytest.approx(2 * np.pi * 10, rel=1e-15)
    for o in (knotspan.VerifyOptions(limit_tolerance=0.01, keep_series=True), knotspan.SimOptions(timestep_s=5e-4),
              knotspan.ExecutionOptions(settle_time=0.25)):
        assert eval(repr(o), {"knotspan": knotspan}) == o
        assert pickle.loads(pickle.dumps(o)) == o


def test_bad_verify_options_name_the_field():
    cases = [(knotspan.VerifyOptions, "limit_tolerance", -1e-3, "must be a finite number >= 0"),
             (knotspan.VerifyOptions, "penetration_tolerance", float("inf"), "must be a finite number >= 0"),
             (knotspan.VerifyOptions, "max_tcp_tracking_error", 0.0, "must be a finite number > 0"),
             (knotspan.VerifyOptions, "max_joint_tracking_error", -1.0, "must be a finite number > 0"),
             (knotspan.VerifyOptions, "max_torque_model_error", float("nan"), "must be a finite number > 0"),
             (knotspan.VerifyOptions, "csv_stride", 0, "must be at least 1"),
             (knotspan.SimOptions, "timestep_s", 0.005, r"must be in \(0, 0.002\] s"),
             (knotspan.SimOptions, "contact_margin_m", -0.001, "must be a finite number >= 0"),
             (knotspan.ExecutionOptions, "settle_time", -0.1, "must be a finite number >= 0"),
             (knotspan.ExecutionOptions, "bandwidth", 0.0, "must be a finite number > 0"),
             (knotspan.ExecutionOptions, "goal_position_tolerance", 0.0, "must be a finite number > 0")]
    for cls, field, value, message in cases:
        with pytest.raises(knotspan.InputError, match=f"{field}: {message}"):
            cls(**{field: value})
        o = cls()
        with pytest.raises(knotspan.InputError, match=field):
            setattr(o, field, value)
        assert o == cls()


def test_verify_series_and_timestep(robot, scene, plan0):
    # Default: no series (a third of the verifier's time goes into storing it).
    assert knotspan.verify(robot, scene, plan0).series is None
    dt = 2e-3
    verdict = knotspan.verify(robot, scene, plan0, knotspan.VerifyOptions(keep_series=True),
                              sim=knotspan.SimOptions(timestep_s=dt))
    assert verdict.passed, verdict.violations
    s = verdict.series
    n = len(s["t"])
    assert n == verdict.steps
    np.testing.assert_allclose(np.diff(s["t"]), dt, rtol=1e-9)
    for key in ("q", "qd", "qdd", "q_des", "tau_cmd", "tau_applied", "tau_ff"):
        assert s[key].shape == (n, robot.dof)
    # The series and the summary are the same run.
    assert np.max(s["tcp_speed"]) == verdict.max_tcp_speed
    assert [j["max_torque_applied"] for j in verdict.joints] == list(np.max(np.abs(s["tau_applied"]), axis=0))
    # Executed in MuJoCo, the arm follows the plan: sampled q within the tracking bound of the plan's q.
    _, q_plan, _, _ = plan0.sample(1.0 / dt)
    m = min(len(q_plan), n)
    assert np.max(np.abs(s["q"][:m] - s["q_des"][:m])) <= 2e-3
    np.testing.assert_allclose(s["q_des"][m - 1], q_plan[m - 1], atol=1e-9)


def test_verify_options_give_the_cli_verdict(robot, scene, plan0, tmp_path):
    folder = tmp_path / "plan"
    folder.mkdir()
    (folder / "trajectory.json").write_text(plan0.to_json())
    run_cli("verify", str(folder / "trajectory.json"), "--timestep", "0.0005", "--limit-tolerance", "0.02",
            "--max-torque-model-error", "0.05", "--no-plot", exit_code=4)  # 4: failed in MuJoCo
    with open(folder / "verify.json") as f:
        cli = json.load(f)
    verdict = knotspan.verify(robot, scene, plan0,
                              knotspan.VerifyOptions(limit_tolerance=0.02, max_torque_model_error=0.05),
                              sim=knotspan.SimOptions(timestep_s=5e-4))
    # A bound this tight fails on the torque model check in both, with the same numbers.
    assert cli["passed"] is False and verdict.passed is False
    assert cli["execution"]["steps"] == verdict.steps
    assert cli["tcp"]["max_speed"] == verdict.max_tcp_speed
    assert cli["max_torque_model_error"] == verdict.max_torque_model_error
    assert cli["limit_tolerance"] == verdict.limit_tolerance == 0.02
    assert [(v["check"], v["subject"], v["first_time"]) for v in cli["violations"]] == \
        [(v["check"], v["subject"], v["first_time"]) for v in verdict.violations]
    assert any(v["check"] == "torque_model" for v in verdict.violations)


def test_limit_tolerance_keyword_overrides_options(robot, scene, plan0):
    v = knotspan.verify(robot, scene, plan0, knotspan.VerifyOptions(limit_tolerance=0.5), limit_tolerance=0.0)
    assert v.limit_tolerance == 0.0
    with pytest.raises(knotspan.InputError, match="limit_tolerance"):
        knotspan.verify(robot, scene, plan0, limit_tolerance=-1.0)


# --- replan --------------------------------------------------------------------------------------------------

def moved_goal(task0):
    goal = np.array(task0["goal"]["q"], dtype=float)
    goal[0] += 0.05
    goal[4] -= 0.04
    return goal


def test_replan_meets_the_new_goal_and_verifies(robot, scene, task0, plan0):
    goal = moved_goal(task0)
    warm = knotspan.replan(robot, scene, plan0, task0["start"]["q"], goal, seed=1)
    assert warm.success, warm.failure_reason
    t, q, qd, _ = warm.sample(100.0)
    np.testing.assert_allclose(q[0], task0["start"]["q"], atol=1e-9)
    np.testing.assert_allclose(q[-1], goal, atol=1e-9)
    np.testing.assert_allclose(qd[-1], 0.0, atol=1e-9)
    assert knotspan.verify(robot, scene, warm).passed
    cold = knotspan.plan(robot, scene, task0["start"]["q"], goal, seed=1)
    assert cold.success
    # Both are time-optimal for the same problem (the README's warm/cold median ratio is 1).
    assert warm.duration == pytest.approx(cold.duration, rel=0.05)
    # The warm start is used, not a cold plan in disguise: it needs fewer evaluations than planning anew.
    assert warm.stats["n_eval"] < cold.stats["n_eval"]


def test_replan_from_json_equals_replan_from_the_plan(robot, scene, task0, plan0):
    # With SLSQP the warm start is the trajectory alone, so one read back from trajectory.json is the same.
    goal = moved_goal(task0)
    a = knotspan.replan(robot, scene, plan0, task0["start"]["q"], goal, solver="slsqp")
    b = knotspan.replan(robot, scene, knotspan.Plan.from_json(plan0.to_json()), task0["start"]["q"], goal,
                        solver="slsqp")
    assert a.duration == b.duration
    for x, y in zip(a.sample(50.0), b.sample(50.0)):
        np.testing.assert_array_equal(x, y)


def test_replan_with_sqp_and_another_k(robot, scene, task0):
    start, goal = task0["start"]["q"], moved_goal(task0)
    first = knotspan.plan(robot, scene, start, task0["goal"]["q"], solver="sqp")
    warm = knotspan.replan(robot, scene, first, start, goal, solver="sqp")
    assert first.success and warm.success
    # A previous plan of another K cannot seed this problem: it is planned from a fresh guess instead.
    other = knotspan.replan(robot, scene, first, start, goal, problem=knotspan.ProblemOptions(num_control=12))
    assert other.success and json.loads(other.to_json())["num_control_points"] == 12


def test_replan_bad_input_is_named(robot, scene, task0, plan0):
    with pytest.raises(knotspan.InputError, match=r"goal: expected 6 values, got 2"):
        knotspan.replan(robot, scene, plan0, task0["start"]["q"], [0.0, 1.0])
    with pytest.raises(knotspan.InputError, match="nosuch"):
        knotspan.replan(robot, scene, plan0, task0["start"]["q"], task0["goal"]["q"], method="nosuch")
    with pytest.raises(TypeError):
        knotspan.replan(robot, scene, None, task0["start"]["q"], task0["goal"]["q"])


@pytest.mark.parametrize("call", ["replan", "verify"])
def test_gil_is_released(robot, scene, task0, plan0, call):
    run = {"replan": lambda: knotspan.replan(robot, scene, plan0, task0["start"]["q"], moved_goal(task0)),
           "verify": lambda: knotspan.verify(robot, scene, plan0)}[call]
    done = threading.Event()
    worker = threading.Thread(target=lambda: (run(), done.set()))
    ticks = 0
    worker.start()
    while not done.is_set() and worker.is_alive():
        ticks += 1
    worker.join()
    assert done.is_set() and ticks > 1000


# --- plan() keywords -----------------------------------------------------------------------------------------

def test_coarse_control_keyword_gives_the_cli_plan(robot, scene, task0, tmp_path):
    start, goal = task0["start"]["q"], task0["goal"]["q"]
    k32 = knotspan.ProblemOptions(num_control=32)
    coarse = knotspan.plan(robot, scene, start, goal, solver="sqp", problem=k32)
    direct = knotspan.plan(robot, scene, start, goal, solver="sqp", problem=k32, coarse_control=0)
    assert coarse.success and direct.success
    assert any(n.startswith("coarse to fine: solved with K = 16 first") for n in coarse.notes), coarse.notes
    assert not any(n.startswith("coarse to fine") for n in direct.notes), direct.notes
    out = run_cli("plan", "--task", "0", "--solver", "sqp", "-K", "32", "--coarse-control", "0", "--json",
                  "--out", str(tmp_path / "cli"))
    cli = json.loads(out)
    assert cli.get("plan", cli)["duration_s"] == direct.duration
    with pytest.raises(knotspan.InputError, match="coarse_control: must not be negative"):
        knotspan.plan(robot, scene, start, goal, coarse_control=-1)


def test_restoration_keyword_gives_the_cli_plan_and_is_rejected_where_it_cannot_act(robot, scene, tmp_path):
    # Kitchen task 42 from this paper guess: the sqp alone ends inside the counter; restored, it plans.
    t42 = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[42]
    start, goal = t42["start"]["q"], t42["goal"]["q"]
    seed = 5667822086771387861
    alone = knotspan.plan(robot, scene, start, goal, solver="sqp", guess="paper", seed=seed, restoration="none")
    restored = knotspan.plan(robot, scene, start, goal, solver="sqp", guess="paper", seed=seed)
    assert not alone.success and restored.success
    assert any(n.startswith("restoration: the sqp found no plan") for n in restored.notes), restored.notes
    out = run_cli("plan", "--task", "42", "--solver", "sqp", "--guess", "paper", "--seed", str(seed), "--json",
                  "--out", str(tmp_path / "cli"))
    cli = json.loads(out)
    assert cli.get("plan", cli)["duration_s"] == restored.duration
    with pytest.raises(knotspan.InputError, match="restoration"):
        knotspan.plan(robot, scene, start, goal, restoration="ipopt")  # the default guess: never restored
    with pytest.raises(knotspan.InputError, match="restoration"):
        knotspan.plan(robot, scene, start, goal, restoration="IPOPT")


# --- robust= (the CLI's --robust) ------------------------------------------------------------------------------

def test_robust_spec_round_trips_and_bad_specs_name_the_field():
    o = knotspan.ProblemOptions(robust="inertia=0.1,payload=0..5")
    assert o.robust == "payload=0..5,com=0.1,inertia=0.1"
    assert pickle.loads(pickle.dumps(o)) == o
    assert knotspan.ProblemOptions().robust == ""
    for bad, names in [("mass=3", "unknown key 'mass'"), ("payload=5..1", "payload=5..1 is not a range"),
                       ("inertia=1", "inertia=1 is outside")]:
        with pytest.raises(knotspan.InputError, match="robust: .*" + names):
            knotspan.ProblemOptions(robust=bad)


def test_a_robust_plan_is_no_shorter_and_records_its_spec(robot, scene, task0, plan0):
    p = knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1, robust="payload=0..5,inertia=0.1")
    assert p.success
    assert p.duration >= plan0.duration * (1 - 1e-3)
    assert json.loads(p.to_json())["robust"] == "payload=0..5,com=0.1,inertia=0.1"
    with pytest.raises(knotspan.InputError, match="robust: "):
        knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], robust="payload=0..x")
