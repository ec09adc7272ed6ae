#include "engine/neighbours.hpp"
#include "engine/clones.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.hpp"

namespace gr {

namespace {

// The largest squared distance of a grain from where it was at the last
// build. A max is exact in any order, so the vectorised reduction and the
// split over threads are deterministic.
GR_VECTOR_CLONES double max_displacement2(
    size_t n, const double* __restrict x, const double* __restrict y, const double* __restrict x0,
    const double* __restrict y0) {
  double max2 = 0.0;
#pragma omp simd reduction(max : max2)
  for (size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x0[i], dy = y[i] - y0[i];
    const double d2 = dx * dx + dy * dy;
    max2 = d2 > max2 ? d2 : max2;  // as std::max, which GCC does not vectorise
  }
  return max2;
}

}  // namespace

bool Neighbours::update(const State& s, bool left_wall) {
  const bool rebuild = stale(s, left_wall, displacement2(s, 0, s.size()));
  if (rebuild) build(s, left_wall);
  return rebuild;
}

double Neighbours::displacement2(const State& s, size_t first, size_t count) const {
  if (x0_.size() != s.size()) return 0.0;  // not built yet: stale() says so
  return max_displacement2(count, s.x.data() + first, s.y.data() + first, x0_.data() + first, y0_.data() + first);
}

bool Neighbours::stale(const State& s, bool left_wall, double max_displacement2) const {
  if (x0_.size() != s.size() || left_wall != left_wall_) return true;
  const double grain = std::sqrt(max_displacement2);
  const double piston = std::fabs(s.piston.y - piston0_);
  // A pair closes by at most twice the largest displacement; a grain and
  // the piston by the sum of theirs.
  return grain + std::max(grain, piston) > skin_;
}

void Neighbours::build(const State& s, bool left_wall) {
  const size_t n = s.size();
  ++builds_;
  left_wall_ = left_wall;
  x0_ = s.x;
  y0_ = s.y;
  piston0_ = s.piston.y;
  pair_i.clear();
  pair_j.clear();
  near_left.clear();
  near_right.clear();
  near_bottom.clear();
  near_top.clear();
  if (n == 0) return;

  double dmax = 0.0, xmin = s.x[0], xmax = s.x[0], ymin = s.y[0], ymax = s.y[0];
  for (size_t i = 0; i < n; ++i) {
    dmax = std::max(dmax, s.diameter[i]);
    xmin = std::min(xmin, s.x[i]);
    xmax = std::max(xmax, s.x[i]);
    ymin = std::min(ymin, s.y[i]);
    ymax = std::max(ymax, s.y[i]);
  }
  // A blown-up run reaches here between the integrator's checks; say so
  // rather than build a grid from NaN.
  bool finite = true;
  for (size_t i = 0; i < n; ++i) finite = finite && std::isfinite(s.x[i] + s.y[i]);
  if (!finite) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "unstable run: a grain position is not finite at t = %.6g (dt = %.3g); try a smaller --dt",
                  s.time, s.dt);
    throw simulation_error(buf);
  }
  // Cells at least one contact range wide; coarser if grains are spread so
  // thin that the grid would dwarf N.
  double cell = dmax + skin_;
  const double limit = 4.0 * static_cast<double>(n) + 16.0;
  while (((xmax - xmin) / cell + 1.0) * ((ymax - ymin) / cell + 1.0) > limit) cell *= 1.5;
  const int nx = static_cast<int>((xmax - xmin) / cell) + 1;
  const int ny = static_cast<int>((ymax - ymin) / cell) + 1;
  cell_head_.assign(static_cast<size_t>(nx) * ny, -1);
  cell_next_.assign(n, -1);
  auto cell_of = [&](size_t i, int& cx, int& cy) {
    cx = std::min(nx - 1, static_cast<int>((s.x[i] - xmin) / cell));
    cy = std::min(ny - 1, static_cast<int>((s.y[i] - ymin) / cell));
  };
  for (size_t i = 0; i < n; ++i) {
    int cx, cy;
    cell_of(i, cx, cy);
    const size_t c = static_cast<size_t>(cy) * nx + cx;
    cell_next_[i] = cell_head_[c];
    cell_head_[c] = static_cast<int>(i);
  }

  auto consider = [&](int i, int j) {
    const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
    const double reach = 0.5 * (s.diameter[i] + s.diameter[j]) + skin_;
    if (dx * dx + dy * dy < reach * reach) {
      pair_i.push_back(std::min(i, j));
      pair_j.push_back(std::max(i, j));
    }
  };
  // Half stencil: each pair of cells is visited once.
  static const int stencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx)
      for (int i = cell_head_[static_cast<size_t>(cy) * nx + cx]; i >= 0; i = cell_next_[i]) {
        for (int j = cell_next_[i]; j >= 0; j = cell_next_[j]) consider(i, j);
        for (const auto& d : stencil) {
          const int ox = cx + d[0], oy = cy + d[1];
          if (ox < 0 || ox >= nx || oy >= ny) continue;
          for (int j = cell_head_[static_cast<size_t>(oy) * nx + ox]; j >= 0; j = cell_next_[j]) consider(i, j);
        }
      }

  // Pairs ordered by their first grain (a counting sort), then by their
  // second, so that each grain's pairs as i are one contiguous range; and for
  // each grain the pairs where it is j. The order, and so the order of every
  // force sum, depends on the pairs alone, not on the cells, the skin or when
  // the list was built: the pairs a larger skin adds are apart, and add 0.
  const size_t pairs = pair_i.size();
  first_pair.assign(n + 1, 0);
  j_start.assign(n + 1, 0);
  for (size_t k = 0; k < pairs; ++k) {
    ++first_pair[pair_i[k] + 1];
    ++j_start[pair_j[k] + 1];
  }
  for (size_t i = 0; i < n; ++i) {
    first_pair[i + 1] += first_pair[i];
    j_start[i + 1] += j_start[i];
  }
  std::vector<int> sorted_i(pairs), sorted_j(pairs);
  std::vector<int>& fill = cell_next_;  // reused as a fill cursor per grain
  std::copy(first_pair.begin(), first_pair.end() - 1, fill.begin());
  for (size_t k = 0; k < pairs; ++k) {
    const int e = fill[pair_i[k]]++;
    sorted_i[e] = pair_i[k];
    sorted_j[e] = pair_j[k];
  }
  // A grain has a handful of pairs as first grain: insertion sort.
  for (size_t i = 0; i < n; ++i)
    for (int e = first_pair[i] + 1; e < first_pair[i + 1]; ++e)
      for (int f = e; f > first_pair[i] && sorted_j[f - 1] > sorted_j[f]; --f) std::swap(sorted_j[f - 1], sorted_j[f]);
  pair_i.swap(sorted_i);
  pair_j.swap(sorted_j);
  j_pairs.resize(pairs);
  std::copy(j_start.begin(), j_start.end() - 1, fill.begin());
  for (size_t k = 0; k < pairs; ++k) j_pairs[fill[pair_j[k]]++] = static_cast<int>(k);
  pair_reach.resize(pairs);
  pair_meff.resize(pairs);
  for (size_t k = 0; k < pairs; ++k) {
    const int i = pair_i[k], j = pair_j[k];
    pair_reach[k] = 0.5 * s.diameter[i] + 0.5 * s.diameter[j];
    pair_meff[k] = s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]);
  }

  for (size_t i = 0; i < n; ++i) {
    const double r = 0.5 * s.diameter[i] + skin_;
    const int id = static_cast<int>(i);
    if (left_wall && s.x[i] - s.walls.left < r) near_left.push_back(id);
    if (s.walls.right - s.x[i] < r) near_right.push_back(id);
    if (s.y[i] - s.walls.bottom < r) near_bottom.push_back(id);
    if (s.piston.y - s.y[i] < r) near_top.push_back(id);
  }
}

