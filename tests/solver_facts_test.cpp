// What a method is, beyond the properties solver_properties_test.cpp measures: its order and
// its cost per step, declared once in SolverProperties (solvers/solver.h) and here held to
// the code and to the solver file's own header. For every registered solver:
//   f-evaluations per step: the harness's count (System, solvers/system.h, which counts f and
//     accelerations alike) in each of 10 steps on harmonic after the start-up steps
//     (start_up_steps: a k-step method's k - 1 starting steps and one more, in which a one-step
//     method may fill an acceleration cache) equals the declared number, at the default
//     options and at each option variant (backwind's iterations, ab2's and position-verlet's
//     start); solvers that iterate to convergence (Newton) are excluded, their count varies
//     with the scene, the step and the tolerance; adaptive ones take no fixed steps;
//   the declarations are complete: an order, and for a fixed-step solver exactly one of a
//     count and "iterates to convergence";
//   the header: where a solver's file (one solver per file) states "N f-evaluations per step"
//     (or accelerations), "f-evaluations per step: a + b k" (k the iterations) or "per step
//     vary", and "Order N", they agree with the declaration; a hand-written solver's header
//     states its cost.
// A wrong declaration (rk4 declaring 3, backwind-euler declaring a constant 2) is caught.
#include <gtest/gtest.h>

#include <optional>
#include <regex>

#include "experiments/metrics/step_cost.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "solvers/source_headers.h"
#include "support/names.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

Parameters options_of(const SolverEntry& entry, const std::string& spec) {
  Parameters options = entry.options();
  const auto colon = spec.find(':');
  if (colon != std::string::npos) options.set_all(split_list(spec.substr(colon + 1)), spec);
  return options;
}

// "" when every counted step of `entry` at `spec`'s options costs what the entry declares,
// else what was counted. The solver is built by the entry itself (not make_solver), so an
// entry that is not registered (a deliberately wrong copy) is measured the same way.
std::string cost_mismatch(const SolverEntry& entry, const std::string& spec) {
  const Parameters options = options_of(entry, spec);
  const int declared = entry.properties.f_evals_per_step(options);
  auto solver = entry.make(options);
  const int start = start_up_steps(entry.properties), counted = 10;
  const auto counts = f_evals_of_each_step(*solver, *make_problem("harmonic"), 0.01, start + counted);
  if (int(counts.size()) < start + counted) return spec + ": a step on harmonic failed";
  std::string wrong;
  for (int n = start; n < start + counted; ++n)
    if (counts[n] != declared)
      wrong += " step " + std::to_string(n + 1) + " costs " + std::to_string(counts[n]) + ";";
  return wrong.empty() ? "" : spec + " declares " + std::to_string(declared) + " f-evaluations per step:" + wrong;
}

class StepCost : public ::testing::TestWithParam<std::string> {};

TEST_P(StepCost, EachStepCostsTheDeclaredFEvaluations) {
  const SolverEntry& entry = find_solver(GetParam());
  if (entry.properties.iterates_to_convergence)
    GTEST_SKIP() << GetParam() << " iterates to convergence: its f-evaluations per step vary (none declared)";
  ASSERT_TRUE(entry.properties.f_evals_per_step.declared()) << GetParam() << " declares no f-evaluations per step";
  for (const auto& spec : testing::option_variants(entry)) EXPECT_EQ(cost_mismatch(entry, spec), "");
}

