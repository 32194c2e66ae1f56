// The implicit solvers' velocity-reduced path (solvers/newton.h): SUNDIALS' band LU against a
// dense LU, the rope chain's band acceleration Jacobian against central differences of its
// acceleration, the reduced Newton step against the full-state Newton step (independent
// code: a different unknown, matrix and factorisation), and the simplified Newton rule
// (one factorisation while h is fixed; a new one when h changes).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "experiments/metrics/score.h"
#include "problems/registry.h"
#include "solvers/newton.h"
#include "solvers/system.h"
#include "solvers/band_lu.h"

namespace solverlab {
namespace {

TEST(BandLU, SolvesLikeADenseLU) {
  const int n = 40, lower = 3, upper = 2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  BandLU lu(n, lower, upper);
  BandMatrix& band = lu.matrix();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - upper); i <= std::min(n - 1, j + lower); ++i) {
      // Small diagonal entries every third row: the LU must pivot.
      const double a = (i == j && i % 3 == 0) ? 1e-3 * u(rng) : u(rng);
      band.add(i, j, a);
      dense(i, j) = a;
    }
  Eigen::VectorXd b(n), x(n);
  for (int i = 0; i < n; ++i) b[i] = u(rng);
  x = b;
  ASSERT_TRUE(lu.factor());
  lu.solve(x);
  const Eigen::VectorXd expected = dense.partialPivLu().solve(b);
  EXPECT_LE((x - expected).lpNorm<Eigen::Infinity>(), 1e-10 * expected.lpNorm<Eigen::Infinity>());
  EXPECT_LE((dense * x - b).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(BandLU, ReportsASingularMatrix) {
  BandLU singular(6, 1, 1);
  singular.matrix().set_identity();
  singular.matrix().add(3, 3, -1.0);  // column 3 is now zero
  EXPECT_FALSE(singular.factor());
  BandLU not_finite(6, 1, 1);
  not_finite.matrix().set_identity();
  not_finite.matrix().add(2, 2, NAN);
  EXPECT_FALSE(not_finite.factor());
  BandLU regular(6, 1, 1);
  regular.matrix().set_identity();
  EXPECT_TRUE(regular.factor());
}

// Every rope: damped and stretched, pinned at both ends, and free (no anchor).
std::vector<std::vector<std::string>> ropes() {
  return {{"masses=6", "damping=0.3"}, {"masses=6", "pin_both_ends=true", "damping=0.2"},
          {"masses=6", "pinned=false", "damping=0.1"}};
}

// Off the initial line, moving; a pinned end stays at rest (its velocity is 0 in every run:
// f gives it q' = 0, which the velocity-reduced form reads as v = 0).
State disturbed(const Problem& p) {
  State s = p.initial_state();
  for (int i = 0; i < s.size(); ++i) s[i] += 0.02 * std::sin(1.7 * i + 0.3);
  if (p.parameters().get_flag("pin_both_ends")) s.tail(2).setZero();
  return s;
}

TEST(RopeChainBandJacobian, MatchesCentralDifferencesOfTheAcceleration) {
  for (const auto& settings : ropes()) {
    auto p = make_problem("rope-chain", settings);
    const int np = p->position_count(), w = p->acceleration_jacobian_bandwidth();
    ASSERT_GE(w, 0);
    const State s = disturbed(*p);
    const double cq = 1.3, cv = -0.7;
    BandMatrix band(np, w, w);
    p->add_acceleration_jacobian(0, s, cq, cv, band);
    // The same combination by central differences, column by column over the whole matrix
    // (entries outside the band must vanish).
    Eigen::MatrixXd fd(np, np);
    State a_plus(np), a_minus(np);
    for (int j = 0; j < np; ++j) {
      fd.col(j).setZero();
      for (int block = 0; block < 2; ++block) {
        State sp = s, sm = s;
        const double step = 1e-6;
        sp[block * np + j] += step, sm[block * np + j] -= step;
        p->acceleration(0, sp.head(np), sp.tail(np), a_plus);
        p->acceleration(0, sm.head(np), sm.tail(np), a_minus);
        fd.col(j) += (block == 0 ? cq : cv) * (a_plus - a_minus) / (2 * step);
      }
    }
    const double scale = fd.lpNorm<Eigen::Infinity>();
    for (int i = 0; i < np; ++i)
      for (int j = 0; j < np; ++j)
        EXPECT_NEAR(band.at(i, j), fd(i, j), 1e-6 * scale) << settings[1] << " at " << i << "," << j;
  }
}

struct Steps {
  std::vector<State> states;
  double worst_residual = 0;  // of the implicit equation, |s2 - s1 - h f(m)|_inf / (1 + |s2|_inf)
  long jac_evals = 0;
  std::string path;
};

Steps take_steps(const Problem& p, double theta, bool allow_band, std::vector<double> hs) {
  System sys(p);
  ThetaNewton newton(theta, 1e-12, 30, allow_band);
  newton.reset(sys);
  Steps out;
  State s1 = disturbed(p), s2 = s1;
  double t = 0;
  for (double h : hs) {
    EXPECT_TRUE(newton.solve(sys, t, s1, h, s2).ok);
    out.states.push_back(s2);
    State fm(s1.size());
    p.f(t + theta * h, State(s1 + theta * (s2 - s1)), fm);
    out.worst_residual = std::max(out.worst_residual, (s2 - s1 - h * fm).lpNorm<Eigen::Infinity>() /
                                                          (1 + s2.lpNorm<Eigen::Infinity>()));
    s1 = s2;
    t += h;
  }
  out.jac_evals = sys.jac_evals();
  out.path = newton.path();
  return out;
}

TEST(VelocityReducedNewton, TakesTheSameStepAsTheFullStateNewton) {
  for (const auto& settings : ropes())
    for (double theta : {1.0, 0.5}) {
      auto p = make_problem("rope-chain", settings);
      // h omega_max = 1/2: close enough to s1 for the implicit equation to have one root there.
      const std::vector<double> hs(8, 0.5 / p->highest_frequency());
      const Steps reduced = take_steps(*p, theta, true, hs), full = take_steps(*p, theta, false, hs);
      EXPECT_NE(reduced.path.find("band LU"), std::string::npos) << reduced.path;
      EXPECT_NE(full.path.find("full state"), std::string::npos) << full.path;
      for (size_t k = 0; k < hs.size(); ++k)
        EXPECT_LE((reduced.states[k] - full.states[k]).lpNorm<Eigen::Infinity>(),
                  1e-9 * (1 + full.states[k].lpNorm<Eigen::Infinity>()))
            << settings[1] << " theta=" << theta << " step " << k;
    }
}

// Far outside every explicit method's stability region (rk4's ends at h omega = 2.83) the
// implicit equation of a compressed chain (pin_both_ends: springs at 0.8 l0, so a negative
// transverse stiffness) has several roots, and the two Newton iterations may find different
// ones (seen at h omega = 3: states 3 m apart). What both must do is solve it.
TEST(VelocityReducedNewton, SolvesTheImplicitEquationAtLargeSteps) {
  for (const auto& settings : ropes())
    for (double theta : {1.0, 0.5})
      for (double h_omega : {3.0, 30.0}) {
        auto p = make_problem("rope-chain", settings);
        const std::vector<double> hs(8, h_omega / p->highest_frequency());
        EXPECT_LE(take_steps(*p, theta, true, hs).worst_residual, 1e-9)
            << settings[1] << " theta=" << theta << " h omega=" << h_omega;
      }
}

TEST(VelocityReducedNewton, KeepsOneFactorisationWhileTheStepIsFixed) {
  auto p = make_problem("rope-chain", {"masses=50"});
  const double h = 0.05 / p->highest_frequency();  // 20 steps: the chain barely moves
  const Steps fixed = take_steps(*p, 1.0, true, std::vector<double>(20, h));
  EXPECT_LE(fixed.jac_evals, 2);
  // Full Newton evaluates a Jacobian at every iterate, at least twice per step.
  EXPECT_GE(take_steps(*p, 1.0, false, std::vector<double>(20, h)).jac_evals, 40);
  // The flip: h alternates, so every step needs a new matrix I - h da/dv - h^2 da/dq.
  std::vector<double> alternating;
  for (int k = 0; k < 20; ++k) alternating.push_back(k % 2 ? h : 1.1 * h);
  EXPECT_GE(take_steps(*p, 1.0, true, alternating).jac_evals, 20);
}

TEST(VelocityReducedNewton, ScoreSaysWhichPathARunTook) {
  auto run = [](const std::string& problem, const std::string& solver) {
    ScoreRequest r;
    r.problem = problem;
    r.solver = solver;
    r.dt = 0.01;
    r.t_end = 0.1;
    return score(r).linear_solve;
  };
  EXPECT_EQ(run("rope-chain", "implicit-euler"), "velocity-reduced, band LU (SUNDIALS), simplified Newton");
  EXPECT_EQ(run("rope-chain", "implicit-midpoint"), "velocity-reduced, band LU (SUNDIALS), simplified Newton");
  EXPECT_EQ(run("kepler", "implicit-euler"), "full state, dense LU (Eigen), Newton");
  EXPECT_EQ(run("rope-chain", "rk4"), "");
}

}  // namespace
}  // namespace solverlab
