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
set -euo pipefail
profile=${1:-run}
run_packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libboost-dev libgsl-dev
              libsundials-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev gnuplot-nox)
case "$profile" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" clang libclang-rt-14-dev chromium git ccache) ;;
  *) echo "setup: unknown profile '$profile'; valid: run, test" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup ($profile): all packages present"
  exit 0
fi
echo "setup ($profile): installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
