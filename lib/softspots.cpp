#include "softspots.hpp"

#include <algorithm>
#include <cmath>

#include "record_columns.hpp"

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

std::vector<SoftSpot> soft_spots(const DisplacementMap& m, double threshold) {
  std::vector<SoftSpot> spots;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double v = m.at(i, j);
      if (!(v > threshold)) continue;
      bool peak = true;
      for (int dj = -1; dj <= 1 && peak; ++dj)
        for (int di = -1; di <= 1 && peak; ++di) {
          if ((di || dj) && i + di >= 0 && i + di < m.nx && j + dj >= 0 && j + dj < m.ny)
            // Ties go to the first node in scan order, so a plateau counts once.
            peak = (dj < 0 || (dj == 0 && di < 0)) ? v > m.at(i + di, j + dj) : v >= m.at(i + di, j + dj);
        }
      if (peak) spots.push_back({m.x0 + i * m.spacing, m.y0 + j * m.spacing, v});
    }
  std::sort(spots.begin(), spots.end(), [](const SoftSpot& a, const SoftSpot& b) { return a.value > b.value; });
  return spots;
}

const Columns& spot_columns() {
  static const Columns c = {
      {"x", "a0", "position of the soft spot, a node of the map"},
      {"y", "a0", "position of the soft spot, a node of the map"},
      {"delta_r", "a0", "the map's value there"},
      {"omega", "rad/t0", "the frequency mapped"},
      amplitude_column(),
      load_column(),
  };
  return c;
}

Table spot_table(const std::vector<SoftSpot>& spots, const DriveRecord& r, const FrequencyRecord& f) {
  Table t(spot_columns());
  for (const auto& s : spots)
    t.add({{"x", s.x}, {"y", s.y}, {"delta_r", s.value}, {"omega", f.omega}, {"amplitude", r.amplitude},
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
