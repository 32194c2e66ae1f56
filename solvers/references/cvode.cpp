// cvode-bdf, cvode-adams -- SUNDIALS CVODE 6.4 (Hindmarsh et al., ACM TOMS 31 (2005) 363;
// CVODE user guide), variable-order variable-step linear multistep methods in Nordsieck
// form, error criterion WRMS norm of the local error with weights 1/(rtol |y_i| + atol) <= 1.
//   cvode-bdf    BDF orders 1..5 (declared 5), Newton iteration on
//                (I - gamma J) dy = -G(y). J: the problem's analytic Jacobian through
//                System when it has one (option jacobian=analytic), else CVODE's difference
//                quotients (jacobian=dq: N f per Jacobian dense, ml+mu+1 banded). Linear
//                solver: banded LU when the problem's sparse Jacobian has a narrow band --
//                mechanical problems are reordered to pair each position with its velocity
//                ([q1 v1 q2 v2 ...]: the rope chain's [q; v] Jacobian has half-bandwidth 2n,
//                paired it has ml = 7, mu = 5, 6 with damping) -- else dense LU.
//   cvode-adams  Adams-Moulton orders 1..12 (declared 12), fixed-point (functional)
//                iteration, no Jacobian: for non-stiff problems.
// Cost per step: ~1-3 f (one per corrector iteration) plus, every <= 20 steps or on a
// convergence failure, one Jacobian (banded: O(n) to form and factor). Every f, every
// difference-quotient f and every analytic Jacobian goes through System (counted).
// One CV_ONE_STEP call per accepted step with the stop time at the end of the run (CVODE
// never steps past it); output times and contact bisection use CVodeGetDky (the
// Nordsieck interpolant of the last step). Contacts: CVodeRootInit on the problem's
// boundary_distance; the step stops at the root CVODE locates (tolerance ~100 eps (|t| +
// |h|)) and the loop bounces there and calls CVodeReInit. Negative flags become failures
// named by CVodeGetReturnFlagName, with CVODE's message (its stderr printer is replaced).
// Properties: both implicit multistep (BDF up to 5 steps, Adams-Moulton up to 12; HNW I
// III.1, HW II V.1), adaptive; neither A-stable past order 2 (Dahlquist's barrier, HW II V.1).
#include "solvers/references/cvode.h"
#include "support/format.h"

#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace solverlab {

CvodeSolver::CvodeSolver(bool bdf) : bdf_(bdf) {
  if (SUNContext_Create(nullptr, &ctx_) != 0) ctx_ = nullptr;  // reported by restart()
}

CvodeSolver::~CvodeSolver() {
  free_memory();
  if (ctx_) SUNContext_Free(&ctx_);  // last: every object above was made in it
}

void CvodeSolver::free_memory() {
  if (mem_) CVodeFree(&mem_);  // before the solvers it holds; it frees none it was given
  if (ls_) SUNLinSolFree(ls_);
  if (A_) SUNMatDestroy(A_);
  if (nls_) SUNNonlinSolFree(nls_);
  if (y_) N_VDestroy(y_);
  if (work_) N_VDestroy(work_);
  mem_ = nullptr, ls_ = nullptr, A_ = nullptr, nls_ = nullptr, y_ = nullptr, work_ = nullptr;
  initialised_ = false;
}

void CvodeSolver::load(N_Vector y) {
  const double* d = NV_DATA_S(y);
  if (perm_.empty()) {
    x_ = Eigen::Map<const State>(d, x_.size());
  } else {
    for (size_t k = 0; k < perm_.size(); ++k) x_[perm_[k]] = d[k];
  }
}

void CvodeSolver::store(const State& from, N_Vector y) const {
  double* d = NV_DATA_S(y);
  if (perm_.empty()) {
    Eigen::Map<State>(d, from.size()) = from;
  } else {
    for (size_t k = 0; k < perm_.size(); ++k) d[k] = from[perm_[k]];
  }
}

int CvodeSolver::rhs(double t, N_Vector y, N_Vector ydot, void* self) {
  auto& me = *static_cast<CvodeSolver*>(self);
  me.load(y);
  me.sys_->f(t, me.x_, me.dx_);
  me.store(me.dx_, ydot);
  return me.dx_.allFinite() ? 0 : 1;  // > 0: recoverable, CVODE retries with a smaller h
}

