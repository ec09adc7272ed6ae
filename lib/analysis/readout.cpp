#include "analysis/readout.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "analysis/jumps.hpp"
#include "base/error.hpp"

namespace gr {

Readout parse_readout(const std::string& text) {
  if (text == "max") return Readout::max;
  if (text == "local") return Readout::local;
  if (text == "lorentzian") return Readout::lorentzian;
  throw std::invalid_argument("must be max, local or lorentzian, got '" + text + "'");
}

std::string readout_name(Readout r) {
  switch (r) {
    case Readout::max: return "max";
    case Readout::local: return "local";
    case Readout::lorentzian: return "lorentzian";
  }
  return "";
}

std::string readout_meaning(Readout r) {
  switch (r) {
    case Readout::max: return "omega0 is the X of the largest Y measured";
    case Readout::local:
      return "omega0 is the top of the curve the sweep followed, between grid points: the vertex of the parabola "
             "through the largest Y and its neighbours, or at a jump onto the largest Y the middle of the jump's "
             "bracket";
    case Readout::lorentzian: return "omega0 is the maximum of the split Lorentzian fitted about the peak";
  }
  return "";
}

namespace {

size_t argmax(const std::vector<double>& y) {
  return static_cast<size_t>(std::max_element(y.begin(), y.end()) - y.begin());
}

bool usable(const Sigmas& s) {
  if (s.empty()) return false;
  for (double v : s)
    if (!std::isfinite(v) || !(v > 0)) return false;
  return true;
}

// The vertex of the parabola through three points (x rising, the middle one
// highest or as high): it lies between the middles of the two intervals.
double vertex3(double x0, double x1, double x2, double y0, double y1, double y2) {
  // The slopes d0, d1 hold at the middles of the two intervals; y'' = 2a.
  const double d0 = (y1 - y0) / (x1 - x0), d1 = (y2 - y1) / (x2 - x1);
  const double a = (d1 - d0) / (x2 - x0);
  if (!(a < 0)) return x1;  // flat: no vertex; the middle point
  return 0.5 * (x0 + x1) - d0 / (2 * a);
}

// The parabola through the three points, at u.
double parabola(double x0, double x1, double x2, double y0, double y1, double y2, double u) {
  return y0 * (u - x1) * (u - x2) / ((x0 - x1) * (x0 - x2)) + y1 * (u - x0) * (u - x2) / ((x1 - x0) * (x1 - x2)) +
         y2 * (u - x0) * (u - x1) / ((x2 - x0) * (x2 - x1));
}

// The vertex of the quadratic fitted by least squares to the points a..b
// (unweighted: a shape, not a noise model), or nan when it has none.
double vertex_lsq(const std::vector<double>& x, const std::vector<double>& y, size_t a, size_t b) {
  const double c = x[(a + b) / 2];  // centred, for conditioning
  double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};
  for (size_t i = a; i <= b; ++i) {
    const double u = x[i] - c;
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      if (k < 3) t[k] += p * y[i];
      s[k] += p;
      p *= u;
    }
  }
  // Normal equations for y = c0 + c1 u + c2 u^2, by Cramer's rule.
  const double m[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}};
  auto det = [](const double q[3][3]) {
    return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) - q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
           q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
  };
  const double d = det(m);
  double m1[3][3], m2[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m1[i][j] = j == 1 ? t[i] : m[i][j];
      m2[i][j] = j == 2 ? t[i] : m[i][j];
    }
  const double c1 = det(m1) / d, c2 = det(m2) / d;
  if (!(c2 < 0) || !std::isfinite(c1)) return std::nan("");
  return c - c1 / (2 * c2);
}


// One evaluation of a model-free readout on one y: omega0, its grid term,
// the peak's Y there, the points used and how it was read.
struct Value {
  double omega0 = 0, grid = 0, peak = 0;
  size_t a = 0, b = 0;  // the points used, a..b
  std::string how;
  bool parabola = false;
};

Value max_value(const std::vector<double>& x, const std::vector<double>& y, size_t k) {
  Value v;
  v.omega0 = x[k];
  v.grid = 0.25 * (x[k + 1] - x[k - 1]);
  v.peak = y[k];
  v.a = k - 1;
  v.b = k + 1;
  v.how = "half the spacing to its neighbours";
  return v;
}

