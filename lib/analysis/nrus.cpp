#include "analysis/nrus.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_multifit.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/fit.hpp"
#include "base/error.hpp"

namespace gr {

std::vector<NrusPoint> nrus_points(std::vector<NrusInput> inputs, const NrusReference& ref) {
  std::stable_sort(inputs.begin(), inputs.end(),
                   [](const NrusInput& a, const NrusInput& b) { return a.amplitude < b.amplitude; });
  std::vector<NrusPoint> out;
  bool referenced = !ref.from_rows;
  for (size_t k = 0; k < inputs.size(); ++k) {
    NrusPoint p;
    p.in = inputs[k];
    // The reference's row: the smallest amplitude with a resonance.
    p.reference = !referenced && std::isfinite(p.in.omega0);
    referenced = referenced || p.reference;
    p.shift = (p.in.omega0 - ref.omega0) / ref.omega0;
    p.own_err = p.in.omega0_err / ref.omega0;
    // d shift / d ref = -omega0 / ref^2.
    p.shift_err = p.reference ? 0.0 : std::hypot(p.own_err, p.in.omega0 / ref.omega0 * ref.omega0_err / ref.omega0);
    p.used = !p.reference && p.shift < 0 && p.in.epsilon > 0;  // false for nan
    out.push_back(p);
  }
  return out;
}

namespace {

bool usable(const std::vector<double>& sigma) {
  if (sigma.empty()) return false;
  for (double s : sigma)
    if (!std::isfinite(s) || !(s > 0)) return false;
  return true;
}

// The policy of fit.hpp: the sigmas' errors, scaled up by sqrt(chi2_dof)
// when chi^2 is improbable; unweighted, the scatter's.
double error_factor(double chi2, size_t points, size_t parameters, bool weighted, double& chi2_dof) {
  const double per_dof = points > parameters ? chi2 / static_cast<double>(points - parameters) : std::nan("");
  if (!weighted) {
    chi2_dof = std::nan("");
    return points > parameters ? std::sqrt(per_dof) : std::nan("");
  }
  chi2_dof = per_dof;
  return chi2_improbable(per_dof, points - parameters) ? std::sqrt(per_dof) : 1.0;
}

}  // namespace

FixedSlopeFit fit_fixed_slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma,
                              double k) {
  FixedSlopeFit f;
  f.points = x.size();
  f.weighted = usable(sigma);
  if (x.empty()) {
    f.c = f.c_err = f.chi2_dof = std::nan("");
    return f;
  }
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double u = std::pow(x[i], k), w = f.weighted ? 1 / (sigma[i] * sigma[i]) : 1.0;
    sxx += w * u * u;
    sxy += w * u * y[i];
  }
  f.c = sxy / sxx;
  double chi2 = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - f.c * std::pow(x[i], k), w = f.weighted ? 1 / (sigma[i] * sigma[i]) : 1.0;
    chi2 += w * r * r;
  }
  f.c_err = error_factor(chi2, x.size(), 1, f.weighted, f.chi2_dof) / std::sqrt(sxx);
  return f;
}

