#include "analysis/jumps.hpp"

#include <algorithm>
#include <cmath>

namespace gr {

std::vector<Jump> find_jumps(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma) {
  std::vector<Jump> jumps;
  const size_t n = x.size();
  if (n < 3) return jumps;  // a step needs a neighbour to be compared with
  // Slopes, not steps: on a grid of mixed spacing (a finer sweep across a
  // bracket) a step is compared with its neighbours per unit of x.
  auto step = [&](size_t i) { return y[i + 1] - y[i]; };
  auto slope = [&](size_t a, size_t b) { return (y[b] - y[a]) / (x[b] - x[a]); };
  auto known = [&](size_t i) { return !sigma.empty() && std::isfinite(sigma[i]) && sigma[i] > 0; };
  // The larger of the slopes just outside the points a..b, 0 where none.
  auto trend = [&](size_t a, size_t b) {
    double t = 0;
    if (a > 0) t = std::max(t, std::fabs(slope(a - 1, a)));
    if (b + 1 < n) t = std::max(t, std::fabs(slope(b, b + 1)));
    return t;
  };
  // Where a point has no error, the curve's own noise: the second
  // differences of white noise of deviation s have deviation sqrt(6) s, and
  // their median absolute value, 0.6745 times that, is not moved by a jump.
  std::vector<double> second;
  for (size_t i = 1; i + 1 < n; ++i) second.push_back(std::fabs(y[i + 1] - 2 * y[i] + y[i - 1]));
  std::nth_element(second.begin(), second.begin() + static_cast<long>(second.size() / 2), second.end());
  const double own = second[second.size() / 2] / (0.6745 * std::sqrt(6.0));
  auto error = [&](size_t i) { return known(i) ? sigma[i] : own; };
  auto jump = [&](size_t a, size_t b) {
    const double d = std::fabs(y[b] - y[a]), s = std::fabs(slope(a, b)), t = trend(a, b);
    if (!(s >= jump_ratio * t) || d == 0) return false;
    if (d < jump_noise * std::hypot(error(a), error(b))) return false;
    Jump j;
    j.at = a;
    j.end = b;
    j.lo = x[a];
    j.hi = x[b];
    j.from = y[a];
    j.to = y[b];
    j.ratio = t > 0 ? s / t : HUGE_VAL;
    jumps.push_back(j);
    return true;
  };
  std::vector<bool> taken(n, false);  // points inside or at the ends of a jump
  for (size_t i = 0; i + 1 < n; ++i)
    if (jump(i, i + 1)) taken[i] = taken[i + 1] = true;
  for (size_t i = 0; i + 2 < n; ++i) {
    if (taken[i] || taken[i + 1] || taken[i + 2] || step(i) * step(i + 1) <= 0) continue;
    if (jump(i, i + 2)) taken[i] = taken[i + 1] = taken[i + 2] = true;
  }
  std::sort(jumps.begin(), jumps.end(), [](const Jump& a, const Jump& b) { return a.at < b.at; });
  return jumps;
}

const Jump* jump_at(const std::vector<Jump>& jumps, size_t i, size_t j) {
  const size_t at = std::min(i, j);
  for (const Jump& jp : jumps)
    if (jp.holds(at)) return &jp;
  return nullptr;
}

const Jump* largest_jump(const std::vector<Jump>& jumps) {
  const Jump* best = nullptr;
  for (const Jump& j : jumps)
    if (!best || std::fabs(j.size()) > std::fabs(best->size())) best = &j;
  return best;
}

Column jump_column() {
  return {"jump", "1",
          "1 where Y jumped from the previous frequency of this branch (in omega) to this one (see JUMPS: a step "
          "at least 4 times the steps beside it and 4 standard errors, or two steps together, on the rows of "
          "both); else 0"};
}

}  // namespace gr
