#!/usr/bin/env bash
# Installs the build into a fresh prefix, builds examples/cpp against it with find_package(knotspan), runs it
# (plans and verifies a kitchen task), and runs the installed `knotspan info` (it must find share/knotspan).
# The installed package, program and library report the version of CMakeLists.txt's project(knotspan VERSION).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || bash scripts/build.sh
prefix="$(mktemp -d /tmp/knotspan-prefix.XXXXXX)"
example="$(mktemp -d /tmp/knotspan-example.XXXXXX)"
trap 'rm -rf "$prefix" "$example"' EXIT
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
echo "test-install: 1 passed, 0 failed"
