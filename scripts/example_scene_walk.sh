#!/usr/bin/env bash
# The README's "Add your own problem" followed literally: clones this repository's committed
# HEAD into a scratch folder, copies examples/planar_pendulum/planar_pendulum.cpp into its
# problems/ and planar_pendulum_uses.cpp into experiments/scene_uses/, adds
# `SOLVERLAB_PROBLEM(planar_pendulum_problem)` to problems/problem_list.inc and
# `SOLVERLAB_SCENE_USES(planar_pendulum_uses)` to experiments/scene_uses/scene_use_list.inc,
# builds the release preset (ccache reuses the main build's objects: only the registry and
# the new scene compile anew) and runs the unit tests there (ctest -LE "suite|browser"): a
# scene added by registration must not fail a test about another part.
# Usage: scripts/example_scene_walk.sh [SCRATCH_DIR]   (default: a new temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
scratch=${1:-$(mktemp -d)}
mkdir -p "$scratch"
clone="$scratch/solverlab"
rm -rf "$clone"
git clone -q . "$clone"
cd "$clone"
export CCACHE_BASEDIR="$PWD"
cp examples/planar_pendulum/planar_pendulum.cpp problems/planar_pendulum.cpp
echo 'SOLVERLAB_PROBLEM(planar_pendulum_problem)' >>problems/problem_list.inc
cp examples/planar_pendulum/planar_pendulum_uses.cpp experiments/scene_uses/planar_pendulum.cpp
echo 'SOLVERLAB_SCENE_USES(planar_pendulum_uses)' >>experiments/scene_uses/scene_use_list.inc
jobs=$(nproc)
cmake --preset release -DSOLVERLAB_WERROR=ON >/dev/null
cmake --build --preset release -j"$jobs" >"$scratch/build.log" 2>&1 || { tail -40 "$scratch/build.log"; exit 1; }
build/release/solverlab list | grep -q '^  planar-pendulum ' || { echo "example scene walk: planar-pendulum not listed"; exit 1; }
ctest --preset release -j"$jobs" -LE "suite|browser" --output-on-failure >"$scratch/ctest.log" 2>&1 ||
  { grep -E 'Failed|FAILED|tests passed' "$scratch/ctest.log" | tail -30; echo "example scene walk: a test failed with the example registered"; exit 1; }
echo "example scene walk: $(grep -o '[0-9]*% tests passed.*' "$scratch/ctest.log")"
