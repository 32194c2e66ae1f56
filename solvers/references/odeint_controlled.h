// A controlled odeint stepper on Eigen state (runge_kutta_fehlberg78, bulirsch_stoer) as
// an adaptive reference: steps clipped to each output time, reconstructed on restart
// (their internal step-size and extrapolation history is stale after a bounce).
#pragma once

#include <functional>

#include "solvers/references/odeint_adapter.h"
#include "solvers/references/stepped_adaptive.h"

namespace solverlab::odeint_glue {

template <class Controlled>
class ControlledReference final : public SteppedAdaptive {
 public:
  using Make = std::function<Controlled(double atol, double rtol)>;
  explicit ControlledReference(Make make) : make_(std::move(make)) {}

 protected:
  void begin(System& sys) override {
    f_.sys = &sys;
    dt_ = 1e-6;
  }
  void restart(double, const State&) override {
    stepper_ = make_(options().get("atol"), options().get("rtol"));
  }
  std::string advance(double t_limit, bool one_step, double& t, State& s, long& accepted,
                      long& rejected) override {
    return controlled_advance(stepper_, f_, s, t, dt_, t_limit, one_step, accepted, rejected);
  }

 private:
  Make make_;
  Controlled stepper_;
  Derivative f_;
  double dt_ = 1e-6;
};

}  // namespace solverlab::odeint_glue
