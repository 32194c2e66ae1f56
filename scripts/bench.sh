#!/usr/bin/env bash
# Builds Release and runs solverlab_bench (docs/performance.md): Google Benchmark CSV to OUT (default
# out/bench/benchmarks.csv, the aggregates over 5 repetitions, as before), then prints the
# ratios (solverlab_bench_summary) and writes the tidy table beside it (OUT's
# folder/performance.csv). Beside it also OUT with .json for .csv: the same run as Google
# Benchmark JSON with every repetition kept, which `solverlab claims --bench-results` reads
# (the inverse-mass-faster claim takes its own medians). Extra arguments go to the benchmark, e.g.
# scripts/bench.sh out/bench/b.csv --benchmark_filter='rope-chain/1000$'.
# A report shows the figure when DIR/performance/benchmarks.csv exists: copy OUT there.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench/benchmarks.csv}"
shift || true
json="${out%.csv}.json"
cmake --preset release >/dev/null
cmake --build --preset release -j2 --target solverlab_bench solverlab_bench_summary >&2
mkdir -p "$(dirname "$out")"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores" >&2
# One run, two outputs: the console reporter writes the CSV (aggregates only, to stdout),
# the file reporter the JSON (every repetition and the aggregates). Both are written to
# temporary names and renamed when the run completed.
build/release/benchmarks/solverlab_bench --benchmark_repetitions=5 \
  --benchmark_display_aggregates_only=true --benchmark_format=csv \
  --benchmark_out="$json.tmp" --benchmark_out_format=json "$@" >"$out.tmp"
mv "$json.tmp" "$json"
mv "$out.tmp" "$out"
echo "benchmark JSON (for solverlab claims --bench-results): $json" >&2
build/release/benchmarks/solverlab_bench_summary "$out" --tidy "$(dirname "$out")/performance.csv"
