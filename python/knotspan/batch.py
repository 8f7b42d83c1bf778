"""Batch planning on a dask.distributed cluster: many problems, one row per plan, streamed to a CSV.

A problem is plain data (model file names, start/goal arrays, options, seed) so that it pickles to any worker;
each worker process loads a robot and scene once and plans with them from then on. A row holds the columns of
`knotspan bench`'s runs.csv (in its order), then `index` (the problem's position in the input, the order of
the returned list) and `error` (empty, or the exception of a problem that could not be planned: the row is
written all the same). Plans are deterministic for a seed, so a batch gives the rows of a sequential loop over
the same problems whatever the cluster (wall times aside).
"""
from __future__ import annotations

import csv
import dataclasses
import math
import os
import sys
import threading
from typing import Any, Iterable, Optional, Sequence, Union

from . import _knotspan as _k
from . import data_path, robot_in_scene

# apps/bench_csv.cpp writes runs.csv with these columns in this order.
BENCH_COLUMNS = ("method", "task", "run", "seed", "success", "success_loose", "compute_s", "gradient_s",
                 "constraint_s", "solver_s", "n_eval", "duration_s", "max_violation", "min_clearance_m", "solver",
                 "qp_s", "timing_margin", "status", "kkt_stationarity", "kkt_complementarity", "kkt_primal",
                 "duration_lb_s", "duration_ratio", "restoration_used")
COLUMNS = BENCH_COLUMNS + ("index", "error")

_MASK = (1 << 64) - 1


def run_seed(seed: int, task: int, run: int) -> int:
    """The seed `knotspan bench` gives run `run` of task `task` (apps/bench_runner.cpp: splitmix64)."""
    x = (seed * 0x9E3779B97F4A7C15 + task * 1000003 + run) & _MASK
    x = (x + 0x9E3779B97F4A7C15) & _MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & _MASK
    return x ^ (x >> 31)


def _floats(v: Optional[Iterable[float]]) -> Optional[tuple]:
    return None if v is None else tuple(float(x) for x in v)


@dataclasses.dataclass(frozen=True)
class Problem:
    """One plan to make. `scene` "" is the shipped kitchen; `robot` ("", "", "") is the robot the scene names
    (as the CLI picks it), else (urdf, side, srdf[, tool]) with "" for the defaults (the tool: the scene's
    robot.tool, else the side file's). `task` and `run` only label the row (-1: not from a task file)."""
    start: Sequence[float]
    goal: Sequence[float]
    scene: str = ""
    robot: tuple = ("", "", "")
    start_qd: Optional[Sequence[float]] = None
    start_qdd: Optional[Sequence[float]] = None
    goal_qd: Optional[Sequence[float]] = None
    goal_qdd: Optional[Sequence[float]] = None
    method: str = "spdup3"
    solver: str = "auto"  # sqp with guess "default", slsqp with "paper" (the row names the one used)
    guess: str = "default"
    seed: int = 1
    time_limit: float = 60.0
    restarts: int = 8
    coarse_control: int = 16  # sqp, default guess: coarse to fine from this many control points (0: none)
    restoration: str = "auto"  # sqp, paper guess: IPOPT restoration ("auto", "ipopt" or "none")
    # The spline, samples and margins (None: ProblemOptions()); picklable, so it travels to the workers.
    problem: Optional[_k.ProblemOptions] = dataclasses.field(default=None, hash=False)
    task: int = -1
    run: int = 0

    def __post_init__(self) -> None:
        # Tuples of floats: hashable, picklable, and no numpy array shared with the caller.
        for name in ("start", "goal", "start_qd", "start_qdd", "goal_qd", "goal_qdd"):
            object.__setattr__(self, name, _floats(getattr(self, name)))
        robot = tuple(self.robot) if not isinstance(self.robot, str) else (self.robot, "", "")
        object.__setattr__(self, "robot", robot + ("",) * (3 - len(robot)))


def problems_from_tasks(tasks_file: str = "", *, scene: str = "", robot: tuple = ("", "", ""),
                        tasks: Optional[Sequence[int]] = None, runs: int = 1, seed: int = 1,
                        methods: Sequence[str] = ("spdup3",), solvers: Sequence[str] = ("auto",),
                        guess: str = "default", time_limit: float = 60.0, restarts: int = 8,
                        coarse_control: int = 16, restoration: str = "auto",
                        problem: Optional[_k.ProblemOptions] = None) -> list[Problem]:
    """The problems of `knotspan bench` on a task file, in its row order (solver, method, task, run) and with
    its seeds: run r of task t has seed run_seed(seed, t, r) for every method. `tasks` None: every task;
    `problem` the ProblemOptions of every problem (None: the defaults)."""
    probe = Problem(start=(), goal=(), scene=scene, robot=robot)
    r, s = _load_models(probe)
    loaded = _k.load_tasks(tasks_file or data_path("scenes/kitchen_tasks.yaml"), r)
    indices = range(len(loaded)) if tasks is None else tasks
    out = []
    for solver in solvers:
        for method in methods:
            for t in indices:
                if not 0 <= t < len(loaded):
                    raise _k.InputError(f"tasks: index {t} outside 0..{len(loaded) - 1}")
                a, b = loaded[t]["start"], loaded[t]["goal"]
                for run in range(runs):
                    out.append(Problem(start=a["q"], goal=b["q"], start_qd=a["qd"], start_qdd=a["qdd"],
                                       goal_qd=b["qd"], goal_qdd=b["qdd"], scene=s.file, robot=probe.robot,
                                       method=method, solver=solver, guess=guess, seed=run_seed(seed, t, run),
                                       time_limit=time_limit, restarts=restarts,
                                       coarse_control=coarse_control, restoration=restoration,
                                       problem=problem, task=t, run=run))
    return out


