// The course's iterative backwind Euler (solvers/backwind_euler.cpp) on a nonlinear
// scene: with one iteration it is Heun's method to round-off; with many iterations it
// converges to backward Euler where the fixed-point iteration contracts (|h J| < 1 here).
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/registry.h"

namespace solverlab {
namespace {

// The plane pendulum x'' = -sin x: nonlinear, so agreement is not an accident of linearity.
class Pendulum final : public Problem {
 public:
  Pendulum() : Problem(Parameters{}) {}
  std::string name() const override { return "test-pendulum"; }
  std::vector<std::string> component_names() const override { return {"x", "v"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{1.2, 0.3}}; }
  void f(double, const State& s, State& sdot) const override {
    sdot[0] = s[1];
    sdot[1] = -std::sin(s[0]);
  }
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    J.resize(2, 2);
    J << 0, 1, -std::cos(s[0]), 0;
  }
};

State one_step(const std::string& spec, const State& s1, double h) {
  Pendulum problem;
  System sys(problem);
  auto solver = make_solver(spec);
  State s2 = s1;
  solver->reset(sys, 0, s1, h);
  EXPECT_TRUE(solver->step(sys, 0, s1, h, s2).ok);
  return s2;
}

TEST(BackwindEuler, OneIterationIsHeun) {
  Pendulum problem;
  const State s1 = problem.initial_state();
  for (double h : {0.01, 0.1, 0.5}) {
    // Heun (improved Euler): s2 = s1 + h/2 (f(s1) + f(s1 + h f(s1))).
    State f1(2), f2(2);
    problem.f(0, s1, f1);
    problem.f(h, State(s1 + h * f1), f2);
    const State heun = s1 + (h / 2) * (f1 + f2);
    EXPECT_LE((one_step("backwind-euler:iterations=1", s1, h) - heun).lpNorm<Eigen::Infinity>(),
              4e-16 * (1 + heun.lpNorm<Eigen::Infinity>()))
        << "h=" << h;
  }
}

TEST(BackwindEuler, ManyIterationsConvergeToImplicitEuler) {
  Pendulum problem;
  const State s1 = problem.initial_state();
  const double h = 0.1;  // |1 + h lambda|/2 ~ 0.5: the iteration contracts by ~1/2 a pass
  const State implicit = one_step("implicit-euler:tol=1e-15", s1, h);
  const State few = one_step("backwind-euler:iterations=5", s1, h);
  const State many = one_step("backwind-euler:iterations=80", s1, h);
  EXPECT_LE((many - implicit).lpNorm<Eigen::Infinity>(), 1e-13);
  // and the approach is gradual, not an accident of the first pass
  EXPECT_GT((few - implicit).lpNorm<Eigen::Infinity>(), 1e-6);
}

}  // namespace
}  // namespace solverlab
