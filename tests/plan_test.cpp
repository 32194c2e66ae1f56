// Plans (`solverlab suite --plan FILE.json`, experiments/plan.h) run as a user runs them: a
// plan file at a relative path, a relative --out, from a scratch working folder. The value
// checks compare with theory, not with earlier output: on harmonic (omega = 1, x0 = 1,
// v0 = 0, E_scale = E0 = 1/2) explicit Euler multiplies the energy by exactly 1 + h^2 a
// step, so after N steps the relative error is (1 + h^2)^N - 1; velocity Verlet conserves
// v^2 + (1 - h^2/4) x^2, so |E - E0|/E0 = (1 - x^2) h^2/4 <= h^2/4 (reached near x = 0);
// rk4's fitted order on kepler is 4. Bad plans: exit 2, one line naming the file, the key
// path and the valid choices, and nothing written to --out.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/csv.h"
#include "tests/cli_helpers.h"

namespace solverlab::testing {
namespace {

namespace fs = std::filesystem;

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

const std::string harmonic_plan = R"({"title": "Euler and Verlet on the oscillator",
 "cases": [{"problem": "harmonic", "periods": 10, "solvers": ["euler", "velocity-verlet"],
            "dt": [0.1], "figures": ["energy", "trajectory", "stability"]}]})";

// The CSV rows of `solver` in a table.
std::vector<CsvRecord> rows_of(const CsvTable& t, const std::string& solver) {
  std::vector<CsvRecord> rows;
  for (const auto& r : t.records())
    if (r.text("solver") == solver) rows.push_back(r);
  return rows;
}

TEST(SuitePlan, HarmonicPlanDrawsItsFiguresAndMatchesTheory) {
  write("plans/harmonic.json", harmonic_plan);
  const auto r = run_cli("suite --plan plans/harmonic.json --out out/h --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"index.html", "report.md", "plan.json", "suite.manifest", "case1/case1-energy.gp",
                        "case1/case1-energy.png", "case1/case1-trajectory.gp", "case1/case1-trajectory.png",
                        "case1/case1-stability.png"})
    EXPECT_TRUE(fs::exists("out/h/" + std::string(f))) << f;
  EXPECT_NE(read_file("out/h/suite.manifest").find("\nplan=plan.json\n"), std::string::npos);
  // The report says it is of a plan, not the suite's size, and has no empty Summary.
  const std::string md = read_file("out/h/report.md");
  EXPECT_NE(md.find("# solverlab report of a plan\n"), std::string::npos);
  EXPECT_NE(md.find("| plan | a plan, not the suite: plan.json, "), std::string::npos) << md.substr(0, 2000);
  EXPECT_EQ(md.find("full size"), std::string::npos);
  if (const size_t summary = md.find("## Summary\n\n"); summary != std::string::npos) {
    EXPECT_NE(md.compare(summary + 12, 3, "## "), 0) << "an empty Summary";
  }
  const CsvTable energy = read_csv("out/h/case1/case1-energy.csv");
  const auto euler = rows_of(energy, "euler"), verlet = rows_of(energy, "velocity-verlet");
  ASSERT_FALSE(euler.empty());
  ASSERT_FALSE(verlet.empty());
  // T = 10 periods of 2 pi, dt 0.1 rounded to T / 628.
  const double steps = std::round(20 * M_PI / 0.1), h = 20 * M_PI / steps;
  EXPECT_EQ(euler.back().text("last"), "1");
  EXPECT_NEAR(euler.back().number("t"), 20 * M_PI, 1e-9);
  EXPECT_NEAR(euler.back().number("energy_error"), std::pow(1 + h * h, steps) - 1, 1e-9);
  EXPECT_EQ(euler.back().text("energy_class"), "GAIN");
  double worst = 0;
  for (const auto& row : verlet) worst = std::max(worst, row.number("energy_envelope"));
  EXPECT_LE(worst, h * h / 4 * (1 + 1e-9));
  EXPECT_GE(worst, 0.99 * h * h / 4);
  EXPECT_EQ(verlet.back().text("energy_class"), "BOUNDED");
  const CsvTable trajectory = read_csv("out/h/case1/case1-trajectory.csv");
  EXPECT_FALSE(rows_of(trajectory, "exact").empty());
  EXPECT_FALSE(rows_of(trajectory, "velocity-verlet").empty());

  // The report again from the folder alone; a second run needs --force.
  const auto again = run_cli("report --from out/h --out out/h-report");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file("out/h-report/case1/case1-energy.csv"), read_file("out/h/case1/case1-energy.csv"));
  EXPECT_TRUE(fs::exists("out/h-report/case1/case1-energy.png"));
  expect_usage_error(run_cli("suite --plan plans/harmonic.json --out out/h --quiet"), "--force");
  EXPECT_EQ(run_cli("suite --plan plans/harmonic.json --out out/h --force --quiet").exit_code, 0);

  // Shards (with --quick, which a plan ignores) merge into the same tables.
  for (const char* shard : {"1/2", "2/2"}) {
    const auto s = run_cli(std::string("suite --quick --plan plans/harmonic.json --jobs 1 --quiet --shard ") + shard +
                           " --out out/s" + shard[0]);
    ASSERT_EQ(s.exit_code, 0) << s.err;
  }
  const auto merged = run_cli("report --from out/s1 out/s2 --out out/merged");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const char* table : {"case1-energy", "case1-trajectory", "case1-stability"})
    EXPECT_EQ(read_file("out/merged/case1/" + std::string(table) + ".csv"),
              read_file("out/h/case1/" + std::string(table) + ".csv")) << table;
}

