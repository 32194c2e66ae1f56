// Glue between the harness's System and GSL odeiv2 (GSL manual, "Ordinary Differential
// Equations"): a gsl_odeiv2_system whose function and Jacobian callbacks go through
// System::f and System::jacobian (GSL counts nothing: docs/library-traps.md), a driver owner,
// and error code -> reason text. Constructing an adapter turns GSL's aborting error
// handler off (gsl_set_error_handler_off), so every code reaches us and is checked.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <memory>
#include <string>

#include "solvers/system.h"

namespace solverlab {

class GslSystem {
 public:
  GslSystem(System& sys, bool autonomous);
  GslSystem(const GslSystem&) = delete;
  GslSystem& operator=(const GslSystem&) = delete;
  void bind(System& sys) { sys_ = &sys; }  // the same problem, a new counter
  const gsl_odeiv2_system* get() const { return &gsys_; }

 private:
  // f: returns GSL_EBADFUNC (stop at once) when f is not finite.
  static int function(double t, const double y[], double f[], void* self);
  // dfdy row-major, dfdy[i * dim + j] = df_i/dy_j; dfdt per time_derivative.h.
  static int jacobian(double t, const double y[], double* dfdy, double dfdt[], void* self);
  System* sys_;
  bool autonomous_;
  State y_, f_, f0_, f1_, dfdt_;
  Eigen::MatrixXd J_;
  gsl_odeiv2_system gsys_;
};

struct GslDriverFree {
  void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
};
using GslDriver = std::unique_ptr<gsl_odeiv2_driver, GslDriverFree>;

// "GSL_EMAXITER (11): exceeded max number of iterations", for any code.
std::string gsl_reason(int code);

}  // namespace solverlab
