// bouncing-ball: the constraint rules, the exact solution, and the simulated impacts
// against the closed form t_k = t0 (1 + e - 2 e^k)/(1 - e), t0 = sqrt(2 h/g), with
// vertical energy e^(2k) g h after the k-th floor impact (the formula, restated here).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

constexpr double g = 9.81, h = 1.0, e = 0.8;
double impact_time(int k) { return std::sqrt(2 * h / g) * (1 + e - 2 * std::pow(e, k)) / (1 - e); }
double vertical_energy(const State& s) { return 0.5 * s[3] * s[3] + g * s[1]; }

std::vector<ContactEvent> floor_contacts(const std::string& contact, double dt, double t_end) {
  auto problem = make_problem("bouncing-ball", {"contact=" + contact});
  auto solver = make_solver("rk4");
  RunOptions options;
  options.dt = dt;
  options.t_end = t_end;
  RunResult r = simulate(*problem, *solver, options);
  EXPECT_FALSE(r.failed) << r.failure;
  std::vector<ContactEvent> floors;
  for (const auto& c : r.contacts)
    if (c.kind == "floor") floors.push_back(c);
  return floors;
}

TEST(BouncingBall, VelocitySignTest) {
  auto p = make_problem("bouncing-ball", {"rest_speed=0"});
  std::vector<ContactEvent> events;
  State past_moving_out{{0.2, -0.01, 0.5, -2.0}};
  EXPECT_TRUE(p->do_constraints(1.0, past_moving_out, &events));
  EXPECT_DOUBLE_EQ(past_moving_out[3], 1.6);    // -e vy
  EXPECT_DOUBLE_EQ(past_moving_out[1], 0.008);  // overshoot reflected, times e
  EXPECT_EQ(past_moving_out[2], 0.5);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "floor");
  EXPECT_EQ(events[0].t, 1.0);
  EXPECT_EQ(events[0].after, past_moving_out);

  State past_moving_in{{0.2, -0.01, 0.5, 0.3}};  // already reversed: no second reversal
  EXPECT_FALSE(p->do_constraints(1.0, past_moving_in, &events));
  EXPECT_EQ(past_moving_in, (State{{0.2, -0.01, 0.5, 0.3}}));

  State right_wall{{1.02, 0.5, 2.0, -1.0}};
  EXPECT_TRUE(p->do_constraints(2.0, right_wall, &events));
  EXPECT_DOUBLE_EQ(right_wall[0], 1 - 0.016);
  EXPECT_DOUBLE_EQ(right_wall[2], -1.6);
  EXPECT_EQ(events.back().kind, "wall");
  State left_wall{{-1.1, 0.5, -1.0, 0.0}};
  EXPECT_TRUE(p->do_constraints(2.0, left_wall, &events));
  EXPECT_DOUBLE_EQ(left_wall[0], -1 + 0.08);
  EXPECT_DOUBLE_EQ(left_wall[2], 0.8);
  State inside{{0.0, 0.5, 3.0, -3.0}};
  EXPECT_FALSE(p->do_constraints(2.0, inside, nullptr));
}

TEST(BouncingBall, SlowBounceComesToRestAndStays) {
  auto p = make_problem("bouncing-ball", {"rest_speed=0.05"});
  State s{{0.0, -1e-4, 0.3, -0.05}};  // outgoing 0.04 < 0.05
  EXPECT_TRUE(p->do_constraints(0, s, nullptr));
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[3], 0.0);
  State sdot(4);
  p->f(0, s, sdot);
  EXPECT_EQ(sdot[3], 0.0);  // resting: the floor carries the weight
  State flying{{0.0, 1e-3, 0.3, 0.0}};
  p->f(0, flying, sdot);
  EXPECT_EQ(sdot[3], -g);  // at an apex, not resting
  EXPECT_EQ(p->boundary_distance(s), 1.0);  // the right wall only: the floor is not approached
}

TEST(BouncingBall, BoundaryDistanceCountsOnlyBoundariesMovedInto) {
  auto p = make_problem("bouncing-ball", {});
  EXPECT_DOUBLE_EQ(p->boundary_distance(State{{0.5, 0.2, 1.0, -1.0}}), 0.2);
  EXPECT_DOUBLE_EQ(p->boundary_distance(State{{0.9, 0.2, 1.0, -1.0}}), 0.1);
  EXPECT_DOUBLE_EQ(p->boundary_distance(State{{-0.9, 0.2, 1.0, 1.0}}), 1.9);
  EXPECT_LT(p->boundary_distance(State{{0.0, -0.1, 0.0, -1.0}}), 0);
}

