// One pool for the suite's cases and the report's figures: `jobs` threads take the tasks
// 0..n-1 in index order, each the next one not yet taken (dynamic scheduling: a thread
// that finishes a short task takes the next at once, so the order of the indices, set by
// the caller, is the order in which work starts). The tasks must not throw.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace solverlab {

template <class Task>
void run_in_parallel(std::size_t n, int jobs, const Task& task) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next++) < n;) task(k);
  };
  const std::size_t threads_wanted = std::min<std::size_t>(n, std::size_t(jobs < 1 ? 1 : jobs));
  if (threads_wanted <= 1) return worker();
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < threads_wanted; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
}

}  // namespace solverlab