# Per worker process: the robots and scenes loaded so far, by file names (shared by a process's worker
# threads: a plan only reads them).
_MODELS: dict = {}
_MODELS_LOCK = threading.Lock()


def _load_models(p: Problem):
    key = (p.robot, p.scene)
    with _MODELS_LOCK:
        if key not in _MODELS:
            scene = _k.Scene(p.scene or data_path("scenes/kitchen.yaml"))
            robot = robot_in_scene(scene, *p.robot)  # the CLI's choice of robot and tool
            _MODELS[key] = (robot, scene)
        return _MODELS[key]


def _label(index: int, p: Problem) -> dict:
    row: dict[str, Any] = dict.fromkeys(COLUMNS)
    row.update(method=p.method, task=p.task, run=p.run, seed=p.seed, solver=_k.resolved_solver(p.solver, p.guess),
               index=index, error="")
    return row


def failure_row(index: int, p: Problem, error: BaseException, return_plans: bool = False) -> dict:
    """The row of a problem that raised instead of planning: labels and the error, no results."""
    row = _label(index, p)
    row["error"] = f"{type(error).__name__}: {error}"
    if return_plans:
        row["plan"] = None
    return row


def plan_one(index: int, p: Problem, return_plans: bool = False) -> dict:
    """Plans problem `p` (number `index` of its batch) in this process and returns its row; an exception
    becomes the row's error. return_plans: the row also holds the knotspan.Plan under "plan" (None when the
    problem raised)."""
    row = _label(index, p)
    if return_plans:
        row["plan"] = None
    try:
        robot, scene = _load_models(p)
        plan = _k.plan(robot, scene, p.start, p.goal, start_qd=p.start_qd, start_qdd=p.start_qdd,
                       goal_qd=p.goal_qd, goal_qdd=p.goal_qdd, method=p.method, solver=p.solver, guess=p.guess,
                       seed=p.seed, time_limit=p.time_limit, restarts=p.restarts,
                       coarse_control=p.coarse_control, restoration=p.restoration,
                       problem=p.problem if p.problem is not None else _k.ProblemOptions())
    except Exception as e:  # noqa: BLE001 - every failure is recorded, none is lost
        return failure_row(index, p, e, return_plans)
    st = plan.stats
    row.update(success=plan.success, success_loose=plan.success_loose, compute_s=st["compute_s"],
               gradient_s=st["gradient_s"], constraint_s=st["constraint_s"], solver_s=st["solver_s"],
               n_eval=st["n_eval"], duration_s=plan.duration, max_violation=plan.max_violation,
               min_clearance_m=plan.min_clearance, qp_s=st["qp_s"], timing_margin=plan.timing_margin)
    kkt = plan.kkt or {}  # None: not checked, NaN as the C++ writer prints it
    row.update(status=plan.status, kkt_stationarity=kkt.get("stationarity", math.nan),
               kkt_complementarity=kkt.get("complementarity", math.nan), kkt_primal=kkt.get("primal", math.nan),
               duration_lb_s=plan.duration_lower_bound, duration_ratio=plan.duration_ratio,
               restoration_used=plan.restoration_used)
    if return_plans:
        row["plan"] = plan  # pickles by value (Plan.__getstate__), so it returns from a worker whole
    return row


def _cell(v: Any) -> str:
    # As the C++ writer prints them: bools 1/0, doubles with 9 significant digits (ostream precision 9).
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return "%.9g" % v
    return str(v)


class _Progress:
    """tqdm on stderr when installed (Debian: python3-tqdm), else a plain bar like the bench's."""

    def __init__(self, total: int, enabled: bool):
        self.total, self.done, self.failed, self.bar = total, 0, 0, None
        self.enabled = enabled
        if enabled:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit="plan", file=sys.stderr, smoothing=0.05)
            except ImportError:
                pass

    def update(self, row: dict) -> None:
        self.done += 1
        self.failed += bool(row["error"]) or not row["success"]
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.set_postfix(failed=self.failed, refresh=False)
            self.bar.update(1)
        else:
            filled = 40 * self.done // max(1, self.total)
            sys.stderr.write(f"\r[{'#' * filled}{' ' * (40 - filled)}] {self.done}/{self.total} plans, "
                             f"{self.failed} failed   ")
            sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled:
            sys.stderr.write("\n")


