// The stability and backwind-iterations experiments' cases against theory: that each case
// runs the scene it names and its rows say what the textbook says of that scene.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "reports/figure_style.h"
#include "tests/suite_case.h"

namespace solverlab {
namespace {

using testing::run_case;

// stability rows: scene, solver, family, steps, omega_max, max_stable_dt, omega_max_dt,
// theory_omega_max_dt, theory_source, limit_above_search, bounded_by_failure, no_interval,
// growth_at_half_limit, failure_dt, dt_max_searched, f_evals_per_step, omega_max_dt_per_f_eval,
// theory_omega_max_dt_per_f_eval, jacobian_spectral_radius, omega_max_estimated,
// bounded_by_runaway, failure, verdict.
TEST(StabilityExperiment, DahlquistAxesGiveTheTextbookIntervals) {
  const std::string real = "stability/dahlquist_lambda_re=-1_lambda_im=0/";
  const std::string imaginary = "stability/dahlquist_lambda_re=0_lambda_im=1/";
  // |R(-x)| = 1 at x = 2.7853 for rk4 (Hairer & Wanner II, IV.2); the growth criterion
  // puts the measured limit within 0.5 % of it.
  const auto rk4 = run_case("stability", real + "rk4");
  ASSERT_EQ(rk4.size(), 1u);
  EXPECT_NEAR(std::stod(rk4[0][6]), 2.785293563, 0.005 * 2.785293563);
  EXPECT_EQ(rk4[0][11], "0");
  const auto rk4_im = run_case("stability", imaginary + "rk4");
  EXPECT_NEAR(std::stod(rk4_im[0][6]), 2 * std::sqrt(2.0), 0.005 * 2 * std::sqrt(2.0));
  // Euler on the imaginary axis: |R(iy)|^2 = 1 + y^2 for every y, no interval.
  EXPECT_EQ(run_case("stability", imaginary + "euler")[0][11], "1");
  EXPECT_EQ(run_case("stability", real + "implicit-euler")[0][9], "1");
}

// The linear figure as data, from the experiment's own rows on the imaginary ray: a panel per
// step and one per f-evaluation, the solvers down the y axis (the first on top); rk4's limit a
// point at its measured 2 sqrt 2 (Hairer & Wanner II, IV.2) with the theory's ring there too;
// Euler, with no interval on that ray (|R(iy)|^2 = 1 + y^2), no point but the label.
TEST(StabilityExperiment, TheLinearFigurePlacesEachLimitOnItsSolversRow) {
  const std::string imaginary = "stability/dahlquist_lambda_re=0_lambda_im=1/";
  CsvTable t{"stability-dahlquist", {}, {}};
  for (const auto& c : find_experiment("stability").cases(SuiteConfig{true}))
    if (c.id == imaginary + "euler" || c.id == imaginary + "rk4") {
      t.header = c.header;
      for (auto& row : c.run()) t.rows.push_back(row);
    }
  ASSERT_EQ(t.rows.size(), 2u);
  const auto figures = find_experiment("stability").figures({{t.name, t}});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(style_problems(figures[0]), std::vector<std::string>{});
  const auto& panels = figures[0].panels;
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].title, "λ = i, per step");
  EXPECT_EQ(panels[1].title, "λ = i, per f-evaluation");
  const double euler_row = 2, rk4_row = 1;  // euler first in the table: on top
  ASSERT_EQ(panels[0].y.tics.size(), 2u);
  EXPECT_EQ(panels[0].y.tics[0], (std::pair<double, std::string>{euler_row, "euler"}));
  EXPECT_EQ(panels[0].y.tics[1], (std::pair<double, std::string>{rk4_row, "rk4"}));
  const auto series = [&](const Panel& p, const std::string& title) -> const Series* {
    for (const auto& s : p.series)
      if (s.title == title) return &s;
    return nullptr;
  };
  for (const auto& [panel, per_f] : {std::pair{&panels[0], 1.0}, {&panels[1], 4.0}}) {
    const Series* limit = series(*panel, "stability limit");
    ASSERT_TRUE(limit) << panel->title;
    ASSERT_EQ(limit->points.size(), 1u) << panel->title;  // rk4's; euler has none
    EXPECT_NEAR(limit->points[0][0], 2 * std::sqrt(2.0) / per_f, 0.005 * 2 * std::sqrt(2.0) / per_f);
    EXPECT_EQ(limit->points[0][1], rk4_row);
    const Series* theory = series(*panel, "limit from R(z) / step matrix");
    ASSERT_TRUE(theory) << panel->title;
    ASSERT_EQ(theory->points.size(), 1u) << panel->title;
    EXPECT_NEAR(theory->points[0][0], 2 * std::sqrt(2.0) / per_f, 1e-6);
    EXPECT_EQ(theory->points[0][1], rk4_row);
    ASSERT_EQ(panel->labels.size(), 1u) << panel->title;
    EXPECT_EQ(panel->labels[0].text, "no interval");
    EXPECT_EQ(panel->labels[0].y, euler_row);
  }
}

