#include "solvers/references/gsl_adapter.h"

#include "solvers/references/time_derivative.h"

namespace solverlab {

GslSystem::GslSystem(System& sys, bool autonomous)
    : sys_(&sys), autonomous_(autonomous),
      gsys_{&GslSystem::function, &GslSystem::jacobian, size_t(sys.dim()), this} {
  gsl_set_error_handler_off();
  y_.resize(sys.dim());
  f_.resize(sys.dim());
}

int GslSystem::function(double t, const double y[], double f[], void* self) {
  auto& me = *static_cast<GslSystem*>(self);
  me.y_ = Eigen::Map<const State>(y, me.y_.size());
  me.sys_->f(t, me.y_, me.f_);
  Eigen::Map<State>(f, me.f_.size()) = me.f_;
  return me.f_.allFinite() ? GSL_SUCCESS : GSL_EBADFUNC;
}

int GslSystem::jacobian(double t, const double y[], double* dfdy, double dfdt[], void* self) {
  auto& me = *static_cast<GslSystem*>(self);
  const Eigen::Index n = me.y_.size();
  me.y_ = Eigen::Map<const State>(y, n);
  me.sys_->jacobian(t, me.y_, me.J_);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(dfdy, n, n) =
      me.J_;
  time_derivative(*me.sys_, me.autonomous_, t, me.y_, me.f0_, me.f1_, me.dfdt_);
  Eigen::Map<State>(dfdt, n) = me.dfdt_;
  return me.J_.allFinite() && me.dfdt_.allFinite() ? GSL_SUCCESS : GSL_EBADFUNC;
}

std::string gsl_reason(int code) {
  const char* name = nullptr;
  switch (code) {
    case GSL_FAILURE: name = "GSL_FAILURE"; break;
    case GSL_EDOM: name = "GSL_EDOM"; break;
    case GSL_EFAULT: name = "GSL_EFAULT"; break;
    case GSL_EINVAL: name = "GSL_EINVAL"; break;
    case GSL_ENOMEM: name = "GSL_ENOMEM"; break;
    case GSL_EBADFUNC: name = "GSL_EBADFUNC"; break;
    case GSL_EMAXITER: name = "GSL_EMAXITER"; break;
    case GSL_ESING: name = "GSL_ESING"; break;
    case GSL_ENOPROG: name = "GSL_ENOPROG"; break;
    default: name = "GSL error"; break;
  }
  return std::string(name) + " (" + std::to_string(code) + "): " + gsl_strerror(code);
}

}  // namespace solverlab
