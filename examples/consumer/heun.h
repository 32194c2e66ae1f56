// heun — Heun's method, the explicit trapezoidal rule: a solver of one's own, written as a
// user of the library writes one (a name not in the compiled-in registry).
//   k1 = f(t, s1);  k2 = f(t + h, s1 + h k1);  s2 = s1 + (h/2)(k1 + k2)
// Order 2, 2 f-evaluations per step, R(z) = 1 + z + z^2/2. Source: K. Heun, Z. Math. Phys.
// 45 (1900) 23-38; Hairer, Norsett & Wanner, Solving ODEs I, II.1.
// The consumer (main.cpp) registers it; so do the library's tests
// (tests/solver_registration_test.cpp), which hold it to every registry-parameterised test.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "solvers/solver.h"

namespace consumer {

class Heun final : public solverlab::Solver {
 public:
  void reset(solverlab::System& sys, double, const solverlab::State&, double) override {
    for (solverlab::State* v : {&k1_, &k2_, &stage_}) v->resize(sys.dim());
  }
  solverlab::StepResult step(solverlab::System& sys, double t, const solverlab::State& s1, double h,
                             solverlab::State& s2) override {
    sys.f(t, s1, k1_);
    stage_ = s1 + h * k1_;
    sys.f(t + h, stage_, k2_);
    s2 = s1 + (h / 2) * (k1_ + k2_);
    return {};
  }

 private:
  solverlab::State k1_, k2_, stage_;  // sized in reset(): step() never allocates
};

// Its entry, with what it is declared as a built-in solver's is: `check` holds it to this
// order, cost and R(z), and the stability-regions figure draws its analytic boundary from it.
inline solverlab::SolverEntry heun_entry(std::string name, std::string family) {
  using namespace solverlab;
  return {std::move(name), "Heun's method (explicit trapezoidal rule)", std::move(family), {},
          [](const Parameters&) { return std::make_unique<Heun>(); },
          SolverProperties{.order = 2,
                           .f_evals_per_step = 2,
                           .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(2)}; }}};
}

}  // namespace consumer
