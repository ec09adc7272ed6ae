#include "analysis/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <functional>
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

// Bin `harmonic` x `cycles` (the drive line, or its harmonic) of s; throws
// where it is not below the Nyquist bin.
double line_power(const Spectrum& s, long cycles, long harmonic = 1) {
  const size_t k = static_cast<size_t>(harmonic * cycles);
  if (k + 1 >= s.power.size()) throw std::invalid_argument("the drive line lies at or above the Nyquist frequency");
  return s.power[k];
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
  const double s_top = line_power(top, cycles);
  const size_t k = static_cast<size_t>(cycles);
  return {top.nu[k], s_top, bottom.power[k], top.coefficient[k], bottom.coefficient[k]};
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

// A quantity of the two walls' spectra over a window of `cycles` whole cycles.
using SpectralValue = std::function<double(const Spectrum& top, const Spectrum& bottom, long cycles)>;

// The standard error of value from the spread of its values over the blocks
// of the measured cycles (eta_standard_error, above: the same blocks for
// every quantity); nan as said there.
double block_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks,
                            const SpectralValue& value) {
  if (!blocks_resolved(r, blocks)) return std::nan("");
  const size_t per_cycle = static_cast<size_t>(r.samples_per_cycle);
  std::vector<double> values;
  for (long j = 0; j < blocks; ++j) {
    // Block j: cycles floor(j C / B) to floor((j + 1) C / B), whole cycles.
    const long c0 = j * r.cycles / blocks, c1 = (j + 1) * r.cycles / blocks;
    const auto [top, bottom] =
        wall_spectra(r, f, component, static_cast<size_t>(c0) * per_cycle, static_cast<size_t>(c1) * per_cycle);
    const double v = value(top, bottom, c1 - c0);
    if (!std::isfinite(v)) return std::nan("");
    values.push_back(v);
  }
  const double b = static_cast<double>(blocks);
  double mean = 0, var = 0;
  for (double e : values) mean += e / b;
  for (double e : values) var += (e - mean) * (e - mean) / (b - 1);
  return std::sqrt(var / b);
}

}  // namespace

double eta_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  return block_standard_error(r, f, component, blocks, [](const Spectrum& top, const Spectrum& bottom, long cycles) {
    return line_power(bottom, cycles) / line_power(top, cycles);
  });
}

// The blocks' phases as offsets from the whole window's, taken into
// (-pi, pi], so that a phase near +-pi does not spread by 2 pi.
double phase_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  if (!blocks_resolved(r, blocks)) return std::nan("");
  const double whole = transmission(r, f, component).phase;
  return block_standard_error(r, f, component, blocks, [whole](const Spectrum& top, const Spectrum& bottom, long cycles) {
    line_power(top, cycles);  // refuses a drive line at or above the Nyquist bin
    const size_t k = static_cast<size_t>(cycles);
    return std::remainder(std::arg(bottom.coefficient[k] / top.coefficient[k]) - whole, 2 * M_PI);
  });
}

Strain drive_strain(const DriveRecord& r, const FrequencyRecord& f, int component) {
  const double interval = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  const size_t k = static_cast<size_t>(r.cycles);  // the drive bin
  const double piston = bin_amplitude(power_spectrum(component == 0 ? f.piston_x : f.piston_y, interval).power.at(k));
  const double bottom = bin_amplitude(power_spectrum(component == 0 ? f.bottom_x : f.bottom_y, interval).power.at(k));
  return strain_of(r, f, piston, bottom);
}

namespace {

double sinc(double x) { return x == 0 ? 1.0 : std::sin(x) / x; }

// S(k nu_d) / S(nu_d) of the force itself from the spectrum of its box-car
// samples (samples per cycle), or nan at or above the Nyquist frequency.
double harmonic_ratio(const Spectrum& s, long cycles, long k, long samples) {
  if (static_cast<size_t>(k * cycles) + 1 >= s.power.size() || !(line_power(s, cycles) > 0)) return std::nan("");
  const double boxcar = sinc(M_PI / static_cast<double>(samples)) / sinc(M_PI * static_cast<double>(k) / static_cast<double>(samples));
  return line_power(s, cycles, k) / line_power(s, cycles) * boxcar * boxcar;
}

}  // namespace

Harmonics harmonics(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  const long spc = r.samples_per_cycle;
  auto of = [&](bool top_wall, long k) -> SpectralValue {
    return [=](const Spectrum& top, const Spectrum& bottom, long cycles) {
      return harmonic_ratio(top_wall ? top : bottom, cycles, k, spc);
    };
  };
  const auto [top, bottom] = wall_spectra(r, f, component, 0, f.top_y.size());
  Harmonics h;
  h.h2_top = of(true, 2)(top, bottom, r.cycles);
  h.h3_top = of(true, 3)(top, bottom, r.cycles);
  h.h2_bottom = of(false, 2)(top, bottom, r.cycles);
  h.h3_bottom = of(false, 3)(top, bottom, r.cycles);
  h.h2_top_sem = block_standard_error(r, f, component, blocks, of(true, 2));
  h.h3_top_sem = block_standard_error(r, f, component, blocks, of(true, 3));
  h.h2_bottom_sem = block_standard_error(r, f, component, blocks, of(false, 2));
  h.h3_bottom_sem = block_standard_error(r, f, component, blocks, of(false, 3));
  return h;
}

const Columns& harmonic_columns() {
  static const Columns c = {
      {"h2_t", "1",
       "S_t(2 nu_d) / S_t(nu_d): the power of the second harmonic of the force of the grains on the top wall (the "
       "driven side) over that of its drive line, corrected for the samples' box-car; nan at or above the Nyquist "
       "frequency"},
      {"h2_t_sem", "1", "standard error of h2_t, over the blocks of eta_sem"},
      {"h3_t", "1", "S_t(3 nu_d) / S_t(nu_d), the third harmonic of the same force, likewise"},
      {"h3_t_sem", "1", "standard error of h3_t"},
      {"h2_b", "1",
       "S_b(2 nu_d) / S_b(nu_d): the second harmonic of the force on the bottom wall (the transmitted side) over "
       "its drive line, likewise"},
      {"h2_b_sem", "1", "standard error of h2_b"},
      {"h3_b", "1", "S_b(3 nu_d) / S_b(nu_d), the third harmonic of the force on the bottom wall, likewise"},
      {"h3_b_sem", "1", "standard error of h3_b"},
  };
  return c;
}

void add_harmonic_row(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component, long blocks) {
  const Harmonics h = harmonics(r, f, component, blocks);
  t.add({{"h2_t", h.h2_top}, {"h2_t_sem", h.h2_top_sem}, {"h3_t", h.h3_top}, {"h3_t_sem", h.h3_top_sem},
         {"h2_b", h.h2_bottom}, {"h2_b_sem", h.h2_bottom_sem}, {"h3_b", h.h3_bottom}, {"h3_b_sem", h.h3_bottom_sem}});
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
