#include "analysis/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <utility>
#include <stdexcept>

#include "base/error.hpp"
#include "analysis/record_columns.hpp"

namespace gr {

Spectrum power_spectrum(const std::vector<double>& samples, double interval) {
  const int n = static_cast<int>(samples.size());
  if (n < 2) throw std::invalid_argument("a spectrum needs at least two samples");
  const int bins = n / 2 + 1;
  std::unique_ptr<double, void (*)(void*)> in(fftw_alloc_real(static_cast<size_t>(n)), fftw_free);
  std::unique_ptr<fftw_complex, void (*)(void*)> out(fftw_alloc_complex(static_cast<size_t>(bins)), fftw_free);
  // FFTW_ESTIMATE: the same plan every run, so the same numbers.
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
  std::copy(samples.begin(), samples.end(), in.get());
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  Spectrum s;
  s.nu.resize(static_cast<size_t>(bins));
  s.power.resize(static_cast<size_t>(bins));
  s.coefficient.resize(static_cast<size_t>(bins));
  const double norm = 2.0 / (static_cast<double>(n) * static_cast<double>(n));
  for (int k = 0; k < bins; ++k) {
    const std::complex<double> x(out.get()[k][0], out.get()[k][1]);
    s.coefficient[static_cast<size_t>(k)] = x;
    s.nu[static_cast<size_t>(k)] = k / (n * interval);
    // DC and Nyquist bins have no mirror image: half the one-sided weight.
    const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
    s.power[static_cast<size_t>(k)] = (single ? 0.5 : 1.0) * norm * std::norm(x);
  }
  return s;
}

namespace {

// The spectra of the forces on the top and bottom walls at one frequency,
// over the samples [begin, end).
std::pair<Spectrum, Spectrum> wall_spectra(const DriveRecord& r, const FrequencyRecord& f, int component, size_t begin,
                                           size_t end) {
  const double interval = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  auto part = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<long>(begin), v.begin() + static_cast<long>(end));
  };
  return {power_spectrum(part(component == 0 ? f.top_x : f.top_y), interval),
          power_spectrum(part(component == 0 ? f.bottom_x : f.bottom_y), interval)};
}

struct DriveLine {
  double nu, s_top, s_bottom;
  std::complex<double> x_top, x_bottom;
};

// The drive line of the samples [begin, end) of each wall force, which hold
// `cycles` whole cycles: bin `cycles` of their spectra.
DriveLine drive_line(const DriveRecord& r, const FrequencyRecord& f, int component, size_t begin, size_t end,
                     long cycles) {
  const auto [top, bottom] = wall_spectra(r, f, component, begin, end);
  const size_t k = static_cast<size_t>(cycles);
  if (k + 1 >= top.power.size()) throw std::invalid_argument("the drive line lies at or above the Nyquist frequency");
  return {top.nu[k], top.power[k], bottom.power[k], top.coefficient[k], bottom.coefficient[k]};
}

}  // namespace

Transmission transmission(const DriveRecord& r, const FrequencyRecord& f, int component) {
  const DriveLine line = drive_line(r, f, component, 0, f.top_y.size(), r.cycles);
  Transmission t;
  t.omega = f.omega;
  t.nu = line.nu;
  t.s_top = line.s_top;
  t.s_bottom = line.s_bottom;
  t.eta = t.s_bottom / t.s_top;
  if (!std::isfinite(t.eta))
    throw data_error("", "eta is not finite at omega = " + message_number(f.omega) +
                             ": no force on the top wall at the drive frequency");
  t.phase = std::arg(line.x_bottom / line.x_top);
  return t;
}

bool blocks_resolved(const DriveRecord& r, long blocks) { return blocks >= 2 && r.cycles >= 2 * blocks; }

