// The hysteresis of a resonance swept up and down (gr-fit --hysteresis):
// the frequencies where each branch jumps, their difference, and the area
// between the two curves.
#pragma once
#include <string>

#include "analysis/readout.hpp"
#include "table/tsv.hpp"

namespace gr {

struct Hysteresis {
  // The largest jump of each branch (jumps.hpp): the middle of its bracket,
  // and half the bracket as its error (a jump many standard errors high is
  // not moved by the noise: the grid alone places it). nan where the branch
  // does not jump.
  double up = 0, up_err = 0, down = 0, down_err = 0;
  double width = 0, width_err = 0;  // up - down
  // The area between the curves, integral of (Y_down - Y_up) over the X both
  // branches span (trapezoids, each branch on its own points, interpolated
  // linearly at the ends): positive where the down branch lies above, as for
  // a softening resonance. area_stat from the errors of Y; area_grid, what
  // the grid cannot resolve: a jump of height H anywhere in its bracket of
  // width h moves the area by up to H h / 2 from the trapezoid's, for each
  // branch's jump, in quadrature. area_err holds both.
  double area = 0, area_err = 0, area_stat = 0, area_grid = 0;
  double lo = 0, hi = 0;  // the X range of the area
};

// up rising (direction up), down its falling sweep's points in rising X
// (direction down). Throws data_error naming source when the two do not
// overlap.
Hysteresis hysteresis(const SweptCurve& up, const SweptCurve& down, const std::string& source);

const Columns& hysteresis_columns();
void add_hysteresis_row(Table& t, const Hysteresis& h);

}  // namespace gr
