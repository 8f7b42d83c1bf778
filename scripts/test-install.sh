#!/usr/bin/env bash
# Installs the build into a fresh prefix, builds examples/cpp against it with find_package(knotspan), runs it
# (plans and verifies a kitchen task), and runs the installed `knotspan info` (it must find share/knotspan).
# The Python package: a copy of the prefix alone (the source and build trees out of its reach) imports knotspan
# from its site directory, finds its data in share/knotspan, plans a kitchen task and loads a shipped robot.
# The installed package, program and library report the version of CMakeLists.txt's project(knotspan VERSION).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || bash scripts/build.sh
prefix="$(mktemp -d /tmp/knotspan-prefix.XXXXXX)"
example="$(mktemp -d /tmp/knotspan-example.XXXXXX)"
moved="$(mktemp -d /tmp/knotspan-moved.XXXXXX)"
trap 'rm -rf "$prefix" "$example" "$moved"' EXIT
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/cpp -B "$example" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$example" -j"$(nproc)" >/dev/null
version="$(sed -n 's/^project(knotspan VERSION \([0-9.]*\) .*/\1/p' CMakeLists.txt)"
[ -n "$version" ] || { echo "no project(knotspan VERSION x.y.z) in CMakeLists.txt" >&2; exit 1; }
out="$("$example/plan_kitchen" 0)"
echo "$out"
grep -q "^knotspan $version, task 0 " <<<"$out" || { echo "the installed library is not version $version" >&2; exit 1; }
config_version="$prefix/lib/cmake/knotspan/knotspanConfigVersion.cmake"
grep -q "PACKAGE_VERSION \"$version\"" "$config_version" ||
  { echo "$config_version does not hold version $version" >&2; exit 1; }
[ "$("$prefix/bin/knotspan" --version)" = "knotspan $version" ] ||
  { echo "the installed knotspan --version is not $version" >&2; exit 1; }
# Headers: the public ones, each compiling on its own from the prefix, and of the internal ones only those they
# include (cmake/install_public_headers.cmake): a solver internal is not installed.
grep -h '#include "' examples/cpp/*.cpp | grep -v '"knotspan/' && { echo "examples/cpp includes internal headers" >&2; exit 1; }
for h in "$prefix"/include/knotspan/*.hpp; do
  echo "#include \"knotspan/$(basename "$h")\"" |
    g++ -std=c++17 -fsyntax-only -x c++ -I"$prefix/include" -I"$prefix/include/knotspan" -isystem /usr/include/eigen3 -
done
for internal in planner/sqp/qp.hpp planner/solve/slsqp_rounds.hpp sim/osmesa_context.hpp; do
  [ ! -e "$prefix/include/knotspan/$internal" ] || { echo "internal header $internal was installed" >&2; exit 1; }
done
"$prefix/bin/knotspan" info --task 0 | grep -q "$prefix/share/knotspan/models/ur5e.urdf"

# Python: only when the build has the module (KNOTSPAN_PYTHON). check_python SITE DATA: from a folder of its own and
# a bare environment, the package in SITE imports, finds its data in DATA, plans and loads a shipped robot, and no
# file of this source tree is loaded.
src_tree="$PWD"
check_python() {
  (cd "$(dirname "$1")" && env -i PATH=/usr/bin:/bin HOME="$(dirname "$1")" PYTHONPATH="$1" /usr/bin/python3 - \
    "$1" "$2" "$src_tree" "$version" <<'PY'
import os, sys
site, data_dir, source, version = sys.argv[1:]
import knotspan
assert knotspan.__file__ == os.path.join(site, "knotspan", "__init__.py"), knotspan.__file__
assert knotspan.__version__ == version, knotspan.__version__
data = knotspan.data_path()
assert data == data_dir, data
scene = knotspan.shipped_scene("kitchen")
robot = knotspan.robot_for(scene)
task = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[0]
plan = knotspan.plan(robot, scene, task["start"]["q"], task["goal"]["q"], seed=1)
assert plan.success, plan.failure_reason
panda = knotspan.Robot(knotspan.data_path("models/panda.urdf"))
assert panda.dof == 7 and panda.urdf.startswith(data + "/"), panda.urdf
loaded = [m.__file__ for m in list(sys.modules.values()) if getattr(m, "__file__", None)]
assert not any(f.startswith(source + "/") for f in loaded), [f for f in loaded if f.startswith(source)]
print(f"python: knotspan {knotspan.__version__} from {os.path.dirname(knotspan.__file__)}, kitchen task 0 "
      f"planned in {plan.duration:.3f} s, {panda.name} read from {data}")
PY
  ) || { echo "the Python package in $1 failed (above)" >&2; exit 1; }
}
passed=1
if [ -n "$(find build/python/knotspan -name '_knotspan*.so' 2>/dev/null)" ]; then
  site="$(find "$prefix" -path '*/dist-packages/knotspan/__init__.py' -printf '%h\n' | head -1)"
  [ -n "$site" ] || { echo "cmake --install put no knotspan package in a dist-packages folder of $prefix" >&2; exit 1; }
  for f in "$site"/_knotspan*.so "$site"/*.py; do
    ! grep -q -F "$src_tree" "$f" || { echo "$f names the source tree $src_tree" >&2; exit 1; }
  done
  # A copy of the prefix alone: nothing may point back at the prefix it was installed to either.
  cp -a "$prefix/." "$moved/"
  site="$moved/${site#"$prefix"/}"
  check_python "$(dirname "$site")" "$moved/share/knotspan"
  passed=2
  # The wheel (Debian's python3-setuptools and python3-wheel), unpacked into a folder as an installer does.
  if /usr/bin/python3 -c "import setuptools, wheel" 2>/dev/null; then
    wheel="$(bash scripts/build-wheel.sh "$moved/wheel")"
    /usr/bin/python3 -m zipfile -e "$wheel" "$moved/wheel-site"
    check_python "$moved/wheel-site" "$moved/wheel-site/knotspan/data"
    passed=3
  else
    echo "test-install: the wheel is not tested (no python3-setuptools or python3-wheel)"
  fi
fi
echo "test-install: $passed passed, 0 failed"
