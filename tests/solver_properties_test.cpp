// Every solver's declared properties (SolverProperties, solvers/solver.h) held to a
// measurement of its code, from theory, both ways: a declared property must be measured,
// and a property a solver does not declare must be measured absent (so a declaration left
// out is caught as surely as a wrong one). For every registered solver:
//   stability function R: one step on dahlquist y' = lambda y, h = 1, equals R(z) at
//     z = lambda to 1e-12, for the default options and for each choice and a few values of
//     each integer option (Hairer & Wanner II, IV.2);
//   A-stable: |R(z)| <= 1 on a grid of Re z < 0 (declared), some |R(z)| > 1 there (not);
//   symplectic: on harmonic (linear, so the step map (x, v) -> (x', v') is its matrix,
//     read column by column from steps of the unit vectors) det = 1 to 1e-12, and a
//     declared step-matrix trace equals the measured one; a solver that does not declare it
//     has |det - 1| > 1e-9 at omega h = 0.3 (GNI VI.2: for a 2 x 2 map, area preservation is
//     symplecticity);
//   time-reversible: a step of h then a step of -h from the result returns to the start to
//     1e-12 (declared), misses it by more than 1e-9 (not) (GNI V.1);
//   linear multistep rho, sigma: the values of a run on dahlquist satisfy
//     sum_j (rho_j - z sigma_j) y_(n+j) = 0 once started, and steps = deg rho.
// Multistep solvers are measured from reset(), i.e. through their start: position-verlet's
// default start=extrapolate makes its first step the method's own step (its q0 is the one a
// run would hold), so its first step is measured as any other.
// Also: a solver registered at run time that declares itself symplectic lands in the energy
// experiment's symplectic group (a Forest-Ruth composition, the scenario), one that
// declares R(z) gets the analytic stability overlay and theory limit, and no compiled-in
// solver's name is a string literal of experiments/ (outside claims/) or reports/.
#include <gtest/gtest.h>

#include <set>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "experiments/case_helpers.h"
#include "experiments/metrics/energy_trace.h"
#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/stability_theory.h"
#include "experiments/metrics/step_map.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"
#include "tests/source_scan.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

using testing::option_variants;

bool fixed_step(const SolverEntry& e) { return !make_solver(e.name)->is_adaptive(); }

// ---- stability functions -------------------------------------------------------------

TEST(SolverProperties, DeclaredStabilityFunctionIsOneStepOnDahlquist) {
  const std::complex<double> zs[] = {{-0.5, 0}, {0.3, 0.8}, {-1.2, 0.4}, {0, 2},
                                     {-2.5, 0}, {-0.1, -1.7}, {-4, 3}, {0.5, -0.2}};
  int declared = 0;
  for (const auto& e : solver_registry()) {
    if (!e.properties.stability_function) continue;
    ++declared;
    auto solver = make_solver(e.name);
    // R(z) is a one-step map of y alone: it must be measurable so.
    ASSERT_TRUE(solver->is_one_step() && !solver->is_adaptive() && !e.properties.needs_mechanical)
        << e.name << " declares R(z) but is not a one-step fixed-step first-order solver";
    for (const auto& spec : option_variants(e)) {
      const RationalFunction r = *known_stability_function(spec);
      for (const auto z : zs) {
        const auto measured = one_step_factor(spec, z);
        ASSERT_TRUE(measured) << spec << " at z=" << z;
        EXPECT_LE(std::abs(*measured - r(z)), 1e-12 * std::max(1.0, std::abs(r(z))))
            << spec << " at z=" << z << ": one step " << *measured << ", declared R " << r(z);
      }
    }
  }
  EXPECT_GE(declared, 13);  // the hand-written one-step solvers and the textbook references
}

TEST(SolverProperties, AStableIffDeclared) {
  for (const auto& e : solver_registry()) {
    if (!e.properties.stability_function) {
      // Nothing to measure by: an A-stable declaration must come with its R(z).
      EXPECT_FALSE(e.properties.a_stable) << e.name << " declares A-stability without an R(z) to check it by";
      continue;
    }
    const RationalFunction r = *known_stability_function(e.name);
    const double largest = largest_left_modulus([&](Complex z) { return std::optional<Complex>(r(z)); });
    if (e.properties.a_stable) {
      EXPECT_LE(largest, 1 + 1e-12) << e.name << " declares A-stability but |R| reaches " << largest;
    } else {
      EXPECT_GT(largest, 1 + 1e-9) << e.name << " is A-stable (|R| <= 1 on the left half-plane) but does not declare it";
    }
  }
}

// ---- the step map on harmonic ------------------------------------------------------------

