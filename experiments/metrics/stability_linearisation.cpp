#include "experiments/metrics/stability_linearisation.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Eigenvalues>
#include <cstdint>
#include <limits>

#include "solvers/system.h"
#include "support/band_matrix.h"

namespace solverlab {
namespace {

class FrozenLinearisation final : public Problem {
 public:
  FrozenLinearisation(const Problem& scene, Eigen::SparseMatrix<double> J, State start)
      : Problem(Parameters{}),
        start_(std::move(start)),
        name_("linearisation of " + scene.name()),
        components_(scene.component_names()),
        p_(scene.position_count()),
        bandwidth_(scene.acceleration_jacobian_bandwidth()),
        J_(std::move(J)) {
    J_.makeCompressed();
    for (int k = 0; k < J_.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J_, k); it; ++it)
        if (p_ > 0 && it.row() >= p_ && it.col() >= p_ && it.value() != 0) velocity_dependent_ = true;
  }
  std::string name() const override { return name_; }
  std::vector<std::string> component_names() const override { return components_; }
  int dim() const override { return int(J_.rows()); }
  State initial_state() const override { return start_; }
  void f(double, const State& s, State& sdot) const override { sdot.noalias() = J_ * s; }
  int position_count() const override { return p_; }
  bool forces_depend_on_velocity() const override { return velocity_dependent_; }
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    a.setZero();
    for (int k = 0; k < J_.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J_, k); it; ++it)
        if (it.row() >= p_) a[it.row() - p_] += it.value() * (it.col() < p_ ? q[it.col()] : v[it.col() - p_]);
  }
  bool has_jacobian() const override { return true; }
  bool jacobian_is_sparse() const override { return true; }
  void jacobian(double, const State&, Eigen::MatrixXd& J) const override { J = Eigen::MatrixXd(J_); }
  void sparse_jacobian(double, const State&, Eigen::SparseMatrix<double>& J) const override { J = J_; }
  int acceleration_jacobian_bandwidth() const override { return bandwidth_; }
  void add_acceleration_jacobian(double, const State&, double cq, double cv, BandMatrix& band) const override {
    for (int k = 0; k < J_.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J_, k); it; ++it) {
        if (it.row() < p_) continue;
        const int row = int(it.row()) - p_, col = int(it.col()) % p_;
        if (std::abs(row - col) <= bandwidth_) band.add(row, col, (it.col() < p_ ? cq : cv) * it.value());
      }
  }

 private:
  State start_;
  std::string name_;
  std::vector<std::string> components_;
  int p_, bandwidth_;
  Eigen::SparseMatrix<double> J_;
  bool velocity_dependent_ = false;
};

}  // namespace

Eigen::SparseMatrix<double> scene_jacobian(const Problem& scene, double t, const State& s) {
  System sys(scene);
  Eigen::SparseMatrix<double> J;
  sys.sparse_jacobian(t, s, J);
  return J;
}

std::unique_ptr<Problem> frozen_linearisation(const Problem& scene, Eigen::SparseMatrix<double> J, State start) {
  return std::make_unique<FrozenLinearisation>(scene, std::move(J), std::move(start));
}

State perturbation_start(int dim) {
  State x(dim);
  std::uint64_t r = 88172645463325252ULL;
  for (int i = 0; i < dim; ++i) {
    r = r * 6364136223846793005ULL + 1442695040888963407ULL;
    x[i] = 0.5 + double(r >> 11) * 0x1.0p-53;  // in [0.5, 1.5): never 0
    if ((r >> 7) & 1) x[i] = -x[i];
  }
  return x / x.norm();
}

double spectral_radius(const Eigen::SparseMatrix<double>& J, State* top) {
  State x = perturbation_start(int(J.rows())), y(x.size());
  double log_growth = 0;
  int counted = 0;
  // The top mode is wanted free of its neighbours (the rope's are within 0.6 % at n = 32:
  // 0.988 per iteration), the radius only to a fraction of a percent.
  const int iterations = top ? 1500 : 300;
  for (int it = 0; it < iterations; ++it) {
    y.noalias() = J * x;
    x.noalias() = J * y;
    const double norm = x.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return std::isfinite(norm) ? 0.0 : norm;
    x /= norm;
    if (it >= iterations - 100) log_growth += std::log(norm), ++counted;
  }
  if (top) *top = x;
  return std::sqrt(std::exp(log_growth / counted));
}

double spectral_abscissa(const Eigen::SparseMatrix<double>& J) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(Eigen::MatrixXd(J), false);
  double alpha = -std::numeric_limits<double>::infinity();
  for (const auto& lambda : solver.eigenvalues()) alpha = std::max(alpha, lambda.real());
  return alpha;
}

}  // namespace solverlab
