#!/usr/bin/python3
"""Joint-count scaling study: plan cost versus the number of moving joints, one scene (tabletop), three arms.

  3 joints  arm3   tests/data/arm3/ (synthetic test arm: the UR5e with its wrist joints fixed at 0)
  6 joints  ur5e   models/ur5e.urdf
  7 joints  panda  models/panda.urdf

Per arm it runs `knotspan bench --guess default --methods spdup3 --verify --solver slsqp,sqp` on the arm's task
set for scenes/tabletop.yaml (all three made by the same knotspan_gen_tasks command, scripts/gen-task-sets.sh) and
`knotspan bench --micro` (the cost of one constraint evaluation and one spdup3 values + Jacobian call), keeps the
bench outputs in docs/bench/scaling/joints/<robot>_tabletop/, and writes docs/bench/scaling/joints.md (table) and
joints.png (plot) from them. Nothing is computed here that the bench does not print or write: this script only
runs it and tabulates.

Usage: scripts/joint-scaling-study.py [--runs N] [--bin PATH] [--solvers slsqp,sqp] [--micro-rounds N]
"""
import argparse
import csv
import datetime
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "bench", "scaling")
SCENE = "scenes/tabletop.yaml"
ARMS = [  # joints, name, URDF, task set
    (3, "arm3", "tests/data/arm3/arm3.urdf", "tests/data/arm3/tabletop_tasks_arm3.yaml"),
    (6, "ur5e", "models/ur5e.urdf", "scenes/tabletop_tasks_ur5e.yaml"),
    (7, "panda", "models/panda.urdf", "scenes/tabletop_tasks_panda.yaml"),
]


def run(cmd):
    print("+ " + " ".join(cmd), file=sys.stderr)
    return subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout


def loadavg():
    with open("/proc/loadavg") as f:
        return f.read().split()[0]