Value local_value(const SweptCurve& c, const std::vector<double>& y, size_t k) {
  const std::vector<double>& x = c.x;
  const std::vector<Jump> jumps = find_jumps(x, y, c.sigma);
  // The neighbours of the largest Y in the order the sweep took them.
  const size_t before = c.direction < 0 ? k + 1 : k - 1, after = c.direction < 0 ? k - 1 : k + 1;
  Value v;
  v.peak = y[k];
  if (const Jump* j = jump_at(jumps, k, before)) {
    // The sweep jumped onto the largest Y: the curve it followed was highest
    // right after the jump, which lies somewhere in the bracket.
    v.omega0 = j->middle();
    v.grid = 0.5 * (j->hi - j->lo);
    v.a = j->at;
    v.b = j->end;
    v.how = "the sweep jumped onto the largest Y: the middle of the jump's bracket, and half the bracket";
    return v;
  }
  if (jump_at(jumps, k, after)) {
    // The sweep fell off its branch right after the largest Y: the top of
    // the branch lies between the two neighbours, the jump on one side.
    v.omega0 = x[k];
    v.grid = 0.5 * (x[k + 1] - x[k - 1]);
    v.a = k - 1;
    v.b = k + 1;
    v.how = "the sweep jumped off its branch right after the largest Y: that frequency, and half the interval "
            "between its neighbours";
    return v;
  }
  v.omega0 = vertex3(x[k - 1], x[k], x[k + 1], y[k - 1], y[k], y[k + 1]);
  v.peak = parabola(x[k - 1], x[k], x[k + 1], y[k - 1], y[k], y[k + 1], v.omega0);
  v.a = k - 1;
  v.b = k + 1;
  v.parabola = true;
  // What the grid leaves open: how far the vertex moves when two more
  // points of the same branch enter (a quadratic fitted to five).
  const bool five = k >= 2 && k + 2 < x.size() && !jump_at(jumps, k - 2, k - 1) && !jump_at(jumps, k + 1, k + 2);
  const double v5 = five ? vertex_lsq(x, y, k - 2, k + 2) : std::nan("");
  if (std::isfinite(v5)) {
    v.grid = std::fabs(v.omega0 - v5);
    v.how = "the vertex of the parabola through the largest Y and its neighbours; grid: its distance from the "
            "vertex of the quadratic fitted to the five points about it";
  } else {
    v.grid = 0.25 * (x[k + 1] - x[k - 1]);
    v.how = "the vertex of the parabola through the largest Y and its neighbours; grid: half the spacing to the "
            "neighbours (fewer than five points of one branch about it)";
  }
  return v;
}

// The model-free width: where the curve crosses half its height over the
// baseline (the lowest Y of the branch), by linear interpolation from the
// peak outward; nan on a side where it does not come down so far. The grid
// term of each crossing is half the interval it lies in.
struct Width {
  double left = std::nan(""), right = std::nan("");
  double grid = 0;
};
Width width_of(const std::vector<double>& x, const std::vector<double>& y, size_t k, double peak, double baseline) {
  const double level = baseline + 0.5 * (peak - baseline);
  Width w;
  double g2 = 0;
  for (size_t i = k; i > 0; --i)
    if (y[i - 1] < level) {
      w.left = x[i - 1] + (x[i] - x[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
      g2 += 0.25 * (x[i] - x[i - 1]) * (x[i] - x[i - 1]);
      break;
    }
  for (size_t i = k; i + 1 < x.size(); ++i)
    if (y[i + 1] < level) {
      w.right = x[i] + (x[i + 1] - x[i]) * (y[i] - level) / (y[i] - y[i + 1]);
      g2 += 0.25 * (x[i + 1] - x[i]) * (x[i + 1] - x[i]);
      break;
    }
  w.grid = std::sqrt(g2);
  return w;
}

// The standard deviation of the finite values of v (0 for fewer than 2).
double spread(const std::vector<double>& v) {
  double n = 0, mean = 0, m2 = 0;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    n += 1;
    const double d = x - mean;
    mean += d / n;
    m2 += d * (x - mean);
  }
  return n > 1 ? std::sqrt(m2 / (n - 1)) : 0.0;
}

void model_free(const SweptCurve& c, Readout r, PeakReadout& p) {
  const std::vector<double>& x = c.x;
  const size_t k = argmax(c.y);
  auto value = [&](const std::vector<double>& y, size_t top) {
    return r == Readout::max ? max_value(x, y, top) : local_value(c, y, top);
  };
  const Value v = value(c.y, k);
  const double baseline = *std::min_element(c.y.begin(), c.y.end());
  const Width w = width_of(x, c.y, k, v.peak, baseline);
  p.omega0 = v.omega0;
  p.omega0_grid = v.grid;
  p.height = v.peak - baseline;
  p.baseline = baseline;
  p.width = w.right - w.left;
  p.half_left = v.omega0 - w.left;
  p.half_right = w.right - v.omega0;
  p.lo = x[v.a];
  p.hi = x[v.b];
  p.points = v.b - v.a + 1;
  p.weighted = false;
  p.chi2_dof = std::nan("");
  if (v.parabola)
    for (int j = 0; j < 50; ++j) {
      const double u = x[v.a] + (x[v.b] - x[v.a]) * j / 49.0;
      p.curve.push_back({u, parabola(x[k - 1], x[k], x[k + 1], c.y[k - 1], c.y[k], c.y[k + 1], u)});
    }
  // The statistical part: the spread over resamplings within sigma.
  double stat = 0, width_stat = 0;
  const bool noisy = usable(c.sigma);
  if (noisy) {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), 1);
    std::vector<double> omegas, widths, y(c.y.size());
    for (int draw = 0; draw < resamplings; ++draw) {
      for (size_t i = 0; i < y.size(); ++i) y[i] = c.y[i] + c.sigma[i] * gsl_ran_gaussian_ziggurat(rng.get(), 1.0);
      const size_t top = argmax(y);
      if (top == 0 || top + 1 == y.size()) continue;  // a draw whose peak left the sweep counts for nothing
      const Value d = value(y, top);
      const Width dw = width_of(x, y, top, d.peak, *std::min_element(y.begin(), y.end()));
      omegas.push_back(d.omega0);
      widths.push_back(dw.right - dw.left);
    }
    stat = spread(omegas);
    width_stat = spread(widths);
  }
  p.omega0_stat = stat;
  p.omega0_err = std::hypot(stat, v.grid);
  p.width_err = std::isfinite(p.width) ? std::hypot(width_stat, w.grid) : std::nan("");
  p.errors = "readout " + readout_name(r) + ": " + readout_meaning(r) + "; omega0_err: " + v.how + " (" +
             message_number(v.grid) + ") and, in quadrature, " +
             (noisy ? "the spread of omega0 over " + std::to_string(resamplings) + " resamplings of Y within its errors (" +
                          message_number(stat) + ")"
                    : std::string("no statistical part (no usable errors of Y: taken as 0)"));
}

