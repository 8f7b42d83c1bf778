"""Results travel: plain client.map(lambda ...: knotspan.plan(robot, scene, ...)) over worker processes returns
plans equal to local ones (Robot, Scene and Plan pickle by content), and plan_many(return_plans=True) returns
each problem's Plan with its row."""
import numpy as np
import pytest

import knotspan
import knotspan.batch as batch

distributed = pytest.importorskip("distributed")

TASKS = [3, 17, 52]


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


def assert_same_plan(a, b):
    assert (a.success, a.duration, a.stats["n_eval"], a.max_violation) == \
        (b.success, b.duration, b.stats["n_eval"], b.max_violation)
    for x, y in zip(a.sample(100.0), b.sample(100.0)):
        np.testing.assert_array_equal(x, y)


def test_a_lambda_over_worker_processes_returns_the_local_plans(client, robot, scene):
    tasks = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)
    pairs = [(tasks[t]["start"]["q"], tasks[t]["goal"]["q"]) for t in TASKS]
    futures = client.map(lambda p: knotspan.plan(robot, scene, p[0], p[1], seed=3), pairs)
    remote = client.gather(futures)
    # Planned in other processes: the workers loaded the robot and scene from the pickled bytes.
    pids = client.run(lambda: __import__("os").getpid())
    assert len(pids) == 2 and __import__("os").getpid() not in pids.values()
    for (start, goal), plan in zip(pairs, remote):
        assert isinstance(plan, knotspan.Plan)
        assert_same_plan(plan, knotspan.plan(robot, scene, start, goal, seed=3))


def test_plan_many_returns_the_plans_with_their_rows(client, robot, scene):
    problems = batch.problems_from_tasks(tasks=TASKS, seed=4)
    rows = batch.plan_many(problems, client, progress=False, return_plans=True)
    for p, row in zip(problems, rows):
        plan = row["plan"]
        assert row["error"] == "" and row["duration_s"] == plan.duration and row["n_eval"] == plan.stats["n_eval"]
        assert_same_plan(plan, knotspan.plan(robot, scene, p.start, p.goal, seed=p.seed))
    # Without it, rows are as before: the CSV's columns only.
    plain = batch.plan_many(problems[:1], client, progress=False)
    assert set(plain[0]) == set(batch.COLUMNS)
    bad = batch.Problem(start=[0.0] * 5, goal=problems[0].goal)
    [failed] = batch.plan_sequential([bad], return_plans=True)
    assert failed["plan"] is None and failed["error"].startswith("InputError")
