#include "analysis/strain.hpp"

#include <cmath>

namespace gr {

double bin_amplitude(double power) { return std::sqrt(2.0 * power); }

Strain strain_of(const DriveRecord& r, const FrequencyRecord& f, double piston_amplitude, double bottom_amplitude) {
  Strain s;
  double mean = 0;
  for (double y : f.piston_y) mean += y / static_cast<double>(f.piston_y.size());
  s.height = mean - r.state.walls.bottom;
  // The piston is sampled at the end of each interval: its line is the
  // displacement's own. The forces are means over the interval, a box-car
  // that scales a sine by sin(pi / S) / (pi / S) for S samples a cycle
  // (gr-drive(1)): undone here, so that the stress is the force's amplitude.
  const double x = M_PI / static_cast<double>(r.samples_per_cycle);
  s.epsilon = piston_amplitude / s.height;
  s.stress = bottom_amplitude / (std::sin(x) / x) / (r.state.walls.right - r.state.walls.left);
  return s;
}

Column epsilon_column() {
  return {"epsilon", "1",
          "dynamic strain: the amplitude of the piston's displacement at the drive frequency (along the drive) over the "
          "packing's height, the piston's mean position above the bottom wall (gr-spectrum(1), STRAIN)"};
}

Column stress_column() {
  return {"stress", "f0/a0",
          "dynamic stress: the amplitude of the force of the grains on the bottom wall at the drive frequency (the "
          "analysed component) over the wall's length, right - left (gr-spectrum(1), STRAIN)"};
}

Columns at_peak_columns() {
  return {{"phase", "rad",
           "the phase of f_b relative to f_t at omega0 (gr-spectrum's phase), what a resonance tracking at this "
           "peak holds (gr-track(1))"},
          epsilon_column(), stress_column()};
}

double value_at(const Table& t, const std::string& x, const std::string& name, double at, bool angle) {
  if (!t.has_column(name) || !t.has_column(x) || !std::isfinite(at)) return std::nan("");
  const size_t cx = t.column(x, ""), cv = t.column(name, "");
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const double xi = t.rows[i][cx];
    if (xi == at) return t.rows[i][cv];
    if (i + 1 < t.rows.size()) {
      const double xj = t.rows[i + 1][cx];
      if ((xi < at && at < xj) || (xj < at && at < xi)) {
        const double u = (at - xi) / (xj - xi);
        const double a = t.rows[i][cv], b = t.rows[i + 1][cv];
        if (angle) return std::remainder(a + u * std::remainder(b - a, 2 * M_PI), 2 * M_PI);
        return a + u * (b - a);
      }
    }
  }
  return std::nan("");
}

}  // namespace gr
