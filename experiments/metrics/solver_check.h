// `solverlab check SOLVER`: every check the built-in solvers are held to in the tests, run on
// one solver (built-in or registered at run time), each with its measured number, its expected
// value and PASS/FAIL, and what the measurements say the method behaves like.
//   order       check_order (order_check.h) on harmonic, forced-oscillator (time-dependent:
//               a stage at the wrong time loses an order there) and, for first-order solvers,
//               dahlquist: observed against declared within 0.15;
//   f per step  the harness's count (solvers/system.h) in each of 10 steps on harmonic after
//               the start-up (start_up_steps) against Solver::f_evals_per_step();
//   R(z)        one step on dahlquist (h = 1) against the declared R(z) at 8 points, to 1e-12;
//   A-stable    max |one step| on the left half-plane (step_map.h's grid) against 1;
//   real / imaginary-axis limit  the measured stability interval (stability_functions.h)
//               against the first crossing of |R| = 1 from the closed form (stability_theory.h);
//   symplectic  the step matrix on harmonic at h = 0.1, 0.3, 0.7: det = 1 to 1e-12
//               (GNI VI.2), and a declared step-matrix trace against the measured one;
//   reversible  step(h), step(-h) returns to 1e-12 (GNI V.1);
//   momentum    the free spinning chain (rope-chain pinned=false, gravity 0, no damping),
//               one turn: linear momentum kept to 1e-10 by every Runge-Kutta, multistep and
//               splitting method (GNI IV.1), angular momentum by the symplectic ones (GNI IV.2,
//               VI.3: a quadratic invariant q x p of central forces);
//   energy      kepler e = 0.6 at 400 steps per period over 50 (quick) or 1000 periods,
//               classified from the fitted drift (energy_trace.h): BOUNDED when symplectic;
//   allocation  no operator new in 20 steps after the first (support/allocation_counter.h) on
//               harmonic, kepler and rope-chain; "not measured here" in a program that does not
//               count allocations;
//   bounce      bouncing-ball with event contacts at dt = 1e-3: the run survives 5 impacts and
//               each impact's energy ratio is within 1% of e^(2k) (the solver restarts after the
//               contact: a history carried across it errs by O(1));
// and a property measured though not declared (symplectic, time-reversible, A-stable) is
// reported as observed, not as a failure. The exit code of `check` is 1 when a check fails.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "problems/problem.h"
#include "solvers/solver.h"
#include "solvers/stability_function.h"

namespace solverlab {

enum class CheckStatus {
  pass,          // measured as declared
  fail,          // a declared property does not hold
  observed,      // not declared, but the measurement shows it
  info,          // measured; nothing declared to hold it to
  not_measured,  // cannot be measured for this solver or in this program
};
std::string status_name(CheckStatus s);  // "PASS", "FAIL", "OBSERVED", "INFO", "N/A"

struct CheckItem {
  std::string name;      // "order on forced-oscillator", "symplectic", ...
  CheckStatus status = CheckStatus::info;
  double measured = 0;   // the number measured (NaN when none)
  std::string measured_text, expected_text;
  std::string detail;    // how: the fit window, the points, the rule
};

struct SolverCheck {
  std::string solver;  // the spec checked
  std::string summary;
  bool quick = false;
  std::vector<CheckItem> items;
  std::vector<std::string> behaves_like;  // "on linear problems this is midpoint's R(z) = ..."
  bool passed() const;                    // no item failed
  const CheckItem* find(const std::string& name) const;
};

// Throws UsageError for an unknown solver or a bad option (before any work).
SolverCheck check_solver(const std::string& spec, bool quick);

std::string solver_check_text(const SolverCheck& c);
std::string solver_check_json(const SolverCheck& c);

}  // namespace solverlab