TEST(SolverProperties, SymplecticIffTheStepMapPreservesArea) {
  int declared = 0;
  for (const auto& e : solver_registry()) {
    if (!fixed_step(e)) continue;
    for (const double h : {0.1, 0.3, 0.7}) {
      const auto m = step_matrix(e.name, h);
      ASSERT_TRUE(m) << e.name << " failed a step on harmonic at h=" << h;
      const double det = m->determinant();
      if (e.properties.symplectic) {
        EXPECT_NEAR(det, 1, 1e-12) << e.name << " declares symplecticity, h=" << h;
      } else if (h == 0.3) {
        EXPECT_GT(std::abs(det - 1), 1e-9) << e.name << " preserves area (det " << det
                                           << ") but does not declare itself symplectic";
      }
      if (!e.properties.oscillator_trace.empty()) {
        EXPECT_NEAR(m->trace(), e.properties.oscillator_trace(h).real(), 1e-12)
            << e.name << ": measured step-matrix trace against the declared T(omega h), h=" << h;
      }
    }
    declared += e.properties.symplectic;
  }
  EXPECT_GE(declared, 7);
}

TEST(SolverProperties, TimeReversibleIffAStepBackReturns) {
  std::vector<std::string> skipped;
  for (const auto& e : solver_registry()) {
    if (!fixed_step(e)) continue;
    ASSERT_TRUE(harmonic_step(e.name, 0.8, -0.6, 0.3)) << e.name;
    const auto measured = reversal_miss(e.name, 0.8, -0.6, 0.3);
    if (!measured) {  // a solver that refuses negative steps cannot be checked (none so far)
      skipped.push_back(e.name);
      continue;
    }
    const double miss = *measured;
    if (e.properties.time_reversible) {
      EXPECT_LE(miss, 1e-12) << e.name << " declares time-reversibility; step(h), step(-h) misses by " << miss;
    } else {
      EXPECT_GT(miss, 1e-9) << e.name << " returns (miss " << miss << ") but does not declare time-reversibility";
    }
  }
  if (!skipped.empty()) std::cout << "not checked, no step of -h: " << join_words(skipped) << "\n";
  EXPECT_TRUE(skipped.empty() || skipped.size() < solver_registry().size() / 2);
}

// ---- linear multistep methods ---------------------------------------------------------------

TEST(SolverProperties, DeclaredRhoSigmaIsTheRecurrenceOnDahlquist) {
  int declared = 0;
  for (const auto& e : solver_registry()) {
    const auto& p = e.properties;
    if (p.rho.empty()) {
      EXPECT_TRUE(p.sigma.empty()) << e.name;
      continue;
    }
    ++declared;
    const int k = int(p.rho.c.size()) - 1;
    EXPECT_EQ(p.steps, k) << e.name << ": steps against the degree of rho";
    for (const std::complex<double> z : {std::complex<double>(-0.3, 0.2), {0.1, -0.5}, {-1.1, 0}}) {
      auto problem = make_problem("dahlquist", {"lambda_re=" + format_number(z.real()),
                                                "lambda_im=" + format_number(z.imag()), "y0=1"});
      auto solver = make_solver(e.name);
      System sys(*problem);
      State s = problem->initial_state(), next = s;
      solver->reset(sys, 0, s, 1.0);
      std::vector<std::complex<double>> y = {{s[0], s[1]}};
      for (int n = 0; n < k + 4; ++n) {
        ASSERT_TRUE(solver->step(sys, n, s, 1.0, next).ok) << e.name;
        s = next;
        y.emplace_back(s[0], s[1]);
      }
      // Windows from n = k - 1 on: the start (the first k - 1 steps) is another method.
      for (size_t n = size_t(k - 1); n + k < y.size(); ++n) {
        std::complex<double> residual = 0;
        for (int j = 0; j <= k; ++j) {
          const double sigma_j = j < int(p.sigma.c.size()) ? p.sigma.c[j] : 0.0;
          residual += (p.rho.c[j] - z * sigma_j) * y[n + j];
        }
        EXPECT_LE(std::abs(residual), 1e-13 * std::abs(y[n + k])) << e.name << " at z=" << z << ", n=" << n;
      }
    }
  }
  EXPECT_GE(declared, 2);
}

// ---- a solver registered at run time ----------------------------------------------------

// Forest & Ruth's fourth-order composition (Physica D 43 (1990) 105; GNI II.4, (4.4)) of
// drift-kick-drift steps, for position-only forces:
//   theta = 1/(2 - 2^(1/3)); drifts theta/2, (1 - theta)/2, (1 - theta)/2, theta/2 and kicks
//   theta, 1 - 2 theta, theta (times h). Order 4, 3 accelerations per step; symplectic and
//   symmetric (a symmetric composition of symplectic steps).
class ForestRuth final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    for (State* x : {&q_, &v_, &a_}) x->resize(sys.position_count());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    const double theta = 1 / (2 - std::cbrt(2.0));
    const double drifts[] = {theta / 2, (1 - theta) / 2, (1 - theta) / 2, theta / 2};
    const double kicks[] = {theta, 1 - 2 * theta, theta};
    q_ = s1.head(n);
    v_ = s1.tail(n);
    double at = 0;  // the drifted positions' time, in units of h
    for (int i = 0; i < 4; ++i) {
      q_ += (drifts[i] * h) * v_;
      at += drifts[i];
      if (i == 3) break;
      sys.acceleration(t + at * h, q_, v_, a_);
      v_ += (kicks[i] * h) * a_;
    }
    s2.head(n) = q_;
    s2.tail(n) = v_;
    return {};
  }

 private:
  State q_, v_, a_;
};

