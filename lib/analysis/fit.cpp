#include "analysis/fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.hpp"

namespace gr {

double lorentzian(const PeakFit& f, double x) {
  const double u = (x - f.omega0) / (x < f.omega0 ? f.half_left : f.half_right);
  return f.baseline + f.height / (1 + u * u);
}

namespace {

struct Points {
  const double* x;
  const double* y;
  size_t n;
};

enum { P_OMEGA0, P_LEFT, P_RIGHT, P_HEIGHT, P_BASELINE, P_COUNT };
static_assert(P_COUNT == peak_parameters);

PeakFit from_parameters(const gsl_vector* p) {
  PeakFit f;
  f.omega0 = gsl_vector_get(p, P_OMEGA0);
  f.half_left = gsl_vector_get(p, P_LEFT);
  f.half_right = gsl_vector_get(p, P_RIGHT);
  f.height = gsl_vector_get(p, P_HEIGHT);
  f.baseline = gsl_vector_get(p, P_BASELINE);
  return f;
}

int residuals(const gsl_vector* p, void* data, gsl_vector* r) {
  const Points* d = static_cast<const Points*>(data);
  const PeakFit f = from_parameters(p);
  for (size_t i = 0; i < d->n; ++i) gsl_vector_set(r, i, lorentzian(f, d->x[i]) - d->y[i]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* data, gsl_matrix* j) {
  const Points* d = static_cast<const Points*>(data);
  const PeakFit f = from_parameters(p);
  for (size_t i = 0; i < d->n; ++i) {
    const bool left = d->x[i] < f.omega0;
    const double half = left ? f.half_left : f.half_right;
    const double u = (d->x[i] - f.omega0) / half;
    const double den = 1 + u * u;
    const double du = -2 * f.height * u / (den * den);  // d model / d u
    gsl_matrix_set(j, i, P_OMEGA0, -du / half);
    gsl_matrix_set(j, i, P_LEFT, left ? -du * u / half : 0.0);
    gsl_matrix_set(j, i, P_RIGHT, left ? 0.0 : -du * u / half);
    gsl_matrix_set(j, i, P_HEIGHT, 1 / den);
    gsl_matrix_set(j, i, P_BASELINE, 1.0);
  }
  return GSL_SUCCESS;
}
// Whether sigma weights the points [a, b] (see Sigmas), and 1 / sigma^2
// there, or 1 for an unweighted fit.
bool weighted(const Sigmas& sigma, size_t a, size_t b) {
  if (sigma.empty()) return false;
  for (size_t i = a; i <= b; ++i)
    if (!std::isfinite(sigma[i]) || !(sigma[i] > 0)) return false;
  return true;
}
std::vector<double> weights(const Sigmas& sigma, size_t a, size_t b, bool use) {
  std::vector<double> w(b - a + 1, 1.0);
  if (use)
    for (size_t i = a; i <= b; ++i) w[i - a] = 1 / (sigma[i] * sigma[i]);
  return w;
}

// The factor of the covariance (J^T W J)^-1 that gives the parameters'
// errors, from the sum of the weighted squared residuals (see Sigmas).
struct ErrorScale {
  double covariance, chi2_dof;
};
ErrorScale error_scale(double chi2, size_t points, size_t parameters, bool use) {
  const double per_dof = points > parameters ? chi2 / static_cast<double>(points - parameters) : std::nan("");
  if (!use) return {points > parameters ? per_dof : 0.0, std::nan("")};
  return {chi2_improbable(per_dof, points - parameters) ? per_dof : 1.0, per_dof};
}

}  // namespace

bool chi2_improbable(double chi2_dof, size_t dof) {
  return dof > 0 && std::isfinite(chi2_dof) &&
         gsl_cdf_chisq_Q(chi2_dof * static_cast<double>(dof), static_cast<double>(dof)) < improbable_chi2;
}

PeakFit fit_peak(const std::vector<double>& x, const std::vector<double>& y, const Sigmas& sigma,
                 const std::string& source) {
  const size_t n = x.size();
  if (n < 6) throw data_error(source, "no peak resolved: " + std::to_string(n) + " points, at least 6 are needed");
  if (!sigma.empty() && sigma.size() != n) throw std::invalid_argument("one sigma a point");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw data_error(source, "a value is not finite");
  for (size_t i = 1; i < n; ++i)
    if (!(x[i] > x[i - 1])) throw data_error(source, "the x column must rise strictly");
  const size_t top = static_cast<size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  if (top == 0 || top == n - 1)
    throw data_error(source, "the maximum is at the edge of the sweep (x = " + message_number(x[top]) +
                                 "): extend the sweep past the peak");
  const double low = *std::min_element(y.begin(), y.end());
  const double level = low + 0.25 * (y[top] - low);
  size_t a = top, b = top;
  while (a > 0 && y[a - 1] >= level) --a;
  while (b + 1 < n && y[b + 1] >= level) ++b;
  if (a > 0) --a;
  if (b + 1 < n) ++b;
  while (b - a + 1 < 6) {  // the 5 parameters need 6 points at the least
    if (a > 0) --a;
    if (b - a + 1 < 6 && b + 1 < n) ++b;
  }
  const size_t m = b - a + 1;
  Points pts{x.data() + a, y.data() + a, m};

  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = m;
  fdf.p = P_COUNT;
  fdf.params = &pts;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, m, P_COUNT);
  // Start: the maximum, the half widths at half height, the lowest value.
  const double half_level = low + 0.5 * (y[top] - low);
  double half_lo = x[top], half_hi = x[top];
  for (size_t i = top; i > a && y[i - 1] >= half_level; --i) half_lo = x[i - 1];
  for (size_t i = top; i < b && y[i + 1] >= half_level; ++i) half_hi = x[i + 1];
  const double spacing = 0.5 * (x[top + 1] - x[top - 1]);
  double start[P_COUNT] = {x[top], std::max(x[top] - half_lo, 0.5 * spacing), std::max(half_hi - x[top], 0.5 * spacing),
                           y[top] - low, low};
  gsl_vector_view p0 = gsl_vector_view_array(start, P_COUNT);
  const bool use = weighted(sigma, a, b);
  std::vector<double> wts = weights(sigma, a, b, use);
  gsl_vector_view wv = gsl_vector_view_array(wts.data(), m);
  gsl_multifit_nlinear_winit(&p0.vector, &wv.vector, &fdf, w);
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, w);