int CvodeSolver::jac(double t, N_Vector y, N_Vector, SUNMatrix J, void* self, N_Vector, N_Vector,
                     N_Vector) {
  auto& me = *static_cast<CvodeSolver*>(self);
  me.load(y);
  if (SUNMatGetID(J) == SUNMATRIX_BAND) {
    // CVODE zeroes J before the call; the pattern was checked to fit the band, but a
    // problem whose pattern changes must not write outside it (SM_ELEMENT_B would).
    me.sys_->sparse_jacobian(t, me.x_, me.sparse_J_);
    for (int c = 0; c < me.sparse_J_.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(me.sparse_J_, c); it; ++it) {
        const long i = long(me.inv_[size_t(it.row())]), j = long(me.inv_[size_t(c)]);
        if (i - j > me.ml_ || j - i > me.mu_) {
          me.last_error_ = "the Jacobian has an entry outside the band chosen at the start";
          return -1;  // unrecoverable: CV_LSETUP_FAIL
        }
        SM_ELEMENT_B(J, i, j) = it.value();
      }
    return 0;
  }
  me.sys_->jacobian(t, me.x_, me.dense_J_);  // dense path: the problem's own ordering
  Eigen::Map<Eigen::MatrixXd>(SM_DATA_D(J), me.dense_J_.rows(), me.dense_J_.cols()) = me.dense_J_;
  return me.dense_J_.allFinite() ? 0 : 1;
}

int CvodeSolver::root(double, N_Vector y, double* g, void* self) {
  auto& me = *static_cast<CvodeSolver*>(self);
  me.load(y);
  // boundary_distance is +inf away from every boundary; the Illinois iteration needs
  // finite values at both ends of a bracket.
  g[0] = std::min(me.sys_->problem().boundary_distance(me.x_), 1e300);
  return 0;
}

void CvodeSolver::error_handler(int code, const char*, const char* function, char* msg,
                                void* self) {
  auto& me = *static_cast<CvodeSolver*>(self);
  (code < 0 ? me.last_error_ : me.last_warning_) = std::string(function) + ": " + msg;
}

std::string CvodeSolver::flag_text(int flag) const {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed: ours to free
  std::string text = name ? name : "CV_UNKNOWN";
  std::free(name);
  text += " (" + std::to_string(flag) + ")";
  if (!last_error_.empty()) text += ": " + last_error_;
  return text;
}

// Band or dense, analytic or difference-quotient Jacobian; decided once per run.
void CvodeSolver::choose_linear_algebra(double t, const State& s) {
  const Problem& p = sys_->problem();
  const long n = sys_->dim();
  perm_.clear();
  analytic_jac_ = false;
  if (!bdf_) {
    linear_solver_ = "none (fixed-point iteration)";
    return;
  }
  const bool dq = options().get_choice("jacobian") == "dq";
  analytic_jac_ = p.has_jacobian() && !dq;
  if (!analytic_jac_) set_effective_option("jacobian", "dq");  // what runs, as spec() echoes it
  linear_solver_ = "dense";
  if (!(p.has_jacobian() && p.jacobian_is_sparse())) return;
  // The pattern, from one (counted) sparse Jacobian at the start.
  sys_->sparse_jacobian(t, s, sparse_J_);
  std::vector<Eigen::Index> perm(static_cast<size_t>(n)), inv(static_cast<size_t>(n));
  const long q = p.position_count();
  for (long k = 0; k < n; ++k) perm[size_t(k)] = (q > 0 && 2 * q == n) ? (k % 2) * q + k / 2 : k;
  for (long k = 0; k < n; ++k) inv[size_t(perm[size_t(k)])] = k;
  long ml = 0, mu = 0;
  for (int c = 0; c < sparse_J_.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(sparse_J_, c); it; ++it) {
      const long i = long(inv[size_t(it.row())]), j = long(inv[size_t(c)]);
      ml = std::max(ml, i - j), mu = std::max(mu, j - i);
    }
  if (2 * ml + mu + 1 >= n / 2) return;  // band storage not worth it: dense
  ml_ = ml, mu_ = mu;
  perm_ = std::move(perm), inv_ = std::move(inv);
  linear_solver_ = "band ml=" + std::to_string(ml) + " mu=" + std::to_string(mu);
}

