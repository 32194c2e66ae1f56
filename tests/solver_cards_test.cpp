// One card per registered solver (DIR/solvers/NAME.html and a section of
// report.md). A card exists for every solver in the registry (a solver registered here
// included, so that a new one is covered without a new test); its observed orders, energy
// classes and stability limits are the tables' (small tables written here, in the columns
// the experiments write: a change in a table changes the card); its formula is the text of
// its own source file's opening comment, read here from the file; it links to every figure
// that selects or titles it, or reads its own table, and to no other.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/markup.h"
#include "reports/solver_cards.h"
#include "solvers/registry.h"
#include "solvers/source_headers.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

CsvTable table(const std::string& name, CsvRow header, std::vector<CsvRow> rows) {
  return {name, std::move(header), std::move(rows)};
}

const CsvRow convergence_header = {"scene", "solver", "family", "declared_order", "dt", "error", "f_evals",
                                   "fitted_order", "in_window", "roundoff", "reference_error_bar", "truth",
                                   "order_flag", "order_note"};
const CsvRow energy_header = {"scene", "solver", "family", "dt", "last", "energy_class"};
const CsvRow stability_header = {"scene", "solver", "family", "omega_max_dt", "theory_omega_max_dt",
                                 "theory_source", "limit_above_search", "bounded_by_failure", "no_interval"};

CsvRow convergence_row(const std::string& solver, const std::string& fitted, const std::string& flag) {
  return {"harmonic", solver, "hand-written", "4", "0.01", "1e-9", "4000", fitted, "1", "0", "0", "exact", flag, ""};
}

// rk4 on harmonic (convergence, stability) and kepler (energy); euler alone on pendulum.
Tables small_tables(const std::string& rk4_order, const std::string& rk4_energy_class) {
  return {{"convergence-harmonic", table("convergence-harmonic", convergence_header,
                                         {convergence_row("rk4", rk4_order, "0"), convergence_row("euler", "1.01", "0")})},
          {"convergence-pendulum",
           table("convergence-pendulum", convergence_header,
                 {{"pendulum", "euler", "hand-written", "1", "0.01", "1e-3", "100", "0.98", "1", "0", "0", "exact", "0", ""}})},
          {"energy-kepler", table("energy-kepler", energy_header,
                                  {{"kepler", "rk4", "hand-written", "0.01", "0", "GAIN"},
                                   {"kepler", "rk4", "hand-written", "0.01", "1", rk4_energy_class}})},
          {"stability-harmonic", table("stability-harmonic", stability_header,
                                       {{"harmonic", "rk4", "hand-written", "2.8274", "2.8284", "R(z)", "0", "0", "0"}})}};
}

const CardScene& scene(const SolverCard& card, const std::string& name) {
  for (const auto& s : card.scenes)
    if (s.scene == name) return s;
  throw std::runtime_error("no scene " + name + " on the card of " + card.name);
}

TEST(SolverCards, ObservedOrderEnergyClassAndStabilityLimitAreTheTables) {
  const SolverCard card = solver_card(find_solver("rk4"), small_tables("4.0196", "BOUNDED"), {});
  EXPECT_EQ(scene(card, "harmonic").observed_order, "4.02");
  EXPECT_EQ(scene(card, "kepler").energy_class, "BOUNDED");  // the row with last = 1, not the GAIN before it
  EXPECT_EQ(scene(card, "harmonic").stability_limit, "2.83 (theory 2.83, R(z))");
  // Not run: the experiment ran the scene without rk4; '-': no table for that scene.
  EXPECT_EQ(scene(card, "pendulum").observed_order, "not run");
  EXPECT_EQ(scene(card, "pendulum").energy_class, "-");
  EXPECT_EQ(scene(card, "kepler").observed_order, "-");
  EXPECT_EQ(scene(card, "harmonic").energy_class, "-");

  // Other values in the tables: another card.
  const SolverCard changed = solver_card(find_solver("rk4"), small_tables("3.5", "LOSS"), {});
  EXPECT_EQ(scene(changed, "harmonic").observed_order, "3.50");
  EXPECT_EQ(scene(changed, "kepler").energy_class, "LOSS");
  const std::string md = card_markdown(changed), html = card_html(changed, "");
  EXPECT_NE(md.find("| harmonic | 3.50 | - | 2.83 (theory 2.83, R(z)) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| kepler | - | LOSS | - |"), std::string::npos) << md;
  EXPECT_NE(html.find("<td>kepler</td><td>-</td><td>LOSS</td>"), std::string::npos) << html;
  // euler's card reads euler's rows.
  EXPECT_EQ(scene(solver_card(find_solver("euler"), small_tables("4.0196", "BOUNDED"), {}), "harmonic").observed_order,
            "1.01");
}

// The opening comment of a source file, "// " removed: read here, independently of
// cmake/solver_headers.cmake.
std::string opening_comment(const std::string& path) {
  std::ifstream in(path);
  std::string line, text;
  while (std::getline(in, line) && line.rfind("//", 0) == 0) {
    line.erase(0, line.rfind("// ", 0) == 0 ? 3 : 2);
    text += line + "\n";
  }
  return text;
}

