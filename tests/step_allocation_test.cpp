// The step loop of every hand-written solver performs no heap allocation after the
// first step (docs/architecture.md: every temporary lives in a workspace sized once), on every
// registered problem it fits. Counted with the counting global operator new this binary links
// (support/allocation_counter.h), by the measurement `solverlab check` reports
// (experiments/metrics/step_cost.h: step_loop_allocations).
#include <gtest/gtest.h>

#include <vector>

#include "experiments/metrics/step_cost.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/allocation_counter.h"

namespace solverlab {
namespace {

TEST(StepAllocation, NoneAfterTheFirstStep) {
  ASSERT_TRUE(AllocationCounter::counting_installed());
  int checked = 0;
  for (const auto& entry : solver_registry()) {
    if (entry.family != "hand-written") continue;
    for (const auto& p : problem_registry()) {
      auto problem = p.make(p.parameters());
      if (entry.properties.needs_mechanical && problem->position_count() == 0) continue;
      if (allocates_by_design(entry.name, *problem)) continue;  // the documented sparse-LU path
      const auto solver = make_solver(entry.name);
      const auto allocations = step_loop_allocations(*solver, *problem, 1e-3);
      ASSERT_TRUE(allocations);
      EXPECT_EQ(*allocations, 0) << entry.name << " on " << p.name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
}

// The measurement sees an allocation in a step: a solver whose step builds a std::vector (an
// Eigen temporary would not be seen: Eigen allocates with std::malloc, not operator new).
class AllocatingEuler final : public Solver {
 public:
  void reset(System&, double, const State&, double) override {}
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    std::vector<double> slopes(size_t(s1.size()));  // one operator new per step
    k_.resize(s1.size());
    sys.f(t, s1, k_);
    for (Eigen::Index i = 0; i < s1.size(); ++i) slopes[size_t(i)] = k_[i];
    for (Eigen::Index i = 0; i < s1.size(); ++i) s2[i] = s1[i] + h * slopes[size_t(i)];
    return {};
  }

 private:
  State k_;
};

TEST(StepAllocation, AnAllocatingStepIsCounted) {
  AllocatingEuler solver;
  auto problem = make_problem("harmonic", {});
  const auto allocations = step_loop_allocations(solver, *problem, 1e-3, 20);
  ASSERT_TRUE(allocations);
  EXPECT_EQ(*allocations, 20);
}

}  // namespace
}  // namespace solverlab
