#!/usr/bin/env bash
# Builds a wheel of the knotspan Python package from the build tree with Debian's tools (python3-setuptools,
# python3-wheel; offline): the compiled module, the pure-Python files and the shipped robots and scenes inside
# the package (knotspan/data, where its data_path() looks). The wheel is for this machine's Debian: the module
# links the system's MuJoCo, OSMesa and IPOPT libraries. Prints the wheel's path.
# Usage: scripts/build-wheel.sh [OUT_DIR]   (default build/wheel)
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(realpath -m "${1:-build/wheel}")"
so="$(find build/python/knotspan -maxdepth 1 -name '_knotspan*.so' | head -1)"
[ -n "$so" ] || { echo "build/python/knotspan has no compiled module: build with KNOTSPAN_PYTHON=ON first" >&2; exit 2; }
/usr/bin/python3 -c "import setuptools, wheel" 2>/dev/null ||
  { echo "building a wheel needs Debian's python3-setuptools and python3-wheel" >&2; exit 2; }
version="$(sed -n 's/^project(knotspan VERSION \([0-9.]*\) .*/\1/p' CMakeLists.txt)"
stage="$(mktemp -d /tmp/knotspan-wheel.XXXXXX)"
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/knotspan/data" "$out"
cp python/knotspan/__init__.py python/knotspan/__init__.pyi python/knotspan/batch.py python/knotspan/py.typed "$so" \
  "$stage/knotspan/"
cp -r models scenes "$stage/knotspan/data/"
printf '# Written by scripts/build-wheel.sh: the data ships inside the package.\nDATA_DIR = "data"\n' \
  >"$stage/knotspan/_data_dir.py"
cat >"$stage/setup.py" <<PY
from setuptools import setup
from setuptools.dist import Distribution


class BinaryDistribution(Distribution):
    """The package holds a compiled module: a wheel for this interpreter and platform, not a pure one."""

    def has_ext_modules(self):
        return True


setup(name="knotspan", version="$version", packages=["knotspan"], distclass=BinaryDistribution,
      package_data={"knotspan": ["*.so", "*.pyi", "py.typed", "data/**/*"]}, include_package_data=True,
      python_requires="==$(/usr/bin/python3 -c 'import sys; print("%d.%d.*" % sys.version_info[:2])')",
      install_requires=["numpy"], zip_safe=False)
PY
(cd "$stage" && /usr/bin/python3 setup.py -q bdist_wheel --dist-dir "$out" >/dev/null 2>"$stage/log") ||
  { cat "$stage/log" >&2; exit 1; }
ls -t "$out"/knotspan-"$version"-*.whl | head -1
