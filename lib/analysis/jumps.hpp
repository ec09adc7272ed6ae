// Jumps of a swept response: where a curve measured frequency by frequency
// (eta, <Z_c>) changes between two neighbouring frequencies of one branch by
// much more than its local trend, as a bistable resonance does where the
// branch the sweep follows ends (gr-drive(1), DIRECTIONS).
#pragma once
#include <string>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

// A jump from point `at` to point `end` (at + 1, or at + 2 where the point
// between caught the packing in the middle of its change) of a curve whose
// x rises.
struct Jump {
  size_t at = 0, end = 0;
  double lo = 0, hi = 0;      // x[at], x[end]: the bracket the jump lies in
  double from = 0, to = 0;    // y[at], y[end]
  double ratio = 0;           // its slope over the larger of the neighbouring slopes
  double size() const { return to - from; }
  double middle() const { return 0.5 * (lo + hi); }
  bool holds(size_t i) const { return i >= at && i < end; }  // the step from point i to i + 1 is part of it
};

// A step is a jump when its slope is at least jump_ratio times the larger
// of the slopes next to it (the local trend: a smooth curve, sampled finely
// enough to show its shape, changes its slope gradually; slopes, so that a
// grid of mixed spacing is judged as a uniform one), and at least jump_noise
// times the standard error of the step (so that noise on a flat stretch is
// no jump): from the points' errors, or where they have none (<Z_c>), from
// the curve's own scatter, the median of its second differences. Two neighbouring steps
// can therefore not both be one-step jumps. Where a point caught the change
// half done (its eta between the branches, its eta_sem large: the state
// changed during its measured cycles), two steps of one sign make the jump:
// they are one when, on the grid of every second point, they would be a
// one-step jump, the slope across the pair at least jump_ratio times the
// larger of the slopes beside it (and the change jump_noise standard
// errors). A peak
// narrower than about the grid's spacing looks like a jump to these rules
// (a Lorentzian of half width below 0.78 spacings, at the worst placing of
// the grid, to the first; below 1.2 to the second, on a uniform grid): the grid does not
// resolve it.
inline constexpr double jump_ratio = 4;
inline constexpr double jump_noise = 4;

// The jumps of y(x), x rising; sigma empty or one per point (a point whose
// sigma is not finite and positive takes the curve's own scatter).
std::vector<Jump> find_jumps(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma);
// The largest jump (by |size|) of a list, or nullptr for none.
const Jump* largest_jump(const std::vector<Jump>& jumps);
// The jump that holds the step between points i and j (neighbours), or nullptr.
const Jump* jump_at(const std::vector<Jump>& jumps, size_t i, size_t j);

// gr-fit --jumps: the column that marks them in a table.
Column jump_column();

}  // namespace gr