namespace {

// The log-log data of the softening points against the reference omega0 ref.
struct LogData {
  std::vector<double> eps, soft, sigma;  // epsilon, -shift, own error of shift
};
LogData log_data(const std::vector<NrusPoint>& points, double ref) {
  LogData d;
  for (const NrusPoint& p : points)
    if (p.used) {
      d.eps.push_back(p.in.epsilon);
      d.soft.push_back(-(p.in.omega0 - ref) / ref);
      d.sigma.push_back(p.in.omega0_err / ref);
    }
  return d;
}

struct BrokenLine {
  double chi2 = HUGE_VAL, knot = 0;
  double low = 0, low_err = 0, high = 0, high_err = 0;
};

// The broken line y = a + s1 min(x - knot, 0) + s2 max(x - knot, 0),
// weighted by w, fitted at the knot (GSL, weighted linear least squares).
BrokenLine broken_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                       double knot) {
  const size_t n = x.size();
  std::unique_ptr<gsl_matrix, void (*)(gsl_matrix*)> X(gsl_matrix_alloc(n, 3), gsl_matrix_free),
      cov(gsl_matrix_alloc(3, 3), gsl_matrix_free);
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> Y(gsl_vector_alloc(n), gsl_vector_free),
      W(gsl_vector_alloc(n), gsl_vector_free), c(gsl_vector_alloc(3), gsl_vector_free);
  for (size_t i = 0; i < n; ++i) {
    gsl_matrix_set(X.get(), i, 0, 1.0);
    gsl_matrix_set(X.get(), i, 1, std::min(x[i] - knot, 0.0));
    gsl_matrix_set(X.get(), i, 2, std::max(x[i] - knot, 0.0));
    gsl_vector_set(Y.get(), i, y[i]);
    gsl_vector_set(W.get(), i, w[i]);
  }
  std::unique_ptr<gsl_multifit_linear_workspace, void (*)(gsl_multifit_linear_workspace*)> work(
      gsl_multifit_linear_alloc(n, 3), gsl_multifit_linear_free);
  BrokenLine b;
  b.knot = knot;
  gsl_multifit_wlinear(X.get(), W.get(), Y.get(), c.get(), cov.get(), &b.chi2, work.get());
  b.low = gsl_vector_get(c.get(), 1);
  b.high = gsl_vector_get(c.get(), 2);
  b.low_err = std::sqrt(gsl_matrix_get(cov.get(), 1, 1));
  b.high_err = std::sqrt(gsl_matrix_get(cov.get(), 2, 2));
  return b;
}

// The crossover of the log data: the best knot between the second and the
// last but one point (two points on each side at least), against the
// straight line's chi^2 chi2_line.
Crossover crossover_of(const LogData& d, double chi2_line) {
  Crossover c;
  c.probability = std::nan("");
  c.epsilon = c.epsilon_err = c.slope_low = c.slope_low_err = c.slope_high = c.slope_high_err = std::nan("");
  const size_t n = d.eps.size();
  if (n < 5) return c;
  const bool weighted = usable(d.sigma);
  std::vector<double> x, y, w;
  for (size_t i = 0; i < n; ++i) {
    x.push_back(std::log(d.eps[i]));
    y.push_back(std::log(d.soft[i]));
    // The sigma of log y: sigma / y.
    w.push_back(weighted ? d.soft[i] * d.soft[i] / (d.sigma[i] * d.sigma[i]) : 1.0);
  }
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[1], hi = sorted[n - 2];
  if (!(hi > lo)) return c;
  constexpr int knots = 401;
  std::vector<BrokenLine> scan;
  BrokenLine best;
  for (int k = 0; k < knots; ++k) {
    const double knot = lo + (hi - lo) * k / (knots - 1);
    scan.push_back(broken_line(x, y, w, knot));
    if (scan.back().chi2 < best.chi2) best = scan.back();
  }
  const double dof = static_cast<double>(n - 4);
  const double per_dof = best.chi2 / dof;
  // A straight line through every point to rounding has nothing to
  // improve; a broken one through every point (per_dof 0) against a
  // straight one that misses them is a break beyond any probability.
  const double f = ((chi2_line - best.chi2) / 2) / per_dof;
  if (chi2_line <= 1e-12 * static_cast<double>(n)) c.probability = 1.0;
  else if (per_dof == 0) c.probability = 0.0;
  else c.probability = f > 0 && std::isfinite(f) ? gsl_cdf_fdist_Q(f, 2, dof) : 1.0;
  c.found = c.probability < crossover_probability;
  if (!c.found) return c;
  // The knot's interval: where chi^2 stays within chi2_dof (or 1) of its
  // least, the profile's one standard error.
  const double scale = weighted ? std::max(1.0, per_dof) : per_dof;
  double k_lo = best.knot, k_hi = best.knot;
  for (const BrokenLine& b : scan)
    if (b.chi2 <= best.chi2 + scale) {
      k_lo = std::min(k_lo, b.knot);
      k_hi = std::max(k_hi, b.knot);
    }
  const double factor = weighted ? (chi2_improbable(per_dof, n - 4) ? std::sqrt(per_dof) : 1.0) : std::sqrt(per_dof);
  c.epsilon = std::exp(best.knot);
  c.epsilon_err = c.epsilon * 0.5 * (k_hi - k_lo);
  c.slope_low = best.low;
  c.slope_low_err = factor * best.low_err;
  c.slope_high = best.high;
  c.slope_high_err = factor * best.high_err;
  return c;
}

