// How tall a grid figure's cell is (Figure::panels in `columns`), so that a panel drawn at one
// scale on both axes (Panel::equal_aspect) fills its cell instead of leaving a blank band.
#pragma once

#include "experiments/figure.h"

namespace solverlab {

// Pixels: the plot's height (its width, the cell's less the y tic labels, times the panel's
// y-over-x range ratio when equal_aspect and both ranges are set, else `plot_px`) plus
// `chrome_px` for the panel's title and the x axis' tics.
int grid_cell_height(const Panel& panel, double cell_width_px, int plot_px, int chrome_px);

}  // namespace solverlab
