#include "analysis/hysteresis.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/jumps.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

// The integral of the linear interpolation of y(x) over [lo, hi] (inside
// the points), and the weight of each point in it.
double trapezoid(const SweptCurve& c, double lo, double hi, std::vector<double>& weight) {
  weight.assign(c.x.size(), 0.0);
  double sum = 0;
  for (size_t i = 0; i + 1 < c.x.size(); ++i) {
    const double a = std::max(lo, c.x[i]), b = std::min(hi, c.x[i + 1]);
    if (!(b > a)) continue;
    const double h = c.x[i + 1] - c.x[i];
    // The interval [a, b] of [x_i, x_i+1]: the line's integral there, split
    // between the two points it interpolates.
    const double ua = (a - c.x[i]) / h, ub = (b - c.x[i]) / h;
    const double wi = (b - a) * (1 - 0.5 * (ua + ub)), wj = (b - a) * 0.5 * (ua + ub);
    weight[i] += wi;
    weight[i + 1] += wj;
    sum += wi * c.y[i] + wj * c.y[i + 1];
  }
  return sum;
}

double variance(const SweptCurve& c, const std::vector<double>& weight) {
  double v = 0;
  for (size_t i = 0; i < weight.size(); ++i)
    if (!c.sigma.empty() && std::isfinite(c.sigma[i])) v += weight[i] * weight[i] * c.sigma[i] * c.sigma[i];
  return v;
}

}  // namespace

Hysteresis hysteresis(const SweptCurve& up, const SweptCurve& down, const std::string& source) {
  Hysteresis h;
  const Jump* ju = nullptr;
  const Jump* jd = nullptr;
  const std::vector<Jump> jumps_up = find_jumps(up.x, up.y, up.sigma), jumps_down = find_jumps(down.x, down.y, down.sigma);
  ju = largest_jump(jumps_up);
  jd = largest_jump(jumps_down);
  const double nan = std::nan("");
  h.up = ju ? ju->middle() : nan;
  h.up_err = ju ? 0.5 * (ju->hi - ju->lo) : nan;
  h.down = jd ? jd->middle() : nan;
  h.down_err = jd ? 0.5 * (jd->hi - jd->lo) : nan;
  h.width = h.up - h.down;
  h.width_err = std::hypot(h.up_err, h.down_err);
  if (up.x.size() < 2 || down.x.size() < 2) throw data_error(source, "a branch of fewer than 2 points has no area");
  h.lo = std::max(up.x.front(), down.x.front());
  h.hi = std::min(up.x.back(), down.x.back());
  if (!(h.hi > h.lo)) throw data_error(source, "the up and down branches span no common range of X");
  std::vector<double> wu, wd;
  h.area = trapezoid(down, h.lo, h.hi, wd) - trapezoid(up, h.lo, h.hi, wu);
  h.area_stat = std::sqrt(variance(up, wu) + variance(down, wd));
  double g2 = 0;
  for (const Jump* j : {ju, jd})
    if (j && j->lo >= h.lo && j->hi <= h.hi) g2 += std::pow(0.5 * std::fabs(j->size()) * (j->hi - j->lo), 2);
  h.area_grid = std::sqrt(g2);
  h.area_err = std::hypot(h.area_stat, h.area_grid);
  return h;
}

const Columns& hysteresis_columns() {
  static const Columns c = {
      {"jump_up", "X", "where the up branch jumps: the middle of the bracket of its largest jump; nan when none"},
      {"jump_up_err", "X", "half that bracket: the grid places the jump no closer"},
      {"jump_down", "X", "where the down branch jumps, likewise"},
      {"jump_down_err", "X", "half its bracket"},
      {"hysteresis", "X", "jump_up - jump_down: the width of the band where the two branches differ"},
      {"hysteresis_err", "X", "standard error of hysteresis: the two half brackets in quadrature"},
      {"area", "X.Y", "integral of (Y_down - Y_up) dX over lo..hi: the area between the branches, positive where the "
                      "down branch lies above"},
      {"area_err", "X.Y", "standard error of area: area_stat and area_grid in quadrature"},
      {"area_stat", "X.Y", "the part of area_err from the errors of Y"},
      {"area_grid", "X.Y", "the part from the grid: each jump's height times half its bracket"},
      {"lo", "X", "lowest X of the area"},
      {"hi", "X", "highest X of the area"},
  };
  return c;
}

void add_hysteresis_row(Table& t, const Hysteresis& h) {
  t.add({{"jump_up", h.up}, {"jump_up_err", h.up_err}, {"jump_down", h.down}, {"jump_down_err", h.down_err},
         {"hysteresis", h.width}, {"hysteresis_err", h.width_err}, {"area", h.area}, {"area_err", h.area_err},
         {"area_stat", h.area_stat}, {"area_grid", h.area_grid}, {"lo", h.lo}, {"hi", h.hi}});
}

}  // namespace gr
