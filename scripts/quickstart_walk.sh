#!/usr/bin/env bash
# The quick start as a newcomer walks it: clones this repository's committed
# HEAD into a fresh folder, runs exactly the README's first command in its quick form,
# `bash scripts/main.sh out/quick --quick`, from the clone's root with its default
# relative output folder, and fails unless the command exits 0, every figure script (.gp)
# has its PNG and SVG beside it (an animation's, its GIF), and index.html reports no figure
# "not drawn".
# Usage: scripts/quickstart_walk.sh [SCRATCH_DIR]   (default: a new temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
scratch=${1:-$(mktemp -d)}
mkdir -p "$scratch"
clone="$scratch/solverlab"
rm -rf "$clone"
git clone -q . "$clone"
cd "$clone"
export CCACHE_BASEDIR="$PWD"
t0=$SECONDS
status=0
bash scripts/main.sh out/quick --quick >"$scratch/walk.log" 2>&1 || status=$?
elapsed=$((SECONDS - t0))
echo "quick start walk: 'bash scripts/main.sh out/quick --quick' exited $status after ${elapsed} s"
fail() { tail -40 "$scratch/walk.log"; echo "quick start walk: $1"; exit 1; }
[ "$status" -eq 0 ] || fail "the README's first command exited $status"
[ -f out/quick/index.html ] || fail "no out/quick/index.html"
scripts=0
missing=()
while IFS= read -r gp; do
  scripts=$((scripts + 1))
  exts="png svg"
  # An animation's script (reports/gnuplot.cpp: `set terminal gif animate`) draws only its GIF.
  if grep -q '^set terminal gif animate' "$gp"; then exts="gif"; fi
  for ext in $exts; do
    [ -s "${gp%.gp}.$ext" ] || missing+=("${gp%.gp}.$ext")
  done
done < <(find out/quick -name '*.gp')
[ "$scripts" -gt 0 ] || fail "no figure scripts under out/quick"
[ ${#missing[@]} -eq 0 ] || fail "figures not drawn: ${missing[*]:0:10}"
if grep -q 'not drawn' out/quick/index.html; then
  grep -o 'not drawn[^<]*' out/quick/index.html | head -5
  fail "index.html reports figures not drawn"
fi
echo "quick start walk: $scripts figures, each with PNG and SVG (animations: GIF); index.html draws them all"
