// A figure of small panels, one per solver, on the same axes and scale (issue 15): gnuplot's
// multiplot with a fixed layout and margins, so every panel gets the same plot area, and the
// axis ranges set once before the first panel, so every panel shows the same window.
#pragma once

#include <string>
#include <vector>

namespace solverlab {

struct GridPanel {  // TRANSITIONAL: figure.h's Panel replaces it
  std::string title;  // drawn above the panel (plain text)
  std::string plot;   // the panel's whole "plot ..." command
};

struct PanelGrid {
  std::string title;   // the figure's title, over the grid
  std::string axes;    // gnuplot commands shared by every panel: ranges, labels, key, size ratio
  std::vector<GridPanel> panels;
  int columns = 4;
  int panel_height = 300;  // pixels per row of panels
};

// The grid's gnuplot script and the image height (Figure::height) it needs.
std::string panel_grid_script(const PanelGrid& grid);
int panel_grid_height(const PanelGrid& grid);

}  // namespace solverlab
