#!/usr/bin/env python3
"""The benchmark tables of README.md and docs/benchmarks.md, computed from the committed runs in docs/bench/.

Each table sits between `<!-- bench-table:NAME -->` and `<!-- /bench-table -->` in its document. Without
arguments the script rewrites every table from the data; with --check it writes nothing and exits 1 naming each
table whose text differs from what the data gives (tests/docs runs it so, under ctest). Every figure comes from a
runs.csv, verified.csv, replan.csv, micro.txt or scaling.md below docs/bench/, and each table says how its
folders were measured from their bench_config.json and summary.md; the knotspan version that measured a folder
is in docs/bench/measured_with.csv. Debian's Python 3 and its standard library only.

Statistics are those of `knotspan bench`'s summary.md (apps/bench_summary.cpp): compute-time quantiles over
every run, linearly interpolated between order statistics; median T over the successful runs; N_eval the mean.
"""
import argparse
import csv
import json
import os
import re
import statistics
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
BENCH = os.path.join(ROOT, "docs", "bench")
DOCUMENTS = ("README.md", os.path.join("docs", "benchmarks.md"))
BEGIN = re.compile(r"<!-- bench-table:([a-z0-9-]+) -->\n")
END = "<!-- /bench-table -->"


# ---------------------------------------------------------------------------------------------- statistics

def quantile(values, q):
    """apps/bench_summary.cpp's quantile: linear between the order statistics around q (n - 1)."""
    if not values:
        return float("nan")
    v = sorted(values)
    pos = q * (len(v) - 1)
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def g(x, digits=3):
    """%g with `digits` significant digits, as the bench's summary prints (ostream precision 3)."""
    if x != x:
        return "–"
    return "%.*g" % (digits, x)


def pct(a, n):
    return "%s%%" % g(100.0 * a / max(1, n))


class Stats:
    """What summary.md reports for one column (solver, method) of a runs file."""

    def __init__(self, rows):
        self.rows = rows
        self.n = len(rows)
        self.ok = sum(r["success"] for r in rows)
        self.ok_loose = sum(r["success_loose"] for r in rows)
        self.compute = [r["compute_s"] for r in rows]
        self.duration_ok = [r["duration_s"] for r in rows if r["success"]]
        self.n_eval_mean = sum(r["n_eval"] for r in rows) / max(1, self.n)
        self.executed = sum(r["verified"] is not None for r in rows)
        self.passed = sum(r["verified"] == 1 for r in rows)

    def median(self):
        return quantile(self.compute, 0.5)

    def p95(self):
        return quantile(self.compute, 0.95)

    def median_t(self):
        return quantile(self.duration_ok, 0.5)

    def success_text(self):
        return "%s (%d/%d)" % (pct(self.ok, self.n), self.ok, self.n)

    def mujoco_text(self):
        return "%d/%d" % (self.passed, self.executed) if self.executed else "not run"


# -------------------------------------------------------------------------------------------------- data

def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_runs(folder, runs_file="runs.csv"):
    """One dict per run; files written before the solver column were all SLSQP's."""
    rows = []
    for r in read_csv(os.path.join(BENCH, folder, runs_file)):
        rows.append({
            "method": r["method"], "task": int(r["task"]), "run": int(r["run"]),
            "solver": r.get("solver") or "slsqp",
            "success": int(r["success"]), "success_loose": int(r["success_loose"]),
            "compute_s": float(r["compute_s"]), "gradient_s": float(r["gradient_s"]),
            "constraint_s": float(r["constraint_s"]), "solver_s": float(r["solver_s"]),
            "n_eval": int(r["n_eval"]), "duration_s": float(r["duration_s"]), "verified": None,
        })
    attach_verified(folder, rows)
    return rows


