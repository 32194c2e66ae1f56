// rope-chain f must be O(n): time one f evaluation at n = 1e4 and 1e5 (the issue asks for
// the 1e5/1e4 ratio to stay within 15x; 10x is linear). Run:
//   build/release/benchmarks/solverlab_problem_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "problems/registry.h"

namespace {

void RopeChainF(benchmark::State& state) {
  const long n = state.range(0);
  auto p = solverlab::make_problem("rope-chain", {"masses=" + std::to_string(n)});
  solverlab::State s = p->initial_state(), sdot(p->dim());
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] += 1e-3 * std::sin(double(i));
  for (auto _ : state) {
    p->f(0, s, sdot);
    benchmark::DoNotOptimize(sdot.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetComplexityN(n);
}
BENCHMARK(RopeChainF)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond)->Complexity();

}  // namespace

BENCHMARK_MAIN();
