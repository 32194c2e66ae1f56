#!/usr/bin/env bash
# The README's first quick-start command: install what is missing, build in Release and
# run the main job, the full experiment suite and its report, into ${1:-out/suite}.
# Pass --quick as the second argument for the CI-sized suite.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/suite}
bash scripts/setup.sh run
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target solverlab
build/release/solverlab list
build/release/solverlab suite ${2:-} --out "$out" --force
echo "open $out/index.html (or read $out/report.md)"
