// An experiment of the suite (`solverlab suite`): a list of independent cases, each of
// which runs solvers and returns rows for one table, and the figures drawn from the
// assembled tables. Cases are deterministic and share nothing, so the suite can run
// them in any order, on any number of jobs, or in shards on a cluster, and get the same
// tables. Each experiment is one file in experiments/ (named *_experiment.cpp) and one
// line in experiments/experiment_list.inc; it states its metric and thresholds at the top.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/figure.h"
#include "support/csv.h"
#include "support/errors.h"

namespace solverlab {

struct SuiteConfig {
  bool quick = false;  // the CI size: fewer step sizes, shorter horizons
};

struct Case {
  std::string id;      // unique and stable, e.g. "convergence/kepler/rk4"
  std::string table;   // the table its rows go to (the CSV file stem)
  CsvRow header;       // the table's header (every case of a table gives the same)
  std::function<std::vector<CsvRow>()> run;
};

// A figure: what it shows (experiments/figure.h), never how it is drawn (reports/).
struct Figure {
  std::string name;     // file stem, unique in the suite
  std::string title;
  std::string caption;  // two or three sentences: what it shows, what to notice (generated)
  std::string table;    // the table it plots (series with table "" read it)
  int height = 720;  // of the image in pixels: taller for stacked panels
  int width = 1100;
  // An animation: one grid of panels per frame, drawn as NAME.gif only, `delay` hundredths
  // of a second apart.
  int delay = 10;
  std::vector<Panel> panels = {};  // a still figure: one panel, or a grid of `columns` per row
  int columns = 1;
  bool shared_key = false;  // a grid: one legend for all panels (their series share titles)
  std::vector<std::vector<Panel>> frames = {};
  std::optional<LabLink> lab = {};  // the settings, when the lab can replay the figure
};

using Tables = std::map<std::string, CsvTable>;

// A small table shown in the report (HTML and markdown), e.g. "cheapest solver per
// target error".
struct ReportTable {
  std::string title;
  std::string caption;
  CsvRow header;
  std::vector<CsvRow> rows;
  // Optional, one per row: the name of the figure (Figure::name, same experiment) that row
  // is decided by, drawn beside the row (a thumbnail in HTML, a link in markdown); "" none.
  std::vector<std::string> row_figures = {};
};

struct Experiment {
  std::string name;
  std::string title;
  std::string summary;  // what is measured and how, for the report
  std::function<std::vector<Case>(const SuiteConfig&)> cases;
  std::function<std::vector<Figure>(const Tables&)> figures;
  // Tables whose values are wall-clock times: they differ from run to run, so they are
  // left out of the suite's reproducibility checks.
  std::vector<std::string> timing_tables = {};
  // Tables for the report computed from the data tables (none by default).
  std::function<std::vector<ReportTable>(const Tables&)> report_tables = {};
};

const std::vector<Experiment>& experiment_registry();
const Experiment& find_experiment(const std::string& name);  // throws UsageError

// The distinct values of a column, in first-seen order (e.g. the solvers of a table).
std::vector<std::string> distinct(const CsvTable& table, const std::string& column);

}  // namespace solverlab
