#!/usr/bin/env bash
# Builds Release and runs solverlab_bench (issue 7): Google Benchmark CSV to OUT (default
# out/bench/benchmarks.csv), then prints the ratios (solverlab_bench_summary) and writes
# the tidy table beside it (OUT's folder/performance.csv). Extra arguments go to the
# benchmark, e.g. scripts/bench.sh out/bench/b.csv --benchmark_filter='rope-chain/1000$'.
# A report shows the figure when DIR/performance/benchmarks.csv exists: copy OUT there.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench/benchmarks.csv}"
shift || true
cmake --preset release >/dev/null
cmake --build --preset release -j2 --target solverlab_bench solverlab_bench_summary >&2
mkdir -p "$(dirname "$out")"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores" >&2
build/release/benchmarks/solverlab_bench --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" \
  --benchmark_out_format=csv "$@" >/dev/null
build/release/benchmarks/solverlab_bench_summary "$out" --tidy "$(dirname "$out")/performance.csv"
