#!/usr/bin/env bash
# Installs the Debian 12 packages simauv builds and runs with, when they are missing.
set -euo pipefail
PKGS=(g++ cmake ninja-build pkg-config
      libeigen3-dev libsundials-dev coinor-libipopt-dev libnlopt-cxx-dev libnlopt-dev
      libceres-dev libyaml-cpp-dev libcli11-dev libfmt-dev libgeographiclib-dev
      libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox nlohmann-json3-dev python3 clang-format
      python3-dev pybind11-dev python3-numpy python3-pytest
      chromium  # tests/report/browser_check.sh
      libopenmpi-dev openmpi-bin  # MPI is optional (risk studies across ranks, issue 16)
      clang libclang-rt-14-dev)  # libFuzzer and the sanitizer runtimes: scripts/fuzz.sh
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
