#!/usr/bin/env bash
# Installs whatever of solverlab's Debian 12 packages a profile needs and is missing; does
# nothing when all are present. Idempotent: run it as often as you like. Needs root (or
# sudo) only when something is missing.
#   scripts/setup.sh run    what scripts/main.sh needs: the build (compiler, CMake, Ninja, Eigen,
#                           Boost, GSL, SUNDIALS, GoogleTest, Google Benchmark) and gnuplot
#                           for the figures (the default)
#   scripts/setup.sh test   also what scripts/test.sh needs: clang and libclang-rt-14-dev
#                           (libFuzzer, clang's sanitizer runtimes), chromium (the `browser`
#                           test opens the report headless), git (the quick-start walk clones
#                           the repository) and ccache (the walk's second build reuses the
#                           first one's objects)
#   scripts/setup.sh lab    also what the lab needs (lab/, preset wasm): emscripten (with
#                           node and node-acorn), chromium (the lab's browser tests, its
#                           screenshot) and npm, then `npm ci` in lab/: uPlot at the version
#                           lab/package-lock.json pins, into lab/node_modules (never committed)
set -euo pipefail
profile=${1:-run}
run_packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libboost-dev libgsl-dev
              libsundials-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev gnuplot-nox)
case "$profile" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" clang libclang-rt-14-dev chromium git ccache) ;;
  lab) packages=("${run_packages[@]}" clang libclang-rt-14-dev chromium git ccache emscripten node-acorn npm) ;;
  *) echo "setup: unknown profile '$profile'; valid: run, test, lab" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
# What emscripten and npm need is there when their commands are (a machine may have its own
# node and npm, not Debian's): those packages are not asked for then.
if command -v emcc >/dev/null && command -v npm >/dev/null; then
  kept=()
  for p in "${missing[@]}"; do
    case "$p" in emscripten|node-acorn|npm) [ "$p" != node-acorn ] || [ -e /usr/share/nodejs/acorn ] || kept+=("$p") ;;
                 *) kept+=("$p") ;; esac
  done
  missing=("${kept[@]}")
fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup ($profile): all packages present"
else
  echo "setup ($profile): installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ "$profile" = lab ]; then
  lab_dir="$(dirname "$0")/../lab"
  if [ -f "$lab_dir/node_modules/uplot/package.json" ] &&
     grep -q "\"version\": \"$(sed -n 's/.*"uplot": "\([^"]*\)".*/\1/p' "$lab_dir/package.json")\"" \
       "$lab_dir/node_modules/uplot/package.json"; then
    echo "setup (lab): uPlot present in lab/node_modules"
  else
    echo "setup (lab): npm ci in lab/ (uPlot, as lab/package-lock.json pins it)"
    (cd "$lab_dir" && npm ci --no-audit --no-fund)
  fi
fi
