// gsl-rk4, gsl-rk2imp, gsl-rk4imp -- GSL odeiv2 steppers as fixed-step solvers, one
// gsl_odeiv2_step_apply(s, t, h, y, yerr, NULL, NULL, sys) per step (GSL manual,
// "Stepping Functions"); never gsl_odeiv2_driver_apply_fixed_step, which fails with
// GSL_FAILURE when the local error estimate exceeds the driver's tolerance
// (docs/library-traps.md). All three use step doubling: a step of h returns two half steps.
//   gsl-rk4    classical RK4 at h/2, twice, plus a full step for the error estimate:
//              order 4, 11 f-evaluations per step with dydt_in = dydt_out = NULL
//              (1 + 3 full step, 3 + 1 + 3 half steps); 12 through the driver, which
//              evaluates dydt_in before each step. Never pair it with rk4 at the same h.
//   gsl-rk2imp implicit midpoint (Gauss 1-stage) at h/2, twice: order 2, symplectic.
//   gsl-rk4imp Gauss-Legendre 2-stage at h/2, twice: order 4, symplectic.
// The *imp steppers solve their stages by modified Newton with the Jacobian callback
// (System::jacobian) and take the Newton tolerance from a driver's control
// (docs/library-traps.md), here gsl_odeiv2_driver_alloc_y_new(..., newton_tol, newton_tol):
// f-evaluations per step vary (declared iterates_to_convergence). A failed step_apply becomes the step's failure
// with the code's name; GSL's error handler is off (GslSystem).
// Properties (step doubling: R(z) = R_1(z/2)^2, R_1 the single step's):
//   gsl-rk4    explicit, R_1 the quartic Taylor polynomial;
//   gsl-rk2imp implicit, R_1 = (1 + z/2)/(1 - z/2); A-stable, symplectic and symmetric
//              (a composition of two implicit midpoint steps; GNI II.4, V.1, VI.4);
//   gsl-rk4imp implicit, R_1 the (2,2) Pade approximant of e^z (Gauss-Legendre 2-stage:
//              A-stable, symplectic, symmetric; HW II IV.5, GNI VI.4 Thm 4.2).
// The *imp steppers factor a dense Jacobian every step (gsl_linalg LU).
#include <optional>

#include "solvers/references/gsl_adapter.h"
#include "solvers/solver.h"

namespace solverlab {
namespace {

class GslFixed final : public Solver {
 public:
  GslFixed(const gsl_odeiv2_step_type* type, double newton_tol) : type_(type), newton_tol_(newton_tol) {}
  void reset(System& sys, double, const State&, double h) override {
    if (!gsys_ || dim_ != sys.dim()) {
      driver_.reset();
      gsys_.emplace(sys, false);
      dim_ = sys.dim();
      driver_.reset(gsl_odeiv2_driver_alloc_y_new(gsys_->get(), type_, h > 0 ? h : 1e-3,
                                                  newton_tol_, newton_tol_));
      yerr_.resize(dim_);
    }
    gsys_->bind(sys);
    // rk2imp and rk4imp factor their Newton matrices inside GSL's private step state
    // (modnewton1.c), which reports no count: unknown. rk4 solves nothing.
    if (type_ != gsl_odeiv2_step_rk4) sys.linear_algebra_unobserved();
    gsl_odeiv2_step_reset(driver_->s);
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    gsys_->bind(sys);
    s2 = s1;
    const int status = gsl_odeiv2_step_apply(driver_->s, t, h, s2.data(), yerr_.data(), nullptr,
                                             nullptr, gsys_->get());
    if (status != GSL_SUCCESS) return StepResult::fail(name() + ": " + gsl_reason(status));
    return {};
  }

 private:
  const gsl_odeiv2_step_type* type_;
  double newton_tol_;
  int dim_ = -1;
  std::optional<GslSystem> gsys_;
  GslDriver driver_;
  State yerr_;
};

// solvers/implicit_midpoint.cpp: s2 = s1 + h f((s1 + s2)/2).
const RationalFunction implicit_midpoint = {{{1.0, 0.5}}, {{1.0, -0.5}}};
// Two-stage Gauss-Legendre, the (2,2) Pade approximant of e^z (HW II, IV.3 Table 3.1).
const RationalFunction gauss2 = {{{1.0, 0.5, 1.0 / 12}}, {{1.0, -0.5, 1.0 / 12}}};

Parameters newton_options() {
  Parameters p;
  p.real("newton_tol", 1e-12, 0, 1, "", "absolute and relative Newton tolerance of the stages")
      .min_open = true;
  return p;
}

}  // namespace

SolverEntry gsl_rk4_solver() {
  return {"gsl-rk4", "GSL rk4 (step doubling: RK4 at h/2 twice, 11 f per step)", "gsl",
          [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<GslFixed>(gsl_odeiv2_step_rk4, 1e-12); },
          SolverProperties{.order = 4,
                           .f_evals_per_step = 11,
                           .stability_function = [](const Parameters&) { return half_step_twice({taylor_exp(4)}); },
                           .step_doubling = true}};
}

SolverEntry gsl_rk2imp_solver() {
  return {"gsl-rk2imp", "GSL rk2imp, implicit midpoint (step doubling)", "gsl", newton_options,
          [](const Parameters& p) {
            return std::make_unique<GslFixed>(gsl_odeiv2_step_rk2imp, p.get("newton_tol"));
          },
          SolverProperties{.order = 2,
                           .iterates_to_convergence = true,
                           .implicit = true,
                           .symplectic = true,
                           .time_reversible = true,
                           .a_stable = true,
                           .stability_function = [](const Parameters&) { return half_step_twice(implicit_midpoint); },
                           .step_doubling = true,
                           .dense_jacobian = true,
                           // symmetric Runge-Kutta (Gauss): symmetric for every f (GNI V.2, Thm 2.3)
                           .time_reversible_for = {ForceType::position_only, ForceType::velocity_dependent, ForceType::time_dependent}}};
}

SolverEntry gsl_rk4imp_solver() {
  return {"gsl-rk4imp", "GSL rk4imp, Gauss-Legendre 2-stage (step doubling)", "gsl",
          newton_options, [](const Parameters& p) {
            return std::make_unique<GslFixed>(gsl_odeiv2_step_rk4imp, p.get("newton_tol"));
          },
          SolverProperties{.order = 4,
                           .iterates_to_convergence = true,
                           .implicit = true,
                           .symplectic = true,
                           .time_reversible = true,
                           .a_stable = true,
                           .stability_function = [](const Parameters&) { return half_step_twice(gauss2); },
                           .step_doubling = true,
                           .dense_jacobian = true,
                           // symmetric Runge-Kutta (Gauss): symmetric for every f (GNI V.2, Thm 2.3)
                           .time_reversible_for = {ForceType::position_only, ForceType::velocity_dependent, ForceType::time_dependent}}};
}

}  // namespace solverlab
