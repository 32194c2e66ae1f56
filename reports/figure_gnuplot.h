// A figure description (experiments/figure.h) as gnuplot commands. The script reads its
// tables, TABLE.csv beside it, by column name, so a user can re-run or tweak it; points the
// experiment computed are written into the script as datablocks.
#pragma once

#include <string>

#include "experiments/experiment.h"

namespace solverlab {

// Whether the figure is described by panels or frames (else it still carries a gnuplot
// `script`, transitionally).
bool is_described(const Figure& figure);
// Whether the figure is an animation: frames, or the transitional flag.
bool is_animation(const Figure& figure);

// The commands that follow gnuplot_script's preamble (terminal, output, data file
// settings): the figure's title, then its panels (a grid of `columns`, one multiplot) or
// its frames (one multiplot per frame: one image of the animation each). Every text of the
// description is drawn as written (noenhanced); only the log axes' 10^{n} tics use markup.
// Throws std::logic_error for a description gnuplot cannot draw as meant (a filter value
// with a comma or a quote, a column name with a quote).
std::string gnuplot_body(const Figure& figure);

// A text as a gnuplot string literal: 'text' with quotes doubled, or "a\nb" with escapes
// when it spans lines.
std::string gnuplot_string(const std::string& text);

}  // namespace solverlab
