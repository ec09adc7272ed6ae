#include "analysis/softspots.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>

#include "analysis/record_columns.hpp"

namespace gr {

DisplacementMap displacement_map(const State& box, const FrequencyRecord& f, double spacing, double sigma) {
  DisplacementMap m;
  m.spacing = spacing;
  const double width = box.walls.right - box.walls.left, height = box.piston.y - box.walls.bottom;
  m.nx = std::max(2, static_cast<int>(std::floor(width / spacing)) + 1);
  m.ny = std::max(2, static_cast<int>(std::floor(height / spacing)) + 1);
  // Centre the grid in the box.
  m.x0 = box.walls.left + 0.5 * (width - (m.nx - 1) * spacing);
  m.y0 = box.walls.bottom + 0.5 * (height - (m.ny - 1) * spacing);
  std::vector<double> sum(static_cast<size_t>(m.nx) * m.ny, 0.0), weight(sum.size(), 0.0);
  const double reach = 3 * sigma, inv2s2 = 1 / (2 * sigma * sigma);
  for (size_t g = 0; g < f.mean_x.size(); ++g) {
    const int ia = std::max(0, static_cast<int>(std::ceil((f.mean_x[g] - reach - m.x0) / spacing)));
    const int ib = std::min(m.nx - 1, static_cast<int>(std::floor((f.mean_x[g] + reach - m.x0) / spacing)));
    const int ja = std::max(0, static_cast<int>(std::ceil((f.mean_y[g] - reach - m.y0) / spacing)));
    const int jb = std::min(m.ny - 1, static_cast<int>(std::floor((f.mean_y[g] + reach - m.y0) / spacing)));
    for (int j = ja; j <= jb; ++j)
      for (int i = ia; i <= ib; ++i) {
        const double dx = m.x0 + i * spacing - f.mean_x[g], dy = m.y0 + j * spacing - f.mean_y[g];
        const double d2 = dx * dx + dy * dy;
        if (d2 > reach * reach) continue;
        const double w = std::exp(-d2 * inv2s2);
        const size_t k = static_cast<size_t>(j) * m.nx + i;
        sum[k] += w * f.max_displacement[g];
        weight[k] += w;
      }
  }
  m.value.resize(sum.size());
  for (size_t k = 0; k < sum.size(); ++k) m.value[k] = weight[k] > 0 ? sum[k] / weight[k] : 0.0;
  return m;
}

double map_threshold(const DisplacementMap& m, double k) {
  double s = 0, s2 = 0;
  for (double v : m.value) {
    s += v;
    s2 += v * v;
  }
  const double n = static_cast<double>(m.value.size());
  const double mean = s / n;
  return mean + k * std::sqrt(std::max(0.0, s2 / n - mean * mean));
}

FrequencyRecord shuffled_displacements(const FrequencyRecord& f, unsigned long seed) {
  FrequencyRecord out = f;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  if (!out.max_displacement.empty())
    gsl_ran_shuffle(rng, out.max_displacement.data(), out.max_displacement.size(), sizeof(double));
  gsl_rng_free(rng);
  return out;
}

namespace {

size_t find_root(std::vector<size_t>& parent, size_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

}  // namespace

// Nodes join from the highest down; a node none of whose neighbours has
// joined yet starts a component (a local maximum). Where components meet, at
// a node of value v, all but the one with the highest maximum end there:
// their maxima's prominence is their height above v.
std::vector<SoftSpot> local_maxima(const DisplacementMap& m) {
  const size_t n = m.value.size();
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return m.value[a] > m.value[b]; });
  const size_t none = n;
  std::vector<size_t> parent(n, none), top(n, none);  // top: a root's maximum
  std::vector<double> prominence(n, NAN);
  for (size_t u : order) {
    const int i = static_cast<int>(u % m.nx), j = static_cast<int>(u / m.nx);
    size_t best = none;
    std::vector<size_t> roots;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((!di && !dj) || i + di < 0 || i + di >= m.nx || j + dj < 0 || j + dj >= m.ny) continue;
        const size_t w = static_cast<size_t>(j + dj) * m.nx + (i + di);
        if (parent[w] == none) continue;
        const size_t r = find_root(parent, w);
        if (std::find(roots.begin(), roots.end(), r) != roots.end()) continue;
        roots.push_back(r);
        if (best == none || m.value[top[r]] > m.value[top[best]]) best = r;
      }
    if (best == none) {
      parent[u] = u;
      top[u] = u;
      continue;
    }
    parent[u] = best;
    for (size_t r : roots)
      if (r != best) {
        prominence[top[r]] = m.value[top[r]] - m.value[u];
        parent[r] = best;
      }
  }
  std::vector<SoftSpot> spots;
  if (n == 0) return spots;
  const double lowest = m.value[order.back()];
  for (size_t k = 0; k < n; ++k)
    if (top[k] == k) {
      const double p = std::isnan(prominence[k]) ? m.value[k] - lowest : prominence[k];
      spots.push_back({m.x0 + static_cast<double>(k % m.nx) * m.spacing,
                       m.y0 + static_cast<double>(k / m.nx) * m.spacing, m.value[k], p});
    }
  std::stable_sort(spots.begin(), spots.end(), [](const SoftSpot& a, const SoftSpot& b) { return a.value > b.value; });
  return spots;
}

