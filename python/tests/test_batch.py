"""knotspan.batch on a LocalCluster of 2 worker processes against plain knotspan.plan calls and the CLI bench."""
import csv
import os
import subprocess

import pytest

import knotspan
import knotspan.batch as batch

distributed = pytest.importorskip("distributed")

TASKS, RUNS, SEED = [8, 11, 40], 2, 5


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


@pytest.fixture(scope="module")
def problems():
    ps = batch.problems_from_tasks(tasks=TASKS, runs=RUNS, seed=SEED, methods=["spdup3"])
    # A bad problem in the middle: a start of 5 joints for a 6-joint robot.
    bad = batch.Problem(start=[0.0] * 5, goal=ps[0].goal, task=TASKS[0], run=RUNS)
    return ps[:3] + [bad] + ps[3:]


@pytest.fixture(scope="module")
def batch_rows(client, problems, tmp_path_factory):
    path = str(tmp_path_factory.mktemp("batch") / "rows.csv")
    return batch.plan_many(problems, client, csv_path=path, progress=False), path


def test_run_seed_is_the_bench_seed():
    # Values from a `knotspan bench --seed 5` runs.csv (apps/bench_runner.cpp).
    assert batch.run_seed(5, 8, 0) == 8391827581572701894
    assert batch.run_seed(5, 40, 1) == 13460361736382499415


def test_batch_equals_sequential_plans(robot, scene, problems, batch_rows):
    rows, _ = batch_rows
    assert [r["index"] for r in rows] == list(range(len(problems)))
    for p, r in zip(problems, rows):
        if len(p.start) != robot.dof:
            continue
        plan = knotspan.plan(robot, scene, p.start, p.goal, method=p.method, seed=p.seed)
        assert r["error"] == ""
        assert (r["success"], r["n_eval"], r["duration_s"]) == (plan.success, plan.stats["n_eval"], plan.duration)
        assert r["max_violation"] == plan.max_violation and r["timing_margin"] == plan.timing_margin
    assert sum(bool(r["success"]) for r in rows) >= len(problems) - 2


def test_chunks_give_the_same_rows_and_a_dead_chunk_is_a_row_per_problem(client, problems, batch_rows):
    # Several problems per dask task: row for row what one problem per task gave (times aside), in input order,
    # the bad problem still its own failure row inside its chunk.
    rows, _ = batch_rows
    chunked = batch.plan_many(problems, client, progress=False, chunk_size=3)
    timed = {"compute_s", "gradient_s", "constraint_s", "solver_s", "qp_s"}
    assert [r["index"] for r in chunked] == list(range(len(problems)))
    for a, b in zip(rows, chunked):
        assert {k: v for k, v in a.items() if k not in timed} == {k: v for k, v in b.items() if k not in timed}
    with pytest.raises(ValueError, match="chunk_size must be a positive integer"):
        batch.plan_many(problems, client, progress=False, chunk_size=0)


def test_the_embedded_cluster_plans_on_threads_and_gives_the_same_rows(problems, batch_rows):
    # client=None: one worker process of 2 threads (plans release the GIL); the rows equal the 2-process ones.
    rows, _ = batch_rows
    timed = {"compute_s", "gradient_s", "constraint_s", "solver_s", "qp_s"}
    embedded = batch.plan_many(problems, progress=False, n_workers=2)
    for a, b in zip(rows, embedded):
        assert {k: v for k, v in a.items() if k not in timed} == {k: v for k, v in b.items() if k not in timed}
    with batch.local_cluster(2) as cluster:
        assert len(cluster.workers) == 1 and sum(cluster.scheduler_info["workers"][w]["nthreads"]
                                                 for w in cluster.scheduler_info["workers"]) == 2


def test_chunk_size_keeps_sixteen_tasks_per_worker_thread():
    assert batch.chunk_size_for(7, 2) == 1
    assert batch.chunk_size_for(100, 2) == 3
    assert batch.chunk_size_for(1000, 2) == 16
    assert batch.chunk_size_for(10**6, 64) == 16
    assert batch.chunk_size_for(10, 0) == 1


def test_failure_is_a_row(batch_rows):
    rows, path = batch_rows
    bad = rows[3]
    assert bad["error"].startswith("InputError: start: expected 6 values, got 5"), bad["error"]
    assert bad["success"] is None and (bad["task"], bad["run"]) == (TASKS[0], RUNS)
    on_disk = batch.read_rows(path)
    assert len(on_disk) == len(rows) and on_disk[3]["error"] == bad["error"] and on_disk[3]["success"] == ""


def test_csv_has_the_bench_columns_and_every_row(batch_rows):
    rows, path = batch_rows
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    assert tuple(header) == batch.COLUMNS and tuple(header[:len(batch.BENCH_COLUMNS)]) == batch.BENCH_COLUMNS
    assert sorted(int(r["index"]) for r in batch.read_rows(path)) == list(range(len(rows)))


@pytest.mark.skipif(not os.environ.get("KNOTSPAN_CLI"), reason="KNOTSPAN_CLI names the knotspan program")
def test_batch_rows_equal_the_cli_bench(batch_rows, tmp_path):
    # The same problems through `knotspan bench --guess default`: every non-time column of runs.csv.
    subprocess.run([os.environ["KNOTSPAN_CLI"], "bench", "--guess", "default", "--methods", "spdup3", "--tasks",
                    ",".join(map(str, TASKS)), "--runs", str(RUNS), "--seed", str(SEED), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    with open(tmp_path / "runs.csv", newline="") as f:
        cli = list(csv.DictReader(f))
    rows = [r for r in batch.read_rows(batch_rows[1]) if not r["error"]]
    assert len(rows) == len(cli)
    timed = {"compute_s", "gradient_s", "constraint_s", "solver_s", "qp_s"}
    for a, b in zip(rows, cli):
        assert {k: a[k] for k in b if k not in timed} == {k: v for k, v in b.items() if k not in timed}


def test_problem_options_travel_with_the_problem(robot, scene):
    import pickle

    options = knotspan.ProblemOptions(num_control=12, samples_per_span=8)
    [p] = batch.problems_from_tasks(tasks=[8], runs=1, seed=SEED, problem=options)
    back = pickle.loads(pickle.dumps(p))
    assert back == p and back.problem == options and hash(back) == hash(p)
    [row] = batch.plan_sequential([back])
    plan = knotspan.plan(robot, scene, p.start, p.goal, seed=p.seed, problem=options)
    assert (row["success"], row["n_eval"], row["duration_s"]) == (plan.success, plan.stats["n_eval"], plan.duration)
    default = knotspan.plan(robot, scene, p.start, p.goal, seed=p.seed)
    assert row["duration_s"] != default.duration