def attach_verified(folder, rows):
    """verified.csv holds one row per successful run, in runs.csv's order; older files lack the solver column,
    so the k-th verified row of a (method, task, run) belongs to the k-th successful run of that key."""
    path = os.path.join(BENCH, folder, "verified.csv")
    if not os.path.exists(path):
        return
    verified = read_csv(path)
    with_solver = bool(verified) and "solver" in verified[0]

    def key(r):
        return (r["method"], int(r["task"]), int(r["run"])) + ((r["solver"],) if with_solver else ())

    queue = {}
    for v in verified:
        queue.setdefault(key(v), []).append(int(v["verified"]))
    for r in rows:
        if r["success"] and queue.get(key(r)):
            r["verified"] = queue[key(r)].pop(0)
    left = sum(len(q) for q in queue.values())
    if left:
        raise SystemExit("%s: %d verified rows match no successful run" % (path, left))


def select(rows, solver=None, method=None):
    return [r for r in rows if (solver is None or r["solver"] == solver) and (method is None or r["method"] == method)]


def columns(rows):
    """(solver, method) pairs in the order runs.csv first names them."""
    seen = []
    for r in rows:
        if (r["solver"], r["method"]) not in seen:
            seen.append((r["solver"], r["method"]))
    return seen


def measured_with():
    return {r["folder"]: r["version"] for r in read_csv(os.path.join(BENCH, "measured_with.csv"))}


def summary_lines(folder, summary_file="summary.md"):
    path = os.path.join(BENCH, folder, summary_file)
    if not os.path.exists(path):
        return {}
    lines = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"- ([a-z ]+?): (.*)", line.rstrip("\n"))
            if m:
                lines[m.group(1)] = m.group(2)
    return lines


