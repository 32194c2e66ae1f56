// odeint-dopri5 -- controlled runge_kutta_dopri5<State> (Dormand-Prince 5(4), FSAL) with
// its dense output (runge_kutta_dopri5::calc_state, 4th-order Hermite-type continuous
// extension), driven one try_step at a time by solvers/references/stepped_adaptive.
// Order 5. 6 f-evaluations per attempted step (7 stages, the last reused: FSAL), plus 1
// at each (re)start. Error criterion: odeint's default_error_checker, err_i / (atol +
// rtol (|x_i| + h |dxdt_i|)) with max norm, rejecting above 1 (docs/library-traps.md: the
// derivative term is in; GSL's *_y_new has none).
// Output times and contacts are located on the dense output (bisection on calc_state);
// the FSAL derivative is re-evaluated after every restart (docs/library-traps.md, FSAL trap).
// Source: odeint docs, "Controlled steppers", "Dense output steppers".
// Properties: explicit, one-step, adaptive (no per-step R in z alone).
#include "solvers/references/odeint_adapter.h"
#include "solvers/references/stepped_adaptive.h"
#include "support/format.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;

class OdeintDopri5 final : public SteppedAdaptive {
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>>;

 public:

 protected:
  bool has_dense_output() const override { return true; }
  void begin(System& sys) override {
    f_.sys = &sys;
    stepper_ = Controlled(odeint::default_error_checker<double, Controlled::algebra_type,
                                                        Controlled::operations_type>(
        options().get("atol"), options().get("rtol")));
    dt_ = 1e-6;
  }
  void restart(double t, const State& s) override {
    x_new_ = s;
    d_new_.resize(s.size());
    f_(x_new_, d_new_, t);
    t_new_ = t;
  }
  std::string advance(double, bool, double& t, State& s, long& accepted, long& rejected) override {
    try {
      x_old_.swap(x_new_);
      d_old_.swap(d_new_);
      t_old_ = t_new_;
      x_new_.resize(x_old_.size());  // odeint does not size the output state
      d_new_.resize(x_old_.size());
      double tt = t_old_;
      for (int fails = 0;; ++rejected) {
        if (!(dt_ > 1e-14 * std::max(1.0, std::abs(tt))) || fails >= 500) {
          x_new_ = x_old_, d_new_ = d_old_;
          return fails >= 500 ? "500 consecutive rejected steps at t=" + format_number(tt)
                              : "step size underflow (dt=" + format_number(dt_) + ") at t=" +
                                    format_number(tt);
        }
        if (stepper_.try_step(std::ref(f_), x_old_, d_old_, tt, x_new_, d_new_, dt_) ==
            odeint::success)
          break;
        ++fails;
      }
      ++accepted;
      t = t_new_ = tt;
      s = x_new_;
      return "";
    } catch (const std::exception& e) {
      return std::string("odeint: ") + e.what();
    }
  }
  void dense_state(double tau, State& out) override {
    out.resize(x_new_.size());
    stepper_.stepper().calc_state(tau, out, x_old_, d_old_, t_old_, x_new_, d_new_, t_new_);
  }

 private:
  Controlled stepper_;
  odeint_glue::Derivative f_;
  State x_old_, d_old_, x_new_, d_new_;
  double t_old_ = 0, t_new_ = 0, dt_ = 1e-6;
};

}  // namespace

SolverEntry odeint_dopri5_solver() {
  return {"odeint-dopri5", "Boost.Odeint dense-output runge_kutta_dopri5, adaptive", "odeint",
          [] { return adaptive_options(); },
          [](const Parameters&) { return std::make_unique<OdeintDopri5>(); },
          SolverProperties{.order = 5}};
}

}  // namespace solverlab
