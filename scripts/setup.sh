#!/usr/bin/env bash
# Installs whatever of solverlab's Debian 12 packages is missing; does nothing when all are
# present. Idempotent: run it as often as you like. Needs root (or sudo) only when something
# is missing. Besides the build (compiler, Eigen, Boost, GSL, GoogleTest, Google Benchmark,
# gnuplot), scripts/test.sh needs: clang and libclang-rt-14-dev (libFuzzer and the
# sanitizer runtimes of clang 14) for the fuzz targets, and chromium for the `browser`
# test, which opens the report headless (it skips where Chromium is missing).
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libboost-dev libgsl-dev libgtest-dev
          libbenchmark-dev gnuplot-nox clang libclang-rt-14-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
