#!/usr/bin/env bash
# Installs the Debian 12 packages knotspan builds and runs with (only those missing). Needs root or sudo.
# Extra package names given as arguments are installed the same way (run-fuzz.sh adds clang).
set -euo pipefail
packages=(cmake g++ make pkg-config libeigen3-dev libnlopt-cxx-dev liburdfdom-dev libfcl-dev liboctomap-dev libassimp-dev libyaml-cpp-dev
  nlohmann-json3-dev libtinyxml2-dev libpng-dev libcli11-dev libmujoco-dev coinor-libipopt-dev libosmesa6-dev libgtest-dev ffmpeg gnuplot-nox python3 python3-yaml
  python3-dev python3-numpy python3-pytest python3-distributed python3-matplotlib python3-tqdm pybind11-dev
  python3-mypy python3-setuptools python3-wheel fonts-dejavu-core nodejs chromium "$@")
# npm bundles report.html's scripts at build time (report/package-lock.json); chromium runs the page's browser
# test. Debian's npm is its own package; a nodejs that brings npm along (NodeSource's) conflicts with it.
command -v npm >/dev/null 2>&1 || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present" >&2
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