TEST(BouncingBall, ExactSolutionFollowsTheImpactFormula) {
  auto p = make_problem("bouncing-ball", {"rest_speed=0"});
  const double t0 = std::sqrt(2 * h / g);
  State s;
  for (int k = 1; k <= 8; ++k) {
    p->exact(impact_time(k) + 1e-9, s);
    EXPECT_NEAR(s[1], 0, 1e-7) << k;
    EXPECT_NEAR(vertical_energy(s), std::pow(e, 2 * k) * g * h, 1e-7) << k;
    p->exact(0.5 * (impact_time(k) + impact_time(k + 1)), s);  // apex of flight k
    EXPECT_NEAR(s[3], 0, 1e-12);
    EXPECT_NEAR(s[1], std::pow(e, 2 * k) * h, 1e-12);
  }
  p->exact(t0 * (1 + e) / (1 - e) + 1e-6, s);  // after t_inf: at rest
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[3], 0.0);
  // x: right wall at t = 1/0.7, then back at 0.56.
  p->exact(1 / 0.7 + 0.5, s);
  EXPECT_NEAR(s[0], 1 - 0.56 * 0.5, 1e-12);
  EXPECT_NEAR(s[2], -0.56, 1e-15);
  EXPECT_FALSE(make_problem("bouncing-ball", {"drag=0.1"})->has_exact());
}

TEST(BouncingBall, EventContactsMatchTheFormula) {
  const auto floors = floor_contacts("event", 1e-3, 3.0);
  ASSERT_GE(floors.size(), 5u);
  for (int k = 1; k <= 5; ++k) {
    const ContactEvent& c = floors[size_t(k - 1)];
    EXPECT_NEAR(c.t, impact_time(k), 1e-6) << "impact " << k;
    const double expected = std::pow(e, 2 * k) * g * h;
    EXPECT_NEAR(vertical_energy(c.after), expected, 1e-6 * expected) << "impact " << k;
  }
}

// contact=course bounces at the end of the step that crossed the floor, from a state up
// to one step (tau <= dt) past it: each impact is late by up to dt, and the reversed speed
// includes the g tau gained below the floor plus the reflected overshoot, so the vertical
// energy gains ~2 (1 + 1/e) g tau / u relative per impact (u the impact speed); both errors
// accumulate over the impacts. Measured with rk4, dt = 1e-3 (this test prints them):
//   impact k            1       2       3       4       5
//   t error (ms)        0.476   2.04    5.09    9.73    15.8
//   energy error (rel)  0.475%  0.880%  2.19%   3.05%   5.39%   (always a gain)
// The first agrees with the estimate: tau = 0.476 ms, 2 (1 + 1.25) g tau / u = 0.474%.
// Bounds are ~1.3x the measurement. At dt = 5e-4 the errors are no larger (11.3 ms at
// k = 5); they do not halve impact by impact, because each one depends on where t_k falls
// on the step grid (t_1 and t_2 fall at the same phase for both dt).
TEST(BouncingBall, CourseContactErrorsAreBounded) {
  const double time_bound[5] = {0.7e-3, 2.7e-3, 6.6e-3, 12.7e-3, 20.5e-3};
  const double energy_bound[5] = {0.62e-2, 1.15e-2, 2.85e-2, 4.0e-2, 7.0e-2};
  double last_error[2] = {0, 0};
  int run = 0;
  for (double dt : {1e-3, 5e-4}) {
    const auto floors = floor_contacts("course", dt, 3.0);
    ASSERT_GE(floors.size(), 5u);
    for (int k = 1; k <= 5; ++k) {
      const ContactEvent& c = floors[size_t(k - 1)];
      const double t_err = c.t - impact_time(k);
      const double expected = std::pow(e, 2 * k) * g * h;
      const double e_err = (vertical_energy(c.after) - expected) / expected;
      std::printf("dt=%g impact %d: t error %.3g s, energy error %.3g\n", dt, k, t_err, e_err);
      EXPECT_GE(t_err, 0) << "course contacts can only be late";
      EXPECT_LE(t_err, time_bound[k - 1]) << k;
      EXPECT_GT(e_err, 0) << "the bounce happens below the floor: energy is gained";
      EXPECT_LE(e_err, energy_bound[k - 1]) << k;
      last_error[run] = t_err;
    }
    ++run;
  }
  EXPECT_LT(last_error[1], last_error[0]);
}

// `run --contacts FILE` writes the documented CSV.
TEST(BouncingBall, CliWritesContactsCsv) {
  const std::string dir = ::testing::TempDir();
  const std::string cmd = std::string(SOLVERLAB_BINARY) +
                          " run bouncing-ball --solver rk4 --dt 1e-3 --t-end 2 --set contact=event"
                          " --force --out " + dir + "ball.csv --contacts " + dir + "contacts.csv";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir + "contacts.csv");
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "t,kind,x,y,vx,vy");
  ASSERT_TRUE(std::getline(in, row));
  EXPECT_EQ(row.substr(row.find(',') + 1, 6), "floor,");
  EXPECT_NEAR(std::stod(row), impact_time(1), 1e-6);
}

}  // namespace
}  // namespace solverlab