// The header layout held here is the one README.md documents under "Add your own integrator"
// (name and title, the indented formula, the notes).
TEST(SolverCards, FormulaAndNotesAreTheSolversOwnHeader) {
  for (const auto& entry : solver_registry()) {
    if (entry.name.rfind("registered-", 0) == 0) continue;  // registered at run time by the tests
    SCOPED_TRACE(entry.name);
    const SolverCard card = solver_card(entry, {}, {});
    ASSERT_FALSE(card.source_file.empty()) << "no source file's first line names " << entry.name;
    const std::string header = opening_comment(std::string(SOLVERLAB_SOURCE_DIR) + "/" + card.source_file);
    const std::string first = header.substr(0, header.find('\n') + 1);
    EXPECT_NE(first.find(entry.name), std::string::npos) << first;
    if (card.formula.empty()) {  // prose only: the whole header
      EXPECT_EQ(card.notes, header);
    } else {
      EXPECT_EQ(first.substr(first.size() - card.title.size() - 1), card.title + "\n");
      EXPECT_EQ(header.substr(first.size()), card.formula + card.notes);
    }
    // A hand-written solver writes its update formula right under its name.
    if (entry.family == "hand-written") {
      EXPECT_FALSE(card.formula.empty()) << header;
    }
    // Shown as written: the formula (or, without one, the whole header) in a block of its own.
    const std::string shown = card.formula.empty() ? card.notes : card.formula;
    EXPECT_NE(card_markdown(card).find("```\n" + shown + "```"), std::string::npos);
    EXPECT_NE(card_html(card, "").find(">" + html_escape(shown) + "</pre>"), std::string::npos);
  }
  // The formula is the indented block under the title, the rest are the notes.
  const SourceHeader h = split_source_header("f.cpp", "x — a method.\n  s2 = s1\n  done\nOrder 1.\n  not formula\n");
  EXPECT_EQ(h.title, "a method.");
  EXPECT_EQ(h.formula, "  s2 = s1\n  done\n");
  EXPECT_EQ(h.notes, "Order 1.\n  not formula\n");
  EXPECT_EQ(header_solver_names("a, b-c -- several\n"), (std::vector<std::string>{"a", "b-c"}));
}

// The same rule read from figure descriptions: a curve of rk4's rows or with rk4's look (a
// spec of it too), a colour map of rk4's own grid; not a curve of the other rows (negated), of
// odeint-rk4's rows, nor an unfiltered curve titled 'euler'.
TEST(SolverCards, LinksEveryDescribedFigureThatShowsTheSolverAndNoOther) {
  Tables tables = small_tables("4.0196", "BOUNDED");
  tables["stability-regions-rk4"] = table("stability-regions-rk4", {"re", "im", "stable"}, {{"0", "0", "1"}});
  auto figure = [](const std::string& name, const std::string& table, const Panel& panel) {
    Figure f;
    f.name = name;
    f.title = name + " title";
    f.table = table;
    f.panels = {panel};
    return CardFigure{"exp", f, true};
  };
  auto curve = [](const std::vector<RowFilter>& where, const Look& look) {
    Panel p;
    p.series = {{.title = "a curve", .look = look, .where = where, .x = "dt", .y = "error"}};
    return p;
  };
  Panel regions;
  regions.colour_map = ColourMap{.table = "stability-regions-rk4", .x = "re", .y = "im", .value = "stable"};
  const std::vector<CardFigure> figures = {
      figure("orders", "convergence-harmonic", curve({{"solver", "rk4"}}, slot_look(0))),
      figure("spec", "convergence-harmonic", curve({}, solver_look("rk4:n=2"))),
      figure("others", "convergence-harmonic", curve({{"solver", "rk4", true}}, slot_look(0))),
      figure("library", "convergence-harmonic", curve({{"solver", "odeint-rk4"}}, solver_look("odeint-rk4"))),
      figure("euler-only", "convergence-pendulum", curve({}, slot_look(1))),
      figure("regions", "stability-regions-odeint-rk4", regions)};
  std::vector<std::string> linked;
  for (const auto& f : solver_card(find_solver("rk4"), tables, figures).figures) linked.push_back(f.figure.name);
  EXPECT_EQ(linked, (std::vector<std::string>{"orders", "spec", "regions"}));
}

TEST(SolverCards, EveryRegisteredSolverHasACardAndALink) {
  static const SolverEntry& added = [] {
    SolverEntry e;
    e.name = "registered-card-test";
    e.summary = "a solver registered by solver_cards_test";
    e.make = [](const Parameters& p) { return find_solver("euler").make(p); };
    e.properties = {.order = 1, .f_evals_per_step = 1};  // euler's
    return std::ref(register_solver(std::move(e)));
  }();
  const std::string out = testing::fresh_dir("solver_cards");
  std::ostringstream html, md;
  write_solver_cards(out, small_tables("4.0196", "BOUNDED"), {}, "", html, md);
  ASSERT_NE(md.str().find("## Solver cards\n"), std::string::npos);
  bool saw_added = false;
  for (const auto& entry : solver_registry()) {
    SCOPED_TRACE(entry.name);
    saw_added |= entry.name == added.name;
    const std::string page = testing::read_file(out + "/solvers/" + entry.name + ".html");
    EXPECT_NE(page.find("<h1 id=\"top\">" + entry.name + "</h1>"), std::string::npos);
    EXPECT_NE(html.str().find("<a href=\"solvers/" + entry.name + ".html\">"), std::string::npos);
    EXPECT_NE(md.str().find("### " + entry.name + "\n"), std::string::npos);
  }
  EXPECT_TRUE(saw_added);
}

