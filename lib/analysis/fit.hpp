// Fits of the measurements: the resonance peak of eta(omega) and power laws
// omega_0 ~ p^beta (GSL).
#pragma once
#include <string>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

// eta(omega) = baseline + height / (1 + u^2), u = (omega - omega0) / h_left
// below omega0 and (omega - omega0) / h_right above: a split Lorentzian, whose
// two half widths let a lopsided peak (the jump of a softening resonance
// swept upward) keep its maximum at omega0. width = h_left + h_right is the
// full width at half height; Q = omega0 / width.
struct PeakFit {
  double omega0 = 0, omega0_err = 0;
  double width = 0, width_err = 0;
  double half_left = 0, half_right = 0;
  double q = 0, q_err = 0;
  double height = 0, baseline = 0;
  double lo = 0, hi = 0;  // the window fitted
  size_t points = 0;
  bool weighted = false;
  double chi2_dof = 0;  // of a weighted fit; nan unweighted
};
double lorentzian(const PeakFit& f, double x);
inline constexpr size_t peak_parameters = 5, power_law_parameters = 2;

// The standard errors of y the fits weight by: empty, or one per point. A fit
// is weighted (each point by 1 / sigma^2) when every point it fits has a
// finite sigma > 0, and unweighted otherwise. Weighted, the errors of the
// parameters are those the sigmas give, (J^T W J)^-1 unscaled, so that they
// cover the truth at their stated rate when the sigmas are right, unless
// chi^2 rejects the sigmas (chi2_improbable): then the scatter about the fit
// says they are too small, or the model does not describe the points, and
// the errors are scaled up by sqrt(chi2_dof), to those of the scatter.
// Unweighted, the errors come from the scatter about the fit.
using Sigmas = std::vector<double>;
// chi^2 = chi2_dof dof this large or larger has probability below
// improbable_chi2 when the sigmas are right.
inline constexpr double improbable_chi2 = 1e-3;
bool chi2_improbable(double chi2_dof, size_t dof);

// Fits around the maximum of y(x) (x rising): the contiguous points above a
// quarter of the peak's height over the lowest value, one more on each side,
// and at least 6 in all. Throws data_error naming source when the maximum is at an edge or no
// peak is resolved.
PeakFit fit_peak(const std::vector<double>& x, const std::vector<double>& y, const Sigmas& sigma,
                 const std::string& source);

// y = c x^beta by least squares on log y against log x; the sigma of log y
// is sigma / y.
struct PowerLawFit {
  double beta = 0, beta_err = 0;
  double c = 0, c_err = 0;
  size_t points = 0;
  bool weighted = false;
  double chi2_dof = 0;  // of a weighted fit; nan unweighted
};
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, const Sigmas& sigma,
                          const std::string& source);

// The column of y's errors gr-fit weights by: given ("none": no column), or
// else the first of Y_sem and Y_err the table has ("" when neither).
std::string error_column(const Table& in, const std::string& y, const std::string& given);
// What a fit weighted by, in words, for standard error and the history:
// column the error column ("" none), weighted whether the fit used it, and
// whether chi^2 scaled its errors up.
std::string errors_used(const std::string& column, bool weighted, double chi2_dof, size_t dof);

// gr-fit's table of a power law: one row of the fitted parameters (the
// peak's is readout.hpp's). Units written "X" and "Y" (and "X.Y", their
// product) are those of the fitted columns, "Y/X^beta" the prefactor's:
// resolve_units puts them in ("" when not known).
const Columns& power_law_columns();
void add_power_law_row(Table& t, const PowerLawFit& f);
void resolve_units(Table& t, const std::string& x_unit, const std::string& y_unit);

}  // namespace gr
