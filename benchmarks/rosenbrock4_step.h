// One fixed step of Boost.Odeint's rosenbrock4<double> (no step-size controller), for the
// implicit pair of solverlab_bench: odeint's implicit_euler is unusable (docs/library-traps.md:
// it can hang and exit(0)), so backward Euler is paired with rosenbrock4, the library's
// stiff stepper. Compiled as C++17 (uBLAS in Boost 1.74, as solvers/references/
// odeint_rosenbrock4.cpp), hence this plain interface.
// Per step: 1 Jacobian (System::jacobian, dense n x n: the rope-chain's sparse one is
// densified) + 1 dense LU + its stage f-evaluations (counted by System; df/dt = 0: both
// benchmark problems are autonomous, and backward Euler computes no df/dt either) and
// element-by-element copies between Eigen and uBLAS at every call, exactly as the
// registered odeint-rosenbrock4 adapter does.
#pragma once

#include <memory>

#include "solvers/system.h"

namespace solverlab::bench {

class Rosenbrock4Step {
 public:
  explicit Rosenbrock4Step(System& sys);
  ~Rosenbrock4Step();
  void step(double t, const State& s1, double h, State& s2);

  struct Impl;  // public so that the odeint system functors can hold it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace solverlab::bench