TEST(StabilityExperiment, HarmonicLimitIsOmegaDtTwoForVelocityVerlet) {
  const auto rows = run_case("stability", "stability/harmonic/velocity-verlet");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(std::stod(rows[0][6]), 2.0, 0.005 * 2.0);
}

// Rope-chain: the scene's omega_max is the chain's 2 sqrt(k/m) sin((2n-1) pi / (2(2n+1)))
// with k = n K, m = M/n, the straight chain's highest longitudinal mode, which is its
// linearisation at the start (the rope starts straight, at rest length). rk4's limit there
// is its imaginary-axis one, omega_max dt = 2 sqrt 2 (|R(iy)|^2 = 1 - y^6/72 + y^8/576).
TEST(StabilityExperiment, RopeChainLimitIsTheLinearisationsLimit) {
  const int n = 16;
  const double K = 1e4;
  const auto rows = run_case("stability", "stability/rope-chain_masses=16_stiffness=1e4_damping=0/rk4");
  ASSERT_EQ(rows.size(), 1u);
  const double omega = 2 * std::sqrt(n * K * n) * std::sin((2 * n - 1) * M_PI / (2.0 * (2 * n + 1)));
  EXPECT_NEAR(std::stod(rows[0][4]), omega, 1e-9 * omega);
  EXPECT_NEAR(std::stod(rows[0][6]), 2 * std::sqrt(2.0), 0.005 * 2 * std::sqrt(2.0));
  EXPECT_EQ(rows[0][9], "0");  // a limit below the search top
  // Per f-evaluation: rk4 takes 4 per step.
  EXPECT_NEAR(std::stod(rows[0][16]), std::stod(rows[0][6]) / 4, 1e-12);
}

// backwind-iterations error rows: scene, solver, iterations, dt, error, f_evals, order.
// On x'' = -x (x0 = 1, v0 = 0, A = [0 1; -1 0]) a linear one-step method is s_N = M^N s0:
// k = 1 is Heun, M = I + hA + (hA)^2/2; k = 20 is implicit Euler, M = (I - hA)^-1, up to
// ((1 + z)/2)^21 ~ 1e-6 relative.
double linear_error(const Eigen::Matrix2d& M, double h, double T) {
  const int N = int(std::lround(T / h));
  Eigen::Vector2d s(1, 0);
  for (int i = 0; i < N; ++i) s = M * s;
  return (s - Eigen::Vector2d(std::cos(T), -std::sin(T))).lpNorm<Eigen::Infinity>();
}

TEST(BackwindIterations, HarmonicErrorsAreHeunAtOneAndImplicitEulerAtTwenty) {
  const auto rows = run_case("backwind-iterations", "backwind-iterations/harmonic/backwind-euler");
  Eigen::Matrix2d A;
  A << 0, 1, -1, 0;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  int checked = 0;
  for (double nominal : {0.1, 0.03, 0.01}) {
    std::map<std::string, double> error;  // by k
    double dt = 0;  // as converge() rounded it to a whole number of steps of T = 10
    for (const auto& r : rows)
      if (std::abs(std::stod(r[3]) / nominal - 1) < 0.01) error[r[2]] = std::stod(r[4]), dt = std::stod(r[3]);
    ASSERT_TRUE(error.count("0") && error.count("1") && error.count("2") && error.count("20"));
    const double e0 = error["0"], e1 = error["1"], e2 = error["2"], e20 = error["20"];
    const Eigen::Matrix2d heun = I + dt * A + dt * dt * A * A / 2;
    const Eigen::Matrix2d implicit = (I - dt * A).inverse();
    EXPECT_NEAR(e1, linear_error(heun, dt, 10), 1e-9 * linear_error(heun, dt, 10) + 1e-13) << dt;
    EXPECT_NEAR(e20, linear_error(implicit, dt, 10), 1e-3 * linear_error(implicit, dt, 10)) << dt;
    // The course's claim: the first iteration is best, more iterations make it worse.
    EXPECT_LT(e1, e0) << dt;
    EXPECT_LT(e1, e2) << dt;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// extent rows: solver, iterations, real, imaginary, contraction limits. k = 0 is Euler
// (real 2, imaginary 0); no k exceeds the contraction limit (3, sqrt 3), which large k
// approach (R_k -> 1/(1 - z), stable there, as long as the iteration converges).
TEST(BackwindIterations, ExtentsStayInsideTheContractionLimit) {
  const auto rows = run_case("backwind-iterations", "backwind-iterations/extent/backwind-euler");
  ASSERT_EQ(rows.size(), 21u);
  EXPECT_NEAR(std::stod(rows[0][2]), 2.0, 1e-5);
  EXPECT_EQ(std::stod(rows[0][3]), 0.0);
  for (const auto& r : rows) {
    EXPECT_LE(std::stod(r[2]), 3.0 + 1e-6) << "k=" << r[1];
    EXPECT_LE(std::stod(r[3]), std::sqrt(3.0) + 1e-6) << "k=" << r[1];
  }
  EXPECT_GT(std::stod(rows[20][2]), 2.5);
}

}  // namespace
}  // namespace solverlab
