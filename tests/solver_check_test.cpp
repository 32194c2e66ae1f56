// `solverlab check` (experiments/metrics/solver_check.h): every registered solver passes its
// own battery (parameterised over the registry, --quick), and solvers that are deliberately
// wrong, registered at run time, each FAIL with the check their mistake breaks:
//   a weight off by 1e-3 (Heun with b = (1/2 - 1e-3, 1/2 + 1e-3)): R(z)'s z^2 coefficient is
//     b2 c2 = 0.501, not 1/2, so one step on dahlquist differs from the declared R(z);
//   a stage at t instead of t + h/2 (midpoint): autonomous scenes cannot tell, the
//     time-dependent forced-oscillator loses an order;
//   a velocity update with only the old acceleration (v2 = v1 + h a1 in velocity Verlet): order
//     1 on harmonic; the step matrix has det 1 + h^2/2 (not area-preserving);
//   a wrong declared R(z) (rk4's code declaring 1 + z + z^2/2 + z^3/6): the one-step check and
//     the real-axis limit (2.51 declared against 2.785 measured) fail;
//   a falsely declared symplectic flag (midpoint, det = 1 + h^4/4 on harmonic);
//   a two-step method that keeps its history across a bounce: the energy after the impacts is
//     no longer e^(2k) to rounding.
// The exit code through solverlab::run_command_line (run_cli without its process set-up): 0 for a solver that passes, 1 for one that fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli/run_cli.h"
#include "examples/consumer/heun.h"
#include "experiments/metrics/solver_check.h"
#include "solvers/registry.h"
#include "tests/cli_helpers.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

// An explicit two-stage Runge-Kutta method: k1 = f(t, s1), k2 = f(t + c2 h [or t], s1 + a21 h k1),
// s2 = s1 + h (b1 k1 + b2 k2).
class TwoStage final : public Solver {
 public:
  TwoStage(double c2, double a21, double b1, double b2, bool stage_at_t)
      : c2_(c2), a21_(a21), b1_(b1), b2_(b2), stage_at_t_(stage_at_t) {}
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&k1_, &k2_, &stage_}) v->resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k1_);
    stage_ = s1 + (a21_ * h) * k1_;
    sys.f(stage_at_t_ ? t : t + c2_ * h, stage_, k2_);
    s2 = s1 + h * (b1_ * k1_ + b2_ * k2_);
    return {};
  }

 private:
  double c2_, a21_, b1_, b2_;
  bool stage_at_t_;
  State k1_, k2_, stage_;
};

// Velocity Verlet whose velocity update uses only the old acceleration: v2 = v1 + h a1.
class OldAccelerationVerlet final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override { a1_.resize(sys.position_count()); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    sys.acceleration(t, s1.head(n), s1.tail(n), a1_);
    s2.head(n) = s1.head(n) + h * s1.tail(n) + (h * h / 2) * a1_;
    s2.tail(n) = s1.tail(n) + h * a1_;
    return {};
  }

 private:
  State a1_;
};

// Two-step Adams-Bashforth, s2 = s1 + h (3/2 f1 - 1/2 f0), started by Heun, that keeps its
// history across a contact: after_constraint() does not reset, so the first step after a bounce
// uses the f from before it (the velocity before it was reversed).
class StaleHistoryAb2 final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&f0_, &f1_, &stage_}) v->resize(sys.dim());
    started_ = false;
  }
  void after_constraint(System&, double, const State&, double) override {}  // the mistake
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, f1_);
    if (!started_) {
      stage_ = s1 + h * f1_;
      sys.f(t + h, stage_, f0_);
      s2 = s1 + (h / 2) * (f1_ + f0_);
      started_ = true;
    } else {
      s2 = s1 + h * (1.5 * f1_ - 0.5 * f0_);
    }
    f0_.swap(f1_);
    return {};
  }

 private:
  State f0_, f1_, stage_;
  bool started_ = false;
};