// The fits against the reference omega0 ref, without the reference's error.
NrusFit fits_at(const std::vector<NrusPoint>& points, double ref) {
  NrusFit f;
  const LogData d = log_data(points, ref);
  f.points = d.eps.size();
  for (double s : d.soft)
    if (!(s > 0)) f.why = "a point no longer softens";
  f.alpha = fit_fixed_slope(d.eps, d.soft, d.sigma, 1);
  f.alpha2 = fit_fixed_slope(d.eps, d.soft, d.sigma, 2);
  if (f.points < 3 || !f.why.empty()) {
    if (f.why.empty()) f.why = std::to_string(f.points) + " softening points, at least 3 are needed for a slope";
    f.slope = f.slope_err = f.slope_chi2_dof = std::nan("");
    f.crossover = crossover_of({}, 0);
    return f;
  }
  const PowerLawFit law = fit_power_law(d.eps, d.soft, d.sigma, "the NRUS points");
  f.slope = law.beta;
  f.slope_err = law.beta_err;
  f.slope_chi2_dof = law.chi2_dof;
  // chi^2 of the straight line, for the F test: sum of w r^2 in the logs.
  const bool weighted = usable(d.sigma);
  double chi2 = 0;
  for (size_t i = 0; i < d.eps.size(); ++i) {
    const double r = std::log(d.soft[i]) - std::log(law.c) - law.beta * std::log(d.eps[i]);
    chi2 += (weighted ? d.soft[i] * d.soft[i] / (d.sigma[i] * d.sigma[i]) : 1.0) * r * r;
  }
  f.crossover = crossover_of(d, chi2);
  return f;
}

// sqrt(a^2 + b^2), with b nan taken as 0 (a side the reference could not move to).
double combined(double a, double b) { return std::isfinite(b) ? std::hypot(a, b) : a; }

}  // namespace

NrusFit nrus_fit(const std::vector<NrusPoint>& points, const NrusReference& ref) {
  NrusFit f = fits_at(points, ref.omega0);
  if (!(ref.omega0_err > 0) || !std::isfinite(ref.omega0_err)) return f;
  // The reference's error moves every shift together: its part of each
  // error is half the change of the parameter between omega0_ref + err and
  // omega0_ref - err (one side alone where the other makes a point harden).
  const NrusFit up = fits_at(points, ref.omega0 + ref.omega0_err), down = fits_at(points, ref.omega0 - ref.omega0_err);
  auto moved = [&](double a, double b, double centre) {
    const bool ok_a = std::isfinite(a), ok_b = std::isfinite(b);
    if (ok_a && ok_b) return 0.5 * std::fabs(a - b);
    if (ok_a) return std::fabs(a - centre);
    if (ok_b) return std::fabs(b - centre);
    return std::nan("");
  };
  const bool up_ok = up.why.empty(), down_ok = down.why.empty();
  auto side = [](bool ok, double v) { return ok ? v : std::nan(""); };
  f.slope_err = combined(f.slope_err, moved(side(up_ok, up.slope), side(down_ok, down.slope), f.slope));
  f.alpha.c_err = combined(f.alpha.c_err, moved(side(up_ok, up.alpha.c), side(down_ok, down.alpha.c), f.alpha.c));
  f.alpha2.c_err = combined(f.alpha2.c_err, moved(side(up_ok, up.alpha2.c), side(down_ok, down.alpha2.c), f.alpha2.c));
  if (f.crossover.found) {
    const Crossover& a = up.crossover;
    const Crossover& b = down.crossover;
    f.crossover.epsilon_err = combined(f.crossover.epsilon_err, moved(a.epsilon, b.epsilon, f.crossover.epsilon));
    f.crossover.slope_low_err = combined(f.crossover.slope_low_err, moved(a.slope_low, b.slope_low, f.crossover.slope_low));
    f.crossover.slope_high_err =
        combined(f.crossover.slope_high_err, moved(a.slope_high, b.slope_high, f.crossover.slope_high));
  }
  return f;
}