def plan_chunk(first: int, chunk: Sequence[Problem], return_plans: bool = False) -> list[dict]:
    """The rows of problems first, first + 1, ... of a batch, planned one after the other in this process
    (one dask task)."""
    return [plan_one(first + k, p, return_plans) for k, p in enumerate(chunk)]


def chunk_size_for(n_problems: int, n_threads: int) -> int:
    """Problems per dask task: a default-mode plan takes tens of milliseconds and a task's trip through the
    scheduler a few, which on a small machine shares the cores with the workers; so up to 16 plans a task,
    while keeping 16 tasks per worker thread for the balance at the end of the batch."""
    return max(1, min(16, n_problems // (16 * max(1, n_threads))))


def local_cluster(n_threads: Optional[int] = None) -> Any:
    """plan_many's embedded cluster: one worker process planning on n_threads threads (default one per core).
    Threads, not processes: a plan releases the GIL, and each worker process's own event loop (heartbeats,
    monitors) and the inter-process traffic took cores from the planners: 1000 plans on 2 cores ran 1.53x faster
    on 2 worker processes than on 1, and 1.9x on 2 threads of one worker (python/tools/batch_speedup.py)."""
    from distributed import LocalCluster

    return LocalCluster(n_workers=1, threads_per_worker=n_threads or os.cpu_count() or 1, processes=False,
                        dashboard_address=None)


def plan_many(problems: Iterable[Problem], client: Union[None, str, Any] = None, *,
              csv_path: Optional[str] = None, progress: bool = True,
              n_workers: Optional[int] = None, chunk_size: Optional[int] = None,
              return_plans: bool = False) -> list[dict]:
    """Plans every problem on a dask.distributed cluster and returns the rows in input order.

    client: None starts an embedded cluster (local_cluster: n_workers plans at a time on threads of one worker
    process, default one per core) and closes it at the end; a string is a scheduler address ("tcp://host:8786") to connect to; else an
    existing distributed.Client. Problems travel chunk_size at a time (None: chunk_size_for the cluster's
    threads); rows are appended to csv_path (header COLUMNS) as chunks complete, so a long batch keeps what
    it has done; `index` restores the input order. Progress on stderr. A chunk whose worker died becomes
    failure rows for each of its problems.

    return_plans: each row also holds its knotspan.Plan under the key "plan" (the trajectory, verdict and
    statistics, as plan() returns them; None for a problem that raised), carried back from the workers by
    pickle; the CSV keeps COLUMNS only. Without it the rows hold the statistics alone (less traffic)."""
    from distributed import Client, as_completed

    problems = list(problems)
    for p in problems:
        if not isinstance(p, Problem):
            raise TypeError(f"plan_many: expected knotspan.batch.Problem, got {type(p).__name__}")
    owned = []
    if client is None:
        cluster = local_cluster(n_workers)
        client = Client(cluster)
        owned = [client, cluster]
    elif isinstance(client, str):
        client = Client(client)
        owned = [client]
    rows: list = [None] * len(problems)
    out = None
    bar = _Progress(len(problems), progress)
    try:
        out = open(csv_path, "w", newline="") if csv_path else None
        writer = csv.writer(out, lineterminator="\n") if out else None
        if writer:
            writer.writerow(COLUMNS)
            out.flush()
        if chunk_size is None:
            chunk_size = chunk_size_for(len(problems), sum(client.nthreads().values()))
        if not isinstance(chunk_size, int) or chunk_size < 1:
            raise ValueError(f"plan_many: chunk_size must be a positive integer, got {chunk_size!r}")
        firsts = list(range(0, len(problems), chunk_size))
        chunks = [problems[f:f + chunk_size] for f in firsts]
        futures = client.map(plan_chunk, firsts, chunks, [return_plans] * len(chunks), pure=False)
        first_of = {f.key: first for f, first in zip(futures, firsts)}
        for future in as_completed(futures):
            first = first_of[future.key]
            chunk = problems[first:first + chunk_size]
            try:
                done = future.result()
            except Exception as e:  # noqa: BLE001 - a worker that died, a problem that did not unpickle
                done = [failure_row(first + k, p, e, return_plans) for k, p in enumerate(chunk)]
            future.release()
            for row in done:
                rows[row["index"]] = row
                if writer:
                    writer.writerow([_cell(row[c]) for c in COLUMNS])
                bar.update(row)
            if writer:
                out.flush()
    finally:
        bar.close()
        if out:
            out.close()
        for o in owned:
            o.close()
    return rows


def plan_sequential(problems: Iterable[Problem], return_plans: bool = False) -> list[dict]:
    """The rows of plan_many, planned one after the other in this process (no cluster)."""
    return [plan_one(i, p, return_plans) for i, p in enumerate(problems)]


def read_rows(csv_path: str) -> list[dict]:
    """A plan_many CSV back as rows of strings, in index order."""
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    return sorted(rows, key=lambda r: int(r["index"]))


__all__ = ["BENCH_COLUMNS", "COLUMNS", "Problem", "problems_from_tasks", "plan_many", "plan_sequential",
           "plan_one", "plan_chunk", "chunk_size_for", "local_cluster", "failure_row", "read_rows", "run_seed"]