SolverProperties rk2_declared() {
  SolverProperties p;
  p.order = 2;
  p.f_evals_per_step = 2;
  p.stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(2)}; };
  return p;
}

// Registered once per process (a test may run repeatedly).
void ensure(SolverEntry e) {
  for (const auto& existing : solver_registry())
    if (existing.name == e.name) return;
  register_solver(std::move(e));
}

void register_wrong_solvers() {
  ensure(consumer::heun_entry("check-heun", "test"));  // examples/consumer/heun.h, correct
  ensure({"check-weight-off", "Heun with b = (1/2 - 1e-3, 1/2 + 1e-3)", "test", {},
          [](const Parameters&) { return std::make_unique<TwoStage>(1, 1, 0.5 - 1e-3, 0.5 + 1e-3, false); },
          rk2_declared()});
  ensure({"check-stage-at-t", "midpoint with its stage at t, not t + h/2", "test", {},
          [](const Parameters&) { return std::make_unique<TwoStage>(0.5, 0.5, 0, 1, true); }, rk2_declared()});
  SolverEntry verlet = find_solver("velocity-verlet");
  verlet.name = "check-old-acceleration";
  verlet.family = "test";
  verlet.make = [](const Parameters&) { return std::make_unique<OldAccelerationVerlet>(); };
  ensure(verlet);
  SolverEntry rk4 = find_solver("rk4");
  rk4.name = "check-wrong-r";
  rk4.family = "test";
  rk4.properties.stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(3)}; };
  ensure(rk4);
  SolverProperties two_step;
  two_step.order = 2;
  two_step.f_evals_per_step = 1;
  two_step.steps = 2;
  ensure({"check-stale-history", "AB2 that keeps its history across a contact", "test", {},
          [](const Parameters&) { return std::make_unique<StaleHistoryAb2>(); }, two_step});
  SolverEntry undeclared = find_solver("velocity-verlet");
  undeclared.name = "check-undeclared-verlet";
  undeclared.family = "test";
  undeclared.properties = {.order = 2, .f_evals_per_step = 1, .needs_mechanical = true};  // no claimed property
  ensure(undeclared);
  SolverEntry midpoint = find_solver("midpoint");
  midpoint.name = "check-false-symplectic";
  midpoint.family = "test";
  midpoint.properties.symplectic = true;
  ensure(midpoint);
}

// The wrong solvers are registered in a child process (a death test's fork), so that they
// never reach the registry the other tests of this process iterate over (register_solver has
// no undo). The child checks its expectations, prints each one that fails and exits 0 if none.
struct Expectations {
  std::string failed;
  void expect(bool holds, const std::string& what) {
    if (!holds) failed += "expected: " + what + "\n";
  }
  [[noreturn]] void exit_child(const std::string& context) const {
    if (!failed.empty()) std::fprintf(stderr, "%s\n%s", failed.c_str(), context.c_str());
    // _Exit: no exit handlers in the child (cli_helpers.h's removes the parent's work folder).
    std::fflush(nullptr);
    std::_Exit(failed.empty() ? 0 : 1);
  }
};
#define IN_CHILD(child) EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "")

bool status_is(const SolverCheck& c, const std::string& name, CheckStatus s) {
  const CheckItem* i = c.find(name);
  return i && i->status == s;
}

double measured(const SolverCheck& c, const std::string& name) {
  const CheckItem* i = c.find(name);
  return i ? i->measured : std::nan("");
}

std::string failures(const SolverCheck& c) {
  std::string text;
  for (const auto& i : c.items)
    if (i.status == CheckStatus::fail) text += "\n  " + i.name + ": " + i.measured_text + "; expected " + i.expected_text;
  return text;
}

bool mentions(const SolverCheck& c, const std::string& part) {
  for (const auto& b : c.behaves_like)
    if (b.find(part) != std::string::npos) return true;
  return false;
}

// ---- every registered solver passes --------------------------------------------------------