const Columns& nrus_point_columns() {
  static const Columns c = {
      {"amplitude", "f0", "drive amplitude A of the row read (the force on the piston is A/10)"},
      {"epsilon", "1", "dynamic strain at the peak (gr-spectrum(1), STRAIN)"},
      {"stress", "f0/a0", "dynamic stress at the peak (gr-spectrum(1), STRAIN); nan where the input has none"},
      {"omega0", "rad/t0", "the resonance read at this amplitude"},
      {"omega0_err", "rad/t0", "its standard error"},
      {"shift", "1", "Delta omega0 / omega0 = (omega0 - omega0_ref) / omega0_ref; negative where the packing softens"},
      {"shift_err", "1",
       "standard error of shift: omega0's own and the reference's in quadrature (the reference's part is common to "
       "every row; the fits take it apart)"},
      {"reference", "1", "1 on the row that is the reference (the smallest amplitude), else 0"},
      {"used", "1", "1 where the row enters the log-log fit (it softens: shift < 0), else 0"},
  };
  return c;
}

void add_nrus_points(Table& t, const std::vector<NrusPoint>& points) {
  for (const NrusPoint& p : points)
    t.add({{"amplitude", p.in.amplitude}, {"epsilon", p.in.epsilon}, {"stress", p.in.stress}, {"omega0", p.in.omega0},
           {"omega0_err", p.in.omega0_err}, {"shift", p.shift}, {"shift_err", p.shift_err},
           {"reference", p.reference ? 1.0 : 0.0}, {"used", p.used ? 1.0 : 0.0}});
}

const Columns& nrus_fit_columns() {
  static const Columns c = {
      {"omega0_ref", "rad/t0", "omega0 at epsilon -> 0 the shifts are taken against (--reference)"},
      {"omega0_ref_err", "rad/t0", "its standard error"},
      {"epsilon_ref", "1", "the reference's strain (nan where it has none)"},
      {"points", "1", "softening points in the fits"},
      {"slope", "1", "log-log slope of -Delta omega0 / omega0 against epsilon: 2 classical, 1 hysteretic"},
      {"slope_err", "1", "its standard error, the reference's part included"},
      {"slope_chi2_dof", "1", "chi^2 per degree of freedom of the log-log fit (nan unweighted)"},
      {"alpha", "1", "the nonlinear parameter of the hysteretic law: -Delta omega0 / omega0 = alpha epsilon, fitted"},
      {"alpha_err", "1", "its standard error"},
      {"alpha_chi2_dof", "1", "chi^2 per degree of freedom of that law (near 1 where it describes the points)"},
      {"alpha2", "1", "the coefficient of the classical law: -Delta omega0 / omega0 = alpha2 epsilon^2, fitted"},
      {"alpha2_err", "1", "its standard error"},
      {"alpha2_chi2_dof", "1", "chi^2 per degree of freedom of that law"},
      {"crossover", "1",
       "the strain where the log-log slope changes (a broken line better than a straight one at probability below "
       "0.001); nan where the data show none or hold fewer than 5 points"},
      {"crossover_err", "1", "its standard error"},
      {"crossover_prob", "1",
       "the F test's probability of the broken line's improvement with no break (nan with fewer than 5 points)"},
      {"slope_low", "1", "the log-log slope below the crossover"},
      {"slope_low_err", "1", "its standard error"},
      {"slope_high", "1", "the log-log slope above the crossover"},
      {"slope_high_err", "1", "its standard error"},
  };
  return c;
}

void add_nrus_fit_row(Table& t, const NrusFit& f, const NrusReference& ref) {
  const Crossover& c = f.crossover;
  const double nan = std::nan("");
  t.add({{"omega0_ref", ref.omega0}, {"omega0_ref_err", ref.omega0_err}, {"epsilon_ref", ref.epsilon},
         {"points", static_cast<double>(f.points)}, {"slope", f.slope}, {"slope_err", f.slope_err},
         {"slope_chi2_dof", f.slope_chi2_dof}, {"alpha", f.alpha.c}, {"alpha_err", f.alpha.c_err},
         {"alpha_chi2_dof", f.alpha.chi2_dof}, {"alpha2", f.alpha2.c}, {"alpha2_err", f.alpha2.c_err},
         {"alpha2_chi2_dof", f.alpha2.chi2_dof}, {"crossover", c.found ? c.epsilon : nan},
         {"crossover_err", c.found ? c.epsilon_err : nan}, {"crossover_prob", c.probability},
         {"slope_low", c.found ? c.slope_low : nan}, {"slope_low_err", c.found ? c.slope_low_err : nan},
         {"slope_high", c.found ? c.slope_high : nan}, {"slope_high_err", c.found ? c.slope_high_err : nan}});
}

}  // namespace gr