INSTANTIATE_TEST_SUITE_P(Registry, StepCost, ::testing::ValuesIn(testing::fixed_step_solvers()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

TEST(SolverFacts, AWrongDeclarationIsCounted) {
  SolverEntry rk4 = find_solver("rk4");
  rk4.properties.f_evals_per_step = 3;
  EXPECT_NE(cost_mismatch(rk4, "rk4"), "");
  rk4.properties.f_evals_per_step = 4;
  EXPECT_EQ(cost_mismatch(rk4, "rk4"), "");
  // A count that depends on the options, declared as a constant: right at iterations=1 only.
  SolverEntry backwind = find_solver("backwind-euler");
  backwind.properties.f_evals_per_step = 2;
  EXPECT_EQ(cost_mismatch(backwind, "backwind-euler:iterations=1"), "");
  EXPECT_NE(cost_mismatch(backwind, "backwind-euler:iterations=3"), "");
}

// Start-up: ab2's first step is a midpoint step (2 f, the file's header), the next ones 1.
TEST(SolverFacts, AMultistepStartIsNotCountedAsAStep) {
  auto ab2 = make_solver("ab2");
  const auto counts = f_evals_of_each_step(*ab2, *make_problem("harmonic"), 0.01, 3);
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[0], 2);
  EXPECT_EQ(counts[1], 1);
  EXPECT_EQ(counts[2], 1);
  EXPECT_EQ(start_up_steps(find_solver("ab2").properties), 2);
}

TEST(SolverFacts, EverySolverDeclaresAnOrderAndAFixedStepOneACost) {
  for (const auto& e : solver_registry()) {
    EXPECT_TRUE(e.properties.order.declared() && e.properties.order(e.options()) > 0) << e.name;
    if (make_solver(e.name)->is_adaptive()) {
      EXPECT_FALSE(e.properties.f_evals_per_step.declared())
          << e.name << " is adaptive: its f-evaluations per step are the library's choice, not a declaration";
      continue;
    }
    EXPECT_NE(e.properties.f_evals_per_step.declared(), e.properties.iterates_to_convergence)
        << e.name << ": declare exactly one of f_evals_per_step and iterates_to_convergence";
  }
}

// ---- the file's header says what the declaration says ------------------------------------

std::optional<int> first_number(const std::string& text, const std::regex& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, pattern)) return std::nullopt;
  return std::stoi(m[1].str());
}

const std::regex stated_count(R"((\d+) (f-evaluations?|acceleration evaluations?|accelerations?) per step)");
const std::regex stated_formula(R"(f-evaluations per step: (\d+) \+ (\d*) ?k\b)");
const std::regex stated_order(R"(\bOrder (\d+))");

TEST(SolverFacts, TheFileHeaderStatesTheDeclaredCostAndOrder) {
  int compared = 0;
  for (const auto& e : solver_registry()) {
    const auto header = solver_source_header(e.name);
    if (!header || header_solver_names(header->text).size() != 1) continue;  // prose about several
    const std::string& text = header->text;
    const Parameters defaults = e.options();
    if (const auto order = first_number(text, stated_order)) {
      EXPECT_EQ(*order, e.properties.order(defaults)) << header->file << " states Order " << *order;
      ++compared;
    }
    if (make_solver(e.name)->is_adaptive()) continue;  // "per attempted step": the library's
    std::smatch formula;
    const bool states_vary = text.find("per step vary") != std::string::npos;
    if (const auto count = first_number(text, stated_count)) {
      EXPECT_EQ(*count, e.properties.f_evals_per_step(defaults)) << header->file << " states " << *count;
      ++compared;
    } else if (std::regex_search(text, formula, stated_formula)) {
      const int a = std::stoi(formula[1].str()), b = formula[2].str().empty() ? 1 : std::stoi(formula[2].str());
      ASSERT_TRUE(e.properties.iteration) << header->file << ": a count in k without a declared iteration";
      for (const int k : {0, 1, 3}) {
        const std::string spec = e.name + ":" + e.properties.iteration->option + "=" + std::to_string(k);
        EXPECT_EQ(a + b * k, e.properties.f_evals_per_step(options_of(e, spec))) << header->file << " at " << spec;
      }
      ++compared;
    } else if (states_vary) {
      EXPECT_TRUE(e.properties.iterates_to_convergence) << header->file << " says its f-evaluations vary";
      ++compared;
    } else {
      EXPECT_NE(e.family, "hand-written") << header->file << " does not state its f-evaluations per step";
    }
  }
  EXPECT_GE(compared, 25);  // the hand-written solvers' orders and costs, and most references'
}

TEST(SolverFacts, TheHeaderPatternsReadTheFormsTheFilesUse) {
  EXPECT_EQ(first_number("Order 2. 1 acceleration evaluation per step", stated_count), 1);
  EXPECT_EQ(first_number("exactly 4 f-evaluations per step (counted)", stated_count), 4);
  EXPECT_EQ(first_number("converge at all otherwise. 1 acceleration per step.", stated_count), 1);
  EXPECT_EQ(first_number("6 f-evaluations per attempted step", stated_count), std::nullopt);
  EXPECT_EQ(first_number("Order 4, 6 acceleration evaluations per step", stated_order), 4);
  EXPECT_EQ(first_number("Kutta's third-order method", stated_order), std::nullopt);
  std::smatch m;
  const std::string formula = "f-evaluations per step: 2 + 2k. iterations=0 is";
  ASSERT_TRUE(std::regex_search(formula, m, stated_formula));
  EXPECT_EQ(m[1].str(), "2");
  EXPECT_EQ(m[2].str(), "2");
}

}  // namespace
}  // namespace solverlab