class CheckRegistry : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckRegistry, PassesItsOwnDeclarations) {
  const SolverCheck c = check_solver(GetParam(), true);
  EXPECT_TRUE(c.passed()) << solver_check_text(c) << "failed:" << failures(c);
}

std::vector<std::string> registry_names() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) names.push_back(e.name);
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n;
  for (char ch : info.param) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Registry, CheckRegistry, ::testing::ValuesIn(registry_names()), test_name);

// ---- deliberately wrong solvers fail the check their mistake breaks --------------------------

TEST(SolverCheck, HeunPassesAndIsMidpointOnLinearProblems) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-heun", true); Expectations e;
           e.expect(c.passed(), "heun passes");
           e.expect(status_is(c, "order on forced-oscillator", CheckStatus::pass), "order 2 on forced-oscillator");
           e.expect(mentions(c, "midpoint's"), "midpoint's R(z) named");
           e.expect(mentions(c, "R(z) = 1 + z + z^2/2"), "R(z) = 1 + z + z^2/2 written");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AWeightOffBy1e3FailsTheStabilityFunction) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-weight-off", true); Expectations e;
           e.expect(!c.passed(), "the check fails");
           e.expect(status_is(c, "R(z) against one step on dahlquist", CheckStatus::fail), "R(z) fails");
           // R(z) = 1 + z + b2 c2 z^2: one step misses the declared z^2/2 by 1e-3 |z|^2 (2.5e-4 at z = -0.5).
           e.expect(measured(c, "R(z) against one step on dahlquist") >= 2.5e-4 * 0.99, "a miss of at least 2.5e-4");
           e.expect(mentions(c, "z^2 coefficient is 0.501"), "the z^2 coefficient named");
           e.expect(!mentions(c, "midpoint's"), "not said to be midpoint");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AStageAtTheWrongTimeFailsTheTimeDependentOrder) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-stage-at-t", true); Expectations e;
           e.expect(!c.passed(), "the check fails");
           e.expect(status_is(c, "order on forced-oscillator", CheckStatus::fail), "order on forced-oscillator fails");
           e.expect(std::abs(measured(c, "order on forced-oscillator") - 1) <= 0.15, "order 1 there");
           // The autonomous scenes cannot see it: the same R(z) as midpoint.
           e.expect(status_is(c, "order on harmonic", CheckStatus::pass), "order 2 on harmonic");
           e.expect(status_is(c, "R(z) against one step on dahlquist", CheckStatus::pass), "R(z) holds");
           e.expect(mentions(c, "wrong time"), "the wrong time named as the cause");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AVelocityUpdateWithTheOldAccelerationFailsTheOrder) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-old-acceleration", true); Expectations e;
           e.expect(!c.passed(), "the check fails");
           e.expect(status_is(c, "order on harmonic", CheckStatus::fail), "order on harmonic fails");
           e.expect(std::abs(measured(c, "order on harmonic") - 1) <= 0.15, "order 1 there");
           // det [[1 - h^2/2, h], [-h, 1]] = 1 + h^2/2: the miss at h = 0.7 is 0.245.
           e.expect(status_is(c, "symplectic", CheckStatus::fail), "symplectic fails");
           e.expect(std::abs(measured(c, "symplectic") - 0.7 * 0.7 / 2) <= 1e-12, "|det - 1| = h^2/2");
           e.expect(mentions(c, "old acceleration"), "the old acceleration named as a cause");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AWrongDeclaredStabilityFunctionFails) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-wrong-r", true); Expectations e;
           e.expect(!c.passed(), "the check fails");
           e.expect(status_is(c, "R(z) against one step on dahlquist", CheckStatus::fail), "R(z) fails");
           e.expect(status_is(c, "real-axis stability limit", CheckStatus::fail), "the real-axis limit fails");
           // The code is rk4: its orders hold, and on linear problems it is said to be rk4.
           e.expect(status_is(c, "order on harmonic", CheckStatus::pass), "order 4 on harmonic");
           e.expect(mentions(c, "rk4's"), "rk4's R(z) named");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AFalselyDeclaredSymplecticFlagFails) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-false-symplectic", true); Expectations e;
           e.expect(!c.passed(), "the check fails");
           e.expect(status_is(c, "symplectic", CheckStatus::fail), "symplectic fails");
           // Midpoint's step matrix on harmonic: det = 1 + h^4/4, 0.060 at h = 0.7.
           e.expect(std::abs(measured(c, "symplectic") - std::pow(0.7, 4) / 4) <= 1e-12, "|det - 1| = h^4/4");
           e.expect(status_is(c, "R(z) against one step on dahlquist", CheckStatus::pass), "R(z) holds");
           e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