TEST(SuitePlan, ConvergenceAndWorkPrecisionWithAnAdaptiveSolver) {
  write("plans/orders.json", R"({"title": "Orders", "cases": [{"problem": "kepler", "periods": 1,
    "solvers": ["rk4", "odeint-dopri5"], "dt": [0.02, 0.01, 0.005], "tol": [1e-6, 1e-8],
    "figures": ["convergence", "work-precision"]}]})");
  const auto r = run_cli("suite --plan plans/orders.json --out out/o --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"case1/case1-convergence.png", "case1/case1-work-precision.png", "index.html"})
    EXPECT_TRUE(fs::exists("out/o/" + std::string(f))) << f;
  const CsvTable c = read_csv("out/o/case1/case1-convergence.csv");
  const auto rk4 = rows_of(c, "rk4");
  ASSERT_EQ(rk4.size(), 3u);
  EXPECT_NEAR(rk4[0].number("fitted_order"), 4, 0.3);
  EXPECT_EQ(rows_of(c, "odeint-dopri5").size(), 2u);
  const CsvTable w = read_csv("out/o/case1/case1-work-precision.csv");
  EXPECT_EQ(rows_of(w, "rk4").size(), 3u);
  EXPECT_EQ(rows_of(w, "odeint-dopri5").size(), 2u);
}

// A bad plan, the key path and the valid choices its one line must name.
struct BadPlan {
  std::string name, json, path, choices;
};

std::string kepler_case(const std::string& extra) {
  return R"({"problem": "kepler", "solvers": ["rk4"], "dt": [0.01], "figures": ["energy"])" + extra + "}";
}
std::string plan_of(const std::string& c) { return R"({"title": "t", "cases": [)" + c + "]}"; }

class PlanRefused : public ::testing::TestWithParam<BadPlan> {};

TEST_P(PlanRefused, BeforeAnyWorkNamingFileKeyAndChoices) {
  const BadPlan& b = GetParam();
  const std::string file = "plans/" + b.name + ".json";
  write(file, b.json);
  const auto r = run_cli("suite --plan " + file + " --out out/" + b.name);
  expect_usage_error(r, file + ": " + b.path);
  EXPECT_NE(r.err.find(b.choices), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("out/" + b.name));
}

INSTANTIATE_TEST_SUITE_P(
    Plans, PlanRefused,
    ::testing::Values(
        BadPlan{"top_key", R"({"title": "t", "colour": 1, "cases": []})", "colour: unknown key", "valid: title, cases"},
        BadPlan{"case_key", plan_of(kepler_case(R"(, "periods": 1, "colour": 1)")), "cases[0].colour: unknown key",
                "valid: problem, set, periods, t_end, solvers, dt, tol, figures"},
        BadPlan{"problem", plan_of(R"({"problem": "keplr", "periods": 1, "solvers": ["rk4"], "dt": [0.01], "figures": ["energy"]})"),
                "cases[0].problem: unknown problem 'keplr'", "harmonic"},
        BadPlan{"solver", plan_of(R"({"problem": "kepler", "periods": 1, "solvers": ["rk4", "rk5"], "dt": [0.01], "figures": ["energy"]})"),
                "cases[0].solvers[1]: unknown solver 'rk5'", "velocity-verlet"},
        BadPlan{"figure", plan_of(R"({"problem": "kepler", "periods": 1, "solvers": ["rk4"], "dt": [0.01], "figures": ["energies"]})"),
                "cases[0].figures[0]: unknown figure 'energies'", "valid: energy, trajectory, convergence, work-precision, stability"},
        BadPlan{"parameter", plan_of(kepler_case(R"(, "periods": 1, "set": {"eccentricty": 0.9})")),
                "cases[0].set.eccentricty: unknown parameter 'eccentricty' for kepler", "eccentricity"},
        BadPlan{"range", plan_of(kepler_case(R"(, "periods": 1, "set": {"eccentricity": 1.5})")),
                "cases[0].set.eccentricity: ", "valid: [0, 1)"},
        BadPlan{"no_period", plan_of(R"({"problem": "rope-chain", "periods": 1, "solvers": ["rk4"], "dt": [0.01], "figures": ["energy"]})"),
                "cases[0].periods: rope-chain has no natural period", "give t_end instead"},
        BadPlan{"both", plan_of(kepler_case(R"(, "periods": 1, "t_end": 5)")), "cases[0]: give periods or t_end",
                "exactly one"},
        BadPlan{"neither", plan_of(kepler_case("")), "cases[0]: give periods or t_end", "exactly one"},
        BadPlan{"one_dt", plan_of(R"({"problem": "kepler", "periods": 1, "solvers": ["rk4"], "dt": [0.01], "figures": ["convergence"]})"),
                "cases[0].figures[0]: convergence needs two or more dt", "cases[0].dt has 1"},
        BadPlan{"json", "{\"title\": \"t\",\n \"cases\": [\n  {\"problem\" \"kepler\"}]}", "not valid JSON",
                "line 3, column"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace solverlab::testing
