#!/usr/bin/env bash
# The README's test command and CI's (.ci/run runs exactly this). Installs what is missing,
# then, timing each stage:
#   1. release: build (Ninja, no LTO), every test (ctest; `browser` skips without Chromium)
#      then examples/consumer/ built against `cmake --install` into a scratch prefix: it
#      registers its own integrator at run time and must pass `check heun` (every check) and
#      run it in `suite --quick --only convergence` (its order measured beside the others');
#      then the README's example scene copied into a scratch clone's problems/ and
#      registered there (scripts/example_scene_walk.sh): its build and unit tests pass
#   1a. wasm: the lab's WebAssembly build (preset wasm, Debian's emscripten: the same solvers
#      and scenes into build/wasm/lab-page.html), before the release tests, whose `browser`
#      lab tests open it in headless Chromium and compare it with `solverlab run` (from scratch:
#      111 s of CPU, 103 user + 8 system, on this project's machine on 2026-12-24; 12 min wall
#      there under a load average of 20)
#   1b. the fault stage (scripts/fault_stage.sh, under a minute): the release binary against a
#      full disk (a 64 KiB tmpfs; skipped, said so, where mount is refused), /dev/full, a
#      closed stdout, a pipe closed early and a FIFO: the documented exit codes, the system's
#      reason on stderr, no incomplete file under its final name
#   1c. the one-definition-rule check (preset odr): solverlab alone, every object with LTO
#      bytecode and linked with -flto -Werror=odr (a type defined twice with different
#      members fails the build)
#   2. the quick start as a newcomer walks it: a fresh clone of this repository, the
#      README's first command in its quick form `bash scripts/main.sh out/quick --quick`,
#      with its default relative output; fails unless it exits 0, every figure script
#      (.gp) has its PNG and SVG (an animation's: its GIF) and index.html says no figure was
#      "not drawn"
#   3. asan: a Debug build (solverlab and its tests; the benchmarks are the release build's) with -D_GLIBCXX_ASSERTIONS (bounds-checked standard containers)
#      and ASan + UBSan (preset asan), the unit tests and `suite --quick`, which must finish
#      with no sanitizer report or assertion (any halts the process: exit != 0)
#   4. fuzz: clang libFuzzer build (preset fuzz), each target for FUZZ_SECONDS (30) from
#      its committed corpus fuzz/corpus/<target>/ (new inputs go to a scratch folder)
# The release and fuzz builds compile with -Werror (-DSOLVERLAB_WERROR=ON; off by default, and so in
# scripts/main.sh's build, so that a newer compiler's new warning never stops a user).
# Locally, SOLVERLAB_SKIP_ODR=1, SOLVERLAB_SKIP_WALK=1, SOLVERLAB_SKIP_SANITIZERS=1 and
# SOLVERLAB_SKIP_FUZZ=1 skip stages 1c, 2, 3 and 4.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-30}
scratch=$(mktemp -d)
timings=()
stage_start() { stage_name=$1; stage_t0=$SECONDS; echo "== $stage_name"; }
stage_end() { timings+=("$(printf '%-32s %5d s' "$stage_name" $((SECONDS - stage_t0)))"); }
report_timings() { echo "== stage times"; printf '%s\n' "${timings[@]}"; }
trap 'report_timings; rm -rf "$scratch"' EXIT

stage_start setup
bash scripts/setup.sh lab  # the test profile and the lab's (emscripten, uPlot)
stage_end

# ccache (from the test profile) lets the quick-start walk's fresh clone reuse this
# build's objects: paths under each tree's root are hashed relative to it.
export CCACHE_BASEDIR="$PWD"
stage_start "release build"
cmake --preset release -DSOLVERLAB_WERROR=ON >/dev/null
cmake --build --preset release -j"$jobs"
stage_end

stage_start "wasm build (the lab)"
cmake --preset wasm >/dev/null
cmake --build --preset wasm -j"$jobs"
stage_end

if [ "${SOLVERLAB_SKIP_WALK:-0}" != 1 ]; then
  stage_start "quick start walk (fresh clone)"
  bash scripts/quickstart_walk.sh "$scratch/walk"
  stage_end
