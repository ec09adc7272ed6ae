#include "spectrum.hpp"

#include <fftw3.h>

#include <memory>
#include <stdexcept>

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

Transmission transmission(const DriveRecord& r, const FrequencyRecord& f, int component) {
  const double interval = 2 * M_PI / f.omega / static_cast<double>(r.samples_per_cycle);
  const Spectrum top = power_spectrum(component == 0 ? f.top_x : f.top_y, interval);
  const Spectrum bottom = power_spectrum(component == 0 ? f.bottom_x : f.bottom_y, interval);
  const size_t k = static_cast<size_t>(r.cycles);
  if (k + 1 >= top.power.size()) throw std::invalid_argument("the drive line lies at or above the Nyquist frequency");
  Transmission t;
  t.omega = f.omega;
  t.nu = top.nu[k];
  t.s_top = top.power[k];
  t.s_bottom = bottom.power[k];
  t.eta = t.s_bottom / t.s_top;
  t.phase = std::arg(bottom.coefficient[k] / top.coefficient[k]);
  return t;
}

}  // namespace gr