  PeakFit f = from_parameters(gsl_multifit_nlinear_position(w));
  f.half_left = std::fabs(f.half_left);
  f.half_right = std::fabs(f.half_right);
  f.width = f.half_left + f.half_right;
  f.lo = x[a];
  f.hi = x[b];
  f.points = m;
  gsl_matrix* covar = gsl_matrix_alloc(P_COUNT, P_COUNT);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar);
  double chi2 = 0;
  gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chi2);
  // The residuals and the Jacobian are weighted: covar is (J^T W J)^-1.
  const ErrorScale scale = error_scale(chi2, m, P_COUNT, use);
  f.weighted = use;
  f.chi2_dof = scale.chi2_dof;
  auto cov = [&](int i, int k) { return scale.covariance * gsl_matrix_get(covar, i, k); };
  f.omega0_err = std::sqrt(cov(P_OMEGA0, P_OMEGA0));
  f.width_err = std::sqrt(std::max(0.0, cov(P_LEFT, P_LEFT) + cov(P_RIGHT, P_RIGHT) + 2 * cov(P_LEFT, P_RIGHT)));
  const double cov_w0 = cov(P_OMEGA0, P_LEFT) + cov(P_OMEGA0, P_RIGHT);
  gsl_matrix_free(covar);
  gsl_multifit_nlinear_free(w);

  if (status != GSL_SUCCESS || !(f.height > 0) || !(f.width > 0) || !std::isfinite(f.omega0) ||
      f.omega0 < f.lo || f.omega0 > f.hi)
    throw data_error(source, "no resonance peak resolved around x = " + message_number(x[top]) +
                                 " (the fit did not settle inside the window " + message_number(f.lo) + " to " +
                                 message_number(f.hi) + ")");
  f.q = f.omega0 / f.width;
  const double r0 = f.omega0_err / f.omega0, rw = f.width_err / f.width;
  f.q_err = f.q * std::sqrt(std::max(0.0, r0 * r0 + rw * rw - 2 * cov_w0 / (f.omega0 * f.width)));
  return f;
}

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, const Sigmas& sigma,
                          const std::string& source) {
  const size_t n = x.size();
  if (n < 3) throw data_error(source, "a power law needs at least 3 points, got " + std::to_string(n));
  if (!sigma.empty() && sigma.size() != n) throw std::invalid_argument("one sigma a point");
  std::vector<double> lx(n), ly(n);
  for (size_t i = 0; i < n; ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw data_error(source, "a power law needs positive values; row " + std::to_string(i + 1) + " has x = " +
                                   message_number(x[i]) + ", y = " + message_number(y[i]));
    lx[i] = std::log(x[i]);
    ly[i] = std::log(y[i]);
  }
  const bool use = weighted(sigma, 0, n - 1);
  std::vector<double> w = weights(sigma, 0, n - 1, use);
  for (size_t i = 0; i < n && use; ++i) w[i] *= y[i] * y[i];  // sigma of log y: sigma / y
  double c0, c1, cov00, cov01, cov11, chi2;
  gsl_fit_wlinear(lx.data(), 1, w.data(), 1, ly.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &chi2);
  const ErrorScale scale = error_scale(chi2, n, power_law_parameters, use);
  PowerLawFit f;
  f.beta = c1;
  f.beta_err = std::sqrt(scale.covariance * cov11);
  f.c = std::exp(c0);
  f.c_err = f.c * std::sqrt(scale.covariance * cov00);
  f.points = n;
  f.weighted = use;
  f.chi2_dof = scale.chi2_dof;
  return f;
}