fi
stage_start "release tests"
ctest --preset release -j"$jobs"
stage_end
stage_start "example scene registered (scratch clone)"
bash scripts/example_scene_walk.sh "$scratch/example-scene"
stage_end
stage_start "fault stage (full disk, /dev/full, closed stdout, pipe, FIFO)"
bash scripts/fault_stage.sh build/release/solverlab
stage_end
stage_start "consumer example against an install prefix"
cmake --install build/release --prefix "$scratch/prefix" >/dev/null
cmake -S examples/consumer -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" -j"$jobs" >/dev/null
# `check heun` through the exported entry point (solverlab::run_cli): every check passes, the
# order is 2 and, on linear problems, heun is midpoint's R(z).
"$scratch/consumer/consumer" check heun >"$scratch/consumer/check.txt" ||
  { cat "$scratch/consumer/check.txt"; echo "consumer: check heun failed"; exit 1; }
grep -q "PASS     order on forced-oscillator .*expected 2 +- 0.15" "$scratch/consumer/check.txt" &&
  grep -q "this is midpoint's.* R(z) = 1 + z + z^2/2" "$scratch/consumer/check.txt" ||
  { cat "$scratch/consumer/check.txt"; echo "consumer: check heun does not say order 2 with midpoint's R(z)"; exit 1; }
# The whole suite machinery sees a solver registered at run time: the convergence experiment
# (its quick form: 10 s of CPU, 26 s wall on the shared 2-core machine) measures heun's order beside the built-in solvers'.
"$scratch/consumer/consumer" suite --quick --only convergence --jobs "$jobs" --quiet \
  --out "$scratch/consumer-suite" >"$scratch/consumer/suite.txt" 2>&1 ||
  { cat "$scratch/consumer/suite.txt"; echo "consumer: suite --quick --only convergence failed"; exit 1; }
grep -rqw --include="*.csv" heun "$scratch/consumer-suite/convergence" ||
  { echo "consumer: heun is in no table of the convergence experiment"; exit 1; }
stage_end

if [ "${SOLVERLAB_SKIP_ODR:-0}" != 1 ]; then
  stage_start "odr check build (-flto -Werror=odr)"
  cmake --preset odr -DSOLVERLAB_WERROR=ON >/dev/null
  cmake --build --preset odr -j"$jobs"
  stage_end
fi

export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if [ "${SOLVERLAB_SKIP_SANITIZERS:-0}" != 1 ]; then
  stage_start "asan build"
  # Not -Werror here: with -fsanitize GCC 12 warns -Wmaybe-uninitialized inside libstdc++'s
  # <regex> (false positives of the instrumentation); the release and fuzz builds hold the line.
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j"$jobs"
  stage_end
  # The `suite` tests run the whole binary many times; under the sanitizers the suite runs
  # once, below, instead.
  stage_start "asan unit tests"
  # Left out here, run in the release stage: twin (the whole binary again) and the four
  # tests that run every claim (150 s each under the sanitizers, 10 of the stage's 12
  # minutes of CPU), whose code `suite --quick` below runs once under them (its claims).
  every_claim='ClaimsCli.EveryClaimHoldsAsExpected|ClaimRegistry.EveryClaimDecidesFromAtLeastSixCases'
  every_claim+='|ClaimCounterexample.SolverListsAreWhatTheDecisionsRun|NoteClaimFlips.SeriesNamesNeedNoQuoting'
  ctest --preset asan -j"$jobs" -LE "suite|browser|twin" -E "$every_claim"
  stage_end
  stage_start "asan suite --quick"
  build/asan/solverlab suite --quick --jobs "$jobs" --out "$scratch/asan-suite" 2>"$scratch/asan.err" ||
    { cat "$scratch/asan.err"; echo "asan: suite --quick failed"; exit 1; }
  if grep -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$scratch/asan.err"; then
    echo "asan: sanitizer report in suite --quick"; exit 1
  fi
  stage_end
fi

if [ "${SOLVERLAB_SKIP_FUZZ:-0}" != 1 ]; then
  stage_start "fuzz build"
  cmake --preset fuzz -DSOLVERLAB_WERROR=ON >/dev/null
  cmake --build --preset fuzz -j"$jobs"
  stage_end
  for target in parse_arguments parse_csv; do
    stage_start "fuzz $target (${fuzz_seconds} s)"
    mkdir -p "$scratch/corpus-$target"
    build/fuzz/fuzz/fuzz_$target -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$scratch/" -print_final_stats=1 "$scratch/corpus-$target" "fuzz/corpus/$target" \
      2>"$scratch/fuzz-$target.log" ||
      { tail -60 "$scratch/fuzz-$target.log"; ls "$scratch"/crash-* 2>/dev/null; echo "fuzz: $target found a bug"; exit 1; }
    grep -E '^stat::number_of_executed_units' "$scratch/fuzz-$target.log" || true
    stage_end
  done
fi
echo "all tests passed"