void CvodeSolver::begin(System& sys) {
  free_memory();  // a new run: CVODE's memory is sized for this problem
  sys_ = &sys;
  x_.resize(sys.dim());
  dx_.resize(sys.dim());
  done_ = {};
  last_error_.clear(), setup_error_.clear();
}

void CvodeSolver::restart(double t, const State& s) {
  at_root_ = false;
  tstop_ = NAN;  // set again by the next advance
  if (initialised_) {
    done_ = statistics();  // ReInit zeroes CVODE's counters
    store(s, y_);
    if (CVodeReInit(mem_, t, y_) < 0) setup_error_ = "CVodeReInit: " + last_error_;
    return;
  }
  initialised_ = true;
  if (!ctx_) {
    setup_error_ = "SUNContext_Create failed";
    return;
  }
  choose_linear_algebra(t, s);
  const long n = sys_->dim();
  y_ = N_VNew_Serial(n, ctx_);
  work_ = N_VClone(y_);
  store(s, y_);
  mem_ = CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_);
  bool ok = mem_ && CVodeInit(mem_, &CvodeSolver::rhs, t, y_) == CV_SUCCESS &&
            CVodeSetUserData(mem_, this) == CV_SUCCESS &&
            CVodeSetErrHandlerFn(mem_, &CvodeSolver::error_handler, this) == CV_SUCCESS &&
            CVodeSStolerances(mem_, options().get("rtol"), options().get("atol")) == CV_SUCCESS &&
            // Per CVode call (default 500); one step per call here, so the run's budget
            // is max_steps, counted by SteppedAdaptive.
            CVodeSetMaxNumSteps(mem_, options().get_integer("max_steps")) == CV_SUCCESS;
  if (ok && bdf_) {
    A_ = perm_.empty() ? SUNDenseMatrix(n, n, ctx_) : SUNBandMatrix(n, mu_, ml_, ctx_);
    ls_ = perm_.empty() ? SUNLinSol_Dense(y_, A_, ctx_) : SUNLinSol_Band(y_, A_, ctx_);
    ok = A_ && ls_ && CVodeSetLinearSolver(mem_, ls_, A_) == CVLS_SUCCESS &&
         (!analytic_jac_ || CVodeSetJacFn(mem_, &CvodeSolver::jac) == CVLS_SUCCESS);
  } else if (ok) {
    // CVODE's default nonlinear solver is Newton, for Adams too: functional iteration
    // must be attached explicitly.
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    ok = nls_ && CVodeSetNonlinearSolver(mem_, nls_) == CV_SUCCESS;
  }
  if (ok && sys_->problem().has_constraints())
    ok = CVodeRootInit(mem_, 1, &CvodeSolver::root) == CV_SUCCESS;
  if (!ok) setup_error_ = last_error_.empty() ? "a CVODE allocation failed" : last_error_;
}

