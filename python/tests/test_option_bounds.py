"""Class of defect: an option the module accepted when it was set, that failed only later (ProblemOptions(degree=10)
was accepted and plan() raised a plain ValueError), or an absurd size or budget accepted at all.
Rule: every options class validates in its constructor, setters and unpickling with the C++ checks
(check_problem_options, check_plan_options, the verifier's and simulator's), and raises InputError naming the
field and, for a size or budget, its bound (docs/cli.md, "Bounds"); plan() and replan() check their keywords and
the dense-work bounds before any work, and Plan.sample() its sample count."""
import json
import pickle
import time

import pytest

import knotspan


@pytest.mark.parametrize("field, value, message", [
    ("degree", 10, r"degree: 10 is above the largest supported 9"),
    ("num_control", 100000, r"K: 100000 is above the largest supported 256 \(control points per joint\)"),
    ("num_control", 257, r"K: 257 is above the largest supported 256"),
    ("samples_per_span", 1000000, r"samples per span: 1000000 is above the largest supported 100"),
    ("safety_margin_m", float("inf"), r"safety margin: must be finite"),
    ("solver_clearance_margin_m", float("inf"), r"solver clearance margin: must be finite"),
])
def test_problem_options_refuse_at_construction_and_assignment(field, value, message):
    with pytest.raises(knotspan.InputError, match=message):
        knotspan.ProblemOptions(**{field: value})
    o = knotspan.ProblemOptions()
    with pytest.raises(knotspan.InputError, match=message):
        setattr(o, field, value)
    assert o == knotspan.ProblemOptions()  # a refused value leaves the options as they were
    state = knotspan.ProblemOptions().__getstate__()
    state[field] = value
    with pytest.raises(knotspan.InputError, match=message):
        knotspan.ProblemOptions.__new__(knotspan.ProblemOptions).__setstate__(state)


def test_the_largest_problem_options_are_accepted():
    o = knotspan.ProblemOptions(degree=9, num_control=256, samples_per_span=100)
    assert pickle.loads(pickle.dumps(o)) == o


@pytest.mark.parametrize("cls, field, value, message", [
    (knotspan.SimOptions, "offscreen_width", 100000, r"offscreen_width: 100000 is above the largest supported 4096"),
    (knotspan.SimOptions, "offscreen_height", 5000, r"offscreen_height: 5000 is above the largest supported 4096"),
    (knotspan.ExecutionOptions, "settle_time", 1e9, r"settle_time: .* s is above the largest supported 300 s"),
])
def test_simulation_sizes_refuse_at_construction(cls, field, value, message):
    with pytest.raises(knotspan.InputError, match=message):
        cls(**{field: value})
    o = cls()
    with pytest.raises(knotspan.InputError, match=message):
        setattr(o, field, value)
    assert o == cls()


@pytest.mark.parametrize("keyword, value, message", [
    ("time_limit", 1e9, r"time_limit: 1e\+09 s is above the largest supported 86400 s"),
    ("time_limit", float("inf"), r"time_limit: inf s is above the largest supported 86400 s"),
    ("time_limit", float("nan"), r"time_limit: must be a positive number of seconds"),
    ("restarts", 100000, r"restarts: 100000 is above the largest supported 1000"),
    ("restarts", -1, r"restarts: must not be negative"),
    ("attempt_threads", 1000, r"attempt_threads: 1000 is above the largest supported 64"),
    ("coarse_control", 3, r"coarse_control: must be at least 7"),
])
def test_plan_keywords_beyond_their_bounds_are_refused_before_any_work(robot, scene, task0, plan0, keyword, value,
                                                                       message):
    s, g = task0["start"]["q"], task0["goal"]["q"]
    for call in (lambda: knotspan.plan(robot, scene, s, g, **{keyword: value}),
                 lambda: knotspan.replan(robot, scene, plan0, s, g, **{keyword: value})):
        t0 = time.monotonic()
        with pytest.raises(knotspan.InputError, match=message):
            call()
        assert time.monotonic() - t0 < 5.0  # refused, not planned


def test_dense_work_beyond_the_solver_is_refused_before_any_work(robot, scene, task0):
    s, g = task0["start"]["q"], task0["goal"]["q"]
    big = knotspan.ProblemOptions(num_control=128)
    with pytest.raises(knotspan.InputError, match=r"solver: slsqp's QP here is .* above the largest supported 5e\+08"):
        knotspan.plan(robot, scene, s, g, problem=big, solver="slsqp")
    with pytest.raises(knotspan.InputError, match=r"method: baseline's Jacobian here is .* above the largest supported"):
        knotspan.plan(robot, scene, s, g, problem=big, method="baseline")


def test_sampling_a_plan_beyond_the_trajectory_sample_bound_is_refused(plan0):
    with pytest.raises(knotspan.InputError, match=r"rate: .* samples of this plan, above the largest supported 300000"):
        plan0.sample(rate=1e9)
    t, q, qd, qdd = plan0.sample(rate=1000.0)
    assert len(t) == q.shape[0] > 1000


def test_a_trajectory_json_beyond_its_bounds_is_refused(plan0):
    record = json.loads(plan0.to_json())
    for key, value, message in (("duration_s", 1e9, r"duration_s: .* above the largest supported 300 s"),
                                ("num_control_points", 100000, r"num_control_points: must be in \[degree \+ 1, 256\]")):
        edited = dict(record, **{key: value})
        with pytest.raises(knotspan.InputError, match=message):
            knotspan.Plan.from_json(json.dumps(edited))
