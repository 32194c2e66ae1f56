// How a series' Look (experiments/figure.h) is drawn: a colour, a point shape and a dash
// pattern. One palette for every figure and every backend, so that a solver looks the same
// wherever it appears and no two curves of one panel share colour and marker.
#pragma once

#include <string>
#include <vector>

#include "experiments/figure.h"

namespace solverlab {

struct Style {
  std::string colour;  // "#rrggbb"
  int point = 7;       // a point shape (gnuplot's pngcairo/svg numbering, 1..15)
  int dash = 1;        // 1 solid, 2 dashed, 3 dotted, 4 dash-dot
  double width = 1.5, point_size = 1.0;
};

// The palette's colours, told apart with common colour-vision deficiencies, none grey or
// black (those are the reference's and the highlight's).
const std::vector<std::string>& palette_colours();
// Slot k of the palette: colour k mod n, point shape and dash varying with k / n so that no
// two of the first n * 14 slots share both colour and point shape.
Style palette_slot(size_t slot);
// The look drawn: a solver from its place in the registry (library references dashed,
// hand-written solid); a slot from the palette; the reference grey and dashed; a highlight
// black open circles.
Style style_of(const Look& look);
// A reference line's: its look's colour and width, dashed (2, or its look's dash when that is
// not solid) or solid as the line says.
Style style_of(const ReferenceLine& line);

}  // namespace solverlab