std::string CvodeSolver::advance(double t_limit, bool one_step, double& t, State& s,
                                 long& accepted, long& rejected) {
  if (!setup_error_.empty()) return "CVODE set-up: " + setup_error_;
  at_root_ = false;
  if (!(tstop_ == t_limit) && t_limit > t) {
    CVodeSetStopTime(mem_, t_limit);  // CVODE would otherwise step past and interpolate
    tstop_ = t_limit;
  }
  long nst0 = 0, netf0 = 0, nncf0 = 0, nst1 = 0, netf1 = 0, nncf1 = 0;
  // CVODE's own counts of its linear algebra, reported to System: with a direct (dense or
  // band) linear solver each setup is one LU factorisation of I - gamma J, and each Newton
  // iteration one solve (CVODE user guide, "Optional output": CVodeGetNumLinSolvSetups,
  // CVodeGetNumNonlinSolvIters). Adams runs functional iteration: none of either.
  long nsetups0 = 0, nni0 = 0, nsetups1 = 0, nni1 = 0;
  if (bdf_) CVodeGetNumLinSolvSetups(mem_, &nsetups0), CVodeGetNumNonlinSolvIters(mem_, &nni0);
  CVodeGetNumSteps(mem_, &nst0);
  CVodeGetNumErrTestFails(mem_, &netf0);
  CVodeGetNumNonlinSolvConvFails(mem_, &nncf0);
  last_error_.clear(), last_warning_.clear();
  const double t_before = t;
  double tret = t;
  const int flag = CVode(mem_, t_limit, y_, &tret, one_step ? CV_ONE_STEP : CV_NORMAL);
  CVodeGetNumSteps(mem_, &nst1);
  CVodeGetNumErrTestFails(mem_, &netf1);
  CVodeGetNumNonlinSolvConvFails(mem_, &nncf1);
  if (bdf_) {
    CVodeGetNumLinSolvSetups(mem_, &nsetups1), CVodeGetNumNonlinSolvIters(mem_, &nni1);
    for (long i = nsetups0; i < nsetups1; ++i) sys_->count_factorisation();
    sys_->count_linear_solves(nni1 - nni0);
  }
  accepted += nst1 - nst0;
  rejected += (netf1 - netf0) + (nncf1 - nncf0);
  // On failure CVODE leaves in y_ the state at its last successful step, tret = its t.
  load(y_);
  s = x_;
  t = tret;
  if (flag < 0) return flag_text(flag) + " at t=" + format_number(tret);
  // Steps below round-off (t + h == t) are only warnings to CVODE, which would repeat them
  // for ever: no progress is a failure here.
  if (!(tret > t_before))
    return "no progress: the step size fell below round-off of t (" +
           (last_warning_.empty() ? std::string("t + h == t") : last_warning_) +
           ") at t=" + format_number(tret);
  at_root_ = flag == CV_ROOT_RETURN;
  return "";
}

void CvodeSolver::dense_state(double tau, State& out) {
  if (CVodeGetDky(mem_, tau, 0, work_) != CV_SUCCESS) {
    out.setConstant(x_.size(), NAN);  // outside the last step: the loop sees a non-finite state
    return;
  }
  load(work_);
  out = x_;
}

CvodeStatistics CvodeSolver::statistics() const {
  CvodeStatistics s = done_;
  if (!mem_) return s;
  long v = 0;
  CVodeGetNumSteps(mem_, &v), s.steps += v;
  CVodeGetNumRhsEvals(mem_, &v), s.rhs_evals += v;
  CVodeGetNumErrTestFails(mem_, &v), s.err_test_fails += v;
  CVodeGetNumNonlinSolvConvFails(mem_, &v), s.conv_fails += v;
  CVodeGetNumGEvals(mem_, &v), s.root_evals += v;
  if (bdf_) {
    CVodeGetNumLinRhsEvals(mem_, &v), s.lin_rhs_evals += v;
    CVodeGetNumJacEvals(mem_, &v), s.jac_evals += v;
  }
  return s;
}

namespace {

Parameters bdf_options() {
  Parameters p = adaptive_options();
  p.choice("jacobian", {"analytic", "dq"},
           "analytic: the problem's Jacobian through System when it has one, else CVODE's "
           "difference quotients; dq: always CVODE's difference quotients (f evaluations)");
  return p;
}

}  // namespace

SolverEntry cvode_bdf_solver() {
  return {"cvode-bdf", "SUNDIALS CVODE BDF 1-5, Newton, banded or dense LU (stiff), adaptive",
          "sundials", bdf_options,
          [](const Parameters&) { return std::make_unique<CvodeSolver>(true); },
          // order: the maximum orders (CVodeSetMaxOrd)
          SolverProperties{.order = 5, .implicit = true, .steps = 5}};
}

SolverEntry cvode_adams_solver() {
  return {"cvode-adams", "SUNDIALS CVODE Adams-Moulton 1-12, fixed-point iteration, adaptive",
          "sundials", [] { return adaptive_options(); },
          [](const Parameters&) { return std::make_unique<CvodeSolver>(false); },
          SolverProperties{.order = 12, .implicit = true, .steps = 12}};
}

}  // namespace solverlab