void lorentzian_readout(const SweptCurve& c, PeakReadout& p, const std::string& source) {
  try {
    p.fit = fit_peak(c.x, c.y, c.sigma, source);
  } catch (const Error& e) {
    if (e.code() != exit_data) throw;
    p.found = false;
    p.why = e.what();
    return;
  }
  const PeakFit& f = p.fit;
  p.omega0 = f.omega0;
  p.omega0_stat = f.omega0_err;
  // What the grid leaves open. Where chi^2 rejects the model, the points
  // the window holds decide where a model that does not describe the curve
  // puts its maximum: how far omega0 moves when the outermost point of the
  // window on each side is left out (a fit chi^2 accepts has its covariance
  // for that; an unweighted one, its scatter, which a model that does not
  // describe the curve makes large). And where a half width is
  // narrower than the grid's spacing at omega0, the fitted maximum lies
  // between points that do not sample it: half that spacing, at least.
  size_t i = 0;
  while (i + 2 < c.x.size() && c.x[i + 1] < f.omega0) ++i;
  const double spacing = c.x[i + 1] - c.x[i];
  const double narrow = std::min(f.half_left, f.half_right) < spacing ? 0.5 * spacing : 0.0;
  double moved = 0;
  size_t a = 0, b = c.x.size() - 1;
  while (c.x[a] < f.lo) ++a;
  while (c.x[b] > f.hi) --b;
  const bool rejected = f.weighted && chi2_improbable(f.chi2_dof, f.points - peak_parameters);
  if (rejected && b - a + 1 >= 8) {
    auto part = [&](const std::vector<double>& v) {
      return std::vector<double>(v.begin() + static_cast<long>(a + 1), v.begin() + static_cast<long>(b));
    };
    try {
      moved = std::fabs(fit_peak(part(c.x), part(c.y), c.sigma.empty() ? c.sigma : part(c.sigma), source).omega0 - f.omega0);
    } catch (const Error&) {
      moved = 0.5 * (f.hi - f.lo);  // the narrower window holds no peak the model settles on
    }
  }
  p.omega0_grid = std::max(narrow, moved);
  p.omega0_err = std::hypot(p.omega0_stat, p.omega0_grid);
  p.width = f.width;
  p.width_err = f.width_err;
  p.half_left = f.half_left;
  p.half_right = f.half_right;
  p.height = f.height;
  p.baseline = f.baseline;
  p.lo = f.lo;
  p.hi = f.hi;
  p.points = f.points;
  p.weighted = f.weighted;
  p.chi2_dof = f.chi2_dof;
  for (int k = 0; k < 200; ++k) {
    const double u = f.lo + (f.hi - f.lo) * k / 199.0;
    p.curve.push_back({u, lorentzian(f, u)});
  }
  // The fit's own errors are said by the caller, who knows what it weighted by.
  if (p.omega0_grid > 0)
    p.errors = "omega0_err holds, in quadrature, omega0_grid = " + message_number(p.omega0_grid) +
               (narrow >= moved ? ", half the spacing at omega0: a fitted half width is narrower than the grid"
                                : ", how far omega0 moves without the outermost point of the window on each side");
}

}  // namespace