namespace {

double median_of(std::vector<double> v) {
  const size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double upper = v[h];
  if (v.size() % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + h));
}

// 1.4826 times the median absolute deviation from the median.
double spread_of(const std::vector<double>& v) {
  if (v.empty()) return 0;
  const double mid = median_of(v);
  std::vector<double> deviation;
  for (double x : v) deviation.push_back(std::fabs(x - mid));
  return 1.4826 * median_of(deviation);
}

}  // namespace

double robust_spread(const DisplacementMap& m) { return spread_of(m.value); }

std::vector<GrainExcess> grain_excesses(const FrequencyRecord& f, double radius) {
  const size_t n = f.max_displacement.size();
  std::vector<GrainExcess> out(n);
  const double r2 = radius * radius;
  for (size_t i = 0; i < n; ++i) {
    std::vector<double> around;
    bool highest = true;
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = f.mean_x[j] - f.mean_x[i], dy = f.mean_y[j] - f.mean_y[i];
      if (dx * dx + dy * dy > r2) continue;
      around.push_back(f.max_displacement[j]);
      highest = highest && f.max_displacement[j] < f.max_displacement[i];
    }
    out[i].neighbours = around.size();
    out[i].highest = highest && !around.empty();
    out[i].excess = around.empty() ? 0.0 : f.max_displacement[i] - median_of(around);
  }
  return out;
}

std::vector<SoftSpot> outlier_grains(const FrequencyRecord& f, double radius, double k, double* spread) {
  const std::vector<GrainExcess> e = grain_excesses(f, radius);
  std::vector<double> excess;
  for (const auto& g : e)
    if (g.neighbours > 0) excess.push_back(g.excess);
  const double mid = excess.empty() ? 0.0 : median_of(excess);
  const double s = spread_of(excess);
  if (spread) *spread = s;
  std::vector<SoftSpot> spots;
  for (size_t i = 0; i < e.size(); ++i)
    if (e[i].highest && e[i].excess - mid > k * s && s > 0)
      spots.push_back({f.mean_x[i], f.mean_y[i], f.max_displacement[i], e[i].excess - mid});
  std::sort(spots.begin(), spots.end(), [](const SoftSpot& a, const SoftSpot& b) { return a.value > b.value; });
  return spots;
}

std::vector<SoftSpot> prominent_spots(const DisplacementMap& m, double k) {
  // A map flat but for rounding has a spread of rounding: its maxima are
  // not spots, whatever K.
  double largest = 0;
  for (double v : m.value) largest = std::max(largest, std::fabs(v));
  const double least = std::max(k * robust_spread(m), 1e-9 * largest);
  std::vector<SoftSpot> spots;
  for (const auto& s : local_maxima(m))
    if (s.prominence > least) spots.push_back(s);
  return spots;
}

std::vector<SoftSpot> soft_spots(const DisplacementMap& m, double threshold) {
  std::vector<SoftSpot> spots;
  for (const auto& s : local_maxima(m))
    if (s.value > threshold) spots.push_back(s);
  return spots;
}

const Columns& spot_columns() {
  static const Columns c = {
      {"x", "a0", "position of the soft spot: a node of the map (with --outliers, the grain's mean position)"},
      {"y", "a0", "position of the soft spot: a node of the map (with --outliers, the grain's mean position)"},
      {"delta_r", "a0", "the map's value there (with --outliers, the grain's delta r_i)"},
      {"prominence", "a0",
       "how far the map descends from it before it reaches a higher maximum (with --outliers, the grain's "
       "excess over its neighbours' median, less the median excess)"},
      {"omega", "rad/t0", "the frequency mapped"},
      amplitude_column(),
      load_column(),
  };
  return c;
}

Table spot_table(const std::vector<SoftSpot>& spots, const DriveRecord& r, const FrequencyRecord& f) {
  Table t(spot_columns());
  for (const auto& s : spots)
    t.add({{"x", s.x}, {"y", s.y}, {"delta_r", s.value}, {"prominence", s.prominence}, {"omega", f.omega}, {"amplitude", r.amplitude},
           {"p", r.state.piston.static_load}});
  return t;
}

const Columns& map_columns() {
  static const Columns c = {
      {"x", "a0", "node of the grid"},
      {"y", "a0", "node of the grid"},
      {"delta_r", "a0", "kernel average of the grains' largest displacements delta r_i there"},
  };
  return c;
}

Table map_table(const DisplacementMap& m) {
  Table t(map_columns());
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) t.add({{"x", m.x0 + i * m.spacing}, {"y", m.y0 + j * m.spacing}, {"delta_r", m.at(i, j)}});
  t.block_rows = static_cast<size_t>(m.nx);
  return t;
}

}  // namespace gr