// What Forest-Ruth is whatever else it claims: order 4, 3 accelerations per step, mechanical
// scenes with position-only forces.
SolverProperties forest_ruth_facts() {
  return {.order = 4, .f_evals_per_step = 3, .needs_mechanical = true, .needs_position_only_forces = true};
}

TEST(SolverProperties, ARegisteredSymplecticSolverIsInTheSymplecticGroup) {
  SolverEntry entry{"registered-forest-ruth", "Forest-Ruth fourth-order composition (registered by the test)",
                    "hand-written", {}, [](const Parameters&) { return std::make_unique<ForestRuth>(); },
                    forest_ruth_facts()};
  entry.properties.symplectic = true;
  entry.properties.time_reversible = true;
  register_solver(std::move(entry));
  // Its declaration is true of its code ...
  const auto m = step_matrix("registered-forest-ruth", 0.3);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->determinant(), 1, 1e-12);
  // ... and the energy experiment groups it by the declaration, beside the Verlets.
  EXPECT_EQ(energy_group("registered-forest-ruth", ForceType::position_only), "symplectic");
  EXPECT_EQ(energy_group("rk4", ForceType::position_only), "other");
  EXPECT_EQ(energy_group("velocity-verlet", ForceType::position_only), "symplectic");
  // On a scene with velocity-dependent forces (damping, Coriolis) no declaration holds.
  EXPECT_EQ(energy_group("velocity-verlet", ForceType::velocity_dependent), "other");
  EXPECT_EQ(energy_group("registered-forest-ruth", ForceType::velocity_dependent), "other");
  // Undeclared, the same code would be drawn with the non-symplectic ones.
  SolverEntry plain{"registered-forest-ruth-undeclared", "the same, without its symplectic properties", "hand-written",
                    {}, [](const Parameters&) { return std::make_unique<ForestRuth>(); }, forest_ruth_facts()};
  register_solver(std::move(plain));
  EXPECT_EQ(energy_group("registered-forest-ruth-undeclared", ForceType::position_only), "other");
}

// A solver registered at run time with a declared R(z) gets the analytic overlay and the
// theory limit a compiled-in one gets (the stability-regions figure's boundary, the
// stability table's "R(z)"); without the declaration it gets its measured map alone.
TEST(SolverProperties, ARegisteredStabilityFunctionIsOverlaid) {
  const auto heun = [](const std::string& name, bool declared) {
    SolverEntry e = find_solver("midpoint");  // the same R(z): 1 + z + z^2/2
    e.name = name;
    e.family = "test";
    if (!declared) e.properties.stability_function = {};
    return e;
  };
  register_solver(heun("registered-rk2-declared", true));
  register_solver(heun("registered-rk2-undeclared", false));
  const auto r = known_stability_function("registered-rk2-declared");
  ASSERT_TRUE(r);
  EXPECT_FALSE(unit_modulus_curve(*r, 16, {-6, 2, -6, 6}).empty());
  const auto limit = theory_limit("registered-rk2-declared", "dahlquist", {"lambda_re=-1", "lambda_im=0"});
  ASSERT_TRUE(limit);
  EXPECT_EQ(limit->source, "R(z)");
  EXPECT_NEAR(limit->value, 2, 1e-9);  // |1 + z + z^2/2| = 1 at z = -2
  EXPECT_FALSE(known_stability_function("registered-rk2-undeclared"));
  EXPECT_FALSE(theory_limit("registered-rk2-undeclared", "dahlquist", {"lambda_re=-1", "lambda_im=0"}));
}

// ---- no solver names in experiments/ and reports/ ---------------------------------------

TEST(SolverProperties, NoSolverNameIsAStringLiteralOfTheExperimentsOrReports) {
  std::vector<std::string> names;  // the compiled-in solvers (tests register others)
  for (const auto& e : solver_registry())
    if (e.name.rfind("registered-", 0) != 0) names.push_back(e.name);
  // No exception: the headline methods and the trajectories' panels are chosen from the
  // properties and the order (experiments/case_helpers.h), the phase-error pairs by
  // symplectic and order, and the solvers an animation contrasts are its scene's
  // declaration (experiments/scene_uses/, AnimationUse).
  const std::string found = names_in_experiments_and_reports(names, {});
  EXPECT_EQ(found, "") << "solver names in experiments/ or reports/ (declare a property instead):" << found;
}

TEST(SolverProperties, TheLiteralScannerFindsANameAndSkipsComments) {
  const auto literals = string_literals("// \"euler\" in a comment\nf(\"a rk4 b\", '\"', \"x\\\"y\");\n/* \"ab2\" */");
  ASSERT_EQ(literals.size(), 2u);
  EXPECT_TRUE(holds_name(literals[0], "rk4"));
  EXPECT_FALSE(holds_name("backwind-euler", "euler"));
  EXPECT_TRUE(holds_name("position-verlet:start=motionless", "position-verlet"));
}

}  // namespace
}  // namespace solverlab