def bench_config(folder):
    path = os.path.join(BENCH, folder, "bench_config.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def ratio_to_slsqp(rows):
    """Median over the (method, task, run) both solvers planned successfully of T(sqp) / T(slsqp)."""
    slsqp = {(r["method"], r["task"], r["run"]): r["duration_s"] for r in rows
             if r["solver"] == "slsqp" and r["success"]}
    ratios = [r["duration_s"] / slsqp[(r["method"], r["task"], r["run"])] for r in rows
              if r["solver"] == "sqp" and r["success"] and (r["method"], r["task"], r["run"]) in slsqp]
    return statistics.median(ratios) if ratios else float("nan")


# ------------------------------------------------------------------------------------------- how measured

def repo_path(path):
    """The repository-relative form of a recorded absolute path (…/models/ur5e.urdf -> models/ur5e.urdf)."""
    m = re.search(r"(models|scenes|tests/data)/.*$", path)
    return m.group(0) if m else path


def command(folder):
    """The bench command a folder's bench_config.json describes (flags at their defaults left out)."""
    c = bench_config(folder)
    if c is None:
        return None
    words = ["knotspan bench", "--guess", c["guess"]]
    if c["plan"].get("plain"):
        words.append("--plain")
    words += ["--methods", ",".join(c["methods"]), "--solver", ",".join(c["solvers"])]
    urdf = repo_path(c["robot"]["urdf"])
    if urdf != "models/ur5e.urdf":
        name = os.path.basename(urdf)[:-len(".urdf")]
        words += ["--robot", name if urdf == "models/%s.urdf" % name else urdf]
    if repo_path(c["scene"]) != "scenes/kitchen.yaml":
        words += ["--scene", repo_path(c["scene"])]
    if repo_path(c["tasks_file"]) != "scenes/kitchen_tasks.yaml":
        words += ["--tasks-file", repo_path(c["tasks_file"])]
    if c["tasks"] != list(range(len(c["tasks"]))):
        words += ["--tasks", ",".join(str(t) for t in c["tasks"])]
    words += ["--runs", str(c["runs"]), "--seed", str(c["seed"])]
    if c["problem"]["num_control"] != 16:
        words += ["-K", str(c["problem"]["num_control"])]
    if c["problem"]["samples_per_span"] != 10:
        words += ["--samples-per-span", str(c["problem"]["samples_per_span"])]
    if c["plan"]["attempt_threads"] != 1:
        words += ["--attempt-threads", str(c["plan"]["attempt_threads"])]
    if c["plan"].get("restoration", "auto") != "auto":
        words += ["--restoration", c["plan"]["restoration"]]
    if c["verify"]:
        words.append("--verify")
    return " ".join(words)


def command_from_summary(folder, summary_file):
    """The bench command of a folder that predates bench_config.json, from its summary.md and runs.csv."""
    s = summary_lines(folder, summary_file)
    rows = load_runs(folder)
    guess = s.get("guess", "")
    words = ["knotspan bench", "--guess", "paper" if guess.startswith("paper") else "default"]
    if guess.startswith("paper protocol, plain"):
        words.append("--plain")
    words += ["--methods", ",".join(dict.fromkeys(r["method"] for r in rows))]
    setting = dict(re.findall(r"([a-z][a-z ]*): ([^,]+)", s.get("scene", "")))
    if setting.get("robot", "ur5e") != "ur5e" or not s.get("scene", "").startswith("kitchen"):
        raise SystemExit("%s: only kitchen runs of the UR5e predate bench_config.json" % folder)
    words += ["--runs", setting["runs per task"], "--seed", setting["seed"]]
    threads = re.search(r"running (\d+) attempts in parallel", s.get("machine", ""))
    if threads:
        words += ["--attempt-threads", threads.group(1)]
    if os.path.exists(os.path.join(BENCH, folder, "verified.csv")):
        words.append("--verify")
    return " ".join(words)


def measured_line(folder, link, summary_file="summary.md"):
    """One list item: the folder, its command, the machine as its summary.md describes it, the version."""
    version = measured_with().get(folder)
    if version is None:
        raise SystemExit("docs/bench/measured_with.csv: no version for %s" % folder)
    what = command(folder) or command_from_summary(folder, summary_file)
    machine = summary_lines(folder, summary_file).get("machine", "not recorded")
    name = folder + ("/" + summary_file if summary_file != "summary.md" else "")
    return "- [%s](%s): `%s`; %s; knotspan %s" % (name, link(folder), what, machine, version)


# --------------------------------------------------------------------------------------------------- tables

def run_table(sources, link, ratio=False, loose=False, n_eval=True):
    """One row per (folder, solver, method): success, MuJoCo, N_eval, compute median [q1, q3], p95, median T."""
    head = ["data", "knotspan", "solver", "method", "success"]
    if loose:
        head.append("loose success")
    head.append("MuJoCo pass")
    if n_eval:
        head.append("N_eval")
    head += ["compute median [q1, q3] (s)", "p95 (s)", "median T (s)"]
    if ratio:
        head.append("T sqp / slsqp per run")
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    measured = []
    for folder, runs_file, label in sources:
        rows = load_runs(folder, runs_file)
        for solver, method in columns(rows):
            s = Stats(select(rows, solver, method))
            cells = ["[%s](%s)" % (label, link(folder)), measured_with()[folder], solver, method, s.success_text()]
            if loose:
                cells.append(pct(s.ok_loose, s.n))
            cells.append(s.mujoco_text())
            if n_eval:
                cells.append("%.0f" % s.n_eval_mean)
            cells += ["%s [%s, %s]" % (g(s.median()), g(quantile(s.compute, 0.25)), g(quantile(s.compute, 0.75))),
                      g(s.p95()), g(s.median_t(), 4)]
            if ratio:
                cells.append(g(ratio_to_slsqp(select(rows, method=method)), 5) if solver == "sqp" else "")
            out.append("| " + " | ".join(cells) + " |")
        summary_file = "summary.md" if runs_file == "runs.csv" else runs_file.replace("runs", "summary")[:-4] + ".md"
        line = measured_line(folder, link, summary_file)
        if line not in measured:
            measured.append(line)
    return "\n".join(out) + "\n\nMeasured:\n" + "\n".join(measured) + "\n"


def reach_pairs():
    return sorted(d for d in os.listdir(os.path.join(BENCH, "reach")) if os.path.isdir(os.path.join(BENCH, "reach", d)))


def common_setup(folders):
    """What every folder of the headline shares, from their bench_config.json and summary.md; refuses to say it
    when one of them differs."""
    said = set()
    for folder in folders:
        c = bench_config(folder)
        machine = summary_lines(folder).get("machine", "")
        said.add((tuple(c["methods"]), c["problem"]["num_control"], c["problem"]["samples_per_span"],
                  re.sub(r", pinned to CPU \d+", ", pinned", machine)))
    if len(said) != 1:
        raise SystemExit("the headline's folders differ in method, K, samples or machine: %s" % sorted(said))
    methods, k, samples, machine = said.pop()
    if "pinned" not in machine or "1 run(s) at a time, each single-threaded" not in machine:
        raise SystemExit("the headline's runs are not one at a time on one pinned core: " + machine)
    return "%s gradients, K = %d, %d samples per span; %s" % (", ".join(methods), k, samples, machine.replace(
        ", pinned", ", each run pinned to one core").replace("1 run(s) at a time, each single-threaded", "one run at a time"))


def headline(link):
    """README: the default mode and the paper's random guesses in the kitchen, and the other shipped pairs."""
    rows_out = ["| setting | solver | success | MuJoCo pass | compute median / p95 (s) | median T (s) |",
                "|---|---|---|---|---|---|"]

    def add(setting, rows, solver_text):
        s = Stats(rows)
        rows_out.append("| %s | %s | %s | %s | %s / %s | %s |" % (
            setting, solver_text, s.success_text(), s.mujoco_text(), g(s.median()), g(s.p95()), g(s.median_t(), 4)))

    default = load_runs("sqp/default")
    add("kitchen, 64 tasks × 3, default guess ([data](%s))" % link("sqp/default"), select(default, "sqp"),
        "sqp (the default)")
    add("", select(default, "slsqp"), "slsqp")
    restored = load_runs("sqp/paper_runs18_restoration")
    plain = load_runs("sqp/paper_runs18")
    add("kitchen, 64 tasks × 18, the paper's random guesses ([data](%s), [data](%s))" % (
        link("sqp/paper_runs18_restoration"), link("sqp/paper_runs18")), select(restored, "sqp"),
        "sqp with IPOPT restoration")
    add("", select(plain, "sqp"), "sqp without restoration")
    add("", select(plain, "slsqp"), "slsqp (the default here)")
    pairs = reach_pairs()
    reach = [r for d in pairs for r in load_runs("reach/" + d)]
    add("%d other robot/scene pairs, 20 tasks × 3 each, default guess ([data](%s))" % (len(pairs), link("reach")),
        select(reach, "sqp"), "sqp (the default)")
    add("", select(reach, "slsqp"), "slsqp")
    folders = ["sqp/default", "sqp/paper_runs18", "sqp/paper_runs18_restoration"] + ["reach/" + d for d in pairs]
    versions = sorted({measured_with()[f] for f in folders})
    return ("\n".join(rows_out) + "\n\n%s; knotspan %s. How each was measured, and every other committed run: "
            "[docs/benchmarks.md](%s).\n" % (common_setup(folders), ", ".join(versions), link("../benchmarks.md")))


def paper_table_i(link):
    """The paper's Table I on knotspan's paper-protocol runs: time per run in each part, N_eval, speed-ups."""
    rows = load_runs("paper_r3")
    methods = [m for _, m in columns(rows)]
    stats = {m: Stats(select(rows, method=m)) for m in methods}

    def per_run(m, part):
        return sum(r[part] for r in stats[m].rows) / stats[m].n

    base_median = stats["baseline"].median()
    base_total = sum(per_run("baseline", p) for p in ("gradient_s", "constraint_s", "solver_s"))
    out = ["| | " + " | ".join(methods) + " |", "|---|" + "---|" * len(methods)]

    def row(name, fn):
        out.append("| %s | %s |" % (name, " | ".join(fn(m) for m in methods)))

    row("gradients (s per run)", lambda m: g(per_run(m, "gradient_s")))
    row("constraints (s per run)", lambda m: g(per_run(m, "constraint_s")))
    row("SLSQP and the rest (s per run)", lambda m: g(per_run(m, "solver_s")))
    row("N_eval (mean)", lambda m: "%.0f" % stats[m].n_eval_mean)
    row("success", lambda m: pct(stats[m].ok, stats[m].n))
    row("compute median (s)", lambda m: g(stats[m].median()))
    row("speed-up over baseline, median compute", lambda m: g(base_median / stats[m].median()) + "×")
    row("speed-up over baseline, total compute", lambda m: g(
        base_total / sum(per_run(m, p) for p in ("gradient_s", "constraint_s", "solver_s"))) + "×")
    return "\n".join(out) + "\n\nMeasured:\n" + measured_line("paper_r3", link) + "\n"


def warm_start(link):
    """bench --replan: the same moved goal planned cold (plan()) and warm (replan() from the first plan)."""
    out = ["| data | solver | cold success | warm success | cold median (s) | warm median (s) | cold N_eval | "
           "warm N_eval | median T warm / cold |", "|---|---|---|---|---|---|---|---|---|"]
    measured = []
    for folder, solver in (("sqp/replan_sqp", "sqp"), ("sqp/replan_slsqp", "slsqp"), ("replan", "slsqp")):
        rows = read_csv(os.path.join(BENCH, folder, "replan.csv"))
        n = len(rows)
        cold_ok = sum(int(r["cold_success"]) for r in rows)
        warm_ok = sum(int(r["warm_success"]) for r in rows)
        both = [float(r["warm_duration_s"]) / float(r["cold_duration_s"]) for r in rows
                if int(r["cold_success"]) and int(r["warm_success"])]
        out.append("| [%s](%s) | %s | %s | %s | %s | %s | %.1f | %.1f | %s |" % (
            folder, link(folder), solver, pct(cold_ok, n), pct(warm_ok, n),
            g(quantile([float(r["cold_s"]) for r in rows], 0.5)), g(quantile([float(r["warm_s"]) for r in rows], 0.5)),
            statistics.mean(int(r["cold_n_eval"]) for r in rows), statistics.mean(int(r["warm_n_eval"]) for r in rows),
            g(quantile(both, 0.5), 4)))
        with open(os.path.join(BENCH, folder, "replan.md")) as f:
            machine = re.search(r"- machine: ([^;]*(?:; one thread)?)", f.read()).group(1)
        measured.append("- [%s](%s): `knotspan bench --replan 0.1 --methods spdup3 --runs 3` (%d re-plans), %s; "
                        "knotspan %s" % (folder, link(folder), n, machine, measured_with()[folder]))
    return "\n".join(out) + "\n\nMeasured:\n" + "\n".join(measured) + "\n"


def scaling(link):
    """docs/bench/scaling/scaling.md's medians: compute per plan against samples per span and against K."""
    with open(os.path.join(BENCH, "scaling", "scaling.md")) as f:
        text = f.read()
    cells = {}
    for m in re.finditer(r"^\| (samples|K)=(\d+) \| ([a-z0-9]+/[a-z]+) \| ([0-9.]+) \|.*\| (\d+)/(\d+) \|$", text, re.M):
        cells[(m.group(1), int(m.group(2)), m.group(3))] = (float(m.group(4)), int(m.group(5)), int(m.group(6)))
    pairs = sorted({k[2] for k in cells}, key=lambda p: (p.split("/")[1], p))
    samples = sorted({k[1] for k in cells if k[0] == "samples"})
    ks = sorted({k[1] for k in cells if k[0] == "K"})
    head = ["method/solver"] + ["%d samples" % s for s in samples] + ["K = %d" % k for k in ks] + ["K = 32 / K = 16"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for p in pairs:
        row = [p] + [g(cells[("samples", s, p)][0]) for s in samples] + [g(cells[("K", k, p)][0]) for k in ks]
        row.append(g(cells[("K", 32, p)][0] / cells[("K", 16, p)][0], 2) + "×")
        out.append("| " + " | ".join(row) + " |")
    runs = {v[2] for v in cells.values()}
    ok = all(v[1] == v[2] for v in cells.values())
    tasks = re.search(r"^Tasks ([0-9,]+), (\d+) runs each, (.*?), AMD EPYC", text, re.M)
    load = re.search(r"load average before ([0-9. ]+)", text)
    return ("\n".join(out) + "\n\nMedian compute per plan (s); %s runs per setting, %s. Measured: "
            "`scripts/scaling-study.sh` ([scaling/scaling.md](%s)): tasks %s × %s runs, %s; AMD EPYC, 2 logical cores, "
            "load average %s before; knotspan %s.\n"
            % ("/".join(str(r) for r in sorted(runs)), "every run successful" if ok else "NOT every run successful",
               link("scaling/scaling.md"), tasks.group(1).replace(",", ", "), tasks.group(2), tasks.group(3),
               load.group(1).split()[0], measured_with()["scaling"]))


def joints(link):
    """Plan cost against the joint count: 3-, 6- and 7-joint arms in the same tabletop scene."""
    arms = (("arm3_tabletop", "arm3", 3), ("ur5e_tabletop", "ur5e", 6), ("panda_tabletop", "panda", 7))
    out = ["| joints | robot | solver | success | MuJoCo pass | N_eval median | compute median (s) | p95 (s) | "
           "median T (s) |", "|---|---|---|---|---|---|---|---|---|"]
    medians = {}
    for folder, robot, n in arms:
        rows = load_runs("scaling/joints/" + folder)
        for solver, method in columns(rows):
            s = Stats(select(rows, solver, method))
            medians[(robot, solver)] = s.median()
            out.append("| %d | [%s](%s) | %s | %s | %s | %s | %s | %s | %s |" % (
                n, robot, link("scaling/joints/" + folder), solver, s.success_text(), s.mujoco_text(),
                g(statistics.median(r["n_eval"] for r in s.rows)), g(s.median()), g(s.p95()), g(s.median_t(), 3)))
    ratios = "; ".join("%s: 7 / 6 joints %s×, 6 / 3 joints %s×" % (
        solver, g(medians[("panda", solver)] / medians[("ur5e", solver)], 2),
        g(medians[("ur5e", solver)] / medians[("arm3", solver)], 2)) for solver in ("slsqp", "sqp"))
    return ("\n".join(out) + "\n\nMedian compute per plan, %s. Measured: `scripts/joint-scaling-study.py --runs 3 "
            "--solvers slsqp,sqp` ([scaling/joints.md](%s), which also splits one evaluation's cost); %s; knotspan %s.\n"
            % (ratios, link("scaling/joints.md"), summary_lines("scaling/joints/ur5e_tabletop").get("machine"),
               measured_with()["scaling/joints"]))


MICRO = (  # (label, regular expression on micro.txt, unit)
    ("forward kinematics (6 joints)", r"forward kinematics.*?([0-9.]+) ns", "ns"),
    ("RNEA inverse dynamics", r"RNEA inverse dynamics\s+([0-9.]+) ns", "ns"),
    ("robot vs kitchen distances (7 shapes × 14 obstacles + 15 self pairs)", r"robot vs scene distances.*?([0-9.]+) ns", "ns"),
    ("one constraint evaluation (110 samples × 33 rows)", r"one full constraint evaluation.*?([0-9.]+) us", "µs"),
    ("values + Jacobian, baseline (3630 × 61)", r"baseline values \+ Jacobian.*?([0-9.]+) ms", "ms"),
    ("values + Jacobian, spdup1 (3630 × 61)", r"spdup1 +values \+ Jacobian.*?([0-9.]+) ms", "ms"),
    ("values + Jacobian, spdup2 (3630 × 61)", r"spdup2 +values \+ Jacobian.*?([0-9.]+) ms", "ms"),
    ("values + Jacobian, spdup3 (363 × 61)", r"spdup3 +values \+ Jacobian.*?([0-9.]+) ms", "ms"),
    ("values + Jacobian, analytic (363 × 61)", r"analytic values \+ Jacobian.*?([0-9.]+) ms", "ms"),
    ("verify() of kitchen task 0, in-process, no files", r"verify\(\) of task 0 .*?([0-9.]+) ms wall", "ms"),
    ("verify() of kitchen task 27, in-process, no files", r"verify\(\) of task 27 .*?([0-9.]+) ms wall", "ms"),
    ("one sqp QP at K = 16, cold", r"sqp \(Goldfarb-Idnani\)\s+cold\s+([0-9.]+) us", "µs"),
    ("one sqp QP at K = 16, warm from the last active set", r"warm from the last active set\s+([0-9.]+) us", "µs"),
)


def micro(link):
    """bench --micro: the cost of the building blocks (docs/bench/sqp/micro.txt)."""
    with open(os.path.join(BENCH, "sqp", "micro.txt")) as f:
        text = f.read()
    out = ["| what | median |", "|---|---|"]
    for label, pattern, unit in MICRO:
        value = float(re.search(pattern, text).group(1))
        if unit == "ns" and value >= 1000:
            value, unit = value / 1000, "µs"
        out.append("| %s | %s %s |" % (label, g(value), unit))
    split = re.search(r"split: (.*)", text).group(1)
    first = text.splitlines()[0]
    return ("\n".join(out) + "\n\nOne evaluation splits into %s. Measured: `knotspan bench --micro` "
            "([sqp/micro.txt](%s): %s); knotspan %s.\n" % (split, link("sqp/micro.txt"), first,
                                                          measured_with()["sqp/micro.txt"]))


def restoration(link):
    """What the sqp's IPOPT restoration changed: the same 1152 paper-protocol runs without and with it."""
    without = {(r["task"], r["run"]): r for r in select(load_runs("sqp/paper_runs18"), "sqp")}
    with_ = {(r["task"], r["run"]): r for r in select(load_runs("sqp/paper_runs18_restoration"), "sqp")}
    if set(without) != set(with_):
        raise SystemExit("sqp/paper_runs18 and sqp/paper_runs18_restoration hold different runs")
    groups = (("succeeded without it", lambda a, b: a["success"] and b["success"]),
              ("failed without it, succeed with it", lambda a, b: not a["success"] and b["success"]),
              ("failed without it and with it", lambda a, b: not a["success"] and not b["success"]),
              ("succeeded without it, fail with it", lambda a, b: a["success"] and not b["success"]))
    out = ["| runs | count | compute with it: median / max (s) | without it: median (s) |", "|---|---|---|---|"]
    for name, member in groups:
        keys = [k for k in sorted(without) if member(without[k], with_[k])]
        if not keys:
            out.append("| %s | 0 | | |" % name)
            continue
        times = [with_[k]["compute_s"] for k in keys]
        out.append("| %s | %d | %s / %s | %s |" % (name, len(keys), g(quantile(times, 0.5)), g(max(times)),
                                                    g(quantile([without[k]["compute_s"] for k in keys], 0.5))))
    goal2 = [k for k in without if k[0] % 8 == 2]
    return ("\n".join(out) + "\n\nKitchen tasks to goal 2 (task index 8 · start + 2), %d runs: %d succeed without the "
            "restoration, %d with it.\n\nMeasured:\n%s\n%s\n" % (
                len(goal2), sum(without[k]["success"] for k in goal2), sum(with_[k]["success"] for k in goal2),
                measured_line("sqp/paper_runs18", link), measured_line("sqp/paper_runs18_restoration", link)))


def kitchen_default(link):
    return run_table([("sqp/default", "runs.csv", "sqp/default"), ("sqp/default_timing", "runs.csv", "sqp/default_timing"),
                      ("default_r3", "runs.csv", "default_r3"), ("default_r3_recheck", "runs.csv", "default_r3_recheck"),
                      ("default_r3_attempts2", "runs.csv", "default_r3_attempts2")], link, ratio=True)


def kitchen_paper(link):
    return run_table([("sqp/paper_runs18_restoration", "runs.csv", "sqp/paper_runs18_restoration"),
                      ("sqp/paper_runs18", "runs.csv", "sqp/paper_runs18"), ("sqp/paper", "runs.csv", "sqp/paper"),
                      ("sqp/paper", "runs_sqp_fast_state.csv", "sqp/paper (fast state)"),
                      ("paper_r3", "runs.csv", "paper_r3")], link, loose=True)


def paper_plain(link):
    return run_table([("paper_plain_r1", "runs.csv", "paper_plain_r1")], link, loose=True)


def other_robots(link):
    pairs = reach_pairs()
    return run_table([("reach/" + d, "runs.csv", d) for d in pairs], link, ratio=True)


def control_points(link):
    return run_table([("sqp/k16", "runs.csv", "sqp/k16"), ("sqp/k32", "runs.csv", "sqp/k32")], link)


# name -> (document, function of link(folder) -> markdown)
TABLES = {
    "headline": ("README.md", headline),
    "kitchen-default": (DOCUMENTS[1], kitchen_default),
    "kitchen-paper": (DOCUMENTS[1], kitchen_paper),
    "restoration": (DOCUMENTS[1], restoration),
    "paper-table-i": (DOCUMENTS[1], paper_table_i),
    "paper-plain": (DOCUMENTS[1], paper_plain),
    "other-robots": (DOCUMENTS[1], other_robots),
    "warm-start": (DOCUMENTS[1], warm_start),
    "control-points": (DOCUMENTS[1], control_points),
    "scaling": (DOCUMENTS[1], scaling),
    "joints": (DOCUMENTS[1], joints),
    "micro": (DOCUMENTS[1], micro),
}


def linker(document):
    """link(path below docs/bench) relative to the document."""
    base = os.path.relpath(BENCH, os.path.dirname(os.path.join(ROOT, document)))

    def link(folder):
        target = os.path.normpath(os.path.join(base, folder))
        return target + ("/" if os.path.isdir(os.path.join(BENCH, folder)) else "")

    return link


def computed(name):
    document, fn = TABLES[name]
    return fn(linker(document))


# ------------------------------------------------------------------------------------------------ documents

def regions(text):
    """[(name, start, end)] of the generated tables' bodies in a document's text."""
    found = []
    for m in BEGIN.finditer(text):
        end = text.find(END, m.end())
        if end < 0:
            raise SystemExit("bench-table:%s has no closing %s" % (m.group(1), END))
        found.append((m.group(1), m.end(), end))
    return found


def differences(root=ROOT):
    """Every table that differs from its data, missing, unknown or in the wrong document: [message]."""
    problems = []
    placed = {}
    for document in DOCUMENTS:
        with open(os.path.join(root, document)) as f:
            text = f.read()
        for name, start, end in regions(text):
            if name not in TABLES:
                problems.append("%s: unknown table bench-table:%s" % (document, name))
                continue
            if TABLES[name][0] != document:
                problems.append("%s: bench-table:%s belongs in %s" % (document, name, TABLES[name][0]))
                continue
            placed[name] = placed.get(name, 0) + 1
            if text[start:end] != computed(name):
                problems.append("%s: bench-table:%s differs from its data (run scripts/bench_tables.py)"
                                % (document, name))
    for name in TABLES:
        if placed.get(name, 0) != 1:
            problems.append("%s: bench-table:%s appears %d times (once expected)"
                            % (TABLES[name][0], name, placed.get(name, 0)))
    return problems


def write(root=ROOT):
    for document in DOCUMENTS:
        path = os.path.join(root, document)
        with open(path) as f:
            text = f.read()
        for name, start, end in reversed(regions(text)):
            if name in TABLES and TABLES[name][0] == document:
                text = text[:start] + computed(name) + text[end:]
        with open(path, "w") as f:
            f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a table differs from its data")
    parser.add_argument("--print", metavar="NAME", help="print one table as computed")
    args = parser.parse_args()
    if args.print:
        sys.stdout.write(computed(args.print))
        return 0
    if args.check:
        problems = differences()
        for p in problems:
            print(p, file=sys.stderr)
        return 1 if problems else 0
    write()
    return 0


if __name__ == "__main__":
    sys.exit(main())