namespace {

Column chi2_column() {
  return {"chi2_dof", "1",
          "chi^2 per degree of freedom of a weighted fit (near 1 when the errors of Y describe its scatter); nan "
          "when unweighted"};
}

}  // namespace

std::string error_column(const Table& in, const std::string& y, const std::string& given) {
  if (given == "none") return "";
  if (!given.empty()) return given;
  for (const char* suffix : {"_sem", "_err"})
    if (in.has_column(y + suffix)) return y + suffix;
  return "";
}

std::string errors_used(const std::string& column, bool weighted, double chi2_dof, size_t dof) {
  if (column.empty()) return "unweighted (no errors of Y); errors from the scatter about the fit";
  if (!weighted)
    return "unweighted (" + column + " is not a finite positive number at every point fitted); errors from the "
           "scatter about the fit";
  const std::string chi2 = "chi2_dof " + message_number(chi2_dof) + ", " + std::to_string(dof) + " degrees of freedom";
  if (!chi2_improbable(chi2_dof, dof)) return "weighted by 1 / " + column + "^2; errors from " + column + " (" + chi2 + ")";
  return "weighted by 1 / " + column + "^2; errors from the scatter about the fit, " + column + "'s scaled up by sqrt(" +
         "chi2_dof) = " + message_number(std::sqrt(chi2_dof)) + " (" + chi2 + "; chi^2 this large has probability " +
         message_number(gsl_cdf_chisq_Q(chi2_dof * static_cast<double>(dof), static_cast<double>(dof))) +
         ": the points scatter more than " + column + " says, or the model does not describe them)";
}

const Columns& power_law_columns() {
  static const Columns c = {
      {"beta", "1", "exponent of Y = c X^beta"},
      {"beta_err", "1", "standard error of beta"},
      {"c", "Y/X^beta", "prefactor c, in the unit of Y over that of X to the power beta (the units line writes "
                        "it so: (rad/t0)/f0^beta)"},
      {"c_err", "Y/X^beta", "standard error of c"},
      {"points", "1", "number of points fitted"},
      chi2_column(),
  };
  return c;
}

namespace {

// The unit of c in Y = c X^beta, Y's over X's to the power beta, beta the
// fitted exponent (its column): (rad/t0)/f0^beta; "" when either is unknown.
std::string prefactor_unit(const std::string& x_unit, const std::string& y_unit) {
  if (x_unit.empty() || y_unit.empty()) return "";
  if (x_unit == "1") return y_unit;
  auto factor = [](const std::string& u) { return u.find_first_of("/^*") == std::string::npos ? u : "(" + u + ")"; };
  return factor(y_unit) + "/" + factor(x_unit) + "^beta";
}

}  // namespace

void resolve_units(Table& t, const std::string& x_unit, const std::string& y_unit) {
  for (auto& u : t.units) {
    if (u == "X") u = x_unit;
    else if (u == "Y") u = y_unit;
    else if (u == "X.Y") u = y_unit == "1" || x_unit.empty() ? x_unit : y_unit.empty() ? "" : x_unit + "." + y_unit;
    else if (u == "Y/X^beta") u = prefactor_unit(x_unit, y_unit);
  }
}

void add_power_law_row(Table& t, const PowerLawFit& f) {
  t.add({{"beta", f.beta}, {"beta_err", f.beta_err}, {"c", f.c}, {"c_err", f.c_err},
         {"points", static_cast<double>(f.points)}, {"chi2_dof", f.chi2_dof}});
}

}  // namespace gr
