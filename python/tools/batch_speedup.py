#!/usr/bin/python3
"""Measures knotspan.batch: the Python calling overhead of one plan, and N default-mode plans of the kitchen
on plan_many's embedded cluster with 1 worker thread against 2 (KNOTSPAN_BATCH_PROCESSES=1: 1 worker process
against 2), alternately over rounds (cluster start-up not counted; the same problems and seeds).

usage: PYTHONPATH=build/python /usr/bin/python3 python/tools/batch_speedup.py [N] [overhead_plans] [rounds]
"""
import os
import statistics
import sys
import time

from distributed import Client, LocalCluster

import knotspan.batch as batch


def overhead(problems):
    # In-process: wall time of the plan call against the planner's own compute time (models loaded first).
    batch.plan_one(0, problems[0])
    wall = compute = 0.0
    for i, p in enumerate(problems):
        t0 = time.perf_counter()
        row = batch.plan_one(i, p)
        wall += time.perf_counter() - t0
        compute += row["compute_s"]
    return wall, compute


def _warm(problem):
    batch._load_models(problem)  # the models stay in the worker; nothing to send back


def timed_batch(problems, workers, processes=False):
    # Default: plan_many's embedded cluster (threads of one worker process); processes=True: one process each.
    cluster = (LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
               if processes else batch.local_cluster(workers))
    with cluster, Client(cluster) as client:
        client.run(_warm, problems[0])  # every worker loads the models before the clock starts
        t0 = time.perf_counter()
        rows = batch.plan_many(problems, client, progress=False)
        return time.perf_counter() - t0, rows


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    n_overhead = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    runs = -(-n // 64)
    problems = batch.problems_from_tasks(runs=runs, seed=1)[:n]
    with open("/proc/loadavg") as f:
        print("load average before:", f.read().split()[:3], "cores:", os.cpu_count(), flush=True)
    wall, compute = overhead(problems[:n_overhead])
    print(f"overhead: {n_overhead} plans in-process, wall {wall:.3f} s, planner compute {compute:.3f} s, "
          f"Python share {100 * (wall - compute) / compute:.2f} %", flush=True)
    # 1 and 2 workers alternately, so a slow spell of the (shared, virtual) machine hits both alike.
    processes = os.environ.get("KNOTSPAN_BATCH_PROCESSES") == "1"  # measure worker processes instead of threads
    ratios, rows1, rows2 = [], None, None
    for r in range(rounds):
        t1, rows1 = timed_batch(problems, 1, processes)
        t2, rows2 = timed_batch(problems, 2, processes)
        c1 = sum(x["compute_s"] for x in rows1 if not x["error"])
        c2 = sum(x["compute_s"] for x in rows2 if not x["error"])
        ratios.append(t1 / t2)
        print(f"round {r + 1}: 1 worker {t1:.1f} s, 2 workers {t2:.1f} s: speed-up {t1 / t2:.2f}x; planner compute "
              f"{c1:.1f} s vs {c2:.1f} s (x{c2 / c1:.3f} when both cores plan); dask share of 1 worker "
              f"{100 * (t1 - c1) / c1:.2f} %, of 2 workers {100 * (2 * t2 - c2) / c2:.2f} %", flush=True)
    print(f"{n} plans (chunks of {batch.chunk_size_for(n, 2)} on 2 worker {'processes' if processes else 'threads'}): "
          f"median speed-up "
          f"{statistics.median(ratios):.2f}x over {rounds} rounds", flush=True)
    keys = ("success", "n_eval", "duration_s", "max_violation", "timing_margin", "error", "solver")
    same = all(all(a[k] == b[k] for k in keys) for a, b in zip(rows1, rows2))
    print("rows identical (non-time columns) between 1 and 2 workers:", same,
          "; failures:", sum(1 for r in rows1 if r["error"] or not r["success"]),
          "; solvers:", sorted({r["solver"] for r in rows1}))
    with open("/proc/loadavg") as f:
        print("load average after:", f.read().split()[:3])


if __name__ == "__main__":
    main()
