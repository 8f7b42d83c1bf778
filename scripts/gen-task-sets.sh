#!/bin/bash
# Regenerates the task sets of the shipped scenes (scenes/*_tasks_*.yaml, and tests/data/arm3/'s) with
# tools/knotspan_gen_tasks.
# Deterministic: same seed, same files. Build first: cmake --build build --target knotspan_gen_tasks
set -euo pipefail
cd "$(dirname "$0")/.."
G=./build/tools/knotspan_gen_tasks
COMMON=(--seed 1 --starts 4 --goals 5 --goal-clearance 0.002,0.005)
# UR arms: sample shoulder_lift with the upper arm above the shoulder's horizontal (table, cage) or at most
# 0.8 rad below it (pedestal in front of the bookshelf): a goal on the far side of "straight down" can only be
# reached through the floor or the pedestal.
UP=(--range shoulder_lift_joint=-3.1416:0)
$G --robot models/panda.urdf --scene scenes/tabletop.yaml "${COMMON[@]}" \
  --start-region 0.2,0.7,-0.5,0.5,0.3,0.7 --goal-region 0.2,0.85,-0.55,0.55,0.0,0.35 --out scenes/tabletop_tasks_panda.yaml
$G --robot models/ur5e.urdf --scene scenes/tabletop.yaml "${COMMON[@]}" "${UP[@]}" \
  --start-region 0.2,0.7,-0.5,0.5,0.3,0.7 --goal-region 0.2,0.85,-0.55,0.55,0.0,0.35 --out scenes/tabletop_tasks_ur5e.yaml
# The joint-count study's synthetic 3-joint arm (tests/data/arm3/: the UR5e with its wrist fixed): the UR5e's command.
$G --robot tests/data/arm3/arm3.urdf --scene scenes/tabletop.yaml "${COMMON[@]}" "${UP[@]}" \
  --start-region 0.2,0.7,-0.5,0.5,0.3,0.7 --goal-region 0.2,0.85,-0.55,0.55,0.0,0.35 --out tests/data/arm3/tabletop_tasks_arm3.yaml
$G --robot models/ur5e.urdf --scene scenes/tabletop_cloud.yaml "${COMMON[@]}" "${UP[@]}" \
  --start-region 0.2,0.7,-0.5,0.5,0.3,0.7 --goal-region 0.2,0.85,-0.55,0.55,0.0,0.35 --out scenes/tabletop_cloud_tasks_ur5e.yaml
for r in ur10e ur16e; do
  $G --robot models/$r.urdf --scene scenes/bookshelf.yaml "${COMMON[@]}" --range shoulder_lift_joint=-3.1416:0.8 \
    --start-region -0.2,0.45,-0.6,0.6,0.7,1.4 --goal-region 0.56,0.88,-0.56,0.56,0.47,1.62 \
    --out scenes/bookshelf_tasks_$r.yaml
done
$G --robot models/ur3e.urdf --scene scenes/cage.yaml "${COMMON[@]}" "${UP[@]}" \
  --start-region -0.3,0.3,-0.3,0.3,0.25,0.6 --goal-region -0.42,0.42,-0.42,0.42,0.0,0.7 --out scenes/cage_tasks_ur3e.yaml
