// Drawing a figure: its gnuplot script is written beside its data so a user can re-run
// or tweak it (`gnuplot NAME.gp` for the PNG, `gnuplot -e "fmt='svg'" NAME.gp` for the
// SVG), then gnuplot is run once per format. gnuplot is looked up on PATH at run time;
// when it is missing or a script fails, that is reported per figure and the data and
// scripts stay.
#pragma once

#include <string>

#include "experiments/experiment.h"

namespace solverlab {

// The script for a figure, complete: terminal, output, data file, title, then its body.
std::string gnuplot_script(const Figure& figure);

struct DrawResult {
  bool ok = false;
  std::string error;  // why not (gnuplot missing, its message)
};

bool gnuplot_available();
// Writes dir/NAME.gp and draws dir/NAME.png and dir/NAME.svg, or dir/NAME.gif for an
// animation (is_animation); each is renamed into place only when gnuplot exited 0 and
// the file is complete (is_complete_image). A write that fails (a full disk) ends the
// process with exit_environment_failure and the system's reason, temporaries removed.
DrawResult draw_figure(const std::string& dir, const Figure& figure);

// Whether `tail`, the last bytes of a file, ends a complete image of `format` ("png":
// the IEND chunk; "gif": the trailer byte; "svg": the closing </svg> tag).
bool is_complete_image(const std::string& format, const std::string& tail);

}  // namespace solverlab
