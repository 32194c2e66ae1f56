// See rosenbrock4_step.h. The glue mirrors solvers/references/odeint_rosenbrock4.cpp
// (autonomous=true) without its controller: one rosenbrock4<double>::do_step per call.
#include "benchmarks/rosenbrock4_step.h"

#include "solvers/references/odeint_include.h"

namespace solverlab::bench {

namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;
using UVector = ublas::vector<double>;
using UMatrix = ublas::matrix<double>;

struct Rosenbrock4Step::Impl {
  System* sys;
  State x, dx;
  Eigen::MatrixXd J;
  UVector u, uout, uerr;
  odeint::rosenbrock4<double> stepper;
  void load(const UVector& v) {
    for (size_t i = 0; i < v.size(); ++i) x[Eigen::Index(i)] = v[i];
  }
};

namespace {
struct Rhs {
  Rosenbrock4Step::Impl* b;
  void operator()(const UVector& u, UVector& du, double t) const {
    b->load(u);
    b->sys->f(t, b->x, b->dx);
    for (size_t i = 0; i < u.size(); ++i) du[i] = b->dx[Eigen::Index(i)];
  }
};
struct Jac {
  Rosenbrock4Step::Impl* b;
  void operator()(const UVector& u, UMatrix& J, double t, UVector& dfdt) const {
    b->load(u);
    b->sys->jacobian(t, b->x, b->J);
    for (size_t i = 0; i < u.size(); ++i) {
      dfdt[i] = 0;  // autonomous
      for (size_t j = 0; j < u.size(); ++j) J(i, j) = b->J(Eigen::Index(i), Eigen::Index(j));
    }
  }
};
}  // namespace

Rosenbrock4Step::Rosenbrock4Step(System& sys) : impl_(std::make_unique<Impl>()) {
  const auto n = size_t(sys.dim());
  impl_->sys = &sys;
  impl_->x.resize(sys.dim());
  impl_->dx.resize(sys.dim());
  impl_->u.resize(n);
  impl_->uout.resize(n);
  impl_->uerr.resize(n);
}

Rosenbrock4Step::~Rosenbrock4Step() = default;

void Rosenbrock4Step::step(double t, const State& s1, double h, State& s2) {
  Impl& m = *impl_;
  for (size_t i = 0; i < m.u.size(); ++i) m.u[i] = s1[Eigen::Index(i)];
  auto system = std::make_pair(Rhs{&m}, Jac{&m});
  m.stepper.do_step(system, m.u, t, m.uout, h, m.uerr);
  for (size_t i = 0; i < m.u.size(); ++i) s2[Eigen::Index(i)] = m.uout[i];
}

}  // namespace solverlab::bench
