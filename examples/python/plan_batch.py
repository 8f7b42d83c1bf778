#!/usr/bin/env python3
"""Plans a batch of kitchen tasks with knotspan.batch.plan_many (dask.distributed) and prints a summary.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_batch.py --tasks 16 --runs 2 --csv rows.csv
    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_batch.py --scheduler tcp://head:8786

Without --scheduler the embedded cluster plans them, --workers at a time (threads). The rows are `knotspan bench`'s
runs.csv columns (same seeds: run r of task t is seeded as the bench seeds it), so --csv gives a file to compare
with a bench run. Exit 0 when every plan succeeded, 1 otherwise.
"""
import argparse
import statistics
import sys

import knotspan
import knotspan.batch as batch


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", type=int, default=8, help="the first N tasks of scenes/kitchen_tasks.yaml")
    ap.add_argument("--runs", type=int, default=1, help="runs per task (different seeds)")
    ap.add_argument("--seed", type=int, default=1, help="base seed, as `knotspan bench --seed`")
    ap.add_argument("--methods", default="spdup3", help="comma-separated gradient strategies")
    ap.add_argument("--workers", type=int, default=2, help="plans at a time (threads of the embedded cluster)")
    ap.add_argument("--scheduler", default=None, help="address of a running dask scheduler instead")
    ap.add_argument("--csv", default=None, help="stream the rows to this CSV")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    return ap.parse_args(argv)


def summarise(rows):
    lines = []
    for method in sorted({r["method"] for r in rows}):
        mine = [r for r in rows if r["method"] == method]
        ok = [r for r in mine if not r["error"] and r["success"]]
        line = f"{method}: {len(ok)}/{len(mine)} succeeded"
        if ok:
            compute = [r["compute_s"] for r in ok]
            line += (f", compute median {statistics.median(compute):.3f} s (max {max(compute):.3f} s), "
                     f"N_eval mean {statistics.fmean(r['n_eval'] for r in ok):.0f}, "
                     f"duration T median {statistics.median(r['duration_s'] for r in ok):.3f} s")
        lines.append(line)
        for r in mine:
            if r["error"] or not r["success"]:
                lines.append(f"  task {r['task']} run {r['run']}: {r['error'] or 'no feasible plan'}")
    return lines


def main(argv=None):
    args = parse_args(argv)
    try:
        problems = batch.problems_from_tasks(tasks=range(args.tasks), runs=args.runs, seed=args.seed,
                                             methods=args.methods.split(","))
    except knotspan.InputError as e:
        print(f"plan_batch: {e}", file=sys.stderr)
        return 2
    rows = batch.plan_many(problems, args.scheduler, csv_path=args.csv, progress=not args.no_progress,
                           n_workers=args.workers)
    print(f"{len(rows)} plans ({args.tasks} tasks x {args.runs} runs x {len(args.methods.split(','))} methods)")
    for line in summarise(rows):
        print(line)
    if args.csv:
        print(f"rows: {args.csv}")
    return 0 if all(not r["error"] and r["success"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