namespace {

// The drive line of each of `blocks` contiguous blocks of whole measured
// cycles: block j holds cycles floor(j C / B) to floor((j + 1) C / B).
std::vector<DriveLine> block_lines(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  const size_t per_cycle = static_cast<size_t>(r.samples_per_cycle);
  std::vector<DriveLine> lines;
  for (long j = 0; j < blocks; ++j) {
    const long c0 = j * r.cycles / blocks, c1 = (j + 1) * r.cycles / blocks;
    lines.push_back(drive_line(r, f, component, static_cast<size_t>(c0) * per_cycle,
                               static_cast<size_t>(c1) * per_cycle, c1 - c0));
  }
  return lines;
}

// The standard error of the mean of values (at least 2).
double standard_error(const std::vector<double>& values) {
  const double b = static_cast<double>(values.size());
  double mean = 0, var = 0;
  for (double e : values) mean += e / b;
  for (double e : values) var += (e - mean) * (e - mean) / (b - 1);
  return std::sqrt(var / b);
}

}  // namespace

double eta_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  if (!blocks_resolved(r, blocks)) return std::nan("");
  std::vector<double> etas;
  for (const DriveLine& line : block_lines(r, f, component, blocks)) {
    const double eta = line.s_bottom / line.s_top;
    if (!std::isfinite(eta)) return std::nan("");
    etas.push_back(eta);
  }
  return standard_error(etas);
}

double phase_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  if (!blocks_resolved(r, blocks)) return std::nan("");
  const double whole = transmission(r, f, component).phase;
  std::vector<double> offsets;
  for (const DriveLine& line : block_lines(r, f, component, blocks)) {
    const double phase = std::arg(line.x_bottom / line.x_top);
    if (!std::isfinite(phase)) return std::nan("");
    offsets.push_back(std::remainder(phase - whole, 2 * M_PI));
  }
  return standard_error(offsets);
}

Strain drive_strain(const DriveRecord& r, const FrequencyRecord& f, int component) {
  const double interval = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  const size_t k = static_cast<size_t>(r.cycles);  // the drive bin
  const double piston = bin_amplitude(power_spectrum(component == 0 ? f.piston_x : f.piston_y, interval).power.at(k));
  const double bottom = bin_amplitude(power_spectrum(component == 0 ? f.bottom_x : f.bottom_y, interval).power.at(k));
  return strain_of(r, f, piston, bottom);
}

const Columns& transmission_columns() {
  static const Columns c = {
      omega_column(),
      {"nu", "1/t0", "drive frequency nu_d = omega / 2 pi, the centre of the drive bin"},
      {"eta", "1", "transmission S_b(nu_d) / S_t(nu_d)"},
      {"S_t", "f0^2", "power of the force on the top wall at nu_d"},
      {"S_b", "f0^2", "power of the force on the bottom wall at nu_d"},
      {"phase", "rad", "phase of f_b relative to f_t at nu_d, in (-pi, pi]"},
      amplitude_column(),
      load_column(),
      {"eta_sem", "1",
       "standard error of eta: the standard deviation of eta over B contiguous blocks of whole measured cycles, "
       "over sqrt(B) (--blocks); nan with fewer than 2 cycles a block, or where no cycles were measured"},
      branch_column(),
      epsilon_column(),
      stress_column(),
  };
  return c;
}

void add_transmission_row(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  const Transmission x = transmission(r, f, component);
  const Strain strain = drive_strain(r, f, component);
  t.add({{"omega", x.omega}, {"nu", x.nu}, {"eta", x.eta}, {"S_t", x.s_top}, {"S_b", x.s_bottom},
         {"phase", x.phase}, {"amplitude", r.amplitude}, {"p", r.state.piston.static_load},
         {"eta_sem", eta_standard_error(r, f, component, blocks)}, {"branch", static_cast<double>(f.branch)},
         {"epsilon", strain.epsilon}, {"stress", strain.stress}});
}

const Columns& spectrum_columns() {
  static const Columns c = {
      omega_column(),
      {"nu", "1/t0", "frequency of the bin"},
      {"S_t", "f0^2", "power of the force on the top wall in the bin"},
      {"S_b", "f0^2", "power of the force on the bottom wall in the bin"},
      branch_column(),
  };
  return c;
}

void add_spectrum_rows(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component) {
  const auto [top, bottom] = wall_spectra(r, f, component, 0, f.top_y.size());
  for (size_t k = 0; k < top.nu.size(); ++k)
    t.add({{"omega", f.omega}, {"nu", top.nu[k]}, {"S_t", top.power[k]}, {"S_b", bottom.power[k]},
           {"branch", static_cast<double>(f.branch)}});
}

}  // namespace gr
