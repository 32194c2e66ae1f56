// The stiff class's rope (problems/rope_chain.cpp, the "stiff" preset) is stiff: the ratio of
// its fastest to its slowest mode, from the eigenvalues of the chain's Jacobian at its hanging
// equilibrium, is at least 1e4. The equilibrium is worked out here: spring j (j = 0 from the
// anchor) carries the n - j masses below it, tension T_j = (n - j) m g, so it is stretched to
// l0 + T_j/k and the chain hangs straight down, at rest.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "experiments/scene_uses.h"
#include "problems/registry.h"

namespace solverlab {
namespace {

std::vector<std::string> stiff_settings() {
  for (const auto& entry : problem_registry())
    if (entry.name == "rope-chain")
      for (const auto& use : suite_uses(entry.name))
        if (use.scene_class == SceneClass::stiff) return use.settings;
  return {};
}

struct Modes {
  double fastest = 0, slowest = INFINITY;
};

Modes modes_at_rest(const std::vector<std::string>& settings) {
  auto p = make_problem("rope-chain", settings);
  const Parameters& q = p->parameters();
  const int n = int(q.get_integer("masses"));
  const double m = q.get("total_mass") / n, k = n * q.get("stiffness"), l0 = q.get("length") / n, g = q.get("gravity");
  State s = State::Zero(4 * n);
  double y = 0;
  for (int j = 0; j < n; ++j) {
    y -= l0 + (n - j) * m * g / k;
    s[2 * j + 1] = y;
  }
  State sdot(4 * n);
  p->f(0, s, sdot);
  // At rest to rounding: k (d - l0) with k = n K ~ 1e8 rounds to ~eps k l0 per spring.
  EXPECT_LT(sdot.lpNorm<Eigen::Infinity>(), 1e-6 * g) << "not at rest";
  Eigen::MatrixXd J;
  p->jacobian(0, s, J);
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(J).eigenvalues();
  Modes out;
  for (const auto& l : lambda) out.fastest = std::max(out.fastest, std::abs(l));
  for (const auto& l : lambda)
    if (std::abs(l) > 1e-9 * out.fastest) out.slowest = std::min(out.slowest, std::abs(l));
  return out;
}

TEST(StiffRope, ItsFastestModeIsAtLeast1e4TimesItsSlowest) {
  const auto settings = stiff_settings();
  ASSERT_FALSE(settings.empty());
  const Modes m = modes_at_rest(settings);
  EXPECT_GE(m.fastest / m.slowest, 1e4);
  // The slowest is the swing of a hanging chain, near the continuous chain's 1.2025 sqrt(g/L)
  // (the first zero of J0, 2.405, over 2: Rayleigh, Theory of Sound, sec. 143).
  EXPECT_NEAR(m.slowest, 1.2025 * std::sqrt(9.81), 0.1 * 1.2025 * std::sqrt(9.81));
}

// The flip: the previous stiff preset, K = 1e4 undamped, is not: 1990 rad/s over 3.8.
TEST(StiffRope, TheUndampedK1e4ChainIsNotStiffByThisMeasure) {
  const Modes m = modes_at_rest({"masses=10", "stiffness=1e4"});
  EXPECT_LT(m.fastest / m.slowest, 1e3);
}

}  // namespace
}  // namespace solverlab
