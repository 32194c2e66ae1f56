// Physics checked independently of each scene's f: every expected value here comes from a
// closed form of textbook mechanics written in this file, never from the scene's own f,
// exact solution or Jacobian, so a mistake a scene makes consistently (one rope spring 1 %
// stiffer in its force, energy and Jacobian alike) still fails. At least one test per scene.
// Runs use rk4 at steps where its error (~(omega dt)^4 omega t / 120) is far below the
// tolerances, which are in turn far below what a 1 % change of any physical constant moves.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

constexpr double pi = std::numbers::pi;

std::string setting(const std::string& name, double value) {
  return name + "=" + format_number(value);
}

// An rk4 run to t_end; `observe` sees every step.
State run_rk4(const Problem& p, double dt, double t_end, const Observer& observe = {}) {
  auto solver = make_solver("rk4");
  RunOptions o;
  o.dt = dt;
  o.t_end = t_end;
  const RunResult r = simulate(p, *solver, o, observe);
  EXPECT_FALSE(r.failed) << r.failure;
  return r.final_state;
}

// x'' = -w^2 x: x = x0 cos wt + (v0/w) sin wt.
TEST(Physics, HarmonicFollowsItsClosedForm) {
  const double w = 2.3, x0 = 0.4, v0 = -1.1, t = 2.5;
  auto p = make_problem("harmonic", {setting("omega", w), setting("x0", x0), setting("v0", v0)});
  const State s = run_rk4(*p, 1e-3, t);
  EXPECT_NEAR(s[0], x0 * std::cos(w * t) + v0 / w * std::sin(w * t), 1e-10);
  EXPECT_NEAR(s[1], -x0 * w * std::sin(w * t) + v0 * std::cos(w * t), 1e-10);
}

// y' = lambda y: y = y0 e^(lambda t), a decaying rotation in the complex plane.
TEST(Physics, DahlquistFollowsTheExponential) {
  const std::complex<double> lambda(-0.5, 2.0);
  const double y0 = 1.5, t = 2;
  auto p = make_problem("dahlquist", {setting("lambda_re", lambda.real()),
                                      setting("lambda_im", lambda.imag()), setting("y0", y0)});
  const State s = run_rk4(*p, 1e-3, t);
  const std::complex<double> y = y0 * std::exp(lambda * t);
  EXPECT_NEAR(s[0], y.real(), 1e-10);
  EXPECT_NEAR(s[1], y.imag(), 1e-10);
}

// x'' + w^2 x = A cos(W t): the free oscillation plus the forced response B cos(W t),
// B = A/(w^2 - W^2), matched to x(0) = x0, v(0) = v0. And the work-energy theorem: the
// scene's energy changes by the work of the forcing, the integral of A cos(W t) v dt.
struct Forcing {
  double w, A, W, x0, v0;
  double x(double t) const {
    const double B = A / (w * w - W * W);
    return (x0 - B) * std::cos(w * t) + v0 / w * std::sin(w * t) + B * std::cos(W * t);
  }
  double v(double t) const {
    const double B = A / (w * w - W * W);
    return -(x0 - B) * w * std::sin(w * t) + v0 * std::cos(w * t) - B * W * std::sin(W * t);
  }
  double power(double t) const { return A * std::cos(W * t) * v(t); }
};

TEST(Physics, ForcedOscillatorFollowsItsClosedFormAndTheWorkDone) {
  // The defaults, and a variant driven below its natural frequency from a moving start.
  for (const Forcing& c : {Forcing{1, 0.5, 1.7, 1, 0}, Forcing{1.3, 0.8, 0.6, -0.2, 0.5}}) {
    auto p = make_problem("forced-oscillator",
                          {setting("omega", c.w), setting("amplitude", c.A),
                           setting("forcing_omega", c.W), setting("x0", c.x0),
                           setting("v0", c.v0)});
    const double t = 7;
    const State s = run_rk4(*p, 1e-3, t);
    EXPECT_NEAR(s[0], c.x(t), 1e-10) << "omega=" << c.w;
    EXPECT_NEAR(s[1], c.v(t), 1e-10) << "omega=" << c.w;
    // Simpson's rule, h = 1e-3: error ~ t h^4 max|P''''| / 180, ~1e-12 here.
    const int n = 7000;
    const double h = t / n;
    double work = c.power(0) + c.power(t);
    for (int i = 1; i < n; ++i) work += (i % 2 ? 4 : 2) * c.power(i * h);
    work *= h / 3;
    EXPECT_GT(std::abs(work), 0.1) << "the forcing must do real work for this to test anything";
    EXPECT_NEAR(p->energy(s) - p->energy(p->initial_state()), work, 1e-9) << "omega=" << c.w;
  }
}

