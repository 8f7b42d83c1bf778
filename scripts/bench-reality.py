#!/usr/bin/env python3
"""The reality benchmark (docs/bench/reality): knotspan's plans on plants that differ from the model.

For every task of a task set: plan it (`knotspan plan`, the default mode), then `knotspan verify --plant` with the
plant set under each controller. Prints, and writes into the output folder, one row per plan and controller
(plans.csv), the summary table (summary.md) and the margin curve (margins.png: the share of plans whose every
corner still passes at each scale of the set). With --franka it also runs every plan's nominal plant under the
Franka-style controller (the reflex check), for the Panda.

Usage: scripts/bench-reality.py [--robot URDF] [--scene YAML] [--tasks YAML] [--plant SPEC|FILE]
       [--controllers torque,position] [--samples N] [--out DIR] [--limit N]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 3, 4):  # 3: no feasible plan, 4: a plant failed verification: data here
        sys.exit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stdout}{r.stderr}")
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--knotspan", default=os.path.join(ROOT, "build/apps/knotspan"))
    ap.add_argument("--robot", default="")
    ap.add_argument("--scene", default=os.path.join(ROOT, "scenes/kitchen.yaml"))
    ap.add_argument("--tasks", default=os.path.join(ROOT, "scenes/kitchen_tasks.yaml"))
    ap.add_argument("--plant", default=os.path.join(ROOT, "models/plants/ur5e_kitchen.yaml"))
    ap.add_argument("--controllers", default="torque,position")
    ap.add_argument("--samples", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--limit", type=int, default=0, help="only the first N tasks")
    ap.add_argument("--side", default="", help="the robot's side file (e.g. models/ur5e_drives.collision.yaml)")
    ap.add_argument("--robust", default="", help="also plan every task with --robust SPEC and study those plans")
    ap.add_argument("--robust-flags", default="",
                    help="more plan flags for the robust plans (e.g. '--limit-scale 0.95 --safety-margin 0.002')")
    ap.add_argument("--bandwidth-hz", type=float, default=0.0, help="the controllers' bandwidth (default: verify's)")
    ap.add_argument("--integral-hz", type=float, default=0.0, help="the controllers' integral action (default: none)")
    ap.add_argument("--no-margins", action="store_true", help="skip the margin bisections")
    ap.add_argument("--study", default="nominal,robust",
                    help="which plans get plant studies (the others are only planned, for the T and time ratios)")
    ap.add_argument("--franka", action="store_true", help="also the Franka-style reflex check, nominal plant")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/bench/reality"))
    ap.add_argument("--from-csv", default="", help="re-summarise and re-plot an earlier plans.csv instead of running")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    model = ["--scene", a.scene] + (["--robot", a.robot] if a.robot else []) + (["--side", a.side] if a.side else [])
    count = len(yaml.safe_load(open(a.tasks))["tasks"])
    if a.limit:
        count = min(count, a.limit)
    controllers = [c for c in a.controllers.split(",") if c]
    rows = []
    work = tempfile.mkdtemp(prefix="knotspan_reality_")
    variants = [("nominal", [])] + ([("robust", ["--robust", a.robust] + a.robust_flags.split())] if a.robust else [])
    if a.from_csv:
        for r in csv.DictReader(open(a.from_csv)):
            for k in ("task", "planned", "runs", "passed", "nominal_passed"):
                r[k] = int(r[k]) if r[k] != "" else ""
            for k in ("duration_s", "compute_s", "margin_scale", "margin_payload_kg", "median_run_s",
                      "nominal_run_s", "study_s", "median_run_cpu_s", "max_run_cpu_s", "nominal_run_cpu_s",
                      "study_cpu_s"):
                r[k] = float(r[k]) if r.get(k, "") != "" else ""
            rows.append(r)
    for task, (variant, plan_flags) in [(t, v) for t in range(count) for v in variants if not a.from_csv]:
        folder = os.path.join(work, f"task{task}_{variant}")
        p = run([a.knotspan, "plan"] + model + plan_flags + ["--tasks", a.tasks, "--task", str(task), "--out", folder])
        traj = os.path.join(folder, "trajectory.json")
        rec = json.load(open(traj))
        if not rec.get("success"):
            rows.append({"task": task, "variant": variant, "controller": "-", "planned": 0})
            print(f"task {task}: no plan", file=sys.stderr)
            continue
        if variant not in a.study.split(","):
            rows.append({"task": task, "variant": variant, "controller": "-", "planned": 1,
                         "duration_s": rec["duration_s"], "compute_s": rec["solver"]["compute_s"]})
            continue
        for c in controllers + (["franka-nominal"] if a.franka else []):
            flags = ["--controller", c, "--samples", str(a.samples), "--seed", str(a.seed)]
            if a.bandwidth_hz:
                flags += ["--bandwidth-hz", str(a.bandwidth_hz)]
            if a.integral_hz and c != "franka-nominal":
                flags += ["--integral-hz", str(a.integral_hz)]
            if a.no_margins and c != "franka-nominal":
                flags += ["--no-margins"]
            plant = a.plant
            if c == "franka-nominal":
                flags = ["--controller", "franka", "--samples", "0", "--no-margins"]
                plant = "noise=0"
            out = os.path.join(folder, c)
            run([a.knotspan, "verify", traj, "--plant", plant, "--out", out] + flags)
            s = json.load(open(os.path.join(out, "plant.json")))
            walls = [r["wall_s"] for r in s["sample_runs"]]
            cpus = [r["cpu_s"] for r in [s["nominal"]] + s["corners"] + s["sample_runs"]]
            m = s["margins"] or {}
            row = {"task": task, "variant": variant, "controller": c, "planned": 1, "duration_s": rec["duration_s"],
                   "compute_s": rec["solver"]["compute_s"], "runs": s["runs"], "passed": s["passed"],
                   "nominal_passed": int(s["nominal"]["passed"]),
                   "nominal_first": (s["nominal"].get("first_violation") or {}).get("check", ""),
                   "worst_first": ((s["worst"] or {}).get("first_violation") or {}).get("check", ""),
                   "margin_scale": m.get("scale", ""), "margin_payload_kg": m.get("payload_kg", ""),
                   "median_run_s": statistics.median(walls) if walls else "", "study_s": s["wall_s"],
                   "nominal_run_s": s["nominal"]["wall_s"],
                   "median_run_cpu_s": statistics.median(cpus), "max_run_cpu_s": max(cpus),
                   "nominal_run_cpu_s": s["nominal"]["cpu_s"], "study_cpu_s": s["cpu_s"]}
            rows.append(row)
            print(f"task {task} {variant} {c}: {row['passed']}/{row['runs']} pass, margin scale {row['margin_scale']}, "
                  f"payload {row['margin_payload_kg']} kg", file=sys.stderr)
    keys = ["task", "variant", "controller", "planned", "duration_s", "compute_s", "runs", "passed", "nominal_passed",
            "nominal_first", "worst_first", "margin_scale", "margin_payload_kg", "median_run_s", "nominal_run_s", "study_s", "median_run_cpu_s", "max_run_cpu_s",
            "nominal_run_cpu_s", "study_cpu_s"]
    with open(os.path.join(a.out, "plans.csv") if not a.from_csv else os.devnull, "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    lines = ["| plans | controller | plans | plans passing every run | runs passed | nominal passes | median margin scale "
             "| median payload margin (kg) | median run CPU (s) | median nominal run CPU (s) | max run CPU (s) "
             "| median study CPU (s) | max study CPU (s) | median study wall (s) | median T (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (variant, _), c in [(v, c) for v in variants for c in controllers + (["franka-nominal"] if a.franka else [])]:
        rs = [r for r in rows if r.get("controller") == c and r.get("variant") == variant]
        if not rs:
            continue
        runs = sum(r["runs"] for r in rs)
        passed = sum(r["passed"] for r in rs)
        every = sum(1 for r in rs if r["passed"] == r["runs"])
        med = lambda k: (f"{statistics.median([float(r[k]) for r in rs if r.get(k, '') != '']):.4g}"
                         if any(r.get(k, "") != "" for r in rs) else "-")
        top = lambda k: (f"{max(float(r[k]) for r in rs if r.get(k, '') != ''):.4g}"
                         if any(r.get(k, "") != "" for r in rs) else "-")
        lines.append(f"| {variant} | {c} | {len(rs)} | {every} | {passed}/{runs} ({100.0 * passed / runs:.1f} %) | "
                     f"{sum(r['nominal_passed'] for r in rs)}/{len(rs)} | {med('margin_scale')} | "
                     f"{med('margin_payload_kg')} | {med('median_run_cpu_s')} | {med('nominal_run_cpu_s')} | "
                     f"{top('max_run_cpu_s')} | {med('study_cpu_s')} | {top('study_cpu_s')} | {med('study_s')} | "
                     f"{med('duration_s')} |")
    # What robustness costs, per task planned both ways: T and planning time, robust over nominal.
    pairs = {}
    for r in rows:
        if r.get("planned") and r.get("controller") in (controllers[:1] + ["-"]):
            pairs.setdefault(r["task"], {})[r["variant"]] = r
    both = [p for p in pairs.values() if "nominal" in p and "robust" in p]
    if both:
        t_cost = statistics.median(p["robust"]["duration_s"] / p["nominal"]["duration_s"] for p in both)
        c_nom = statistics.median(p["nominal"]["compute_s"] for p in both)
        c_rob = statistics.median(p["robust"]["compute_s"] for p in both)
        lines += ["", f"robust vs nominal over {len(both)} tasks planned both ways: median T ratio {t_cost:.4f} "
                      f"({100.0 * (t_cost - 1.0):+.1f} %), median planning time {c_nom:.4f} s -> {c_rob:.4f} s "
                      f"({c_rob / c_nom:.2f} x)"]
    table = "\n".join(lines)
    rel = lambda p: os.path.relpath(p, ROOT) if p else p
    head = (f"plant set: {rel(a.plant) if os.path.exists(a.plant) else a.plant}; samples {a.samples} + corners + "
            f"nominal per plan, seed {a.seed} (franka-nominal: the nominal plant alone); tasks: {rel(a.tasks)} ({count}); scene {rel(a.scene)}; robot "
            f"{rel(a.robot) or 'the scene default'}, side {rel(a.side) or 'default'}; robust plans: "
            f"{a.robust or 'none'}{' ' + a.robust_flags if a.robust_flags else ''}; controller bandwidth "
            f"{a.bandwidth_hz or 10:g} Hz, integral action {a.integral_hz or 0:g} Hz; tracking: every shape's deviation below the plan's clearance there "
            f"(it decides collisions: MuJoCo's contacts off); CPU times are each run's own thread time")
    open(os.path.join(a.out, "summary.md"), "w").write(head + "\n\n" + table + "\n")
    print(head)
    print(table)
    # The margin curve: the share of plans whose every corner passes at scale s, per controller.
    curve = os.path.join(a.out, "margins.dat")
    with open(curve, "w") as f:
        series = []
        for (variant, _), c in [(v, c) for v in variants for c in controllers]:
            ms = sorted(float(r["margin_scale"]) for r in rows
                        if r.get("controller") == c and r.get("variant") == variant and r["margin_scale"] != "")
            if not ms:
                continue
            series.append(f"{variant} plans, {c} controller")
            f.write(f"# {variant} {c}\n")
            top = max(1.0, 1.25 * max(ms))
            for k in range(0, 201):
                s = top * k / 200
                f.write(f"{s:.2f} {100.0 * sum(1 for m in ms if m >= s) / len(ms):.2f}\n")
            f.write("\n\n")
    if not series:
        return
    plot = "; ".join([
        "set terminal pngcairo size 800,450", f"set output '{os.path.join(a.out, 'margins.png')}'",
        "set xlabel 'scale of the plant set (1 = the set itself)'", "set ylabel 'plans passing every corner (%)'",
        "set yrange [0:105]", "set grid", "set key top right",
        "plot " + ", ".join(f"'{curve}' index {i} with lines lw 2 title '{t}'" for i, t in enumerate(series))])
    subprocess.run(["gnuplot", "-e", plot], check=False)


if __name__ == "__main__":
    main()