def percentile(values, p):
    """Nearest-rank percentile (the bench's summary uses the same rule for p95)."""
    v = sorted(values)
    k = max(0, min(len(v) - 1, int(-(-p * len(v) // 100)) - 1))
    return v[k]


def summary_row(summary, label):
    """The cells of the summary.md table row whose first cell starts with label, one per solver column."""
    for line in summary.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and cells[0].startswith(label):
            return cells[1:]
    raise SystemExit("summary.md has no row '%s'" % label)


def micro_figures(text):
    full = re.search(r"one full constraint evaluation \((\d+) samples x (\d+) rows\)\s+([\d.]+) us", text)
    jac = re.search(r"spdup3\s+values \+ Jacobian \(\s*(\d+) x (\d+)\)\s+([\d.]+) ms", text)
    split = re.search(r"split: (.*)", text)
    parts = dict((k.strip(), float(v)) for k, v in re.findall(r"([A-Za-z +]+) ([\d.]+) us", split.group(1))) \
        if split else {}
    if not full or not jac:
        raise SystemExit("bench --micro output not understood:\n" + text)
    return {
        "eval_us": float(full.group(3)), "rows_per_sample": int(full.group(2)),
        "jac_us": float(jac.group(3)) * 1e3, "jac_rows": int(jac.group(1)), "n_z": int(jac.group(2)),
        "split": split.group(1) if split else "",
        # Parts that grow with the joints (kinematics, dynamics) and with the collision model (shapes, pairs).
        "joint_part_us": parts.get("FK", 0.0) + parts.get("RNEA", 0.0),
        "shape_part_us": parts.get("shapes + self pairs", 0.0) + parts.get("nearest obstacles", 0.0),
    }


def folder(name):
    return os.path.join("docs", "bench", "scaling", "joints", name + "_tabletop")


def inputs(urdf, tasks):
    return ["--robot", urdf, "--scene", SCENE, "--tasks-file", tasks]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--bin", default=os.environ.get("KNOTSPAN_BIN", "build/apps/knotspan"))
    ap.add_argument("--solvers", default="slsqp,sqp")
    ap.add_argument("--micro-rounds", type=int, default=5)
    ap.add_argument("--tabulate-only", action="store_true",
                    help="no bench runs: rewrite joints.md and joints.png from the kept outputs")
    a = ap.parse_args()
    solvers = a.solvers.split(",")
    load_before = loadavg()
    started = datetime.datetime.now(datetime.timezone.utc)
    micro_runs = {name: [] for _, name, _, _ in ARMS}
    if a.tabulate_only:
        # The kept outputs of an earlier run: micro.txt holds its rounds one after the other.
        for _, name, _, _ in ARMS:
            with open(os.path.join(ROOT, folder(name), "micro.txt")) as f:
                micro_runs[name] = ["micro-benchmark" + t for t in f.read().split("micro-benchmark")[1:]]
        with open(os.path.join(OUT, "joints.md")) as f:
            made = re.search(r"\non (\d{4}-\d\d-\d\d \d\d:\d\d) UTC.*?load average (\S+) before, (\S+) after",
                             f.read(), re.S)
        started = datetime.datetime.strptime(made.group(1), "%Y-%m-%d %H:%M")
        load_before, load_after = made.group(2), made.group(3)
        a.micro_rounds = len(micro_runs[ARMS[0][1]])
    else:
        for joints, name, urdf, tasks in ARMS:
            run([a.bin, "bench", "--guess", "default", "--methods", "spdup3", "--verify", "--solver", a.solvers,
                 "--runs", str(a.runs), "--threads", "1", "--out", folder(name)] + inputs(urdf, tasks))
        # The micro-benchmark in rounds over the arms, so that a burst of load hits all of them alike; per
        # figure the least over the rounds (other processes only ever add time: the least loaded round is
        # the cost).
        for _ in range(a.micro_rounds):
            for joints, name, urdf, tasks in ARMS:
                micro_runs[name].append(run([a.bin, "bench", "--micro"] + inputs(urdf, tasks)))
        for _, name, _, _ in ARMS:
            with open(os.path.join(ROOT, folder(name), "micro.txt"), "w") as f:
                f.write("".join(micro_runs[name]))
    rows = []
    for joints, name, urdf, tasks in ARMS:
        rounds = [micro_figures(t) for t in micro_runs[name]]
        micro = {k: min(r[k] for r in rounds) for k in ("eval_us", "jac_us")}
        micro.update({k: rounds[0][k] for k in ("rows_per_sample", "jac_rows", "n_z")})
        least = min(rounds, key=lambda r: r["eval_us"])
        micro.update({k: least[k] for k in ("split", "joint_part_us", "shape_part_us")})
        with open(os.path.join(ROOT, folder(name), "summary.md")) as f:
            summary = f.read()
        success = summary_row(summary, "success (true limits")
        mujoco = summary_row(summary, "successful plans that pass the MuJoCo")
        with open(os.path.join(ROOT, folder(name), "runs.csv")) as f:
            runs = list(csv.DictReader(f))
        for i, solver in enumerate(solvers):
            mine = [r for r in runs if r["solver"] == solver]
            ok = [r for r in mine if r["success"] == "1"]
            compute = [float(r["compute_s"]) for r in mine]
            n_eval = [int(r["n_eval"]) for r in mine]
            # In-plan cost of one evaluation: constraint and gradient time over the plan's evaluations.
            per_eval = [(float(r["constraint_s"]) + float(r["gradient_s"])) / int(r["n_eval"]) for r in mine]
            rows.append({
                "joints": joints, "robot": name, "tasks": tasks, "solver": solver, "success": success[i],
                "mujoco": mujoco[i], "median": statistics.median(compute), "p95": percentile(compute, 95),
                "n_eval": statistics.median(n_eval), "in_plan_us": 1e6 * statistics.median(per_eval),
                "T": statistics.median(float(r["duration_s"]) for r in ok) if ok else float("nan"),
                "plans": len(mine), **micro,
            })
    if not a.tabulate_only:
        load_after = loadavg()
    write_markdown(rows, a, started, load_before, load_after)
    plot(rows, solvers)


def ratio(rows, solver, key, num, den):
    pick = {r["joints"]: r[key] for r in rows if r["solver"] == solver}
    return pick[num] / pick[den]


def write_markdown(rows, a, started, load_before, load_after):
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    cmd = "scripts/joint-scaling-study.py --runs %d --solvers %s --micro-rounds %d" % (a.runs, a.solvers,
                                                                                      a.micro_rounds)
    lines = [
        "# Joint-count scaling study",
        "",
        "Plan cost versus the number of moving joints, all three arms in the same scene (`scenes/tabletop.yaml`),",
        "each on its own 20 tight-goal tasks made by the same generator command (see \"Task sets\" below).",
        "`knotspan bench --guess default --methods spdup3 --verify --solver %s --runs %d --threads 1` per arm,"
        % (a.solvers, a.runs),
        "and `knotspan bench --micro` for the per-evaluation costs. Made by `%s`" % cmd,
        "on %s, %s; **loaded**: other engineers were building on the 2 cores (load average %s before, %s after),"
        % (started.strftime("%Y-%m-%d %H:%M UTC"), cpu, load_before, load_after),
        "so absolute times are noisy; ratios between arms measured back to back are the figure to read.",
        "Bench outputs per arm (runs.csv, summary.md, verified.csv, micro.txt): `joints/<robot>_tabletop/`.",
        "",
        "| joints | robot | solver | success | MuJoCo pass | compute median (s) | p95 (s) | N_eval median | "
        "in-plan µs per evaluation | one evaluation (µs) | one spdup3 Jacobian (µs) | N_z | median T (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            "| %d | %s | %s | %s | %s | %.4f | %.4f | %g | %.0f | %.1f | %.1f | %d | %.2f |"
            % (r["joints"], r["robot"], r["solver"], r["success"], r["mujoco"], r["median"], r["p95"],
               r["n_eval"], r["in_plan_us"], r["eval_us"], r["jac_us"], r["n_z"], r["T"]))
    lines += [
        "",
        "- *compute*: the whole `plan()` call per run (guess, solver, verdicts, restarts), over every run of",
        "  the arm's tasks (%d per solver). *N_eval*: constraint evaluations of the plan (each with its Jacobian)."
        % rows[0]["plans"],
        "- *in-plan µs per evaluation*: the plan's constraint + gradient time divided by its N_eval (median over",
        "  plans); *one evaluation* / *one spdup3 Jacobian*: `bench --micro` (one full constraint evaluation at",
        "  110 samples; spdup3 values + Jacobian, median of 21 batches) at a perturbed line guess of task 0,",
        "  the least of %d rounds that alternate between the arms (load only adds time; the split: of that" % a.micro_rounds,
        "  round). The in-plan column is the steadier one: a median over every plan.",
        "",
        "## Per-evaluation cost split (`bench --micro`)",
        "",
        "| joints | robot | rows per sample | split of one evaluation |",
        "|---|---|---|---|",
    ]
    seen = set()
    for r in rows:
        if r["robot"] in seen:
            continue
        seen.add(r["robot"])
        lines.append("| %d | %s | %d | %s |" % (r["joints"], r["robot"], r["rows_per_sample"], r["split"]))
    lines += ["", "## Ratios (7-joint panda / 6-joint ur5e, and 6 / 3)", "",
              "| solver | median compute 7/6 | p95 7/6 | N_eval 7/6 | one evaluation 7/6 | spdup3 Jacobian 7/6 | "
              "median compute 6/3 | N_eval 6/3 | spdup3 Jacobian 6/3 |", "|---|---|---|---|---|---|---|---|---|"]
    for s in sorted({r["solver"] for r in rows}, key=[r["solver"] for r in rows].index):
        lines.append("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            s, ratio(rows, s, "median", 7, 6), ratio(rows, s, "p95", 7, 6), ratio(rows, s, "n_eval", 7, 6),
            ratio(rows, s, "eval_us", 7, 6), ratio(rows, s, "jac_us", 7, 6), ratio(rows, s, "median", 6, 3),
            ratio(rows, s, "n_eval", 6, 3), ratio(rows, s, "jac_us", 6, 3)))
    misses = []
    for name in dict.fromkeys(r["robot"] for r in rows):
        with open(os.path.join(ROOT, folder(name), "verified.csv")) as f:
            misses += ["%s task %s run %s (%s)" % (name, v["task"], v["run"], v["first_violation"])
                       for v in csv.DictReader(f) if v["verified"] == "0"]
    lines += ["", "MuJoCo misses (`verified.csv`, which has no solver column; the MuJoCo pass column says whose): " +
              ("; ".join(misses) if misses else "none") + ".", ""]
    lines += ["", "![time versus joint count](joints.png)", ""]
    lines += verdict(rows) + TASK_SETS
    with open(os.path.join(OUT, "joints.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def verdict(rows):
    """The target of issue 14, read off the table: a 7-joint plan costs at most 1.5x a 6-joint plan."""
    out = ["## Target: a 7-joint plan costs at most 1.5x a 6-joint plan (same scene, per-plan median)", ""]
    solvers = sorted({r["solver"] for r in rows}, key=[r["solver"] for r in rows].index)
    for s in solvers:
        c, n = ratio(rows, s, "median", 7, 6), ratio(rows, s, "n_eval", 7, 6)
        out.append("- %s: median compute 7/6 = %.2f (p95 %.2f): **%s**. Evaluations per plan 7/6 = %.2f; "
                   "in-plan cost per evaluation 7/6 = %.2f." % (s, c, ratio(rows, s, "p95", 7, 6),
                                                             "met" if c <= 1.5 else "NOT met", n,
                                                             ratio(rows, s, "in_plan_us", 7, 6)))
    s = solvers[0]
    per_eval = [ratio(rows, s, "in_plan_us", 7, 6), ratio(rows, s, "eval_us", 7, 6), ratio(rows, s, "jac_us", 7, 6)]
    out += [
        "",
        "Reading: one evaluation of the 7-joint arm costs %.2f-%.2fx the 6-joint one (in-plan %s, bench --micro "
        "evaluation %.2f, spdup3 Jacobian %.2f); the per-plan figure is lower because the Panda's plans need "
        "fewer evaluations (its plans are also shorter: median T %.2f against %.2f s). At equal N_eval the "
        "7-joint plan would cost about %.2f-%.2fx: %s. Of the per-evaluation growth, the part that scales with "
        "the joints is the smaller one: FK + RNEA "
        "%.2fx (%.1f -> %.1f us), against %.2fx for shapes, self pairs and nearest obstacles (%.1f -> %.1f us: "
        "the Panda's 10 capsules and 41 self pairs against the UR5e's 7 and 15)."
        % (min(per_eval), max(per_eval), s, per_eval[1], per_eval[2], pick(rows, s, 7, "T"), pick(rows, s, 6, "T"),
           min(per_eval), max(per_eval),
           "comfortably within 1.5x" if max(per_eval) <= 1.35 else
           "at the 1.5x limit, not clearly under it" if max(per_eval) <= 1.6 else "over the 1.5x limit",
           ratio(rows, s, "joint_part_us", 7, 6), pick(rows, s, 6, "joint_part_us"), pick(rows, s, 7, "joint_part_us"),
           ratio(rows, s, "shape_part_us", 7, 6), pick(rows, s, 6, "shape_part_us"), pick(rows, s, 7, "shape_part_us")),
        "",
        "3 against 6 joints (the same arm, links and capsules; only the wrist's joints differ): one evaluation "
        "%.2fx, one spdup3 Jacobian %.2fx (N_z %d -> %d columns), evaluations per plan %.2fx (%s), so the "
        "median plan costs %.2fx (%s)."
        % (ratio(rows, s, "eval_us", 6, 3), ratio(rows, s, "jac_us", 6, 3), pick(rows, s, 3, "n_z"),
           pick(rows, s, 6, "n_z"), ratio(rows, s, "n_eval", 6, 3), s, ratio(rows, s, "median", 6, 3), s),
        "",
    ]
    return out


def pick(rows, solver, joints, key):
    return next(r[key] for r in rows if r["solver"] == solver and r["joints"] == joints)


# Independent of the measured numbers: how the three task sets relate.
TASK_SETS = """## Task sets: why the comparison is fair
A task is a pair of joint configurations, so no task can be shared between arms with different joints.
All three sets come from one `knotspan_gen_tasks` command (`scripts/gen-task-sets.sh`): same scene, seed 1,
4 starts x 5 goals, starts with the TCP in the same box over the table and >= 30 mm clearance, goals with the
TCP in the same box near the table and 2-5 mm from the scene ("tight"), the same self-clearance and goal spacing.
The UR arms (ur5e, arm3) sample shoulder lift in [-pi, 0] (upper arm above the shoulder; below it goals can
only be reached through the table); the Panda's set needs no such range (its joint 2 limit, 1.76 rad from
upright, keeps the upper arm at most 11 degrees below horizontal). So the goals are of the same kind, not the
same poses: each arm's set has its own joint-space distances and durations (median T column), and that shows
up in N_eval. The per-evaluation columns are free of that: they are measured at one point each and
depend only on the arm (joints, shapes, self pairs). arm3 is the UR5e with its wrist joints fixed at 0 (same
links, masses, limits, capsules, SRDF; `tests/data/arm3/README.md`), so 3 against 6 changes only the joint
count (and drops the self pairs the rigid wrist makes constant); the Panda has its own 10 capsules and 41 self
pairs (UR5e: 7 and 15), which is most of its extra per-evaluation cost (see the split).
""".splitlines()


def plot(rows, solvers):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    joints = sorted({r["joints"] for r in rows})
    for s, marker in zip(solvers, "os^"):
        mine = sorted((r for r in rows if r["solver"] == s), key=lambda r: r["joints"])
        ax[0].plot([r["joints"] for r in mine], [r["median"] for r in mine], marker=marker, label=s + " median")
        ax[0].plot([r["joints"] for r in mine], [r["p95"] for r in mine], marker=marker, ls=":", label=s + " p95")
        ax[1].plot([r["joints"] for r in mine], [r["n_eval"] for r in mine], marker=marker, label=s)
    first = sorted((r for r in rows if r["solver"] == solvers[0]), key=lambda r: r["joints"])
    ax[2].plot([r["joints"] for r in first], [r["eval_us"] for r in first], marker="o", label="bench --micro: one evaluation")
    ax[2].plot([r["joints"] for r in first], [r["jac_us"] for r in first], marker="s",
               label="bench --micro: one spdup3 values + Jacobian")
    for s, marker in zip(solvers, "os^"):
        mine = sorted((r for r in rows if r["solver"] == s), key=lambda r: r["joints"])
        ax[2].plot([r["joints"] for r in mine], [r["in_plan_us"] for r in mine], marker=marker, ls="--",
                   label="in-plan per evaluation, " + s)
    titles = ["compute per plan [s]", "N_eval per plan (median)", "cost of one evaluation [µs]"]
    for a, t in zip(ax, titles):
        a.set_xticks(joints)
        a.set_xticklabels(["%d\n%s" % (j, next(r["robot"] for r in rows if r["joints"] == j)) for j in joints])
        a.set_xlabel("moving joints (tabletop scene)")
        a.set_title(t)
        a.grid(True, alpha=0.4)
        a.set_ylim(bottom=0)
        a.legend(fontsize=8)
    fig.suptitle("knotspan, spdup3, default guess: cost versus joint count (loaded machine)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "joints.png"), dpi=100)


if __name__ == "__main__":
    main()