SweptCurve swept_curve(const Table& t, const std::string& x, const std::string& y, const std::string& err,
                       const std::string& source) {
  const size_t cx = t.column(x, source), cy = t.column(y, source);
  const size_t ce = err.empty() ? cy : t.column(err, source);
  SweptCurve c;
  for (const auto& row : t.rows) {
    c.x.push_back(row[cx]);
    c.y.push_back(row[cy]);
    if (!err.empty()) c.sigma.push_back(row[ce]);
  }
  if (t.has_column("branch") && !t.rows.empty()) c.direction = t.rows[0][t.column("branch", source)] < 0 ? -1 : 1;
  return c;
}

PeakReadout read_peak(const SweptCurve& c, Readout r, const std::string& source) {
  const size_t n = c.x.size();
  if (!c.sigma.empty() && c.sigma.size() != n) throw std::invalid_argument("one sigma a point");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) throw data_error(source, "a value is not finite");
  for (size_t i = 1; i < n; ++i)
    if (!(c.x[i] > c.x[i - 1])) throw data_error(source, "the x column must rise strictly");
  PeakReadout p;
  p.readout = r;
  p.found = true;
  if (n < 3) {
    p.found = false;
    p.why = "no peak resolved: " + std::to_string(n) + " points, at least 3 are needed";
    return p;
  }
  const size_t k = argmax(c.y);
  if (k == 0 || k == n - 1) {
    p.found = false;
    p.why = "the maximum is at the edge of the sweep (x = " + message_number(c.x[k]) + "): extend the sweep past the peak";
    return p;
  }
  if (r == Readout::lorentzian) lorentzian_readout(c, p, source);
  else model_free(c, r, p);
  if (!p.found) return p;
  p.q = p.omega0 / p.width;
  p.q_err = p.q * std::hypot(p.omega0_err / p.omega0, p.width_err / p.width);
  if (r == Readout::lorentzian) p.q_err = std::hypot(p.fit.q_err, p.q * p.omega0_grid / p.omega0);
  const std::vector<Jump> jumps = find_jumps(c.x, c.y, c.sigma);
  const Jump* j = largest_jump(jumps);
  p.jump_lo = j ? j->lo : std::nan("");
  p.jump_hi = j ? j->hi : std::nan("");
  return p;
}

const Columns& peak_columns() {
  static const Columns c = {
      {"omega0", "X", "resonance omega_0, as the readout reads it (see READOUTS)"},
      {"omega0_err", "X", "standard error of omega0: omega0_stat and omega0_grid in quadrature"},
      {"omega0_stat", "X", "the statistical part of omega0_err (from the errors of Y)"},
      {"omega0_grid", "X", "what the frequency grid cannot resolve, the other part of omega0_err (see READOUTS)"},
      {"width", "X", "full width at half height, half_left + half_right; nan where the curve does not fall so far"},
      {"width_err", "X", "standard error of width"},
      {"Q", "1", "quality factor omega0 / width"},
      {"Q_err", "1", "standard error of Q"},
      {"half_left", "X", "half width below omega0"},
      {"half_right", "X", "half width above omega0"},
      {"height", "Y", "height of the peak over the baseline"},
      {"baseline", "Y", "baseline: the fitted curve's, or the lowest Y of the branch"},
      {"lo", "X", "lowest X the readout used (the fitted window)"},
      {"hi", "X", "highest X the readout used"},
      {"points", "1", "number of points the readout used"},
      {"chi2_dof", "1",
       "chi^2 per degree of freedom of the lorentzian's weighted fit (near 1 when the errors of Y describe its "
       "scatter); nan when unweighted, and for max and local"},
      {"jump_lo", "X", "the lower end of the bracket of the branch's largest jump in Y (see JUMPS); nan when none"},
      {"jump_hi", "X", "the upper end of that bracket"},
  };
  return c;
}

void add_peak_row(Table& t, const PeakReadout& p) {
  t.add({{"omega0", p.omega0}, {"omega0_err", p.omega0_err}, {"omega0_stat", p.omega0_stat},
         {"omega0_grid", p.omega0_grid}, {"width", p.width}, {"width_err", p.width_err}, {"Q", p.q},
         {"Q_err", p.q_err}, {"half_left", p.half_left}, {"half_right", p.half_right}, {"height", p.height},
         {"baseline", p.baseline}, {"lo", p.lo}, {"hi", p.hi}, {"points", static_cast<double>(p.points)},
         {"chi2_dof", p.chi2_dof}, {"jump_lo", p.jump_lo}, {"jump_hi", p.jump_hi}});
}

}  // namespace gr