TEST(SolverCheck, AHistoryCarriedAcrossABounceFailsTheBounce) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-stale-history", true); Expectations e;
    e.expect(!c.passed(), "the check fails");
    e.expect(status_is(c, "bounce", CheckStatus::fail), "bounce fails");
    // Without contacts it is AB2: the orders hold.
    e.expect(status_is(c, "order on forced-oscillator", CheckStatus::pass), "order 2 on forced-oscillator");
    e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
  // The flip: the registry's AB2 restarts after a contact and passes (measured in this process).
  EXPECT_EQ(check_solver("ab2", true).find("bounce")->status, CheckStatus::pass);
}

// A property measured but not declared is reported, not failed: velocity Verlet's code with no
// declarations is symplectic (det 1) and time-reversible, and its check passes.
TEST(SolverCheck, AnUndeclaredPropertyIsObservedNotFailed) {
  const auto child = [] {
    register_wrong_solvers();
    const SolverCheck c = check_solver("check-undeclared-verlet", true); Expectations e;
    e.expect(c.passed(), "the check passes");
    e.expect(status_is(c, "symplectic", CheckStatus::observed), "symplectic observed");
    e.expect(status_is(c, "time-reversible", CheckStatus::observed), "time-reversible observed");
    e.expect(solver_check_text(c).find("Observed but not declared:\n  symplectic") != std::string::npos,
             "listed under Observed but not declared");
    e.expect(mentions(c, "velocity-verlet's step"), "its step matrix is velocity-verlet's");
    e.exit_child(solver_check_text(c));
  };
  IN_CHILD(child);
}

// ---- the command line ------------------------------------------------------------------------

int run_in_process(std::vector<std::string> args, std::string& out) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream captured;
  std::streambuf* const kept = std::cout.rdbuf(captured.rdbuf());
  const int code = run_command_line(int(argv.size()), argv.data());
  std::cout.rdbuf(kept);
  out = captured.str();
  return code;
}

TEST(SolverCheck, ExitCodeIsOneWhenADeclaredPropertyFails) {
  const auto child = [] {
    register_wrong_solvers();
    std::string out, json; Expectations e;
           e.expect(run_in_process({"solverlab", "check", "check-false-symplectic", "--quick"}, out) == 1, "exit 1");
           e.expect(out.find("FAIL     symplectic") != std::string::npos, "FAIL     symplectic in the text");
           e.expect(run_in_process({"solverlab", "check", "check-heun", "--quick", "--format", "json"}, json) == 0,
                    "exit 0 for heun");
           e.expect(json.find("\"passed\":true") != std::string::npos, "\"passed\":true in the JSON");
           e.exit_child(out + json);
  };
  IN_CHILD(child);
}

TEST(SolverCheck, BadInputIsExitTwo) {
  testing::expect_usage_error(testing::run_cli("check no-such-solver"), "no-such-solver");
  testing::expect_usage_error(testing::run_cli("check rk4 --format xml"), "xml");
  const auto r = testing::run_cli("check rk4 --quick");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("PASS     order on forced-oscillator"), std::string::npos) << r.out;
  // The solverlab program counts allocations: measured, not "not measured here".
  EXPECT_NE(r.out.find("PASS     no allocation in the step loop"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace solverlab
