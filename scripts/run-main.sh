#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, then plan the default UR5e
# kitchen task, verify it in MuJoCo and render the video. Extra arguments go to `knotspan plan-and-verify`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
exec ./build/apps/knotspan plan-and-verify "$@"
