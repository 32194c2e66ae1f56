#include "experiments/panel_grid.h"

#include "experiments/experiment.h"

namespace solverlab {

namespace {
constexpr int title_band = 80;  // pixels above the first row for the figure's title
int rows_of(const PanelGrid& g) { return int((g.panels.size() + size_t(g.columns) - 1) / size_t(g.columns)); }
}  // namespace

int panel_grid_height(const PanelGrid& g) { return title_band + g.panel_height * rows_of(g); }

std::string panel_grid_script(const PanelGrid& g) {
  const double top = 1 - double(title_band) / panel_grid_height(g);
  std::string s = "set multiplot layout " + std::to_string(rows_of(g)) + "," + std::to_string(g.columns) +
                  " rowsfirst title " + gnuplot_quote(g.title) + " font ',14' noenhanced margins 0.07,0.98,0.06," +
                  std::to_string(top) + " spacing 0.06,0.1\n" + g.axes + "\n";
  for (const auto& p : g.panels)
    s += "set title " + gnuplot_quote(p.title) + " font ',12' noenhanced\n" + p.plot + "\n";
  return s + "unset multiplot";
}

}  // namespace solverlab
