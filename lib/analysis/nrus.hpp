// The analysis of nonlinear resonant ultrasound spectroscopy (NRUS;
// gr-nrus(1)): the relative shift of the resonance, Delta omega_0 / omega_0,
// against the dynamic strain epsilon at the peak, from several drive
// amplitudes of one packing at one load. Its log-log slope tells a
// classical (Landau) nonlinearity, 2, from a hysteretic one, 1; alpha, the
// experiments' nonlinear parameter, is the coefficient of the slope-1 law,
// alpha2 that of the slope-2 law; a crossover is where the slope changes.
#pragma once
#include <string>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

// One amplitude: its resonance and the strain there (a row of gr-fit
// --peak or of gr-track).
struct NrusInput {
  double amplitude = 0, epsilon = 0, stress = 0, omega0 = 0, omega0_err = 0;
};

// omega_0 at epsilon -> 0: the smallest amplitude's row, or one given
// (gr-fit --peak of gr-modes --response, the linear response).
struct NrusReference {
  double omega0 = 0, omega0_err = 0, epsilon = 0;
  bool from_rows = true;  // the smallest amplitude's row
};

struct NrusPoint {
  NrusInput in;
  double shift = 0, shift_err = 0;  // (omega0 - ref) / ref, and its error with the reference's in quadrature
  double own_err = 0;               // omega0_err / ref: its own part
  bool reference = false;           // the reference's own row
  bool used = false;                // in the log-log fit (a softening: shift < 0)
};

// The points of inputs against ref, sorted by amplitude; with ref from the
// rows, the smallest amplitude whose omega0 is finite is the reference's
// row. A row whose omega0 is nan (no peak) stays, its shift nan, unused.
std::vector<NrusPoint> nrus_points(std::vector<NrusInput> inputs, const NrusReference& ref);

// A weighted least-squares fit of y = c x^k at a fixed k (through the
// origin): the weights 1 / sigma^2 when every sigma is finite and > 0
// (errors as fit.hpp's: the sigmas', scaled up by sqrt(chi2_dof) when chi^2
// is improbable), else unweighted (errors from the scatter, chi2_dof nan).
struct FixedSlopeFit {
  double c = 0, c_err = 0, chi2_dof = 0;
  size_t points = 0;
  bool weighted = false;
};
FixedSlopeFit fit_fixed_slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma,
                              double k);

// Where the log-log slope changes: a broken line, continuous at the knot,
// fitted against the straight one; reported when the F test gives the
// improvement a probability below crossover_probability.
inline constexpr double crossover_probability = 1e-3;
struct Crossover {
  bool found = false;
  double probability = 0;  // of the F test; nan with fewer than 5 points
  double epsilon = 0, epsilon_err = 0;
  double slope_low = 0, slope_low_err = 0, slope_high = 0, slope_high_err = 0;
};

struct NrusFit {
  size_t points = 0;  // in the log-log fit
  double slope = 0, slope_err = 0, slope_chi2_dof = 0;
  FixedSlopeFit alpha, alpha2;  // -shift = alpha epsilon, -shift = alpha2 epsilon^2
  Crossover crossover;
  std::string why;  // when there are too few points for a slope ("" otherwise)
};

// The fits of the softening -shift against epsilon over the points that
// soften (shift < 0, not the reference's own row), each point weighted by
// its own error; the reference's error, common to every point, enters each
// parameter's error as how far the parameter moves when omega0_ref moves by
// it. Fewer than 3 such points: no slope (nan) and why; fewer than 2: no
// alpha either.
NrusFit nrus_fit(const std::vector<NrusPoint>& points, const NrusReference& ref);

// gr-nrus's tables: the points, and the one row of the fit.
const Columns& nrus_point_columns();
void add_nrus_points(Table& t, const std::vector<NrusPoint>& points);
const Columns& nrus_fit_columns();
void add_nrus_fit_row(Table& t, const NrusFit& f, const NrusReference& ref);

}  // namespace gr
