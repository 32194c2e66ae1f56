#!/usr/bin/env bash
# The README's first quick-start command: install what is missing, build in Release and
# run the main job, the full experiment suite and its report, into ${1:-out/suite}.
# Pass --quick as the second argument for the CI-sized suite.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/suite}
bash scripts/setup.sh run
# A build/release configured by an older checkout with the Makefile generator: CMake refuses
# to change a build folder's generator, so that folder (build products only) starts afresh.
if [ -f build/release/CMakeCache.txt ] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' build/release/CMakeCache.txt; then
  echo "build/release was made with another generator than Ninja: removing it"
  rm -rf build/release
fi
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target solverlab
build/release/solverlab list
build/release/solverlab suite ${2:-} --out "$out" --force
echo "open $out/index.html (or read $out/report.md)"
