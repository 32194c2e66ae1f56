// rope-chain pinned=false (the free chain) and spin: its forces are internal pairs, so on
// any state the accelerations sum to zero (gravity 0) or to -M g (with gravity) and exert
// no torque about the centre of mass; the spin's start has P0 = 0 and
// L0 = m spin l0^2 n (n^2 - 1)/12; the invariants are those sums; the highest frequency is
// the free-free chain's; the Jacobian is f's derivative; bad combinations are usage errors.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "problems/registry.h"
#include "support/errors.h"

namespace solverlab {
namespace {

// A state near the straight chain: positions off by up to 0.1 l0, velocities up to 1.
State scrambled(const Problem& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  State s = p.initial_state();
  const int n = p.position_count();
  for (int i = 0; i < n; ++i) s[i] += 0.1 / (n / 2) * u(rng), s[n + i] = u(rng);
  return s;
}

TEST(FreeRopeChain, ForcesAreInternalPairs) {
  for (double g : {0.0, 9.81}) {
    const int n = 7;
    const double M = 2.5;
    auto p = make_problem("rope-chain", {"pinned=false", "masses=7", "total_mass=2.5", "stiffness=300",
                                         "damping=0.2", "gravity=" + std::to_string(g)});
    for (unsigned seed : {1u, 2u, 3u}) {
      const State s = scrambled(*p, seed);
      State sdot(p->dim());
      p->f(0, s, sdot);
      const double m = M / n;
      double fx = 0, fy = 0, torque = 0, rx = 0, ry = 0, scale = 0;
      for (int i = 0; i < n; ++i) rx += s[2 * i] / n, ry += s[2 * i + 1] / n;
      for (int i = 0; i < n; ++i) {
        const double ax = sdot[2 * n + 2 * i], ay = sdot[2 * n + 2 * i + 1];
        fx += m * ax, fy += m * ay, scale += m * std::hypot(ax, ay);
        torque += m * ((s[2 * i] - rx) * ay - (s[2 * i + 1] - ry) * ax);
      }
      EXPECT_NEAR(fx, 0, 1e-13 * scale) << "g=" << g;
      EXPECT_NEAR(fy, -M * g, 1e-13 * scale) << "g=" << g;
      EXPECT_NEAR(torque, 0, 1e-13 * scale) << "g=" << g;  // central pair forces, uniform gravity
      for (int i = 0; i < 2 * n; ++i) EXPECT_EQ(sdot[i], s[2 * n + i]);  // q' = v: nothing pinned
    }
  }
}

TEST(FreeRopeChain, SpinStartsTurningAboutTheCentreOfMass) {
  const int n = 6;
  const double L = 1.5, M = 3, spin = 0.7, l0 = L / n, m = M / n;
  auto p = make_problem("rope-chain", {"pinned=false", "gravity=0", "masses=6", "length=1.5", "total_mass=3",
                                       "spin=0.7"});
  ASSERT_EQ(p->invariant_names(), (std::vector<std::string>{"momentum_x", "momentum_y", "angular_momentum_cm"}));
  const State s = p->initial_state();
  for (int i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(s[2 * i], (i + 1) * l0);
    EXPECT_EQ(s[2 * n + 2 * i], 0.0);
    EXPECT_NEAR(s[2 * n + 2 * i + 1], spin * ((i + 1) * l0 - (n + 1) * l0 / 2), 1e-15);
  }
  EXPECT_NEAR(p->invariant(0, s), 0, 1e-15);
  EXPECT_NEAR(p->invariant(1, s), 0, 1e-15);
  EXPECT_NEAR(p->invariant(2, s), m * spin * l0 * l0 * n * (n * n - 1) / 12.0, 1e-14);
  // With gravity the vertical momentum is no invariant (it changes by -M g per unit time).
  auto falling = make_problem("rope-chain", {"pinned=false", "masses=3"});
  EXPECT_EQ(falling->invariant_names(), (std::vector<std::string>{"momentum_x", "angular_momentum_cm"}));
  EXPECT_TRUE(make_problem("rope-chain", {})->invariant_names().empty());  // pinned: external anchor force
}

// The invariants on an arbitrary state: P = m sum v, L = m sum (q - R) x (v - V).
TEST(FreeRopeChain, InvariantsAreTheMomenta) {
  const int n = 4;
  auto p = make_problem("rope-chain", {"pinned=false", "gravity=0", "masses=4", "total_mass=2"});
  const State s = scrambled(*p, 9);
  const double m = 2.0 / n;
  double px = 0, py = 0, rx = 0, ry = 0;
  for (int i = 0; i < n; ++i) px += m * s[2 * n + 2 * i], py += m * s[2 * n + 2 * i + 1];
  for (int i = 0; i < n; ++i) rx += s[2 * i] / n, ry += s[2 * i + 1] / n;
  double l = 0;
  for (int i = 0; i < n; ++i)
    l += m * ((s[2 * i] - rx) * (s[2 * n + 2 * i + 1] - py / 2) - (s[2 * i + 1] - ry) * (s[2 * n + 2 * i] - px / 2));
  EXPECT_NEAR(p->invariant(0, s), px, 1e-14);
  EXPECT_NEAR(p->invariant(1, s), py, 1e-14);
  EXPECT_NEAR(p->invariant(2, s), l, 1e-14);  // V = P / M, M = 2
}

// Free-free chain of n masses and n - 1 springs at rest length: omega_j =
// 2 sqrt(k/m) sin(j pi/(2n)), j = 0..n-1, with k = n K, m = M/n.
TEST(FreeRopeChain, HighestFrequencyIsTheFreeFreeChains) {
  for (int n : {2, 5, 12}) {
    auto p = make_problem("rope-chain", {"pinned=false", "masses=" + std::to_string(n), "stiffness=300"});
    const double theory = 2 * std::sqrt(n * 300.0 / (1.0 / n)) * std::sin((n - 1) * M_PI / (2 * n));
    EXPECT_NEAR(p->highest_frequency(), theory, 1e-12 * theory) << n;
    Eigen::MatrixXd J;
    p->jacobian(0, p->initial_state(), J);  // straight, at rest length: only longitudinal modes ring
    EXPECT_NEAR(J.eigenvalues().cwiseAbs().maxCoeff(), theory, 1e-8 * theory) << n;
  }
}

TEST(FreeRopeChain, JacobianIsTheDerivativeOfF) {
  auto p = make_problem("rope-chain", {"pinned=false", "masses=4", "damping=0.3", "stiffness=50"});
  const State s = scrambled(*p, 5);
  Eigen::MatrixXd J;
  p->jacobian(0, s, J);
  for (int j = 0; j < s.size(); ++j) {
    const double h = 1e-6;
    State sp = s, sm = s, fp(s.size()), fm(s.size());
    sp[j] += h, sm[j] -= h;
    p->f(0, sp, fp);
    p->f(0, sm, fm);
    const State column = (fp - fm) / (2 * h);
    EXPECT_LE((J.col(j) - column).lpNorm<Eigen::Infinity>(), 1e-5 * (1 + column.lpNorm<Eigen::Infinity>())) << j;
  }
}

// The energy without the anchor spring: kinetic plus the n - 1 springs', conserved by f.
TEST(FreeRopeChain, EnergyIsConservedByF) {
  auto p = make_problem("rope-chain", {"pinned=false", "masses=5", "stiffness=80", "spin=2"});
  const State s = scrambled(*p, 3);
  State sdot(p->dim());
  p->f(0, s, sdot);
  double rate = 0;
  for (int j = 0; j < s.size(); ++j) {
    const double h = 1e-6;
    State sp = s, sm = s;
    sp[j] += h, sm[j] -= h;
    rate += (p->energy(sp) - p->energy(sm)) / (2 * h) * sdot[j];
  }
  EXPECT_NEAR(rate, 0, 1e-6 * sdot.norm());
  // At the start every spring is at rest length: E0 = kinetic = sum m v^2/2.
  const State s0 = p->initial_state();
  EXPECT_NEAR(p->energy(s0), 0.5 * (1.0 / 5) * s0.tail(10).squaredNorm(), 1e-14);
}

TEST(FreeRopeChain, BadCombinationsAreUsageErrors) {
  EXPECT_THROW(make_problem("rope-chain", {"pinned=false", "pin_both_ends=true"}), UsageError);
  EXPECT_THROW(make_problem("rope-chain", {"pinned=false", "masses=1"}), UsageError);
  EXPECT_THROW(make_problem("rope-chain", {"spin=1"}), UsageError);  // spin needs the free chain
}

}  // namespace
}  // namespace solverlab
