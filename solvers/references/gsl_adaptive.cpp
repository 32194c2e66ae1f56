// gsl-rkf45, gsl-rk8pd, gsl-msadams, gsl-msbdf, gsl-bsimp -- GSL odeiv2 adaptive
// references through a driver, gsl_odeiv2_driver_alloc_y_new(sys, T, 1e-6, atol, rtol)
// (GSL manual, "Driver"): error criterion atol + rtol |y_i|, no derivative term,
// reject above 1.1 (docs/library-traps.md: not odeint's criterion).
//   rkf45   Runge-Kutta-Fehlberg 4(5): order 5 is not propagated, declared 4; 6 f/step.
//   rk8pd   Prince-Dormand 8(7): order 8; 13 f per attempted step.
//   msadams variable-order (1..12) Adams, functional iteration; declared 12 (max).
//   msbdf   variable-order (1..5) BDF, Newton with the Jacobian; declared 5 (max).
//   bsimp   implicit Bulirsch-Stoer (Bader & Deuflhard), Jacobian and df/dt; declared 6.
// With output times and no constraints, gsl_odeiv2_driver_apply to each output time;
// otherwise (a row per step, or contacts to locate) one gsl_odeiv2_evolve_apply on the
// driver's own step/control/evolve per step -- what driver_apply loops over. Every
// return code is checked and becomes the failure (gsl_reason); the driver's nmax is
// max_steps. After a bounce gsl_odeiv2_driver_reset clears the Nordsieck history of
// msadams/msbdf (docs/library-traps.md). Jacobians via System::jacobian (analytic when the
// problem has one), row-major; df/dt per time_derivative.h (option autonomous).
// Properties (all adaptive, so no per-step R(z)): rkf45, rk8pd explicit one-step (rk8pd
// the independent cross-check of the truth reference, experiments/metrics/truth.h);
// msadams an Adams-Moulton corrector solved by functional iteration (implicit), up to 12
// steps; msbdf implicit, up to 5 steps; bsimp implicit extrapolation (HNW I II.9; HW II
// IV.9); msbdf and bsimp factor dense Jacobians (gsl_linalg LU).
#include <optional>

#include "solvers/references/gsl_adapter.h"
#include "solvers/references/stepped_adaptive.h"
#include "support/format.h"

namespace solverlab {
namespace {

class GslAdaptive final : public SteppedAdaptive {
 public:
  explicit GslAdaptive(const gsl_odeiv2_step_type* type) : type_(type) {}

 protected:
  void begin(System& sys) override {
    driver_.reset();
    const auto& o = options();
    bool autonomous = false;  // only the Jacobian-taking ones have the option
    for (const auto& p : o.all())
      if (p.name == "autonomous") autonomous = o.get_flag("autonomous");
    gsys_.emplace(sys, autonomous);
    // msbdf and bsimp factor their iteration matrices inside GSL's private step state, which
    // reports no count: unknown. The explicit ones and msadams (functional iteration) do none.
    if (type_ == gsl_odeiv2_step_msbdf || type_ == gsl_odeiv2_step_bsimp) sys.linear_algebra_unobserved();
    driver_.reset(gsl_odeiv2_driver_alloc_y_new(gsys_->get(), type_, 1e-6, o.get("atol"),
                                                o.get("rtol")));
    gsl_odeiv2_driver_set_nmax(driver_.get(), (unsigned long)o.get_integer("max_steps"));
  }
  void restart(double, const State&) override { gsl_odeiv2_driver_reset(driver_.get()); }
  std::string advance(double t_limit, bool one_step, double& t, State& s, long& accepted,
                      long& rejected) override {
    gsl_odeiv2_driver* d = driver_.get();
    const unsigned long count = d->e->count, failed = d->e->failed_steps;
    const double t_before = t;
    const int status = one_step ? gsl_odeiv2_evolve_apply(d->e, d->c, d->s, d->sys, &t, t_limit,
                                                          &d->h, s.data())
                                : gsl_odeiv2_driver_apply(d, &t, t_limit, s.data());
    accepted += long(d->e->count - count);
    rejected += long(d->e->failed_steps - failed);
    if (status != GSL_SUCCESS) return gsl_reason(status) + " at t=" + format_number(t);
    if (!(t > t_before)) return gsl_reason(GSL_ENOPROG) + " at t=" + format_number(t);
    return "";
  }

 private:
  const gsl_odeiv2_step_type* type_;
  std::optional<GslSystem> gsys_;
  GslDriver driver_;
};

SolverEntry entry(const char* name, const char* summary, const gsl_odeiv2_step_type* type,
                  bool jacobian, SolverProperties properties) {
  return {name, summary, "gsl",
          [jacobian] { return jacobian ? jacobian_adaptive_options() : adaptive_options(); },
          [type](const Parameters&) { return std::make_unique<GslAdaptive>(type); },
          std::move(properties)};
}

}  // namespace

SolverEntry gsl_rkf45_solver() {
  return entry("gsl-rkf45", "GSL rkf45, adaptive", gsl_odeiv2_step_rkf45, false, {.order = 4});
}
SolverEntry gsl_rk8pd_solver() {
  return entry("gsl-rk8pd", "GSL rk8pd (Prince-Dormand 8(7)), adaptive", gsl_odeiv2_step_rk8pd,
               false, {.order = 8, .truth = TruthRole::cross_check});
}
SolverEntry gsl_msadams_solver() {
  return entry("gsl-msadams", "GSL msadams (variable-order Adams), adaptive",
               gsl_odeiv2_step_msadams, false, {.order = 12, .implicit = true, .steps = 12});
}
SolverEntry gsl_msbdf_solver() {
  return entry("gsl-msbdf", "GSL msbdf (variable-order BDF, stiff), adaptive", gsl_odeiv2_step_msbdf,
               true, {.order = 5, .implicit = true, .steps = 5, .dense_jacobian = true});
}
SolverEntry gsl_bsimp_solver() {
  return entry("gsl-bsimp", "GSL bsimp (implicit Bulirsch-Stoer, stiff), adaptive",
               gsl_odeiv2_step_bsimp, true,
               {.order = 6, .implicit = true, .dense_jacobian = true, .extrapolation = true});
}

}  // namespace solverlab
