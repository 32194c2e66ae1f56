// What a figure shows, as data: panels of series drawn from the experiment's tables (or from
// points the experiment computed), their axes and scales, reference lines and labels. Nothing
// here says how it is drawn: reports/ turns it into a plotting program's script, and the
// HTML report, the solver cards and the browser lab read the same description. The split is
// google/benchmark's: running (experiments/) produces data, reporting (reports/) draws it.
//
// All text is plain UTF-8 ("E_0", "ω·dt", "10^-6" are shown as written): no markup of any
// drawing program, so a backend never misreads "e^{2k}" or "_" in a solver's name.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace solverlab {

enum class Scale { linear, log };

struct Axis {
  std::string label = "";         // with its unit, e.g. "step size dt (s)"
  Scale scale = Scale::linear;
  std::optional<double> min = {}, max = {};  // the range shown; unset: fitted to the data
  std::optional<double> tic_step = {};  // a linear axis' distance between tics; unset: automatic
  // Named tics, replacing the automatic ones: {value, text}, e.g. {0, "E_0"}.
  std::vector<std::pair<double, std::string>> tics = {};
};

enum class Mark { line, points, line_and_points, boxes };

// Where a series' look (colour, point shape, dash) comes from, so that one thing looks the
// same everywhere: a solver's curve has that solver's look in every figure (from its place in
// the registry); other series take a slot of the figure's palette; the exact or reference
// motion is grey; a highlight (rings on points, a failure's end) is black.
enum class LookKind { solver, slot, reference, highlight };

// The mark of a failed run: a cross (gnuplot's point type 2), which no solver's own points
// use (reports/palette.cpp).
inline constexpr int failure_point = 2;

struct Look {
  LookKind kind = LookKind::slot;
  std::string solver = "";  // kind == solver: its spec, e.g. "rk4"
  int slot = 0;        // kind == slot: 0, 1, 2, ... in the figure
  double width = 1.5;  // line width
  double point_size = 1.0;
  // Overrides of the kind's dash (1 solid, 2 dashed, 3 dotted, 4 dash-dot) and point shape
  // (as reports/palette.h numbers them: 1 plus, 2 cross, 6 open circle, 7 dot, ...); 0: the kind's. For a
  // second curve of one thing (a solver's fitted line beside its data, its failed runs).
  int dash = 0, point = 0;
};

Look solver_look(const std::string& spec);
Look slot_look(int slot);
Look reference_look();
Look highlight_look();

// The rows of a table whose `column` reads `equals` (the CSV's text, compared exactly), or,
// when `negated`, every other row.
struct RowFilter {
  std::string column = "", equals = "";
  bool negated = false;
};

// One curve (or set of points) of a panel. Its points come either from a table (the rows of
// `table`, or of the figure's table when "", passing every filter, optionally only rows
// `rows[0]..rows[1]` counted from 0, x and y read from the named columns; NA is a gap) or,
// when `x` is empty, from `points`, computed by the experiment.
struct Series {
  std::string title = "";  // the legend's text; "" keeps it out of the legend
  Mark mark = Mark::line;
  Look look = {};
  std::string table = "";
  std::vector<RowFilter> where = {};
  std::string x = "", y = "";
  std::optional<std::array<size_t, 2>> rows = {};
  std::vector<std::array<double, 2>> points = {};
  // Mark::line_and_points: a marker on every n-th point only (a dense time series whose
  // markers would merge into a band); 0 or 1: on every point.
  int marker_every = 0;
};

// A heat map: each row of `table` is a cell at (x, y) coloured by `value` (the stability
// regions' log10 |R(z)|), with a colour bar labelled `label`.
struct ColourMap {
  std::string table = "", x = "", y = "", value = "";
  std::string label = "";
  double min = 0, max = 1;
  std::vector<std::pair<double, std::string>> tics = {};   // named tics on the bar
  std::vector<std::pair<double, std::string>> stops = {};  // value -> colour "#rrggbb"
  bool bar = true;                                         // draw the colour bar
};

// A straight line across the whole panel at x = at (vertical) or y = at (horizontal): a
// floor, a reference's error bar, a stability limit. In the legend when it has a title. It
// does not widen the panel's range: a line outside the data needs the axis' min or max.
struct ReferenceLine {
  bool vertical = false;
  double at = 0;
  std::string title = "";  // legend text; "" none
  Look look = reference_look();
  bool dashed = true;
};

// Text in the panel: at data coordinates, or at fractions of the panel (0..1) when `in_panel`.
struct Label {
  double x = 0, y = 0;
  std::string text = "";
  bool in_panel = false;
};

// Where the legend goes. Never over the data: outside the plot area, or none.
enum class KeyPlace { right, below, none };

struct Panel {
  std::string title = "";  // above the panel; "" none
  Axis x = {}, y = {};
  bool equal_aspect = false;  // one unit is as long on x as on y (orbits, pendulums, ropes)
  std::vector<Series> series = {};
  std::optional<ColourMap> colour_map = {};
  std::vector<ReferenceLine> lines = {};
  std::vector<Label> labels = {};
  KeyPlace key = KeyPlace::right;
  // Why the panel draws more than 8 curves (a reader tells at most about 8 apart), when it
  // must: "" for a panel that does not. The style test (tests/figure_style_test.cpp) holds
  // every panel of more than 8 titled series to having a reason here.
  std::string crowded_because = "";
};

// The settings a figure was drawn from, for an "open in the lab" link (reports/ builds it).
struct LabLink {
  std::string scene = "";
  std::vector<std::pair<std::string, std::string>> parameters = {};  // name, value as text
  std::vector<std::string> solvers = {};
  double dt = 0, t_end = 0;
};

}  // namespace solverlab
