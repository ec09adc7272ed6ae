// Readouts of a driven peak: the frequency gr-fit --peak calls omega_0 on a
// swept eta(omega), read one of several ways, each with an error that holds
// what the frequency grid cannot resolve beside the statistical one.
//
// A softening resonance driven hard is not a Lorentzian: swept up it climbs
// on the lower branch, jumps onto the upper one where the lower ends, and
// falls over a plateau; swept down it climbs the upper branch past the peak
// and jumps down at a lower frequency (gr-drive(1), DIRECTIONS). The
// readouts mean different things on such a curve (gr-fit(1), READOUTS):
//   max         the frequency of the largest eta measured: the paper's "peak
//               value". Up, the first frequency after the jump; down, the
//               measured frequency nearest the top of the upper branch.
//   local       the maximum of the curve the sweep followed, resolved
//               between grid points: the vertex of the parabola through the
//               largest eta and its two neighbours; where the sweep jumped
//               onto the largest eta, the middle of the jump's bracket (the
//               curve it followed was highest just after jumping); where
//               the sweep fell off the branch right after it, the largest
//               eta's frequency, the top lying between its two neighbours.
//   lorentzian  the maximum of the split Lorentzian fitted about the peak
//               (fit.hpp): a model of a symmetric-ish peak, which on a
//               jumping curve lies inside the plateau.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "analysis/fit.hpp"
#include "table/tsv.hpp"

namespace gr {

enum class Readout { max, local, lorentzian };
// "max", "local", "lorentzian"; throws std::invalid_argument with a reason.
Readout parse_readout(const std::string& text);
std::string readout_name(Readout r);
// What the readout means, one sentence, for the history and standard error.
std::string readout_meaning(Readout r);
// The default: the paper's reading.
inline constexpr Readout default_readout = Readout::max;

// One branch of a swept curve: x rising strictly, y, and the standard
// errors of y (empty, or one per point); direction is the way the sweep
// went (branch_up, branch_down of model/drive_record.hpp), which decides
// which neighbour of a point came before it.
struct SweptCurve {
  std::vector<double> x, y;
  Sigmas sigma;
  int direction = 1;
};

// The curve of columns x and y of a table, with the errors of column err
// ("": none), the direction its branch column gives (up without one).
// Throws data_error naming source for a missing column.
SweptCurve swept_curve(const Table& t, const std::string& x, const std::string& y, const std::string& err,
                       const std::string& source);

// The statistical error of the model-free readouts comes from the spread of
// their value over resamplings of y within sigma (Gaussian, seeded, so the
// same table gives the same numbers): this many.
inline constexpr int resamplings = 1000;

struct PeakReadout {
  bool found = false;
  std::string why;  // when not found: why the curve holds no peak
  Readout readout = default_readout;
  double omega0 = 0, omega0_err = 0;
  double omega0_stat = 0;  // the statistical part of omega0_err
  double omega0_grid = 0;  // what the grid cannot resolve: the other part, in quadrature
  double width = 0, width_err = 0, q = 0, q_err = 0;
  double half_left = 0, half_right = 0;
  double height = 0, baseline = 0;
  double lo = 0, hi = 0;  // the x range the readout used
  size_t points = 0;
  bool weighted = false;
  double chi2_dof = 0;  // of the lorentzian's weighted fit; nan otherwise
  double jump_lo = 0, jump_hi = 0;  // the bracket of the branch's largest jump; nan when none
  std::string errors;  // what omega0_err is made of, in words
  PeakFit fit;         // lorentzian: the fit
  std::vector<std::pair<double, double>> curve;  // the curve omega0 is read off (none for max)
};

// Reads the peak of c. Bad data (a value not finite, x not rising) throw
// data_error naming source; a curve that holds no peak (the largest y at an
// end, a fit that does not settle, too few points) gives found = false and
// why.
PeakReadout read_peak(const SweptCurve& c, Readout r, const std::string& source);

// gr-fit --peak's table: one row per branch. Units written "X" and "Y" are
// those of the fitted columns (fit.hpp resolve_units).
const Columns& peak_columns();
void add_peak_row(Table& t, const PeakReadout& p);

}  // namespace gr