void Neighbours::align(ContactHistory& h) const {
  const size_t width = static_cast<size_t>(h.width);
  const size_t n = first_pair.empty() ? 0 : first_pair.size() - 1;
  // h's pairs by their first grain (a counting sort), so that each listed
  // pair looks among the few of its own first grain.
  std::vector<int> start(n + 1, 0), entries(h.pair_i.size());
  for (int i : h.pair_i) ++start[static_cast<size_t>(i) + 1];
  for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t e = 0; e < h.pair_i.size(); ++e) entries[static_cast<size_t>(fill[h.pair_i[e]]++)] = static_cast<int>(e);
  std::vector<double> values(pair_i.size() * width, 0.0);
  for (size_t k = 0; k < pair_i.size(); ++k)
    for (int a = start[pair_i[k]]; a < start[pair_i[k] + 1]; ++a) {
      const size_t e = static_cast<size_t>(entries[static_cast<size_t>(a)]);
      if (h.pair_j[e] != pair_j[k]) continue;
      std::copy_n(h.pair.begin() + static_cast<long>(e * width), width, values.begin() + static_cast<long>(k * width));
      break;
    }
  h.pair_i = pair_i;
  h.pair_j = pair_j;
  h.pair.swap(values);
  std::vector<int> at(n, -1);  // a grain's entry in h's list of one wall
  for (int w = 0; w < 4; ++w) {
    for (size_t e = 0; e < h.wall_grain[w].size(); ++e) at[static_cast<size_t>(h.wall_grain[w][e])] = static_cast<int>(e);
    const std::vector<int>& listed = near(w);
    std::vector<double> v(listed.size() * width, 0.0);
    for (size_t k = 0; k < listed.size(); ++k)
      if (at[listed[k]] >= 0)
        std::copy_n(h.wall[w].begin() + at[listed[k]] * static_cast<long>(width), width, v.begin() + static_cast<long>(k * width));
    for (int g : h.wall_grain[w]) at[static_cast<size_t>(g)] = -1;
    h.wall_grain[w] = listed;
    h.wall[w].swap(v);
  }
}

}  // namespace gr
