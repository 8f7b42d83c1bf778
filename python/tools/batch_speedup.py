#!/usr/bin/python3
"""Measures knotspan.batch: the Python calling overhead of one plan, and N default-mode plans of the kitchen
on a LocalCluster of 1 worker against 2 (cluster start-up not counted; the same problems and seeds).

usage: PYTHONPATH=build/python /usr/bin/python3 python/tools/batch_speedup.py [N] [overhead_plans]
"""
import os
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


def timed_batch(problems, workers):
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.run(_warm, problems[0])  # every worker loads the models before the clock starts
        t0 = time.perf_counter()
        rows = batch.plan_many(problems, client, progress=False)
        return time.perf_counter() - t0, rows


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    n_overhead = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    runs = -(-n // 64)
    problems = batch.problems_from_tasks(runs=runs, seed=1)[:n]
    with open("/proc/loadavg") as f:
        print("load average before:", f.read().split()[:3], "cores:", os.cpu_count(), flush=True)
    wall, compute = overhead(problems[:n_overhead])
    print(f"overhead: {n_overhead} plans in-process, wall {wall:.3f} s, planner compute {compute:.3f} s, "
          f"Python share {100 * (wall - compute) / compute:.2f} %", flush=True)
    t1, rows1 = timed_batch(problems, 1)
    print(f"1 worker: {n} plans in {t1:.1f} s", flush=True)
    t2, rows2 = timed_batch(problems, 2)
    print(f"2 workers: {n} plans in {t2:.1f} s; speed-up {t1 / t2:.2f}x", flush=True)
    compute1 = sum(r["compute_s"] for r in rows1 if not r["error"])
    print(f"1 worker: sum of planner compute {compute1:.1f} s, dask share {100 * (t1 - compute1) / compute1:.2f} %")
    keys = ("success", "n_eval", "duration_s", "max_violation", "timing_margin", "error")
    same = all(all(a[k] == b[k] for k in keys) for a, b in zip(rows1, rows2))
    print("rows identical (non-time columns) between 1 and 2 workers:", same,
          "; failures:", sum(1 for r in rows1 if r["error"] or not r["success"]))
    with open("/proc/loadavg") as f:
        print("load average after:", f.read().split()[:3])


if __name__ == "__main__":
    main()
