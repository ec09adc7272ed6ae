// Power spectra of sampled wall forces (FFTW), and the transmission at the
// drive frequency (doc/design.md 2 step 4).
#pragma once
#include <complex>
#include <vector>

#include "record.hpp"
#include "tsv.hpp"

namespace gr {

struct Spectrum {
  std::vector<double> nu;     // cyclic frequency of each bin, k / (n dt_sample)
  std::vector<double> power;  // 2 |X_k|^2 / n^2: a sine of amplitude a gives a^2 / 2 in its bin
  std::vector<std::complex<double>> coefficient;  // X_k
};

// One-sided spectrum of n real samples spaced by interval.
Spectrum power_spectrum(const std::vector<double>& samples, double interval);

struct Transmission {
  double omega, nu;
  double eta;      // S_b / S_t at the drive bin
  double s_top, s_bottom;
  double phase;    // arg(X_b / X_t) at the drive bin, radians
};

// The drive bin is bin CYCLES of the measured window (whole cycles).
// component: 0 for x, 1 for y.
Transmission transmission(const DriveRecord& r, const FrequencyRecord& f, int component);

// gr-spectrum's table, one row per frequency of a record.
const Columns& transmission_columns();
void add_transmission_row(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component);
// With --full, the whole spectra: one row per bin and frequency.
const Columns& spectrum_columns();
void add_spectrum_rows(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component);

}  // namespace gr
