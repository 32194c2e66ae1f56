// Horizons in periods (`--periods N`, cli/horizon.h): T is N natural periods from the
// problem's own formula, the step is rounded to a whole number of steps of T and the
// command says so; a scene without a period refuses --periods, naming --t-end.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "problems/registry.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;

// The last row of `run`'s CSV: t and the state.
std::vector<double> last_row(const std::string& csv) {
  std::istringstream in(csv.substr(csv.rfind('\n', csv.size() - 2) + 1));
  std::vector<double> row;
  for (std::string field; std::getline(in, field, ',');) row.push_back(std::stod(field));
  return row;
}

TEST(Periods, HarmonicEndsAfterNPeriodsBackAtItsStart) {
  const double omega = 2, expected_t = 3 * 2 * std::numbers::pi / omega;
  const auto r = run_cli("run harmonic --solver rk4 --dt 0.01 --periods 3 --set omega=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto row = last_row(r.out);
  EXPECT_NEAR(row[0], expected_t, 1e-12);
  EXPECT_NEAR(row[1], 1.0, 1e-6);  // x(T) = x0 after whole periods
  EXPECT_NEAR(row[2], 0.0, 1e-6);  // v(T) = v0
  // 0.01 does not divide 3 pi: the step was rounded, and the command says to what.
  const double steps = std::round(expected_t / 0.01);
  EXPECT_NE(r.err.find("rounded to"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(" + std::to_string(long(steps)) + " steps)"), std::string::npos) << r.err;
}

TEST(Periods, KeplerReturnsToPericentreAfterTwoOrbits) {
  const double mu = 4, e = 0.5;  // period 2 pi/sqrt(mu) = pi; pericentre (1 - e, 0)
  const auto r = run_cli("run kepler --solver rk4 --dt 0.001 --periods 2 --set mu=4 --set eccentricity=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto row = last_row(r.out);
  EXPECT_NEAR(row[0], 2 * 2 * std::numbers::pi / std::sqrt(mu), 1e-12);
  EXPECT_NEAR(row[1], 1 - e, 1e-6);
  EXPECT_NEAR(row[2], 0.0, 1e-6);
}

TEST(Periods, SpringPendulumUsesTheSmallSwingPeriod) {
  auto p = make_problem("spring-pendulum", {});
  const auto& q = p->parameters();
  const double l = q.get("rest_length") + q.get("mass") * q.get("gravity") / q.get("stiffness");
  const double swing = 2 * std::numbers::pi * std::sqrt(l / q.get("gravity"));
  ASSERT_TRUE(p->period());
  EXPECT_NEAR(p->period()->value, swing, 1e-12 * swing);
  const auto r = run_cli("score spring-pendulum --solver rk4 --dt 0.01 --periods 2 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(2 * swing).substr(0, 6)), std::string::npos) << r.out;
}

TEST(Periods, DahlquistHasAPeriodOnlyOnTheImaginaryAxis) {
  EXPECT_FALSE(make_problem("dahlquist", {})->period());  // lambda = -1: decays
  const auto rotation = make_problem("dahlquist", {"lambda_re=0", "lambda_im=4"})->period();
  ASSERT_TRUE(rotation);
  EXPECT_NEAR(rotation->value, 2 * std::numbers::pi / 4, 1e-15);
}

TEST(Periods, DescribeShowsThePeriodOrThatThereIsNone) {
  const auto with = run_cli("describe harmonic --set omega=4");
  // 2 pi / 4 = 1.5708, shown to 4 significant digits for a person.
  EXPECT_NE(with.out.find("period: 1.571 "), std::string::npos) << with.out;
  EXPECT_NE(run_cli("describe rope-chain").out.find("period: none"), std::string::npos);
}

struct Refusal {
  const char* arguments;
  const char* message_part;
};
class PeriodsRefuse : public ::testing::TestWithParam<Refusal> {};

TEST_P(PeriodsRefuse, WithOneLineAndExit2) {
  testing::expect_usage_error(run_cli(GetParam().arguments), GetParam().message_part);
}

INSTANTIATE_TEST_SUITE_P(
    BadHorizons, PeriodsRefuse,
    ::testing::Values(
        Refusal{"run rope-chain --solver rk4 --dt 0.001 --periods 1", "rope-chain has no natural period with these parameters; give --t-end T"},
        Refusal{"run kepler --solver rk4 --dt 0.01 --periods 1 --set softening=0.1", "kepler has no natural period"},
        Refusal{"run harmonic --solver rk4 --dt 0.01 --periods 1 --t-end 1", "give --t-end T or --periods N"},
        Refusal{"run harmonic --solver rk4 --dt 0.01", "give --t-end T or --periods N"},
        Refusal{"score harmonic --solver rk4 --dt 0.01 --periods nan", "--periods must be a positive finite number"},
        Refusal{"cheapest harmonic --target-error 1e-6 --solver rk4 --periods -2", "--periods must be a positive finite number"}));

}  // namespace
}  // namespace solverlab
