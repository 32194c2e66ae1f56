#!/usr/bin/env bash
# The README's first quick-start command: install what is missing, build in Release and
# run the main job. Output goes to ${1:-out/}.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
mkdir -p "$out"
build/release/solverlab list
build/release/solverlab run harmonic --solver velocity-verlet --dt 0.1 --t-end 10 --every 10 \
  --out "$out/harmonic-velocity-verlet.csv"
echo "wrote $out/harmonic-velocity-verlet.csv"