// The report of a suite run as a user runs it has the cards, linked from solvers.html.
TEST(SuiteReport, HasASolverCardForEveryCompiledInSolver) {
  const auto& r = testing::cached_suite("claims", "--quick --only claims");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string index = testing::read_file(r.dir + "/solvers.html");
  const std::string md = testing::read_file(r.dir + "/report.md");
  for (const auto& entry : solver_registry()) {
    if (entry.name.rfind("registered-", 0) == 0) continue;  // registered in this test process only
    SCOPED_TRACE(entry.name);
    EXPECT_TRUE(fs::exists(r.dir + "/solvers/" + entry.name + ".html"));
    EXPECT_NE(index.find("<a href=\"solvers/" + entry.name + ".html\">"), std::string::npos);
    EXPECT_NE(md.find("### " + entry.name + "\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// "Use it for / avoid it for" lines come from measured facts: the guide rows a solver wins, its
// energy class, its stability limit, the targets it missed; an adaptive solver's card shows its
// measured cost. Each with its flip.
TEST(SolverCards, UseAndAvoidLinesAreGeneratedFromTheMeasurements) {
  Tables t = small_tables("4.0", "GAIN");
  const CsvRow guide_header = {"scene", "solver", "family", "kind", "metric", "target", "t_end", "met", "minimal",
                               "dt", "tol", "error", "steps", "f_evals", "jac_evals", "factorisations",
                               "linear_solves", "wall_seconds_median", "wall_seconds_min", "wall_seconds_max",
                               "repeats", "runs", "pruned"};
  auto guide_row = [](const std::string& solver, const std::string& family, const std::string& met,
                      const std::string& evals, const std::string& wall) {
    return CsvRow{"harmonic", solver, family, family == "hand-written" ? "fixed" : "adaptive", "final_error",
                  "0.001", "10", met, met, "0.05", "NA", met == "1" ? "0.0004" : "0.01", "200", evals, "0", "0", "0",
                  wall, wall, wall, "5", "12", ""};
  };
  t["guide-harmonic"] = table("guide-harmonic", guide_header,
                              {guide_row("rk4", "hand-written", "1", "800", "1e-06"),
                               guide_row("odeint-dopri5", "odeint", "1", "139", "3e-06"),
                               guide_row("euler", "hand-written", "0", "4096", "1e-05")});
  auto card_of = [&](const std::string& name) { return solver_card(find_solver(name), t, {}); };
  auto has = [](const std::vector<std::string>& lines, const std::string& part) {
    for (const auto& l : lines)
      if (l.find(part) != std::string::npos) return true;
    return false;
  };
  auto rk4 = card_of("rk4");
  EXPECT_TRUE(has(rk4.use_for, "error <= 0.001 at T on harmonic (T = 10): fastest measured")) << rk4.use_for.size();
  EXPECT_TRUE(has(rk4.avoid_for, "long runs on kepler: energy GAIN"));
  EXPECT_TRUE(has(rk4.avoid_for, "steps with omega_max dt above 2.83 on harmonic"));
  EXPECT_FALSE(has(rk4.use_for, "long runs on kepler"));
  const auto euler = card_of("euler");
  EXPECT_TRUE(has(euler.avoid_for, "error <= 0.001 on harmonic: not reached")) << euler.avoid_for.size();
  EXPECT_FALSE(has(euler.use_for, "harmonic"));
  // The adaptive card: its measured cost, not "not run".
  const auto dopri = card_of("odeint-dopri5");
  EXPECT_NE(scene(dopri, "harmonic").cheapest.find("139 f"), std::string::npos) << scene(dopri, "harmonic").cheapest;
  EXPECT_TRUE(has(dopri.avoid_for, "harmonic") == false);
  // The flips: rk4's energy bounded, and dopri5 faster than rk4.
  t = small_tables("4.0", "BOUNDED");
  t["guide-harmonic"] = table("guide-harmonic", guide_header,
                              {guide_row("rk4", "hand-written", "1", "800", "5e-06"),
                               guide_row("odeint-dopri5", "odeint", "1", "139", "3e-06")});
  rk4 = card_of("rk4");
  EXPECT_TRUE(has(rk4.use_for, "long runs on kepler: energy BOUNDED"));
  EXPECT_FALSE(has(rk4.avoid_for, "long runs on kepler"));
  EXPECT_FALSE(has(rk4.use_for, "fastest measured"));
  EXPECT_TRUE(has(card_of("odeint-dopri5").use_for, "on harmonic (T = 10): fastest measured"));
}

}  // namespace
}  // namespace solverlab
