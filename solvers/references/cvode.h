// SUNDIALS CVODE 6.4 (Debian libsundials-dev) as an adaptive reference: cvode-bdf and
// cvode-adams (solvers/references/cvode.cpp). Declared here, not in an anonymous
// namespace, so that the tests can compare the harness's counters with CVODE's own
// statistics and the benchmark can time one CVODE step at a time.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <string>
#include <vector>

#include "solvers/references/stepped_adaptive.h"

namespace solverlab {

// CVODE's own counters, summed over every CVodeReInit of a run (ReInit zeroes them).
struct CvodeStatistics {
  long steps = 0, rhs_evals = 0, lin_rhs_evals = 0, jac_evals = 0, err_test_fails = 0,
       conv_fails = 0, root_evals = 0;
};

class CvodeSolver final : public SteppedAdaptive {
 public:
  explicit CvodeSolver(bool bdf);
  ~CvodeSolver() override;
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;

  // The linear algebra the last run used: "band ml=7 mu=6", "dense", "none (fixed point)".
  const std::string& linear_solver() const { return linear_solver_; }
  bool analytic_jacobian() const { return analytic_jac_; }
  CvodeStatistics statistics() const;

  // SteppedAdaptive's hooks, public for the benchmark (solverlab_bench: step/cvode-bdf).
  void begin(System& sys) override;
  void restart(double t, const State& s) override;
  std::string advance(double t_limit, bool one_step, double& t, State& s, long& accepted,
                      long& rejected) override;

 protected:
  bool has_dense_output() const override { return true; }
  void dense_state(double tau, State& out) override;
  bool stopped_at_root() const override { return at_root_; }

 private:
  static int rhs(double t, N_Vector y, N_Vector ydot, void* self);
  static int jac(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* self, N_Vector, N_Vector,
                 N_Vector);
  static int root(double t, N_Vector y, double* g, void* self);
  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* self);
  void free_memory();                    // CVODE's memory, vectors, matrix, solvers
  void load(N_Vector y);                 // CVODE's ordering -> x_ (the problem's)
  void store(const State& from, N_Vector y) const;  // the problem's ordering -> CVODE's
  std::string flag_text(int flag) const;
  void choose_linear_algebra(double t, const State& s);

  bool bdf_;
  SUNContext ctx_ = nullptr;  // one per solver, freed last (everything below refers to it)
  void* mem_ = nullptr;
  N_Vector y_ = nullptr, work_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  System* sys_ = nullptr;
  bool initialised_ = false, analytic_jac_ = false, at_root_ = false;
  long ml_ = 0, mu_ = 0;
  double tstop_ = 0;
  std::vector<Eigen::Index> perm_;  // CVODE index k holds the problem's component perm_[k]
  std::vector<Eigen::Index> inv_;   // and the problem's i is CVODE's inv_[i]
  State x_, dx_;                    // f's argument and result in the problem's ordering
  Eigen::MatrixXd dense_J_;
  Eigen::SparseMatrix<double> sparse_J_;
  std::string linear_solver_, last_error_, last_warning_, setup_error_;
  CvodeStatistics done_;  // counters of the segments before the last ReInit
};

}  // namespace solverlab
