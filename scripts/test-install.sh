#!/usr/bin/env bash
# Installs the build into a fresh prefix, builds examples/cpp against it with find_package(knotspan), runs it
# (plans and verifies a kitchen task), and runs the installed `knotspan info` (it must find share/knotspan).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || bash scripts/build.sh
prefix="$(mktemp -d /tmp/knotspan-prefix.XXXXXX)"
example="$(mktemp -d /tmp/knotspan-example.XXXXXX)"
trap 'rm -rf "$prefix" "$example"' EXIT
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/cpp -B "$example" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$example" -j"$(nproc)" >/dev/null
"$example/plan_kitchen" 0
"$prefix/bin/knotspan" info --task 0 | grep -q "$prefix/share/knotspan/models/ur5e.urdf"
echo "test-install: 1 passed, 0 failed"
