#include "experiments/grid_size.h"

#include <algorithm>
#include <cmath>

namespace solverlab {

int grid_cell_height(const Panel& p, double cell_width_px, int plot_px, int chrome_px) {
  constexpr double tic_labels_px = 80;  // the y tic labels and label beside the plot, and the right margin
  if (!p.equal_aspect || !p.x.min || !p.x.max || !p.y.min || !p.y.max || !(*p.x.max > *p.x.min)) return plot_px + chrome_px;
  const double plot_w = std::max(60.0, cell_width_px - tic_labels_px);
  const double aspect = (*p.y.max - *p.y.min) / (*p.x.max - *p.x.min);
  // A window far taller than wide (a ball dropped straight down) is capped: the plot narrows.
  return int(std::lround(std::clamp(plot_w * aspect, 0.3 * plot_w, 2.0 * plot_w))) + chrome_px;
}

}  // namespace solverlab