// Kepler's third law, T = 2 pi sqrt(a^3/(G M)), with the scene's semi-major axis a = 1:
// after T the moon is back at pericentre with its starting velocity (a wrong force
// constant or starting speed changes a or T, and the orbit misses its start by ~v dT).
TEST(Physics, KeplerOrbitClosesAfterThePeriodOfKeplersThirdLaw) {
  const double mu = 2.5, e = 0.6, a = 1, period = 2 * pi * std::sqrt(a * a * a / mu);
  auto p = make_problem("kepler", {setting("mu", mu), setting("eccentricity", e)});
  const int steps = 40000;
  const State s = run_rk4(*p, period / steps, period);
  EXPECT_LE((s - p->initial_state()).lpNorm<Eigen::Infinity>(), 1e-8) << s.transpose();
  EXPECT_NEAR(s[0], a * (1 - e), 1e-8) << "pericentre distance a (1 - e)";
}

// The spring pendulum's two small-oscillation modes about the hanging equilibrium, whose
// length is l = L0 + m g/k (the spring carries the bob's weight): bouncing along the
// vertical at sqrt(k/m) (exact for any amplitude: a linear spring on a straight line), and
// swinging at sqrt(g/l) (amplitude theta0 = 1e-3: the period's theta0^2/16 correction and
// the coupling to the stretch are ~1e-6 of the amplitude over these few periods).
struct SpringPendulumSettings {
  double m = 1.5, k = 60, L0 = 0.8, g = 9.81;
  std::vector<std::string> with(double theta0, double stretch0) const {
    return {setting("mass", m),    setting("stiffness", k),    setting("rest_length", L0),
            setting("gravity", g), setting("theta0", theta0), setting("stretch0", stretch0)};
  }
};

TEST(Physics, SpringPendulumBouncesAtSqrtKOverM) {
  const SpringPendulumSettings c;
  const double l = c.L0 + c.m * c.g / c.k, delta = 0.02, w = std::sqrt(c.k / c.m);
  auto p = make_problem("spring-pendulum", c.with(0, l - c.L0 + delta));
  double worst = 0;
  run_rk4(*p, 1e-3, 5, [&](long, double t, const State& s) {
    worst = std::max({worst, std::abs(s[0]), std::abs(s[1] + l + delta * std::cos(w * t))});
  });
  EXPECT_LE(worst, 1e-6 * delta);  // rk4: ~4e-10 delta; k or m 1 % off: ~0.16 delta
}

TEST(Physics, SpringPendulumSwingsAtSqrtGOverL) {
  const SpringPendulumSettings c;
  const double l = c.L0 + c.m * c.g / c.k, theta0 = 1e-3, w = std::sqrt(c.g / l);
  auto p = make_problem("spring-pendulum", c.with(theta0, l - c.L0));
  double worst = 0;
  run_rk4(*p, 1e-3, 8, [&](long, double t, const State& s) {  // ~3 swings
    worst = std::max(worst, std::abs(s[0] - l * theta0 * std::cos(w * t)));
  });
  EXPECT_LE(worst, 1e-4 * l * theta0);  // g or l 1 % off: ~0.1 of the amplitude
}

// Rope chain at rest, hanging straight down from its pin: spring j (j = 1 at the pin)
// carries the weight of the masses below it, (n - j + 1) m g, so it is stretched by that
// over its stiffness k = n K; with segment rest length l0 = L/n and particle mass m = M/n.
struct Rope {
  int n;
  double L = 1, M = 1, K = 100, g = 9.81;
  double l0() const { return L / n; }
  double m() const { return M / n; }
  double k() const { return n * K; }
  double tension(int j) const { return (n - j + 1) * m() * g; }  // spring j = 1..n
  std::vector<std::string> settings() const {
    return {setting("masses", n), setting("length", L), setting("total_mass", M),
            setting("stiffness", K), setting("gravity", g)};
  }
  // s = [x1, y1, ..., xn, yn, velocities 0].
  State equilibrium() const {
    State s = State::Zero(4 * n);
    double y = 0;
    for (int j = 1; j <= n; ++j) {
      y -= l0() + tension(j) / k();
      s[2 * (j - 1) + 1] = y;
    }
    return s;
  }
};

