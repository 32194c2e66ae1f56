// odeint-rosenbrock4 -- rosenbrock4_controller<rosenbrock4<double>> (Shampine's
// L-stable 4(3) Rosenbrock method, as in Hairer & Wanner II, IV.7), for stiff problems.
// State and Jacobian are boost::numeric::ublas vector/matrix (docs/library-traps.md), copied
// from/to Eigen at each call. Order 4. Per attempted step: 1 Jacobian (System::jacobian:
// analytic when the problem has one) + 1 LU + 6 f-evaluations (5 stages + the initial
// derivative), plus 2 f for df/dt unless autonomous=true (solvers/references/
// time_derivative.h). Not implicit_euler: it can hang and exit(0) (docs/library-traps.md).
// Error criterion: odeint's default (atol + rtol |x|, max norm, reject above 1).
// Source: odeint docs, "Stiff systems".
// Properties: linearly implicit (one LU per stage set), one-step, adaptive, dense
// (ublas) Jacobian and LU. A-stability is its source's claim, not declared here: an
// adaptive step has no R(z) to check it by.
#include <optional>

#include "solvers/references/odeint_adapter.h"
#include "solvers/references/stepped_adaptive.h"
#include "solvers/references/time_derivative.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;
using UVector = ublas::vector<double>;
using UMatrix = ublas::matrix<double>;

struct Buffers {
  System* sys = nullptr;
  bool autonomous = false;
  State x, dx, f0, f1, dfdt;
  Eigen::MatrixXd J;
  void load(const UVector& u) {
    x.resize(Eigen::Index(u.size()));
    for (size_t i = 0; i < u.size(); ++i) x[Eigen::Index(i)] = u[i];
  }
};

struct Rhs {
  Buffers* b;
  void operator()(const UVector& u, UVector& du, double t) const {
    b->load(u);
    b->dx.resize(b->x.size());
    b->sys->f(t, b->x, b->dx);
    for (size_t i = 0; i < u.size(); ++i) du[i] = b->dx[Eigen::Index(i)];
  }
};

struct Jac {
  Buffers* b;
  void operator()(const UVector& u, UMatrix& J, double t, UVector& dfdt) const {
    b->load(u);
    b->sys->jacobian(t, b->x, b->J);
    // rosenbrock4::do_step calls this once per attempted step, then lu_factorize once and
    // lu_substitute six times (five stages and the error estimate; boost/numeric/odeint/
    // stepper/rosenbrock4.hpp).
    b->sys->count_factorisation();
    b->sys->count_linear_solves(6);
    time_derivative(*b->sys, b->autonomous, t, b->x, b->f0, b->f1, b->dfdt);
    for (size_t i = 0; i < u.size(); ++i) {
      dfdt[i] = b->dfdt[Eigen::Index(i)];
      for (size_t j = 0; j < u.size(); ++j) J(i, j) = b->J(Eigen::Index(i), Eigen::Index(j));
    }
  }
};

class OdeintRosenbrock4 final : public SteppedAdaptive {
  using Controlled = odeint::rosenbrock4_controller<odeint::rosenbrock4<double>>;

 public:

 protected:
  void begin(System& sys) override {
    b_.sys = &sys;
    b_.autonomous = options().get_flag("autonomous");
    dt_ = 1e-6;
  }
  void restart(double, const State&) override {
    stepper_.emplace(options().get("atol"), options().get("rtol"));  // not assignable
  }
  std::string advance(double t_limit, bool one_step, double& t, State& s, long& accepted,
                      long& rejected) override {
    u_.resize(size_t(s.size()));
    for (size_t i = 0; i < u_.size(); ++i) u_[i] = s[Eigen::Index(i)];
    Rhs rhs{&b_};
    Jac jac{&b_};
    auto system = std::make_pair(rhs, jac);
    const std::string why =
        odeint_glue::controlled_advance(*stepper_, system, u_, t, dt_, t_limit, one_step, accepted,
                                        rejected);
    for (size_t i = 0; i < u_.size(); ++i) s[Eigen::Index(i)] = u_[i];
    return why;
  }

 private:
  std::optional<Controlled> stepper_;
  Buffers b_;
  UVector u_;
  double dt_ = 1e-6;
};

// This file is compiled as C++17 (CMakeLists.txt): no designated initialisers.
SolverProperties properties() {
  SolverProperties p;
  p.order = 4;
  p.implicit = true;
  p.dense_jacobian = true;
  return p;
}

}  // namespace

SolverEntry odeint_rosenbrock4_solver() {
  return {"odeint-rosenbrock4", "Boost.Odeint rosenbrock4 (stiff), adaptive", "odeint",
          [] { return jacobian_adaptive_options(); },
          [](const Parameters&) { return std::make_unique<OdeintRosenbrock4>(); },
          properties()};
}

}  // namespace solverlab
