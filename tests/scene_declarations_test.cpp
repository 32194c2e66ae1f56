// How the suite runs each scene is declared (experiments/suite_use.h, one file per scene in
// experiments/scene_uses/): every registered scene's declarations are complete for its class
// and valid for its parameters; no experiment or report names a scene; and a scene registered
// with its problem entry and its uses (the README's planar pendulum, examples/planar_pendulum/)
// reaches every experiment its declarations fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "experiments/scene_uses.h"
#include "experiments/suite.h"
#include "problems/registry.h"
#include "tests/source_scan.h"

namespace solverlab {
ProblemEntry planar_pendulum_problem();  // examples/planar_pendulum/planar_pendulum.cpp
SceneUses planar_pendulum_uses();        // examples/planar_pendulum/planar_pendulum_uses.cpp

namespace {

// Registered by another test of this process already, or compiled in (the README's walk,
// scripts/example_scene_walk.sh, copies it into problems/ and lists it): registered once.
void register_pendulum_once() {
  if (std::none_of(problem_registry().begin(), problem_registry().end(),
                   [](const auto& e) { return e.name == "planar-pendulum"; })) {
    register_problem(planar_pendulum_problem());
    register_suite_uses(planar_pendulum_uses());
  }
}

TEST(SceneDeclarations, EveryRegisteredSceneDeclaresWhatItsClassNeeds) {
  for (const auto& entry : problem_registry()) {
    SCOPED_TRACE(entry.name);
    ASSERT_FALSE(suite_uses(entry.name).empty()) << "declares no suite use: no experiment runs it";
    for (const auto& use : suite_uses(entry.name)) {
      const auto missing = missing_declarations(use);
      std::string words;
      for (const auto& m : missing) words += " " + m;
      EXPECT_TRUE(missing.empty()) << scene_class_name(use.scene_class) << " scene misses:" << words;
      const auto p = make_problem(entry.name, use.settings);  // the settings are valid
      for (const auto* sweep : {&use.convergence, &use.work_precision})
        if (*sweep) {
          EXPECT_GT((*sweep)->horizon.in_time(*p), 0);  // throws on periods without a period
          EXPECT_GT((*sweep)->dt_min, 0);
          EXPECT_LT((*sweep)->dt_min, (*sweep)->dt_max);
          EXPECT_LT((*sweep)->dt_max, (*sweep)->horizon.in_time(*p));
        }
      if (use.energy) {
        EXPECT_TRUE(p->has_energy());
        EXPECT_LT(use.energy->dt.in_time(*p), use.energy->quick.in_time(*p));
        EXPECT_LE(use.energy->quick.in_time(*p), use.energy->full.in_time(*p));
      }
      if (use.portrait) {
        EXPECT_NE(use.portrait->a, use.portrait->b);
        EXPECT_LT(use.portrait->dt.in_time(*p), use.portrait->quick.in_time(*p));
        if (!use.portrait->coordinates) {
          EXPECT_GE(p->dim(), 2);
        }
      }
      if (use.snapshots) {
        EXPECT_GT(p->position_count(), 0);
        EXPECT_EQ(p->position_count() % 2, 0) << "snapshots draw positions as (x, y) pairs";
        const double per_instant = use.snapshots->spacing / use.snapshots->dt.in_time(*p);
        EXPECT_NEAR(per_instant, std::round(per_instant), 1e-9) << "an instant falls between steps";
      }
      if (use.stability)
        for (const auto& config : use.stability->full) {
          std::vector<std::string> settings = use.settings;
          settings.insert(settings.end(), config.begin(), config.end());
          const auto q = make_problem(entry.name, settings);
          if (use.scene_class == SceneClass::test_equation) {
            EXPECT_TRUE(q->test_eigenvalue());
          }
        }
    }
  }
}

// The decision flips: a conservative scene without a long run lacks what the energy
// experiment needs, and the same declarations as a smooth scene are complete.
TEST(SceneDeclarations, AMissingDeclarationIsNamedAndTheClassDecidesWhich) {
  SuiteUse use{.scene_class = SceneClass::conservative, .purpose = "a test",
               .convergence = StepSweep{.horizon = {.time = 1}, .dt_min = 1e-3, .dt_max = 0.1},
               .work_precision = StepSweep{.horizon = {.time = 1}, .dt_min = 1e-3, .dt_max = 0.1},
               .portrait = Portrait{.a = "x", .b = "v"}};
  EXPECT_EQ(missing_declarations(use), std::vector<std::string>{"energy"});
  use.scene_class = SceneClass::smooth;
  EXPECT_TRUE(missing_declarations(use).empty());
  use.scene_class = SceneClass::stiff;
  EXPECT_EQ(missing_declarations(use), std::vector<std::string>{"stability"});
  use.purpose.clear();
  EXPECT_EQ(missing_declarations(use).front(), "purpose");
}

// Spans and steps in periods are multiples of the scene's own period: harmonic's is 2 pi/omega.
TEST(SceneDeclarations, SpansAndStepsCountTheScenesPeriods) {
  const auto harmonic = make_problem("harmonic", {"omega=2"});
  EXPECT_NEAR((Span{.periods = 3}).in_time(*harmonic), 3 * 2 * std::numbers::pi / 2, 1e-14);
  EXPECT_NEAR((Step{.per_period = 400}).in_time(*harmonic), 2 * std::numbers::pi / 2 / 400, 1e-16);
  EXPECT_EQ((Span{.time = 5}).in_time(*harmonic), 5);
  EXPECT_EQ((Span{.periods = 50}).text(*harmonic), "50 periods");
  EXPECT_EQ((Step{.time = 0.01}).text(*make_problem("spring-pendulum")), "0.01 s");
  EXPECT_THROW((Span{.periods = 1}).in_time(*make_problem("rope-chain")), std::logic_error);  // no period
}

TEST(SceneDeclarations, NoSceneNameIsAStringLiteralOfTheExperimentsOrReports) {
  std::vector<std::string> names;
  for (const auto& e : problem_registry()) names.push_back(e.name);
  // One exception, listed so that it cannot grow unseen: the stability-region measurement,
  // which is defined on Dahlquist's test equation (one step on y' = z y, z = h lambda, set
  // through its parameters). The course demonstrations (bounces, verlet-start, backwind
  // iterations, phase error, animations) take their scenes from declarations
  // (experiments/suite_use.h), and a picture finds an anchor or a floor through the Problem.
  // And `solverlab check`'s battery (solver_check.cpp with its step-matrix and free-chain
  // measurements, step_map.cpp, momentum_drift.cpp): the checks a solver is held to are
  // defined on fixed test scenes (the oscillator's step matrix, Dahlquist's equation, the
  // free spinning chain), as the tests that hold the built-in solvers to them are; the card
  // `check --out` draws from them (check_card_tables.cpp, check_card.cpp) says so.
  const std::string found = names_in_experiments_and_reports(
      names, {"experiments/metrics/stability_functions.cpp", "experiments/metrics/solver_check.cpp",
              "experiments/metrics/step_map.cpp", "experiments/metrics/momentum_drift.cpp",
              "experiments/metrics/check_card_tables.cpp", "reports/check_card.cpp"});
  EXPECT_EQ(found, "") << "scene names in experiments/ or reports/ (declare it in the scene instead):" << found;
}

// The README's worked example: one entry, no other edit, and it is in every experiment its
// class fits, and in none it does not.
TEST(SceneDeclarations, ARegisteredSceneReachesEveryExperimentItsDeclarationsFit) {
  register_pendulum_once();
  std::map<std::string, int> cases;  // experiment -> cases on the pendulum
  for (const auto& listed : list_cases(SuiteConfig{.quick = true}, {}))
    if (listed.item.id.find("planar-pendulum") != std::string::npos) ++cases[listed.experiment->name];
  for (const char* fits : {"convergence", "work-precision", "energy", "trajectories"})
    EXPECT_GT(cases[fits], 5) << fits;
  for (const char* does_not : {"stability", "bounces"}) EXPECT_EQ(cases[does_not], 0) << does_not;
}

// What the pendulum's runs show is physics, not the declarations: velocity Verlet keeps the
// energy of a conservative scene bounded (symplectic) and Euler's grows (its step multiplies
// a small oscillation's energy by 1 + (w h)^2).
TEST(SceneDeclarations, TheRegisteredPendulumsEnergyRunsShowBoundedAndGrowingEnergy) {
  register_pendulum_once();
  std::map<std::string, std::string> energy_class;
  for (const auto& listed : list_cases(SuiteConfig{.quick = true}, {"energy"})) {
    const auto& id = listed.item.id;
    if (id != "energy/planar-pendulum/velocity-verlet" && id != "energy/planar-pendulum/euler") continue;
    const CsvTable table{"energy", listed.item.header, listed.item.run()};
    energy_class[id.substr(id.rfind('/') + 1)] = table.record(table.rows.back()).text("energy_class");
  }
  EXPECT_EQ(energy_class["velocity-verlet"], "BOUNDED");
  EXPECT_EQ(energy_class["euler"], "GAIN");
}

// The pendulum's period against theory: small swings 2 pi sqrt(L/g), and a measured swing
// (time between the first two crossings of theta = 0 downward, by rk4 at a fine step).
TEST(SceneDeclarations, ThePendulumsPeriodIsThePhysicalOne) {
  const auto entry = planar_pendulum_problem();
  Parameters small = entry.parameters();
  small.set_all({"theta0=1e-4"}, "planar-pendulum");
  EXPECT_NEAR(entry.make(small)->period()->value, 2 * std::numbers::pi * std::sqrt(1 / 9.81), 1e-8);
  Parameters wide = entry.parameters();
  const auto p = entry.make(wide);
  // Integrate by rk4 and time the crossings of theta = 0 going negative (linear interpolation).
  State s = p->initial_state(), k1(2), k2(2), k3(2), k4(2), y(2);
  const double h = 1e-4;
  std::vector<double> crossings;
  for (double t = 0; crossings.size() < 2 && t < 10; t += h) {
    p->f(t, s, k1), y = s + h / 2 * k1, p->f(t, y, k2), y = s + h / 2 * k2, p->f(t, y, k3), y = s + h * k3;
    p->f(t, y, k4);
    const State next = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (s[0] > 0 && next[0] <= 0) crossings.push_back(t + h * s[0] / (s[0] - next[0]));
    s = next;
  }
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_NEAR(crossings[1] - crossings[0], p->period()->value, 1e-6);
}

// A scene's anchor and contact planes are physics, not drawing: the spring pendulum's force
// (no gravity) lies along the line from its anchor to the bob, and the ball's constraint
// reflects a state past each declared plane that moves out through it, and leaves the same
// state alone when it moves back in.
TEST(SceneDeclarations, AnchorsAndContactPlanesAreWhereTheForcesAndTheBouncesAre) {
  const auto pendulum = make_problem("spring-pendulum", {"gravity=0"});
  const auto anchor = pendulum->anchor();
  ASSERT_TRUE(anchor);
  for (const auto& [x, y] : {std::pair{0.3, -0.4}, std::pair{-1.2, 0.5}}) {
    State q(2), v = State::Zero(2), a(2);
    q << x, y;
    pendulum->acceleration(0, q, v, a);
    EXPECT_GT(a.norm(), 0);
    EXPECT_NEAR(a[0] * (y - anchor->y) - a[1] * (x - anchor->x), 0, 1e-12) << x << ", " << y;
  }
  EXPECT_FALSE(make_problem("rope-chain", {"pinned=false", "masses=2"})->anchor());
  EXPECT_TRUE(make_problem("rope-chain")->anchor());

  const auto ball = make_problem("bouncing-ball");
  const auto planes = ball->contact_planes();
  ASSERT_EQ(planes.size(), 3u);
  for (const auto& plane : planes) {
    SCOPED_TRACE(plane.kind);
    // 1 mm past the plane, 1 m above the floor along the plane where it is a wall.
    const double px = plane.point.x - 1e-3 * plane.normal.x;
    const double py = plane.point.y - 1e-3 * plane.normal.y + (plane.normal.x != 0 ? 1.0 : 0.0);
    for (const double sign : {-1.0, 1.0}) {  // moving out through the plane, then back in
      State s(4);
      s << px, py, sign * plane.normal.x, sign * plane.normal.y;
      const bool changed = ball->do_constraints(0, s, nullptr);
      EXPECT_EQ(changed, sign < 0);
      EXPECT_GT(s[2] * plane.normal.x + s[3] * plane.normal.y, 0);  // moving in afterwards
    }
  }
}

// The README shows the example file as it is, so that what a reader copies is what is tested.
TEST(SceneDeclarations, TheReadmeShowsThePendulumFileAsItIs) {
  const std::string root = SOLVERLAB_SOURCE_DIR;
  const std::string readme = read_text(root + "/README.md");
  const std::string file = read_text(root + "/examples/planar_pendulum/planar_pendulum.cpp");
  ASSERT_GT(file.size(), 1000u);
  EXPECT_NE(readme.find("```cpp\n" + file + "```"), std::string::npos)
      << "README.md's planar pendulum differs from examples/planar_pendulum/planar_pendulum.cpp";
  const std::string uses = read_text(root + "/examples/planar_pendulum/planar_pendulum_uses.cpp");
  ASSERT_GT(uses.size(), 500u);
  EXPECT_NE(readme.find("```cpp\n" + uses + "```"), std::string::npos)
      << "README.md's planar pendulum uses differ from examples/planar_pendulum/planar_pendulum_uses.cpp";
}

}  // namespace
}  // namespace solverlab