TEST(Physics, RopeChainIsAtRestInItsStaticEquilibrium) {
  for (const Rope& rope : {Rope{5}, Rope{20}, Rope{7, 1.3, 0.4, 37, 3.7}}) {
    auto p = make_problem("rope-chain", rope.settings());
    const State s = rope.equilibrium();
    State sdot(p->dim());
    p->f(0, s, sdot);
    // Round-off in the tensions is ~1e-16 k L / m; a 1 % error in one spring leaves
    // 1 % of the weight it carries unbalanced, an acceleration ~1e-2 g.
    EXPECT_LE(sdot.lpNorm<Eigen::Infinity>(), 1e-9 * rope.g) << "masses=" << rope.n;
  }
}

// Small oscillations of the two-mass rope about that equilibrium. Along the rope, masses m
// on springs k fixed at the top and free at the bottom: w^2 = (k/m)(3 -+ sqrt 5)/2. Across
// it, a sideways offset u of a spring end turns its tension T toward the axis by u/d, so each
// spring acts as a string of stiffness T/d (d its stretched length): with a = T1/(m d1),
// b = T2/(m d2), w^2 are the eigenvalues of [[a + b, -b], [-b, b]]. The two directions
// decouple at linear order. The modes are measured as eigenvalues of the linearisation of
// the scene's accelerations (central differences).
TEST(Physics, TwoMassRopeOscillatesAtTheChainFrequencies) {
  const Rope rope{2};
  const double km = rope.k() / rope.m();
  const double d1 = rope.l0() + rope.tension(1) / rope.k();
  const double d2 = rope.l0() + rope.tension(2) / rope.k();
  const double a = rope.tension(1) / (rope.m() * d1), b = rope.tension(2) / (rope.m() * d2);
  const double trace = a + 2 * b, root = std::sqrt(trace * trace - 4 * a * b);
  std::vector<double> expected = {km * (3 - std::sqrt(5.0)) / 2, km * (3 + std::sqrt(5.0)) / 2,
                                  (trace - root) / 2, (trace + root) / 2};

  auto p = make_problem("rope-chain", rope.settings());
  const State s = rope.equilibrium();
  Eigen::MatrixXd stiffness(4, 4);  // -da/dq
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6;
    State sp = s, sm = s, fp(8), fm(8);
    sp[j] += h, sm[j] -= h;
    p->f(0, sp, fp);
    p->f(0, sm, fm);
    stiffness.col(j) = -(fp.tail(4) - fm.tail(4)) / (2 * h);
  }
  const Eigen::MatrixXd symmetric = (stiffness + stiffness.transpose()) / 2;  // FD noise only
  EXPECT_LE((stiffness - symmetric).lpNorm<Eigen::Infinity>(), 1e-6 * km);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(symmetric);
  std::vector<double> measured(modes.eigenvalues().data(), modes.eigenvalues().data() + 4);
  std::sort(expected.begin(), expected.end());
  std::sort(measured.begin(), measured.end());
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(std::sqrt(measured[i]), std::sqrt(expected[i]), 1e-6 * std::sqrt(expected[i]))
        << "mode " << i << " (rad/s)";
}

// Dropped from rest at height h, the ball first reaches the floor after sqrt(2 h/g).
// rk4 is exact on a parabola and contact=event bisects the step to 1e-14.
TEST(Physics, BouncingBallFallsForSqrtTwoHOverG) {
  const double h = 2.5, g = 3.7;
  auto p = make_problem("bouncing-ball",
                        {setting("height", h), setting("gravity", g), "vx0=0", "contact=event"});
  auto solver = make_solver("rk4");
  RunOptions o;
  o.dt = 1e-3;
  o.t_end = 1.5;
  const RunResult r = simulate(*p, *solver, o);
  ASSERT_FALSE(r.contacts.empty());
  EXPECT_EQ(r.contacts.front().kind, "floor");
  EXPECT_NEAR(r.contacts.front().t, std::sqrt(2 * h / g), 1e-9);
}

}  // namespace
}  // namespace solverlab
